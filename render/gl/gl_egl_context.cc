// The EGL implementation of GlContext: Mesa's surfaceless platform, an
// OpenGL core context with no surface and no config; the renderer draws into
// framebuffer objects of its own.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/gl/gl_context.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

[[noreturn]] void Fail(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", eglGetError());
  throw InputError("OpenGL through egl: " + what + " (EGL error " + code + ")");
}

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr;
       p = std::strstr(p + length, name)) {
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == 0)) {
      return true;
    }
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context)
      : display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  GlBackend backend() const override { return GlBackend::kEgl; }

  void MakeCurrent(int, int) override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw std::runtime_error("eglMakeCurrent failed (EGL error " +
                               std::to_string(eglGetError()) + ")");
    }
  }

  Proc GetProcAddress(const char* name) const override {
    return reinterpret_cast<Proc>(eglGetProcAddress(name));
  }

  const std::uint8_t* DefaultFramebufferPixels() const override {
    return nullptr;
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

}  // namespace

std::unique_ptr<GlContext> CreateEglContext() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    throw InputError(
        "OpenGL through egl: the EGL library has no surfaceless Mesa "
        "platform (EGL_MESA_platform_surfaceless)");
  }
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
          eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) Fail("no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                            EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) Fail("no surfaceless display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    Fail("eglInitialize failed on the surfaceless display");
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!HasExtension(extensions, "EGL_KHR_no_config_context") ||
      !HasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    eglTerminate(display);
    throw InputError(
        "OpenGL through egl: the display lacks EGL_KHR_no_config_context or "
        "EGL_KHR_surfaceless_context");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    Fail("eglBindAPI(EGL_OPENGL_API) failed");
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext context =
      eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    Fail("eglCreateContext could not create an OpenGL 3.3 core context");
  }
  return std::make_unique<EglContext>(display, context);
}

}  // namespace safetrack
