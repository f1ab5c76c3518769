#include "render/gl/gl_mesh.h"

#include <algorithm>
#include <cmath>

#include "src/base/angles.h"

namespace safetrack {
namespace {

const Vec3 kUnlit{0.0, 0.0, 0.0};
Vec3 At(const Point& p, double z) { return {p.x, p.y, z}; }

Point CirclePoint(const Point& center, double radius, int i, int segments) {
  const double angle = 2 * kPi * i / segments;
  return {center.x + radius * std::cos(angle),
          center.y + radius * std::sin(angle)};
}

}  // namespace

MeshVertex MakeVertex(const Vec3& p, const Vec3& n, Color color) {
  return {{static_cast<float>(p.x), static_cast<float>(p.y),
           static_cast<float>(p.z)},
          {static_cast<float>(n.x), static_cast<float>(n.y),
           static_cast<float>(n.z)},
          {color.r, color.g, color.b, color.a}};
}

double Dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Vec3 Normalized(const Vec3& a) {
  const double length = std::sqrt(Dot(a, a));
  return length > 0 ? (1.0 / length) * a : a;
}

void Mesh::AddTriangle(const Vec3& a, const Vec3& b, const Vec3& c,
                       const Vec3& normal, Color color) {
  vertices.push_back(MakeVertex(a, normal, color));
  vertices.push_back(MakeVertex(b, normal, color));
  vertices.push_back(MakeVertex(c, normal, color));
}

void Mesh::AddQuad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                   const Vec3& normal, Color color) {
  AddTriangle(a, b, c, normal, color);
  AddTriangle(a, c, d, normal, color);
}

void AddBox(const Vec3& lo, const Vec3& hi, Color color, Mesh* mesh) {
  const Vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  mesh->AddQuad(p[4], p[5], p[6], p[7], kUp, color);
  mesh->AddQuad(p[0], p[1], p[5], p[4], {0, -1, 0}, color);
  mesh->AddQuad(p[1], p[2], p[6], p[5], {1, 0, 0}, color);
  mesh->AddQuad(p[2], p[3], p[7], p[6], {0, 1, 0}, color);
  mesh->AddQuad(p[3], p[0], p[4], p[7], {-1, 0, 0}, color);
}

void AddCylinder(const Point& center, double radius, double z0, double z1,
                 int segments, Color color, Mesh* mesh) {
  for (int i = 0; i < segments; ++i) {
    const Point a = CirclePoint(center, radius, i, segments);
    const Point b = CirclePoint(center, radius, i + 1, segments);
    const Vec3 normal = Normalized(
        {(a.x + b.x) / 2 - center.x, (a.y + b.y) / 2 - center.y, 0.0});
    mesh->AddQuad(At(a, z0), At(b, z0), At(b, z1), At(a, z1), normal, color);
    mesh->AddTriangle(At(center, z1), At(a, z1), At(b, z1), kUp, color);
  }
}

void AddRing(const Point& center, double inner_radius, double outer_radius,
             double z, int segments, Color color, Mesh* mesh) {
  for (int i = 0; i < segments; ++i) {
    const Point a0 = CirclePoint(center, inner_radius, i, segments);
    const Point b0 = CirclePoint(center, inner_radius, i + 1, segments);
    const Point a1 = CirclePoint(center, outer_radius, i, segments);
    const Point b1 = CirclePoint(center, outer_radius, i + 1, segments);
    mesh->AddQuad(At(a0, z), At(a1, z), At(b1, z), At(b0, z), kUnlit, color);
  }
}

void AddRibbon(const std::vector<Point>& points, double width, double z,
               bool closed, Color color, Mesh* mesh) {
  const int n = static_cast<int>(points.size());
  if (n < 2) return;
  const double half = width / 2;
  // The unit left normal of segment i (points[i] to points[i + 1]).
  auto segment_normal = [&](int i) {
    const Point& a = points[i];
    const Point& b = points[(i + 1) % n];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double length = std::hypot(dx, dy);
    return length > 0 ? Point{-dy / length, dx / length} : Point{0.0, 0.0};
  };
  auto offset = [&](int i) {
    const bool has_before = closed || i > 0;
    const bool has_after = closed || i < n - 1;
    const Point before =
        has_before ? segment_normal((i - 1 + n) % n) : segment_normal(i);
    const Point after = has_after ? segment_normal(i % n) : before;
    Point m{before.x + after.x, before.y + after.y};
    const double length = std::hypot(m.x, m.y);
    if (length < 1e-9) return Point{half * after.x, half * after.y};
    m = {m.x / length, m.y / length};
    // The mitre grows as 1 / cos(half the turn), capped for sharp turns.
    const double cosine = std::max(m.x * after.x + m.y * after.y, 0.5);
    return Point{half * m.x / cosine, half * m.y / cosine};
  };
  const int segments = closed ? n : n - 1;
  Point previous = offset(0);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % n;
    const Point next = offset(j);
    const Point& a = points[i];
    const Point& b = points[j];
    mesh->AddQuad({a.x - previous.x, a.y - previous.y, z},
                  {b.x - next.x, b.y - next.y, z},
                  {b.x + next.x, b.y + next.y, z},
                  {a.x + previous.x, a.y + previous.y, z}, kUnlit, color);
    previous = next;
  }
}

