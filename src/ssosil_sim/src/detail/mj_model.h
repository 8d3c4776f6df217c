#pragma once
// RAII owners of MuJoCo's model and data, and MJCF loading with MuJoCo's own message. Private:
// includes mujoco.h.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace detail {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// MuJoCo's default error handler calls exit(). During setup, turn its fatal errors into
// RenderError instead; restored on scope exit. (Setup only: not used on the hot path.)
class ScopedMujocoErrorsThrow {
 public:
  ScopedMujocoErrorsThrow() : previous_(mju_user_error) { mju_user_error = &throwError; }
  ~ScopedMujocoErrorsThrow() { mju_user_error = previous_; }
  ScopedMujocoErrorsThrow(const ScopedMujocoErrorsThrow&) = delete;
  ScopedMujocoErrorsThrow& operator=(const ScopedMujocoErrorsThrow&) = delete;

 private:
  static void throwError(const char* msg) { throw RenderError(std::string("MuJoCo: ") + msg); }
  void (*previous_)(const char*);
};

// Loads an MJCF file. Throws RenderError "cannot load <what> model '<path>': <MuJoCo's
// message>".
inline ModelPtr loadModel(const std::string& path, const std::string& what) {
  char error[1024] = "";
  ModelPtr model(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!model) throw RenderError("cannot load " + what + " model '" + path + "': " + error);
  return model;
}

// The id of a named model element; -1 if the model has none of that name.
inline int findId(const mjModel* m, int type, const std::string& name) {
  return mj_name2id(m, type, name.c_str());
}

}  // namespace detail
}  // namespace ssosil_sim
