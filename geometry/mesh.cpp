#include "geometry/mesh.hpp"

namespace asmplan::geometry {

Eigen::Vector3d triangle_normal_scaled(const Mesh& mesh, std::size_t t) {
  const Eigen::Vector3d a = mesh.corner(t, 0);
  return (mesh.corner(t, 1) - a).cross(mesh.corner(t, 2) - a);
}

Eigen::AlignedBox3d bounding_box(const Mesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& pose) {
  Mesh out = mesh;
  for (auto& v : out.vertices) v = pose * v;
  return out;
}

Mesh scaled(const Mesh& mesh, double factor) {
  Mesh out = mesh;
  for (auto& v : out.vertices) v *= factor;
  return out;
}

}  // namespace asmplan::geometry
