// The OpenGL renderer: draws triangle meshes (gl_mesh.h) in perspective
// from a CameraView into an RGBA image, off-screen, through a GlContext
// (OSMesa or EGL surfaceless). Lighting is one directional light plus
// ambient; unlit vertices keep their colour. Edges are smoothed by drawing
// into a multisample framebuffer object (4 samples by default) resolved
// into the context's buffer, or, where the context offers no multisampling,
// by drawing at twice the size and filtering down (supersampling).
//
// The context is created once, by the constructor, on the calling thread,
// and every frame is drawn on that thread. A frame is a static layer,
// uploaded once, and a dynamic layer uploaded per frame; in each, opaque
// triangles are drawn before translucent ones. GL's error flag is checked
// once per frame and a GL error throws, so a job fails instead of writing
// black frames.
#ifndef SAFETRACK_RENDER_GL_GL_RENDERER_H_
#define SAFETRACK_RENDER_GL_GL_RENDERER_H_

#include <memory>
#include <string>

#include "render/canvas/image.h"
#include "render/gl/gl_camera.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_mesh.h"

namespace safetrack {

struct GlRendererOptions {
  GlBackend backend = GlBackend::kAuto;
  int width_px = 800;
  int height_px = 800;
  int samples = 4;           // multisampling; 1 draws without antialiasing
  bool supersample = false;  // 2 x 2 supersampling instead of multisampling
};

// What the renderer got.
struct GlInfo {
  GlBackend backend = GlBackend::kAuto;
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // GL_VERSION
  int max_samples = 0;   // GL_MAX_SAMPLES
  int samples = 1;       // used per pixel by multisampling (1: none)
  int supersampling = 1;  // the drawing scale (2: 2 x 2 supersampling)
  std::string Describe() const;
};

struct MeshLayers {
  Mesh opaque;
  Mesh translucent;
  void Clear() {
    opaque.Clear();
    translucent.Clear();
  }
};

class GlRenderer {
 public:
  // Throws InputError if no context can be created for the options, and
  // std::runtime_error on a GL failure.
  explicit GlRenderer(const GlRendererOptions& options);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  const GlInfo& info() const;
  // Uploads the meshes every later frame draws first.
  void SetStaticLayer(const MeshLayers& layers);
  // Draws the static layer and `dynamic` from `camera` over `background`.
  void Render(const CameraView& camera, Color background,
              const MeshLayers& dynamic, ImageRgba* image);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_RENDERER_H_
