#pragma once

#include <memory>
#include <string>

namespace ssosil_sim {
namespace detail {

// A headless OpenGL context for MuJoCo's offscreen renderer (no X, no window): EGL on Mesa's
// surfaceless platform, or OSMesa. Both render with llvmpipe and give byte-identical images.
// Each environment owns one; it must be current on the calling thread before any mjr_* call.
class OffscreenContext {
 public:
  // backend: "egl", "osmesa", or "auto" (EGL, falling back to OSMesa). width/height size the
  // OSMesa default framebuffer (MuJoCo renders into its own FBO either way).
  // Throws RenderError saying what failed.
  OffscreenContext(const std::string& backend, int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context current on the calling thread; a no-op if it already is. Hot path:
  // returns false instead of throwing.
  bool makeCurrent();

  // Makes no context current on the calling thread, so that another thread may take this
  // one (a context is current on at most one thread). Hot path: no throw.
  void release();

  // "egl" or "osmesa": the backend actually in use.
  const std::string& backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace detail
}  // namespace ssosil_sim
