// Triangle meshes for the OpenGL renderer, built on the CPU with no GL in
// sight: each vertex has a position (metres, z up), a normal and an RGBA
// colour. A zero normal marks an unlit vertex (grid lines, ribbons, marks on
// the ground), drawn in its own colour. The builders append the shapes the
// 3D view is made of: quads, boxes, cylinders, rings, flat ribbons along a
// polyline and prisms over a convex polygon.
#ifndef SAFETRACK_RENDER_GL_GL_MESH_H_
#define SAFETRACK_RENDER_GL_GL_MESH_H_

#include <array>
#include <cstdint>
#include <vector>

#include "render/canvas/image.h"
#include "render/canvas/scene.h"

namespace safetrack {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
double Dot(const Vec3& a, const Vec3& b);
Vec3 Cross(const Vec3& a, const Vec3& b);
Vec3 Normalized(const Vec3& a);

struct MeshVertex {
  float position[3];
  float normal[3];
  std::uint8_t color[4];
};

// Up, the ground's normal.
inline constexpr Vec3 kUp{0.0, 0.0, 1.0};

// The vertex at `p` with normal `n`, in single precision.
MeshVertex MakeVertex(const Vec3& p, const Vec3& n, Color color);

struct Mesh {
  std::vector<MeshVertex> vertices;  // three per triangle

  void Clear() { vertices.clear(); }
  void AddTriangle(const Vec3& a, const Vec3& b, const Vec3& c,
                   const Vec3& normal, Color color);
  // Two triangles a b c, a c d.
  void AddQuad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
               const Vec3& normal, Color color);
};

// An axis-aligned box, lit.
void AddBox(const Vec3& low, const Vec3& high, Color color, Mesh* mesh);
// A vertical cylinder from z0 to z1 with a lit side and top cap.
void AddCylinder(const Point& center, double radius, double z0, double z1,
                 int segments, Color color, Mesh* mesh);
// A flat unlit ring between two radii at height z.
void AddRing(const Point& center, double inner_radius, double outer_radius,
             double z, int segments, Color color, Mesh* mesh);
// A flat unlit strip of `width` metres along the polyline at height z, with
// mitred joints; `closed` joins the last point to the first.
void AddRibbon(const std::vector<Point>& points, double width, double z,
               bool closed, Color color, Mesh* mesh);
// A flat unlit convex polygon at height z.
void AddFlatPolygon(const std::vector<Point>& polygon, double z, Color color,
                    Mesh* mesh);
// A lit solid over a convex counter-clockwise polygon, from z0 to z1.
void AddPrism(const std::vector<Point>& polygon, double z0, double z1,
              Color color, Mesh* mesh);

// A lit solid over a simple polygon, convex or not, either way round, from
// z0 to z1 (its top cap by ear clipping).
void AddSimplePrism(const std::vector<Point>& polygon, double z0, double z1,
                    Color color, Mesh* mesh);
// The triangles (indices into `polygon`) of a simple polygon's interior,
// each counter-clockwise: n - 2 of them.
std::vector<std::array<int, 3>> TriangulateSimplePolygon(
    const std::vector<Point>& polygon);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_MESH_H_
