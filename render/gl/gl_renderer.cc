#include "render/gl/gl_renderer.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "render/gl/gl_functions.h"

namespace safetrack {
namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view_projection;
uniform vec3 u_light;
out vec4 v_color;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  float lit = 1.0;
  if (dot(a_normal, a_normal) > 0.5) {
    lit = 0.45 + 0.55 * max(dot(a_normal, u_light), 0.0);
  }
  v_color = vec4(a_color.rgb * lit, a_color.a);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
)";

// Towards the light: from above, a little to the south-east.
constexpr float kLight[3] = {0.35f, -0.45f, 0.82f};

}  // namespace

std::string GlInfo::Describe() const {
  std::string aa = samples > 1 ? std::to_string(samples) + "x MSAA"
                   : supersampling > 1
                       ? std::to_string(supersampling) + "x" +
                             std::to_string(supersampling) + " supersampling"
                       : "no antialiasing";
  return std::string(ToString(backend)) + ": " + renderer + ", OpenGL " +
         version + ", " + aa;
}

struct GlRenderer::State {
  // A vertex array with its buffer.
  struct GpuMesh {
    GLuint vao = 0;
    GLuint vbo = 0;
    GLsizei count = 0;
  };

  std::unique_ptr<GlContext> context;
  GlFunctions gl;
  GlInfo info;
  int width = 0, height = 0;
  int draw_width = 0, draw_height = 0;
  GLuint program = 0;
  GLint view_projection_location = -1;
  GLint light_location = -1;
  GLuint draw_fbo = 0, draw_color = 0, draw_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0;  // without a default buffer
  GpuMesh static_opaque, static_translucent, dynamic_opaque,
      dynamic_translucent;
  std::vector<std::uint8_t> readback;

