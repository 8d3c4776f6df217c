#pragma once
// Offscreen rendering of one fixed model camera into an Image, shared by the MuJoCo
// environments. Private: includes mujoco.h.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "detail/offscreen_context.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {
namespace detail {

struct CameraOptions {
  int camera = -1;  // model camera id
  int width = 64;
  int height = 64;
  std::string backend = "auto";  // OffscreenContext's
  bool shadows = false;          // shadows and reflections
  int hidden_group = -1;         // geoms of this group are not drawn; -1: all are
};

class CameraRenderer {
 public:
  // Sizes the model's offscreen buffer to the image (a larger one costs resolve time) and
  // sets up the GL context and MuJoCo's scene. Throws RenderError.
  CameraRenderer(mjModel* model, const CameraOptions& options);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Renders the data's configuration into `out` (top row first); the caller keeps the
  // kinematics current (mj_step leaves those of the pre-step configuration). Hot path: keeps
  // `out` as it was where the context cannot be made current.
  void render(const mjModel* model, mjData* data, Image& out);

  // A black image of the camera's size: the frame before the first episode.
  Image blank() const;

  const std::string& backend() const { return gl_->backend(); }

 private:
  CameraOptions options_;
  // The GL context is created first and destroyed last.
  std::unique_ptr<OffscreenContext> gl_;
  mjvScene scene_;
  mjvCamera cam_;
  mjvOption option_;
  mjrContext context_;
  bool ready_ = false;
  std::vector<std::uint8_t> raw_pixels_;  // bottom row first, as mjr_readPixels gives it
};

}  // namespace detail
}  // namespace ssosil_sim
