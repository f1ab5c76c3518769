// The OSMesa implementation of GlContext: an OpenGL core context rendering
// into a buffer in client memory.
#include <GL/osmesa.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl_context.h"
#include "input_error.h"

namespace safetrack {
namespace {

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(OSMesaContext context) : context_(context) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  GlBackend backend() const override { return GlBackend::kOsMesa; }

  void MakeCurrent(int width, int height) override {
    buffer_.resize(4u * width * height);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width,
                           height)) {
      throw std::runtime_error("OSMesaMakeCurrent failed for a " +
                               std::to_string(width) + "x" +
                               std::to_string(height) + " buffer");
    }
  }

  Proc GetProcAddress(const char* name) const override {
    return reinterpret_cast<Proc>(OSMesaGetProcAddress(name));
  }

  const std::uint8_t* DefaultFramebufferPixels() const override {
    return buffer_.data();
  }

 private:
  OSMesaContext context_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> CreateOsMesaContext() {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    throw InputError(
        "OpenGL through osmesa: OSMesaCreateContextAttribs could not create "
        "an OpenGL 3.3 core context");
  }
  return std::make_unique<OsMesaContext>(context);
}

}  // namespace safetrack