  GLuint Compile(GLenum kind, const char* source) {
    const GLuint shader = gl.CreateShader(kind);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {};
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      gl.DeleteShader(shader);
      throw std::runtime_error(std::string("OpenGL: shader compile: ") + log);
    }
    return shader;
  }

  void MakeProgram() {
    const GLuint vertex = Compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fragment = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = gl.CreateProgram();
    gl.AttachShader(program, vertex);
    gl.AttachShader(program, fragment);
    gl.LinkProgram(program);
    gl.DeleteShader(vertex);
    gl.DeleteShader(fragment);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[1024] = {};
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: program link: ") + log);
    }
    view_projection_location =
        gl.GetUniformLocation(program, "u_view_projection");
    light_location = gl.GetUniformLocation(program, "u_light");
  }

  GLuint Renderbuffer(int samples, GLenum format, int w, int h) {
    GLuint buffer = 0;
    gl.GenRenderbuffers(1, &buffer);
    gl.BindRenderbuffer(GL_RENDERBUFFER, buffer);
    if (samples > 1) {
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
    } else {
      gl.RenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    }
    return buffer;
  }

  void CheckFramebuffer(const char* what) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      char code[16];
      std::snprintf(code, sizeof code, "0x%04x", status);
      throw std::runtime_error(std::string("OpenGL: the ") + what +
                               " framebuffer is incomplete (" + code + ")");
    }
  }

  // Without multisampling or supersampling, frames are drawn straight into
  // the buffer they are read from: OSMesa's own, or one framebuffer object.
  bool Direct() const { return info.samples == 1 && info.supersampling == 1; }

  void MakeFramebuffers(int samples) {
    if (Direct() && context->DefaultFramebufferPixels() != nullptr) return;
    gl.GenFramebuffers(1, &draw_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
    draw_color = Renderbuffer(samples, GL_RGBA8, draw_width, draw_height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                               GL_RENDERBUFFER, draw_color);
    draw_depth =
        Renderbuffer(samples, GL_DEPTH_COMPONENT24, draw_width, draw_height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                               GL_RENDERBUFFER, draw_depth);
    CheckFramebuffer("drawing");
    if (context->DefaultFramebufferPixels() == nullptr && !Direct()) {
      gl.GenFramebuffers(1, &resolve_fbo);
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      resolve_color = Renderbuffer(1, GL_RGBA8, width, height);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                 GL_RENDERBUFFER, resolve_color);
      CheckFramebuffer("resolve");
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  GpuMesh MakeMesh() {
    GpuMesh mesh;
    gl.GenVertexArrays(1, &mesh.vao);
    gl.GenBuffers(1, &mesh.vbo);
    gl.BindVertexArray(mesh.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
    const GLsizei stride = sizeof(MeshVertex);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(
        0, 3, GL_FLOAT, GL_FALSE, stride,
        reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(
        1, 3, GL_FLOAT, GL_FALSE, stride,
        reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(
        2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
        reinterpret_cast<const void*>(offsetof(MeshVertex, color)));
    gl.BindVertexArray(0);
    return mesh;
  }

  void Upload(const Mesh& mesh, GLenum usage, GpuMesh* gpu) {
    gl.BindBuffer(GL_ARRAY_BUFFER, gpu->vbo);
    gl.BufferData(
        GL_ARRAY_BUFFER,
        static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(MeshVertex)),
        mesh.vertices.empty() ? nullptr : mesh.vertices.data(), usage);
    gpu->count = static_cast<GLsizei>(mesh.vertices.size());
  }

  void Draw(const GpuMesh& mesh) {
    if (mesh.count == 0) return;
    gl.BindVertexArray(mesh.vao);
    gl.DrawArrays(GL_TRIANGLES, 0, mesh.count);
  }

  void DeleteMesh(GpuMesh* mesh) {
    if (mesh->vao != 0) gl.DeleteVertexArrays(1, &mesh->vao);
    if (mesh->vbo != 0) gl.DeleteBuffers(1, &mesh->vbo);
  }

  // Rows bottom-up in `rows`, to top-down RGBA with opaque alpha.
  void CopyFlipped(const std::uint8_t* rows, ImageRgba* image) const {
    if (image->width != width || image->height != height) {
      *image = ImageRgba(width, height);
    }
    const std::size_t row_bytes = 4u * width;
    for (int y = 0; y < height; ++y) {
      std::memcpy(&image->pixels[row_bytes * y],
                  rows + row_bytes * (height - 1 - y), row_bytes);
    }
    for (std::size_t i = 3; i < image->pixels.size(); i += 4) {
      image->pixels[i] = 255;
    }
  }
};

GlRenderer::GlRenderer(const GlRendererOptions& options)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.width = options.width_px;
  s.height = options.height_px;
  s.context = CreateGlContext(options.backend);
  s.context->MakeCurrent(s.width, s.height);
  s.gl.Load(*s.context);
  GlFunctions& gl = s.gl;
  s.info.backend = s.context->backend();
  auto text = [&](GLenum name) {
    const GLubyte* value = gl.GetString(name);
    return value != nullptr ? std::string(reinterpret_cast<const char*>(value))
                            : std::string();
  };
  s.info.renderer = text(GL_RENDERER);
  s.info.version = text(GL_VERSION);
  gl.GetIntegerv(GL_MAX_SAMPLES, &s.info.max_samples);
  const int wanted = std::max(1, options.samples);
  if (options.supersample || (wanted > 1 && s.info.max_samples < 2)) {
    s.info.supersampling = 2;
    s.info.samples = 1;
  } else {
    s.info.samples = std::min(wanted, std::max(1, s.info.max_samples));
  }
  s.draw_width = s.width * s.info.supersampling;
  s.draw_height = s.height * s.info.supersampling;
  s.MakeProgram();
  s.MakeFramebuffers(s.info.samples);
  s.static_opaque = s.MakeMesh();
  s.static_translucent = s.MakeMesh();
  s.dynamic_opaque = s.MakeMesh();
  s.dynamic_translucent = s.MakeMesh();
  gl.CheckError("while setting up the renderer");
}

GlRenderer::~GlRenderer() {
  State& s = *state_;
  GlFunctions& gl = s.gl;
  if (gl.DeleteProgram == nullptr) return;
  s.DeleteMesh(&s.static_opaque);
  s.DeleteMesh(&s.static_translucent);
  s.DeleteMesh(&s.dynamic_opaque);
  s.DeleteMesh(&s.dynamic_translucent);
  const GLuint framebuffers[] = {s.draw_fbo, s.resolve_fbo};
  gl.DeleteFramebuffers(2, framebuffers);
  const GLuint renderbuffers[] = {s.draw_color, s.draw_depth, s.resolve_color};
  gl.DeleteRenderbuffers(3, renderbuffers);
  gl.DeleteProgram(s.program);
}

const GlInfo& GlRenderer::info() const { return state_->info; }

void GlRenderer::SetStaticLayer(const MeshLayers& layers) {
  State& s = *state_;
  s.Upload(layers.opaque, GL_STATIC_DRAW, &s.static_opaque);
  s.Upload(layers.translucent, GL_STATIC_DRAW, &s.static_translucent);
}

void GlRenderer::Render(const CameraView& camera, Color background,
                        const MeshLayers& dynamic, ImageRgba* image) {
  State& s = *state_;
  GlFunctions& gl = s.gl;
  s.Upload(dynamic.opaque, GL_STREAM_DRAW, &s.dynamic_opaque);
  s.Upload(dynamic.translucent, GL_STREAM_DRAW, &s.dynamic_translucent);

  gl.BindFramebuffer(GL_FRAMEBUFFER, s.draw_fbo);
  gl.Viewport(0, 0, s.draw_width, s.draw_height);
  gl.ClearColor(background.r / 255.0f, background.g / 255.0f,
                background.b / 255.0f, 1.0f);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.UseProgram(s.program);
  const Mat4 matrix =
      camera.ViewProjection(static_cast<double>(s.width) / s.height);
  gl.UniformMatrix4fv(s.view_projection_location, 1, GL_FALSE, matrix.data());
  gl.Uniform3fv(s.light_location, 1, kLight);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Disable(GL_BLEND);
  s.Draw(s.static_opaque);
  s.Draw(s.dynamic_opaque);
  // Translucent triangles blend over what is drawn and leave depth alone;
  // alpha stays opaque.
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                       GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  s.Draw(s.static_translucent);
  s.Draw(s.dynamic_translucent);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.BindVertexArray(0);

  // Resolve: the multisample (or large) buffer into the context's buffer or
  // the resolve framebuffer, filtering down when supersampling.
  const GLuint resolved = s.Direct() ? s.draw_fbo : s.resolve_fbo;
  if (!s.Direct()) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, s.draw_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolve_fbo);
    gl.BlitFramebuffer(0, 0, s.draw_width, s.draw_height, 0, 0, s.width,
                       s.height, GL_COLOR_BUFFER_BIT,
                       s.info.supersampling > 1 ? GL_LINEAR : GL_NEAREST);
  }
  const std::uint8_t* pixels = s.context->DefaultFramebufferPixels();
  if (pixels == nullptr) {
    s.readback.resize(4u * s.width * s.height);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE,
                  s.readback.data());
    pixels = s.readback.data();
  }
  // OSMesa writes its buffer only with the default framebuffer bound when
  // the commands finish.
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Finish();
  gl.CheckError("while drawing a frame");
  s.CopyFlipped(pixels, image);
}

}  // namespace safetrack
