#pragma once
// An off-screen OpenGL 3.3 core context, behind a small interface so each window-system binding
// (EGL on Mesa's surfaceless platform, and OSMesa, which Mesa 25.1 removed) stays in one file.
// The drawer renders into its own framebuffer object, so a context needs no default framebuffer
// of any particular size.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvsim {

class GlContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the context to the calling thread. Throws GlContextError on failure.
  virtual void MakeCurrent() = 0;
  virtual std::string backend() const = 0;
  // GL_VERSION / GL_RENDERER, queried once at creation.
  const std::string& version() const { return version_; }
  const std::string& renderer() const { return renderer_; }

 protected:
  GlContext() = default;
  // Called by implementations once current: records the strings and checks GL >= 3.3.
  void QueryStrings();

 private:
  std::string version_;
  std::string renderer_;
};

// Backend names accepted by CreateGlContext besides "auto" (render.backend in the world spec).
std::vector<std::string> GlContextBackends();

// Creates and makes current a context of `backend`: "egl", "osmesa", or "auto" (EGL, and
// OSMesa when EGL cannot be made; then `fallback_note`, if given, says why). Unknown names and
// creation failures throw GlContextError with the reason and the available backends.
std::unique_ptr<GlContext> CreateGlContext(const std::string& backend,
                                           std::string* fallback_note = nullptr);

// Implementations (one file each).
std::unique_ptr<GlContext> CreateEglContext();
std::unique_ptr<GlContext> CreateOsMesaContext();

}  // namespace auvsim
