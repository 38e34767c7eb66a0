// OSMesa (Mesa's off-screen software binding, llvmpipe): core 3.3 with explicit depth and
// stencil bits (OSMesa's defaults are none). Removed in Mesa 25.1; EGL surfaceless replaces it.

#include <GL/osmesa.h>

#include <vector>

#include "render/gl_context.h"

namespace auvsim {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) {
      throw GlContextError(
          "osmesa: OSMesaCreateContextAttribs(core 3.3, depth 24, stencil 8) returned NULL "
          "(is libOSMesa built with gallium llvmpipe? try GALLIUM_DRIVER=llvmpipe)");
    }
    try {
      MakeCurrent();
      QueryStrings();
    } catch (...) {
      OSMesaDestroyContext(context_);  // the destructor does not run for a throwing constructor
      throw;
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  void MakeCurrent() override {
    // The drawer renders into its own FBO; the client buffer only satisfies OSMesa's API.
    if (!OSMesaMakeCurrent(context_, surface_.data(), GL_UNSIGNED_BYTE, kSurfaceSize,
                           kSurfaceSize)) {
      throw GlContextError("osmesa: OSMesaMakeCurrent failed");
    }
  }
  std::string backend() const override { return "osmesa"; }

 private:
  static constexpr int kSurfaceSize = 16;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> surface_ = std::vector<unsigned char>(kSurfaceSize * kSurfaceSize * 4);
};

}  // namespace

std::unique_ptr<GlContext> CreateOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace auvsim