void AddFlatPolygon(const std::vector<Point>& polygon, double z, Color color,
                    Mesh* mesh) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    mesh->AddTriangle(At(polygon[0], z), At(polygon[i], z),
                      At(polygon[i + 1], z), kUnlit, color);
  }
}

void AddPrism(const std::vector<Point>& polygon, double z0, double z1,
              Color color, Mesh* mesh) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    mesh->AddTriangle(At(polygon[0], z1), At(polygon[i], z1),
                      At(polygon[i + 1], z1), kUp, color);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % n];
    const Vec3 normal = Normalized({b.y - a.y, a.x - b.x, 0.0});
    mesh->AddQuad(At(a, z0), At(b, z0), At(b, z1), At(a, z1), normal, color);
  }
}

namespace {

double Cross2(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Whether p lies in the counter-clockwise triangle abc or on its edges.
bool InTriangle(const Point& p, const Point& a, const Point& b,
                const Point& c) {
  return Cross2(a, b, p) >= 0 && Cross2(b, c, p) >= 0 && Cross2(c, a, p) >= 0;
}

}  // namespace

std::vector<std::array<int, 3>> TriangulateSimplePolygon(
    const std::vector<Point>& polygon) {
  const int n = static_cast<int>(polygon.size());
  std::vector<std::array<int, 3>> triangles;
  if (n < 3) return triangles;
  double twice_area = 0.0;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    twice_area += polygon[j].x * polygon[i].y - polygon[i].x * polygon[j].y;
  }
  std::vector<int> left(n);  // the vertices not yet cut off, ccw
  for (int i = 0; i < n; ++i) left[i] = twice_area >= 0 ? i : n - 1 - i;
  // Ear clipping: cut off a convex corner no other vertex lies in, until a
  // triangle is left. O(n^3) at worst, for the few vertices of obstacles.
  while (left.size() > 3) {
    const int m = static_cast<int>(left.size());
    bool cut = false;
    for (int k = 0; k < m && !cut; ++k) {
      const int ia = left[(k + m - 1) % m], ib = left[k],
                ic = left[(k + 1) % m];
      const Point& a = polygon[ia];
      const Point& b = polygon[ib];
      const Point& c = polygon[ic];
      if (Cross2(a, b, c) <= 0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (int other : left) {
        if (other == ia || other == ib || other == ic) continue;
        if (InTriangle(polygon[other], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.push_back({ia, ib, ic});
      left.erase(left.begin() + k);
      cut = true;
    }
    // Only on a polygon that is not simple (refused before drawing): cut a
    // corner anyway so the loop ends.
    if (!cut) {
      triangles.push_back({left[m - 1], left[0], left[1]});
      left.erase(left.begin());
    }
  }
  triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

void AddSimplePrism(const std::vector<Point>& polygon, double z0, double z1,
                    Color color, Mesh* mesh) {
  for (const std::array<int, 3>& t : TriangulateSimplePolygon(polygon)) {
    mesh->AddTriangle(At(polygon[t[0]], z1), At(polygon[t[1]], z1),
                      At(polygon[t[2]], z1), kUp, color);
  }
  double twice_area = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    twice_area += polygon[j].x * polygon[i].y - polygon[i].x * polygon[j].y;
  }
  for (std::size_t i = 0; i < n; ++i) {
    // Walls face outwards whichever way round the vertices go.
    const Point& a = polygon[twice_area >= 0 ? i : (i + 1) % n];
    const Point& b = polygon[twice_area >= 0 ? (i + 1) % n : i];
    const Vec3 normal = Normalized({b.y - a.y, a.x - b.x, 0.0});
    mesh->AddQuad(At(a, z0), At(b, z0), At(b, z1), At(a, z1), normal, color);
  }
}

}  // namespace safetrack
