#pragma once
/// Fixtures for the contact, classification and kinematics tests: two-part assemblies built from
/// primitives, placed in random orientations and scales, and a pose-independent description of the
/// free motions.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "geometry/assembly.hpp"
#include "geometry/primitives.hpp"
#include "relations/relation_set.hpp"
#include "tests/geometry/fixtures.hpp"

namespace asmplan::relations::testing {

using geometry::Mesh;

inline Mesh box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return geometry::box({x0, y0, z0}, {x1, y1, z1});
}

/// A rigid placement with a uniform scale: p -> rotation * (scale * p) + translation.
struct Placement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;

  [[nodiscard]] Mesh apply(const Mesh& mesh) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation;
    pose.translation() = translation;
    return geometry::transformed(geometry::scaled(mesh, scale), pose);
  }
  [[nodiscard]] Eigen::Vector3d point(const Eigen::Vector3d& p) const { return rotation * (scale * p) + translation; }
  [[nodiscard]] std::string describe() const {
    const Eigen::AngleAxisd aa(rotation);
    return "scale " + std::to_string(scale) + ", rotation " + std::to_string(aa.angle()) + " rad about (" +
           std::to_string(aa.axis().x()) + ", " + std::to_string(aa.axis().y()) + ", " +
           std::to_string(aa.axis().z()) + ")";
  }
};

/// Identity, then seeded random rotations and translations at scales 0.001x .. 1000x.
inline std::vector<Placement> placements() {
  std::vector<Placement> out(1);
  std::mt19937_64 rng(20240917);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (double scale : {0.001, 0.1, 1.0, 1.0, 25.4, 1000.0}) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    Placement p;
    p.rotation = q.toRotationMatrix();
    p.scale = scale;
    p.translation = scale * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 30.0;
    out.push_back(p);
  }
  return out;
}

using geometry::testing::make_part;

/// Reference part (index 0) and moving part (index 1), both placed by `placement`.
inline geometry::Assembly two_parts(const Mesh& reference, const Mesh& moving, const Placement& placement = {},
                                    geometry::TaskLabel moving_label = geometry::TaskLabel::graspable) {
  geometry::Assembly assembly;
  assembly.parts.push_back(make_part("reference", placement.apply(reference)));
  assembly.parts.push_back(make_part("moving", placement.apply(moving), moving_label));
  assembly.parts[0].is_base = true;
  return assembly;
}

/// The free motions as pose-independent names: each free motion's direction mapped back to the
/// unplaced geometry and snapped to an axis ("T+Z": translation along +z, "R-X": rotation about -x).
/// A direction off every axis gives "T?" / "R?".
inline std::set<std::string> canonical_free(const Frame& frame, const std::array<bool, 12>& free,
                                            const Placement& placement) {
  std::set<std::string> out;
  for (int j = 0; j < 12; ++j) {
    if (!free[static_cast<std::size_t>(j)]) continue;
    const Eigen::Vector3d d =
        placement.rotation.transpose() * ((j % 2 == 0 ? 1.0 : -1.0) * frame.axes.col((j % 6) / 2));
    std::string name = j < 6 ? "T" : "R";
    Eigen::Index axis = 0;
    const double largest = d.cwiseAbs().maxCoeff(&axis);
    if (largest < 0.999) {
      out.insert(name + "?");
      continue;
    }
    name += d[axis] > 0 ? "+" : "-";
    name += static_cast<char>('X' + axis);
    out.insert(name);
  }
  return out;
}

/**
 * A block [-w, w] x [-h, 0] x [z0, z1] with a half-cylindrical groove of radius r < w, h about the
 * z axis (the lower half of the circle), its arc tessellated in `segments` facets: a cradle.
 */
inline Mesh cradle(double w, double h, double r, double z0, double z1, int segments) {
  // Profile boundary, counter-clockwise: bottom edge (with the columns' feet), right side, top
  // right, the arc from (r, 0) through (0, -r) to (-r, 0), top left.
  std::vector<Eigen::Vector2d> profile{{-w, -h}};
  std::vector<double> xs;
  for (int i = 0; i <= segments; ++i) xs.push_back(r * std::cos(-std::numbers::pi * i / segments));
  for (int i = segments; i >= 0; --i) profile.emplace_back(xs[static_cast<std::size_t>(i)], -h);  // b_i, left to right
  profile.emplace_back(w, -h);
  profile.emplace_back(w, 0.0);
  for (int i = 0; i <= segments; ++i) {
    const double a = -std::numbers::pi * i / segments;
    profile.emplace_back(r * std::cos(a), r * std::sin(a));  // a_i
  }
  profile.emplace_back(-w, 0.0);
  const int n = segments;
  auto b = [&](int i) { return 1 + (n - i); };
  auto a = [&](int i) { return n + 4 + i; };
  std::vector<std::array<int, 3>> cap{{b(0), n + 2, n + 3}, {b(0), n + 3, a(0)}, {0, b(n), a(n)}, {0, a(n), 2 * n + 5}};
  for (int i = 0; i < n; ++i) {
    cap.push_back({b(i + 1), b(i), a(i)});
    cap.push_back({b(i + 1), a(i), a(i + 1)});
  }
  Mesh m;
  const int count = static_cast<int>(profile.size());
  for (double z : {z0, z1})
    for (const auto& p : profile) m.vertices.emplace_back(p.x(), p.y(), z);
  for (const auto& t : cap) {
    m.triangles.push_back({t[0] + count, t[1] + count, t[2] + count});  // top, counter-clockwise from +z
    m.triangles.push_back({t[0], t[2], t[1]});                           // bottom, reversed
  }
  for (int i = 0; i < count; ++i) {
    const int j = (i + 1) % count;
    m.triangles.push_back({i, j, j + count});
    m.triangles.push_back({i, j + count, i + count});
  }
  return m;
}

}  // namespace asmplan::relations::testing
