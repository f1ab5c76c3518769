#include "render/gl/gl_context.h"

#include <string>

#include "src/base/input_error.h"

namespace safetrack {

std::vector<GlBackend> CompiledGlBackends() {
  std::vector<GlBackend> backends;
#ifdef SAFETRACK_HAVE_OSMESA
  backends.push_back(GlBackend::kOsMesa);
#endif
#ifdef SAFETRACK_HAVE_EGL
  backends.push_back(GlBackend::kEgl);
#endif
  return backends;
}

namespace {

std::unique_ptr<GlContext> CreateCompiled(GlBackend backend) {
#ifdef SAFETRACK_HAVE_OSMESA
  if (backend == GlBackend::kOsMesa) return CreateOsMesaContext();
#endif
#ifdef SAFETRACK_HAVE_EGL
  if (backend == GlBackend::kEgl) return CreateEglContext();
#endif
  throw InputError(
      "OpenGL through " + std::string(ToString(backend)) +
      ": this safetrack was built without it (install " +
      (backend == GlBackend::kOsMesa ? "libosmesa6-dev" : "libegl-dev") +
      " and rebuild)");
}

}  // namespace

std::unique_ptr<GlContext> CreateGlContext(GlBackend backend) {
  if (backend != GlBackend::kAuto) return CreateCompiled(backend);
  std::string reasons;
  for (GlBackend candidate : CompiledGlBackends()) {
    try {
      return CreateCompiled(candidate);
    } catch (const InputError& error) {
      reasons += std::string(reasons.empty() ? "" : "; ") + error.what();
    }
  }
  throw InputError("no OpenGL context could be created" +
                   (reasons.empty()
                        ? std::string(" (built with neither OSMesa nor "
                                      "EGL)")
                        : ": " + reasons));
}

}  // namespace safetrack
