#include "detail/camera_renderer.h"

#include <cstring>

#include "detail/mj_model.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace detail {

CameraRenderer::CameraRenderer(mjModel* model, const CameraOptions& options) : options_(options) {
  model->vis.global.offwidth = options.width;
  model->vis.global.offheight = options.height;
  for (int i = 0; i < model->nlight; ++i) model->light_castshadow[i] = options.shadows ? 1 : 0;

  gl_.reset(new OffscreenContext(options.backend, options.width, options.height));
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  {
    ScopedMujocoErrorsThrow guard;
    mjv_makeScene(model, &scene_, 64 + model->ngeom);
    try {
      mjr_makeContext(model, &context_, mjFONTSCALE_50);
    } catch (...) {
      mjv_freeScene(&scene_);
      throw;
    }
  }
  ready_ = true;
  gl_->release();
  if (context_.offWidth < options.width || context_.offHeight < options.height)
    throw RenderError("offscreen buffer smaller than the image");
  cam_.type = mjCAMERA_FIXED;
  cam_.fixedcamid = options.camera;
  for (int g = 0; g < mjNGROUP; ++g) {
    option_.geomgroup[g] = g == options.hidden_group ? 0 : 1;
    option_.sitegroup[g] = 0;  // sites mark frames (an effector, a goal); the camera sees geoms
  }
  scene_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = options.shadows ? 1 : 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  raw_pixels_.assign(static_cast<std::size_t>(options.width) * options.height * 3, 0);
}

CameraRenderer::~CameraRenderer() {
  if (ready_) {
    gl_->makeCurrent();
    mjr_freeContext(&context_);
    gl_->release();
    mjv_freeScene(&scene_);
  }
}

Image CameraRenderer::blank() const {
  Image image;
  image.width = options_.width;
  image.height = options_.height;
  image.rgb.assign(static_cast<std::size_t>(options_.width) * options_.height * 3, 0);
  return image;
}

void CameraRenderer::render(const mjModel* model, mjData* data, Image& out) {
  if (!ready_ || !gl_->makeCurrent()) return;  // keeps the previous frame
  const int width = options_.width;
  const int height = options_.height;
  mj_camlight(model, data);
  mjv_updateScene(model, data, &option_, nullptr, &cam_, mjCAT_ALL, &scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport = {0, 0, width, height};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(raw_pixels_.data(), nullptr, viewport, &context_);
  out.width = width;
  out.height = height;
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  out.rgb.resize(row * height);
  // OpenGL rows run bottom-up; Image is top row first.
  for (int y = 0; y < height; ++y)
    std::memcpy(out.rgb.data() + row * y, raw_pixels_.data() + row * (height - 1 - y), row);
  // Leave no context current, so the next call may come from another thread (EGL lets a
  // context be current on one thread only); measured free at this frame rate.
  gl_->release();
}

}  // namespace detail
}  // namespace ssosil_sim
