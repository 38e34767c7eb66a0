// EGL on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): no window system, no
// pbuffer, no GPU needed (llvmpipe when there is none); the drawer renders into its own FBO, so
// the context is made current with no surface (EGL_KHR_surfaceless_context). The successor of
// OSMesa, which Mesa 25.1 removed.
//
// Both libraries dispatch GL calls through Mesa's shared glapi, so the gl* entry points the
// drawer calls reach whichever context (OSMesa or EGL) is current on the thread.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "render/gl_context.h"

namespace auvsim {
namespace {

std::string EglErrorName(EGLint error) {
  switch (error) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      break;
  }
  char hex[16];
  std::snprintf(hex, sizeof(hex), "0x%04x", error);
  return hex;
}

[[noreturn]] void FailEgl(const std::string& call) {
  throw GlContextError("egl: " + call + " failed: " + EglErrorName(eglGetError()));
}

bool HasExtension(const char* extensions, const char* name) {
  if (!extensions) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(extensions, name); p; p = std::strstr(p + n, name)) {
    if ((p == extensions || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// The process's surfaceless display, initialized at the first context and never terminated.
// Every eglGetPlatformDisplayEXT call for this platform returns the same display and
// eglTerminate is not reference-counted, so terminating it along with one context would leave
// every other EglContext unable to become current (EGL_BAD_DISPLAY). Staying initialized also
// keeps Mesa's DRI driver loaded: the last eglTerminate unloads it, and what the driver still
// holds in its globals is then reported by LeakSanitizer as leaks from an unknown module.
// A failed initialization throws and is retried by the next context.
EGLDisplay SurfacelessDisplay() {
  static const EGLDisplay display = [] {
    // Client extensions (EGL_NO_DISPLAY): the platform must be there before a display exists.
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!HasExtension(client, "EGL_MESA_platform_surfaceless")) {
      throw GlContextError("egl: EGL_MESA_platform_surfaceless not offered (client extensions: " +
                           std::string(client ? client : "none") + ")");
    }
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw GlContextError("egl: eglGetPlatformDisplayEXT not found");
    const EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) FailEgl("eglGetPlatformDisplayEXT(surfaceless)");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) FailEgl("eglInitialize");
    if (!HasExtension(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      eglTerminate(d);
      throw GlContextError("egl: EGL_KHR_surfaceless_context not offered by the display");
    }
    return d;
  }();
  return display;
}

class EglContext final : public GlContext {
 public:
  EglContext() : display_(SurfacelessDisplay()) {
    try {
      if (!eglBindAPI(EGL_OPENGL_API)) FailEgl("eglBindAPI(EGL_OPENGL_API)");
      // No surface type required (EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which the
      // surfaceless platform has none of): the context never gets a surface.
      const EGLint config_attributes[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                          EGL_NONE};
      EGLConfig config = nullptr;
      EGLint configs = 0;
      if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs) || configs < 1) {
        FailEgl("eglChooseConfig(EGL_OPENGL_BIT)");
      }
      const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                           3,
                                           EGL_CONTEXT_MINOR_VERSION,
                                           3,
                                           EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                           EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                           EGL_NONE};
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
      if (context_ == EGL_NO_CONTEXT) FailEgl("eglCreateContext(core 3.3)");
      MakeCurrent();
      QueryStrings();
    } catch (...) {
      Release();  // the destructor does not run for a throwing constructor
      throw;
    }
  }
  ~EglContext() override { Release(); }

  void MakeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      FailEgl("eglMakeCurrent(no surface)");
    }
  }
  std::string backend() const override { return "egl"; }

 private:
  // Unbinds the context only if it is this thread's current one: another EglContext current
  // here stays current.
  void Release() {
    if (context_ == EGL_NO_CONTEXT) return;
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
    context_ = EGL_NO_CONTEXT;
  }

  const EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> CreateEglContext() { return std::make_unique<EglContext>(); }

}  // namespace auvsim
