#include "render/gl_context.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <cstdio>

namespace auvsim {

void GlContext::QueryStrings() {
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "");
  };
  version_ = text(GL_VERSION);
  renderer_ = text(GL_RENDERER);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw GlContextError(backend() + ": OpenGL 3.3 needed, got '" + version_ + "' on '" +
                         renderer_ + "'");
  }
}

std::vector<std::string> GlContextBackends() { return {"egl", "osmesa"}; }

std::unique_ptr<GlContext> CreateGlContext(const std::string& backend, std::string* fallback_note) {
  if (backend == "egl") return CreateEglContext();
  if (backend == "osmesa") return CreateOsMesaContext();
  if (backend == "auto") {
    try {
      return CreateEglContext();
    } catch (const GlContextError& e) {
      if (fallback_note) *fallback_note = std::string(e.what()) + "; falling back to osmesa";
      return CreateOsMesaContext();
    }
  }
  std::string names = "auto";
  for (const std::string& b : GlContextBackends()) names += (names.empty() ? "" : ", ") + b;
  throw GlContextError("unknown GL backend '" + backend + "' (available: " + names + ")");
}

}  // namespace auvsim
