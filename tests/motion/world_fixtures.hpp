#pragma once
// Shared fixtures of the motion tests: shapes from primitives and a brute-force oracle of the
// collision world's measures, written independently of it (winding numbers, all triangles).
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/mesh.hpp"
#include "geometry/primitives.hpp"
#include "motion/collision_world.hpp"
#include "motion/triangle_distance.hpp"
#include "tests/geometry/fixtures.hpp"

namespace asmplan::motion::testing {

using Eigen::Isometry3d;
using Eigen::Vector3d;

using geometry::testing::make_part;

/// A box part from its corners, with its mass properties and bounding box (products built in code).
inline geometry::Part box_part(const std::string& name, const Vector3d& min, const Vector3d& max) {
  return make_part(name, geometry::box(min, max));
}

inline Isometry3d pose(const Vector3d& t, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = r;
  T.translation() = t;
  return T;
}

inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

/// A link's box in the body frame.
inline Eigen::AlignedBox3d link_box(const Link& link) {
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : link.shape->mesh().vertices) box.extend(link.T_BL * v);
  return box;
}

inline MovingBody body_of(const ShapePtr& shape) { return MovingBody{{Link{shape, Isometry3d::Identity()}}}; }

/// Generalised winding number of a closed mesh at p (1 inside, 0 outside; Jacobson et al. 2013).
inline double winding_number(const geometry::Mesh& mesh, const Vector3d& p) {
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vector3d a = mesh.corner(t, 0) - p, b = mesh.corner(t, 1) - p, c = mesh.corner(t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(numerator, denominator);
  }
  return sum / (4.0 * std::numbers::pi);
}

inline double surface_distance(const geometry::Mesh& mesh, const Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    best = std::min(best, (geometry::closest_point_on_triangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)) - p).norm());
  return best;
}

/// Depth of p inside the closed mesh (0 outside).
inline double depth(const geometry::Mesh& mesh, const Vector3d& p) {
  return winding_number(mesh, p) > 0.5 ? surface_distance(mesh, p) : 0.0;
}

/// Edges of a mesh whose faces are not coplanar (the feature edges), computed here by brute force.
inline std::vector<std::pair<Vector3d, Vector3d>> feature_edges(const geometry::Mesh& mesh) {
  std::vector<std::pair<Vector3d, Vector3d>> out;
  const auto normal = [&](std::size_t t) { return geometry::triangle_normal_scaled(mesh, t).normalized(); };
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const Vector3d a = mesh.corner(t, c), b = mesh.corner(t, (c + 1) % 3);
      bool feature = true, owner = true;
      for (std::size_t u = 0; u < mesh.triangles.size(); ++u) {
        if (u == t) continue;
        for (int k = 0; k < 3; ++k) {
          if (mesh.corner(u, k) == b && mesh.corner(u, (k + 1) % 3) == a) {
            feature = normal(t).dot(normal(u)) < std::cos(0.5 * std::numbers::pi / 180.0);
            owner = t < u;
          }
        }
      }
      if (feature && owner) out.emplace_back(a, b);
    }
  }
  return out;
}

/// A mesh with its feature edges, for the oracle (edges found once, posed per query).
struct OracleMesh {
  geometry::Mesh mesh;
  std::vector<std::pair<Vector3d, Vector3d>> edges;
  explicit OracleMesh(geometry::Mesh m) : mesh(std::move(m)), edges(feature_edges(mesh)) {}
};

/// The penetration M of collision_world.hpp by brute force: the deepest point, sampled every
/// `step` along the feature edges of either mesh, inside the other (each placed by its pose).
inline double penetration(const OracleMesh& a, const Isometry3d& T_a, const OracleMesh& b, const Isometry3d& T_b,
                          double step) {
  double deepest = 0.0;
  const geometry::Mesh a_posed = geometry::transformed(a.mesh, T_a), b_posed = geometry::transformed(b.mesh, T_b);
  for (int side = 0; side < 2; ++side) {
    const OracleMesh& from = side == 0 ? a : b;
    const Isometry3d& T_from = side == 0 ? T_a : T_b;
    const geometry::Mesh& into = side == 0 ? b_posed : a_posed;
    const Eigen::AlignedBox3d box = geometry::bounding_box(into);
    for (const auto& [p0, q0] : from.edges) {
      const Vector3d p = T_from * p0, q = T_from * q0;
      const int n = std::max(1, static_cast<int>(std::ceil((q - p).norm() / step)));
      for (int i = 0; i <= n; ++i) {
        const Vector3d x = p + (q - p) * (double(i) / n);
        if (box.contains(x)) deepest = std::max(deepest, depth(into, x));
      }
    }
  }
  return deepest;
}

/// The distance between two surfaces by all triangle pairs.
inline double mesh_distance(const geometry::Mesh& a, const geometry::Mesh& b) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < a.triangles.size(); ++s)
    for (std::size_t t = 0; t < b.triangles.size(); ++t)
      best = std::min(best, closest_triangle_triangle(a.corner(s, 0), a.corner(s, 1), a.corner(s, 2), b.corner(t, 0),
                                                      b.corner(t, 1), b.corner(t, 2))
                                .distance);
  return best;
}

}  // namespace asmplan::motion::testing
