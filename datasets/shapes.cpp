#include "datasets/shapes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace asmplan::datasets {

namespace {

using geometry::Mesh;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  return twice / 2.0;
}

/// p inside or on the triangle (a, b, c), counter-clockwise.
bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}

/// Ear clipping (O(n^3), the profiles here have a handful of vertices): triangles of polygon indices, counter-clockwise.
std::vector<std::array<int, 3>> triangulate(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<int> remaining(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) remaining[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> triangles;
  while (remaining.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < remaining.size() && !clipped; ++i) {
      const int prev = remaining[(i + remaining.size() - 1) % remaining.size()];
      const int cur = remaining[i];
      const int next = remaining[(i + 1) % remaining.size()];
      const auto& a = polygon[static_cast<std::size_t>(prev)];
      const auto& b = polygon[static_cast<std::size_t>(cur)];
      const auto& c = polygon[static_cast<std::size_t>(next)];
      if (cross2(b - a, c - b) <= 0.0) continue;  // reflex or straight: not an ear
      bool empty = true;
      for (const int other : remaining)
        if (other != prev && other != cur && other != next && in_triangle(polygon[static_cast<std::size_t>(other)], a, b, c))
          empty = false;
      if (!empty) continue;
      triangles.push_back({prev, cur, next});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("prism: polygon is not simple (no ear to clip)");
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

void add_quad(Mesh& mesh, int a, int b, int c, int d) {  // a b c d counter-clockwise from outside
  mesh.triangles.push_back({a, b, c});
  mesh.triangles.push_back({a, c, d});
}

}  // namespace

Mesh prism(const std::vector<Eigen::Vector2d>& polygon, double z0, double z1) {
  if (polygon.size() < 3) throw std::invalid_argument("prism: needs at least 3 polygon vertices");
  if (!(z1 > z0)) throw std::invalid_argument("prism: needs z1 > z0");
  if (!(signed_area(polygon) > 0.0)) throw std::invalid_argument("prism: polygon must be counter-clockwise with positive area");
  const int n = static_cast<int>(polygon.size());
  Mesh mesh;
  for (const double z : {z0, z1})
    for (const auto& p : polygon) mesh.vertices.emplace_back(p.x(), p.y(), z);
  for (const auto& t : triangulate(polygon)) {
    mesh.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});  // top, facing +z
    mesh.triangles.push_back({t[0], t[2], t[1]});              // bottom, facing -z
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    add_quad(mesh, i, j, j + n, i + n);  // outward: to the right of a counter-clockwise edge
  }
  return mesh;
}

Mesh prism_along_y(const std::vector<Eigen::Vector2d>& polygon_xz, double y0, double y1) {
  // Extrude along w in [-y1, -y0], then rotate +90 deg about x: (u, v, w) -> (u, -w, v), a proper
  // rotation, so the counter-clockwise (x, z) polygon keeps outward normals.
  Mesh mesh = prism(polygon_xz, -y1, -y0);
  for (auto& v : mesh.vertices) v = Eigen::Vector3d(v.x(), -v.z(), v.y());
  return mesh;
}

Mesh revolved(const std::vector<Eigen::Vector2d>& profile, int segments) {
  if (profile.size() < 2 || segments < 3) throw std::invalid_argument("revolved: needs >= 2 profile points and >= 3 segments");
  if (!(profile.front().y() < profile.back().y())) throw std::invalid_argument("revolved: profile must start below its end");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!(profile[i].x() > 0.0)) throw std::invalid_argument("revolved: profile radii must be positive");
    if (i > 0 && profile[i] == profile[i - 1]) throw std::invalid_argument("revolved: repeated profile point");
  }
  Mesh mesh;
  for (const auto& point : profile)
    for (int i = 0; i < segments; ++i) {
      // The same expression as geometry::cylinder (phase 0), for bit-equal rings.
      const double a = 2.0 * std::numbers::pi * i / segments;
      mesh.vertices.emplace_back(point.x() * std::cos(a), point.x() * std::sin(a), point.y());
    }
  const int bottom_centre = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, profile.front().y());
  const int top_centre = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, profile.back().y());
  const int last = static_cast<int>(profile.size()) - 1;
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    for (int ring = 0; ring < last; ++ring) {
      const int lo = ring * segments, hi = (ring + 1) * segments;
      add_quad(mesh, lo + i, lo + j, hi + j, hi + i);
    }
    mesh.triangles.push_back({bottom_centre, j, i});
    mesh.triangles.push_back({top_centre, last * segments + i, last * segments + j});
  }
  return mesh;
}

Mesh stacked_cylinder(double radius, const std::vector<double>& levels, int segments) {
  std::vector<Eigen::Vector2d> profile;
  for (const double z : levels) {
    if (!profile.empty() && !(z > profile.back().y())) throw std::invalid_argument("stacked_cylinder: levels must increase");
    profile.emplace_back(radius, z);
  }
  return revolved(profile, segments);
}

Mesh translated(const Mesh& mesh, const Eigen::Vector3d& offset) {
  Mesh out = mesh;
  for (auto& v : out.vertices) v += offset;
  return out;
}

}  // namespace asmplan::datasets
