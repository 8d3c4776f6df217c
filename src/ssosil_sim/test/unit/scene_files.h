#pragma once
// Scene files for the tests: the shipped reacher, and variants of it written to a temporary
// folder (the model path resolved against the shipped models/).

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#ifndef SSOSIL_SIM_SOURCE_DIR
#error "SSOSIL_SIM_SOURCE_DIR must be defined by the build"
#endif

namespace ssosil_sim {
namespace test {

inline std::string reacherScene() {
  return std::string(SSOSIL_SIM_SOURCE_DIR) + "/scenes/reacher.yaml";
}
inline std::string reacherModel() {
  return std::string(SSOSIL_SIM_SOURCE_DIR) + "/models/reacher.xml";
}

// A temporary folder removed with its files at scope exit.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/ssosil_scene_XXXXXX";
    if (!::mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` to <dir>/<name>; returns the path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A shipped task file (scenes/<stem>.yaml) with its model given by absolute path, ready for
// edits.
inline std::string sceneText(const std::string& stem, const std::string& model_file) {
  std::ifstream in(std::string(SSOSIL_SIM_SOURCE_DIR) + "/scenes/" + stem + ".yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "model: ../models/" + model_file;
  const std::size_t at = text.find(key);
  if (at == std::string::npos) throw std::runtime_error(stem + ".yaml has no model line");
  return text.replace(at, key.size(),
                      "model: " + std::string(SSOSIL_SIM_SOURCE_DIR) + "/models/" + model_file);
}
inline std::string reacherText() { return sceneText("reacher", "reacher.xml"); }
// The pointmass as a scene file: its action maps onto actuators.
inline std::string pointmassSceneText() { return sceneText("pointmass_scene", "point_mass.xml"); }

// `text` with the first occurrence of `from` replaced by `to`; throws if absent.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in the scene text");
  return text.replace(at, from.size(), to);
}

}  // namespace test
}  // namespace ssosil_sim
