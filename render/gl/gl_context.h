// An OpenGL context for drawing off-screen, with no display: the small
// interface the OpenGL renderer creates its context through. Two
// implementations, one file each: OSMesa (gl_osmesa_context.cc, a context
// with its default framebuffer in client memory) and EGL on Mesa's
// surfaceless platform (gl_egl_context.cc, a context with no default
// framebuffer). Both ask for OpenGL 3.3 core or newer and get Mesa's
// llvmpipe rasterizer. GL functions are looked up through the context, so
// the binary never links a GL library and the two can live side by side
// (Mesa removed OSMesa in 25.1; EGL keeps safetrack working after that).
#ifndef SAFETRACK_RENDER_GL_GL_CONTEXT_H_
#define SAFETRACK_RENDER_GL_GL_CONTEXT_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "src/scenario/render_settings.h"

namespace safetrack {

// The backends this build was compiled with, in the order kAuto tries them.
std::vector<GlBackend> CompiledGlBackends();

class GlContext {
 public:
  using Proc = void (*)();
  virtual ~GlContext() = default;
  virtual GlBackend backend() const = 0;
  // Binds the context to the calling thread; frames will be `width` x
  // `height` (the size of OSMesa's buffer). Throws std::runtime_error.
  virtual void MakeCurrent(int width, int height) = 0;
  // A GL function by name, or nullptr.
  virtual Proc GetProcAddress(const char* name) const = 0;
  // The default framebuffer's pixels in client memory (RGBA8, bottom row
  // first), or nullptr when the context has none and the renderer reads
  // frames back from a framebuffer object of its own.
  virtual const std::uint8_t* DefaultFramebufferPixels() const = 0;
};

// Creates a context with `backend`, or with the first compiled backend that
// works for kAuto. Throws InputError naming the backend and the reason when
// none can be created (not compiled in, no driver, no core profile).
std::unique_ptr<GlContext> CreateGlContext(GlBackend backend);

// The implementations; each throws InputError when it cannot create a
// context. Defined only where the build found the library.
std::unique_ptr<GlContext> CreateOsMesaContext();
std::unique_ptr<GlContext> CreateEglContext();

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_CONTEXT_H_
