#include "render/gl/gl_functions.h"

#include <cstdio>
#include <stdexcept>

namespace safetrack {

void GlFunctions::Load(const GlContext& context) {
#define SAFETRACK_GL_LOAD(type, name)                                \
  name = reinterpret_cast<type>(context.GetProcAddress("gl" #name)); \
  if (name == nullptr) {                                             \
    throw std::runtime_error("OpenGL: the context has no gl" #name); \
  }
  SAFETRACK_GL_FUNCTIONS(SAFETRACK_GL_LOAD)
#undef SAFETRACK_GL_LOAD
}

void GlFunctions::CheckError(const std::string& what) const {
  const GLenum error = GetError();
  if (error == GL_NO_ERROR) return;
  for (int i = 0; i < 16 && GetError() != GL_NO_ERROR; ++i) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw std::runtime_error("OpenGL error " + std::string(code) + " " + what);
}

}  // namespace safetrack
