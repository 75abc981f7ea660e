#pragma once
/// Mesh measures written for the tests on purpose, independent of the library's (mesh_checks,
/// mass properties), so the generators and the loader are checked against arithmetic of their own.
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <utility>

#include "geometry/mesh.hpp"

namespace asmplan::geometry::testing {

/// Signed volume by the divergence theorem about the origin (positive for an outward closed mesh).
inline double divergence_volume(const Mesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) v += m.corner(t, 0).dot(m.corner(t, 1).cross(m.corner(t, 2)));
  return v / 6.0;
}

/// Every directed edge appears once and its reverse once: closed, manifold, consistently oriented.
/// (Stricter than geometry::edge_report, which counts undirected edges and ignores orientation.)
inline bool closed_and_oriented(const Mesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (std::size_t c = 0; c < 3; ++c) ++directed[{t[c], t[(c + 1) % 3]}];
  for (const auto& [edge, count] : directed)
    if (count != 1 || !directed.contains({edge.second, edge.first})) return false;
  return true;
}

/// Area of the regular n-gon of circumradius r (the cross-section of a tessellated cylinder).
inline double ngon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n); }

}  // namespace asmplan::geometry::testing
