#include "detail/offscreen_context.h"

// Prototypes off: every EGL/OSMesa function is looked up at run time (see GlLibraries).
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace detail {
namespace {

// Why the GL platform libraries are dlopen()ed instead of linked: MuJoCo 2.2 resolves its GL
// functions once per process, through the first of eglGetProcAddress / OSMesaGetProcAddress /
// glXGetProcAddressARB that it finds in the global symbol table, else through the first GL
// platform library loaded. Linking libEGL would therefore make it use EGL's dispatch even for
// an OSMesa context. So libEGL is loaded RTLD_LOCAL (MuJoCo then finds it by its loaded name)
// and libOSMesa RTLD_GLOBAL (MuJoCo then finds OSMesaGetProcAddress first, even if a failed
// EGL attempt left libEGL loaded). The libraries stay loaded for the life of the process.

struct EglApi {
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLQUERYSTRINGPROC queryString = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC getCurrentContext = nullptr;
  std::string error;  // non-empty if the library could not be loaded
};

struct OsmesaApi {
  using CreateContextExt = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
  using DestroyContext = void (*)(OSMesaContext);
  using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using GetCurrentContext = OSMesaContext (*)();
  CreateContextExt createContextExt = nullptr;
  DestroyContext destroyContext = nullptr;
  MakeCurrent makeCurrent = nullptr;
  GetCurrentContext getCurrentContext = nullptr;
  std::string error;
};

template <typename F>
bool loadSymbol(void* lib, const char* name, F* out, std::string* error) {
  *out = reinterpret_cast<F>(dlsym(lib, name));
  if (*out == nullptr && error->empty()) *error = std::string("missing symbol ") + name;
  return *out != nullptr;
}

const EglApi& egl() {
  static const EglApi api = [] {
    EglApi a;
    void* lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
      a.error = std::string("cannot load libEGL.so.1: ") + dlerror();
      return a;
    }
    loadSymbol(lib, "eglGetProcAddress", &a.getProcAddress, &a.error);
    loadSymbol(lib, "eglQueryString", &a.queryString, &a.error);
    loadSymbol(lib, "eglGetError", &a.getError, &a.error);
    loadSymbol(lib, "eglInitialize", &a.initialize, &a.error);
    loadSymbol(lib, "eglTerminate", &a.terminate, &a.error);
    loadSymbol(lib, "eglChooseConfig", &a.chooseConfig, &a.error);
    loadSymbol(lib, "eglBindAPI", &a.bindApi, &a.error);
    loadSymbol(lib, "eglCreateContext", &a.createContext, &a.error);
    loadSymbol(lib, "eglDestroyContext", &a.destroyContext, &a.error);
    loadSymbol(lib, "eglMakeCurrent", &a.makeCurrent, &a.error);
    loadSymbol(lib, "eglGetCurrentContext", &a.getCurrentContext, &a.error);
    return a;
  }();
  return api;
}

const OsmesaApi& osmesa() {
  static const OsmesaApi api = [] {
    OsmesaApi a;
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
    if (lib == nullptr) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_GLOBAL);
    if (lib == nullptr) {
      a.error = std::string("cannot load libOSMesa.so.8: ") + dlerror();
      return a;
    }
    loadSymbol(lib, "OSMesaCreateContextExt", &a.createContextExt, &a.error);
    loadSymbol(lib, "OSMesaDestroyContext", &a.destroyContext, &a.error);
    loadSymbol(lib, "OSMesaMakeCurrent", &a.makeCurrent, &a.error);
    loadSymbol(lib, "OSMesaGetCurrentContext", &a.getCurrentContext, &a.error);
    return a;
  }();
  return api;
}

// The backend MuJoCo's GL loader was (or will be) bound to in this process; the first
// context decides, and a context of the other kind would render garbage, so it is refused.
std::mutex& backendMutex() {
  static std::mutex m;
  return m;
}
std::string& processBackend() {
  static std::string b;
  return b;
}

