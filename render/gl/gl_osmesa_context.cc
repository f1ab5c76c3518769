// The OSMesa implementation of GlContext: an OpenGL core context rendering
// into a buffer in client memory. libOSMesa is opened with dlopen when the
// first context is made rather than linked: it pulls in LLVM, whose loading
// would otherwise add about 80 ms to every safetrack command.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl/gl_context.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

// The four OSMesa entry points safetrack uses, looked up once.
struct OsMesaApi {
  decltype(&::OSMesaCreateContextAttribs) create_context = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
  std::string error;
};

const OsMesaApi& LoadOsMesa() {
  static const OsMesaApi api = [] {
    OsMesaApi loaded;
    void* library = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library != nullptr) break;
    }
    if (library == nullptr) {
      loaded.error = "libOSMesa.so.8 not found (Debian: libosmesa6)";
      return loaded;
    }
    auto symbol = [library](const char* name) { return dlsym(library, name); };
    loaded.create_context = reinterpret_cast<decltype(loaded.create_context)>(
        symbol("OSMesaCreateContextAttribs"));
    loaded.make_current = reinterpret_cast<decltype(loaded.make_current)>(
        symbol("OSMesaMakeCurrent"));
    loaded.get_proc_address =
        reinterpret_cast<decltype(loaded.get_proc_address)>(
            symbol("OSMesaGetProcAddress"));
    loaded.destroy_context = reinterpret_cast<decltype(loaded.destroy_context)>(
        symbol("OSMesaDestroyContext"));
    if (!loaded.create_context || !loaded.make_current ||
        !loaded.get_proc_address || !loaded.destroy_context) {
      loaded.error = "libOSMesa lacks OSMesaCreateContextAttribs";
    }
    return loaded;
  }();
  return api;
}

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(OSMesaContext context) : context_(context) {}
  ~OsMesaContext() override { LoadOsMesa().destroy_context(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  GlBackend backend() const override { return GlBackend::kOsMesa; }

  void MakeCurrent(int width, int height) override {
    buffer_.resize(4u * width * height);
    if (!LoadOsMesa().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE,
                                   width, height)) {
      throw std::runtime_error("OSMesaMakeCurrent failed for a " +
                               std::to_string(width) + "x" +
                               std::to_string(height) + " buffer");
    }
  }

  Proc GetProcAddress(const char* name) const override {
    return reinterpret_cast<Proc>(LoadOsMesa().get_proc_address(name));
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
  const OsMesaApi& api = LoadOsMesa();
  if (!api.error.empty()) {
    throw InputError("OpenGL through osmesa: " + api.error);
  }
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
  OSMesaContext context = api.create_context(attributes, nullptr);
  if (context == nullptr) {
    throw InputError(
        "OpenGL through osmesa: OSMesaCreateContextAttribs could not create "
        "an OpenGL 3.3 core context");
  }
  return std::make_unique<OsMesaContext>(context);
}

}  // namespace safetrack
