#pragma once
/// Indexed triangle mesh in double precision; the one mesh type of the project.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace asmplan::geometry {

/** Triangles index `vertices`; counter-clockwise seen from outside (outward normals). */
struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;

  [[nodiscard]] bool empty() const { return triangles.empty(); }
  [[nodiscard]] Eigen::Vector3d corner(std::size_t t, int c) const {
    return vertices[static_cast<std::size_t>(triangles[t][static_cast<std::size_t>(c)])];
  }
};

/// Unnormalised normal of triangle t (length = twice its area).
Eigen::Vector3d triangle_normal_scaled(const Mesh& mesh, std::size_t t);
/// Axis-aligned bounding box of all vertices referenced or not.
Eigen::AlignedBox3d bounding_box(const Mesh& mesh);
/// The mesh with every vertex mapped by `pose`.
Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& pose);
/// The mesh with every vertex scaled about the origin.
Mesh scaled(const Mesh& mesh, double factor);

}  // namespace asmplan::geometry
