#include "geometry/mass_properties.hpp"

namespace asmplan::geometry {

MassProperties mass_properties(const Mesh& mesh) {
  MassProperties out;
  if (mesh.triangles.empty()) return out;
  const Eigen::Vector3d r = bounding_box(mesh).center();
  Eigen::Matrix3d canonical;
  canonical << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // about r
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Eigen::Matrix3d a;
    a.col(0) = mesh.corner(t, 0) - r;
    a.col(1) = mesh.corner(t, 1) - r;
    a.col(2) = mesh.corner(t, 2) - r;
    const double det = a.determinant();
    volume += det / 6.0;
    first_moment += det / 24.0 * (a.col(0) + a.col(1) + a.col(2));
    covariance += det / 120.0 * a * canonical * a.transpose();
  }
  out.volume = volume;
  if (volume == 0.0) return out;
  const Eigen::Vector3d centre_r = first_moment / volume;  // centre relative to r
  out.center_of_mass = r + centre_r;
  const Eigen::Matrix3d covariance_c = covariance - volume * centre_r * centre_r.transpose();
  out.inertia = covariance_c.trace() * Eigen::Matrix3d::Identity() - covariance_c;
  return out;
}

}  // namespace asmplan::geometry