std::string eglErrorString() {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "0x%04x", static_cast<unsigned>(egl().getError()));
  return buf;
}

// eglGetPlatformDisplayEXT returns the same EGLDisplay for every caller in the process and
// one eglTerminate() would kill every context on it, so the display is reference-counted.
class SurfacelessDisplay {
 public:
  static EGLDisplay acquire() {
    std::lock_guard<std::mutex> lock(mutex());
    if (count() == 0) {
      const EglApi& api = egl();
      if (!api.error.empty()) throw RenderError("EGL: " + api.error);
      const char* ext = api.queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
      if (ext == nullptr || std::strstr(ext, "EGL_MESA_platform_surfaceless") == nullptr) {
        throw RenderError("EGL: EGL_MESA_platform_surfaceless is not available");
      }
      auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
          api.getProcAddress("eglGetPlatformDisplayEXT"));
      if (get_platform_display == nullptr) {
        throw RenderError("EGL: eglGetPlatformDisplayEXT is not available");
      }
      EGLDisplay display =
          get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display == EGL_NO_DISPLAY) {
        throw RenderError("EGL: no surfaceless display (" + eglErrorString() + ")");
      }
      EGLint major = 0, minor = 0;
      if (api.initialize(display, &major, &minor) != EGL_TRUE) {
        throw RenderError("EGL: eglInitialize failed (" + eglErrorString() + ")");
      }
      display_() = display;
    }
    ++count();
    return display_();
  }

  static void release() {
    std::lock_guard<std::mutex> lock(mutex());
    if (count() > 0 && --count() == 0) {
      egl().terminate(display_());
      display_() = EGL_NO_DISPLAY;
    }
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& count() {
    static int c = 0;
    return c;
  }
  static EGLDisplay& display_() {
    static EGLDisplay d = EGL_NO_DISPLAY;
    return d;
  }
};

}  // namespace

struct OffscreenContext::Impl {
  std::string backend;

  // EGL
  EGLDisplay egl_display = EGL_NO_DISPLAY;
  EGLContext egl_context = EGL_NO_CONTEXT;

  // OSMesa
  OSMesaContext osmesa_context = nullptr;
  std::vector<std::uint8_t> osmesa_buffer;
  int width = 0;
  int height = 0;

  ~Impl() { destroy(); }

