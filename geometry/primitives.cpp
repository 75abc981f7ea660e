#include "geometry/primitives.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace asmplan::geometry {

namespace {

int add_vertex(Mesh& mesh, double x, double y, double z) {
  mesh.vertices.emplace_back(x, y, z);
  return static_cast<int>(mesh.vertices.size()) - 1;
}

void add_quad(Mesh& mesh, int a, int b, int c, int d) {  // a b c d counter-clockwise from outside
  mesh.triangles.push_back({a, b, c});
  mesh.triangles.push_back({a, c, d});
}

/// Ring of `segments` vertices of radius r at height z; returns the first index.
int add_ring(Mesh& mesh, double r, double z, int segments, double phase) {
  const int first = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments + phase;
    add_vertex(mesh, r * std::cos(a), r * std::sin(a), z);
  }
  return first;
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Mesh box(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  require((max.array() > min.array()).all(), "box: max must exceed min on every axis");
  Mesh m;
  for (int i = 0; i < 8; ++i)
    add_vertex(m, (i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
  add_quad(m, 0, 2, 3, 1);  // z = min
  add_quad(m, 4, 5, 7, 6);  // z = max
  add_quad(m, 0, 1, 5, 4);  // y = min
  add_quad(m, 2, 6, 7, 3);  // y = max
  add_quad(m, 0, 4, 6, 2);  // x = min
  add_quad(m, 1, 3, 7, 5);  // x = max
  return m;
}

Mesh cylinder(double radius, double z0, double z1, int segments, double phase) {
  require(radius > 0 && z1 > z0 && segments >= 3, "cylinder: needs radius > 0, z1 > z0, segments >= 3");
  Mesh m;
  const int bottom = add_ring(m, radius, z0, segments, phase);
  const int top = add_ring(m, radius, z1, segments, phase);
  const int cb = add_vertex(m, 0, 0, z0);
  const int ct = add_vertex(m, 0, 0, z1);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    add_quad(m, bottom + i, bottom + j, top + j, top + i);
    m.triangles.push_back({cb, bottom + j, bottom + i});
    m.triangles.push_back({ct, top + i, top + j});
  }
  return m;
}

Mesh tube(double r_inner, double r_outer, double z0, double z1, int segments) {
  require(r_inner > 0 && r_outer > r_inner && z1 > z0 && segments >= 3,
          "tube: needs 0 < r_inner < r_outer, z1 > z0, segments >= 3");
  Mesh m;
  const int ob = add_ring(m, r_outer, z0, segments, 0.0);
  const int ot = add_ring(m, r_outer, z1, segments, 0.0);
  const int ib = add_ring(m, r_inner, z0, segments, 0.0);
  const int it = add_ring(m, r_inner, z1, segments, 0.0);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    add_quad(m, ob + i, ob + j, ot + j, ot + i);  // outer wall, facing out
    add_quad(m, ib + j, ib + i, it + i, it + j);  // inner wall, facing the axis
    add_quad(m, ot + i, ot + j, it + j, it + i);  // top annulus
    add_quad(m, ob + j, ob + i, ib + i, ib + j);  // bottom annulus
  }
  return m;
}

Mesh sphere(const Eigen::Vector3d& center, double radius, int rings, int segments) {
  require(radius > 0 && rings >= 2 && segments >= 3, "sphere: needs radius > 0, rings >= 2, segments >= 3");
  Mesh m;
  const int south = add_vertex(m, center.x(), center.y(), center.z() - radius);
  for (int r = 1; r < rings; ++r) {
    const double polar = std::numbers::pi * r / rings;
    const int first = add_ring(m, radius * std::sin(polar), -radius * std::cos(polar), segments, 0.0);
    for (int i = 0; i < segments; ++i) m.vertices[static_cast<std::size_t>(first + i)] += center;
  }
  const int north = add_vertex(m, center.x(), center.y(), center.z() + radius);
  auto ring = [&](int r, int i) { return 1 + (r - 1) * segments + (i % segments); };
  for (int i = 0; i < segments; ++i) {
    m.triangles.push_back({south, ring(1, i + 1), ring(1, i)});
    m.triangles.push_back({north, ring(rings - 1, i), ring(rings - 1, i + 1)});
    for (int r = 1; r + 1 < rings; ++r) add_quad(m, ring(r, i), ring(r, i + 1), ring(r + 1, i + 1), ring(r + 1, i));
  }
  return m;
}

Mesh merged(const std::vector<Mesh>& meshes) {
  Mesh out;
  for (const auto& mesh : meshes) {
    const int offset = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (const auto& t : mesh.triangles) out.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return out;
}

}  // namespace asmplan::geometry