  void initEgl() {
    egl_display = SurfacelessDisplay::acquire();
    const EglApi& api = egl();
    try {
      // Surfaceless configs are pbuffer-capable only; the default EGL_WINDOW_BIT matches none.
      const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                       EGL_PBUFFER_BIT,
                                       EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT,
                                       EGL_RED_SIZE,
                                       8,
                                       EGL_GREEN_SIZE,
                                       8,
                                       EGL_BLUE_SIZE,
                                       8,
                                       EGL_NONE};
      EGLConfig config = nullptr;
      EGLint num_configs = 0;
      if (api.chooseConfig(egl_display, config_attribs, &config, 1, &num_configs) != EGL_TRUE ||
          num_configs < 1) {
        throw RenderError("EGL: no OpenGL config (" + eglErrorString() + ")");
      }
      if (api.bindApi(EGL_OPENGL_API) != EGL_TRUE) {
        throw RenderError("EGL: eglBindAPI(EGL_OPENGL_API) failed (" + eglErrorString() + ")");
      }
      // No attributes: Mesa then gives a compatibility-profile context, which MuJoCo needs.
      egl_context = api.createContext(egl_display, config, EGL_NO_CONTEXT, nullptr);
      if (egl_context == EGL_NO_CONTEXT) {
        throw RenderError("EGL: eglCreateContext failed (" + eglErrorString() + ")");
      }
      if (api.makeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context) != EGL_TRUE) {
        throw RenderError("EGL: eglMakeCurrent without a surface failed (" + eglErrorString() +
                          ")");
      }
    } catch (...) {
      destroy();
      throw;
    }
    backend = "egl";
  }

  void initOsmesa() {
    const OsmesaApi& api = osmesa();
    if (!api.error.empty()) throw RenderError("OSMesa: " + api.error);
    // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer.
    osmesa_context = api.createContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (osmesa_context == nullptr) {
      throw RenderError("OSMesa: OSMesaCreateContextExt failed");
    }
    osmesa_buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
    if (!api.makeCurrent(osmesa_context, osmesa_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      destroy();
      throw RenderError("OSMesa: OSMesaMakeCurrent failed");
    }
    backend = "osmesa";
  }

  bool makeCurrent() {
    if (egl_context != EGL_NO_CONTEXT) {
      const EglApi& api = egl();
      if (api.getCurrentContext() == egl_context) return true;
      return api.makeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context) == EGL_TRUE;
    }
    if (osmesa_context != nullptr) {
      const OsmesaApi& api = osmesa();
      if (api.getCurrentContext() == osmesa_context) return true;
      return api.makeCurrent(osmesa_context, osmesa_buffer.data(), GL_UNSIGNED_BYTE, width,
                             height) != 0;
    }
    return false;
  }

  void release() {
    if (egl_context != EGL_NO_CONTEXT) {
      const EglApi& api = egl();
      if (api.getCurrentContext() == egl_context) {
        api.makeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      }
    }
    if (osmesa_context != nullptr) {
      const OsmesaApi& api = osmesa();
      if (api.getCurrentContext() == osmesa_context) {
        api.makeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
      }
    }
  }

  void destroy() {
    if (egl_context != EGL_NO_CONTEXT) {
      const EglApi& api = egl();
      if (api.getCurrentContext() == egl_context) {
        api.makeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      }
      api.destroyContext(egl_display, egl_context);
      egl_context = EGL_NO_CONTEXT;
    }
    if (egl_display != EGL_NO_DISPLAY) {
      SurfacelessDisplay::release();
      egl_display = EGL_NO_DISPLAY;
    }
    if (osmesa_context != nullptr) {
      osmesa().destroyContext(osmesa_context);
      osmesa_context = nullptr;
    }
  }
};

OffscreenContext::OffscreenContext(const std::string& backend, int width, int height)
    : impl_(new Impl) {
  if (width <= 0 || height <= 0) {
    throw RenderError("offscreen context: bad size " + std::to_string(width) + "x" +
                      std::to_string(height));
  }
  if (backend != "auto" && backend != "egl" && backend != "osmesa") {
    throw RenderError("unknown render backend '" + backend + "': expected auto, egl or osmesa");
  }
  impl_->width = width;
  impl_->height = height;

  std::lock_guard<std::mutex> lock(backendMutex());
  std::string& bound = processBackend();
  const std::string wanted = backend == "auto" ? bound : backend;
  if (!bound.empty() && !wanted.empty() && wanted != bound) {
    throw RenderError("render backend '" + backend + "' requested, but this process already " +
                      "renders with '" + bound + "' (MuJoCo binds its GL functions once)");
  }
  if (wanted == "egl") {
    impl_->initEgl();
  } else if (wanted == "osmesa") {
    impl_->initOsmesa();
  } else {  // auto, first context of the process
    try {
      impl_->initEgl();
    } catch (const RenderError& egl_error) {
      try {
        impl_->initOsmesa();
      } catch (const RenderError& osmesa_error) {
        throw RenderError(std::string("no headless OpenGL context: ") + egl_error.what() + "; " +
                          osmesa_error.what());
      }
    }
  }
  bound = impl_->backend;
}

OffscreenContext::~OffscreenContext() = default;

bool OffscreenContext::makeCurrent() { return impl_->makeCurrent(); }

void OffscreenContext::release() { impl_->release(); }

const std::string& OffscreenContext::backend() const { return impl_->backend; }

}  // namespace detail
}  // namespace ssosil_sim
