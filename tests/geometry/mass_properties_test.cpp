#include "geometry/mass_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/mesh_checks.hpp"
#include "geometry/pose.hpp"
#include "geometry/primitives.hpp"
#include "tests/geometry/fixtures.hpp"

namespace asmplan::geometry {
namespace {

// Orientations the checks must not depend on (rpy, radians) and offsets far from the origin.
const std::vector<Eigen::Vector3d> kRpys{{0, 0, 0}, {0.3, -0.7, 1.1}, {std::numbers::pi / 2, 0, std::numbers::pi / 2}, {-2.0, 0.4, 2.9}};
const Eigen::Vector3d kOffset(1234.5, -987.25, 4321.0);

Eigen::Isometry3d pose_of(const Eigen::Vector3d& rpy, const Eigen::Vector3d& translation) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rpy_rotation(rpy.x(), rpy.y(), rpy.z());
  pose.translation() = translation;
  return pose;
}

TEST(MassProperties, BoxVolumeCentreAndInertiaInEveryOrientation) {
  const double a = 10, b = 20, c = 30;
  const Mesh local = box(Eigen::Vector3d(-a / 2, -b / 2, -c / 2), Eigen::Vector3d(a / 2, b / 2, c / 2));
  const double volume = a * b * c;
  const Eigen::Matrix3d inertia_local =
      Eigen::Vector3d(volume * (b * b + c * c) / 12, volume * (a * a + c * c) / 12, volume * (a * a + b * b) / 12).asDiagonal();
  for (const auto& rpy : kRpys) {
    const Eigen::Isometry3d pose = pose_of(rpy, kOffset);
    const MassProperties m = mass_properties(transformed(local, pose));
    EXPECT_NEAR(m.volume, volume, 1e-9 * volume);
    EXPECT_LT((m.center_of_mass - kOffset).norm(), 1e-9 * kOffset.norm());
    const Eigen::Matrix3d expected = pose.linear() * inertia_local * pose.linear().transpose();
    EXPECT_LT((m.inertia - expected).norm(), 1e-8 * expected.norm()) << "rpy " << rpy.transpose();
  }
}

TEST(MassProperties, OffCentreBoxHasItsOwnCentre) {
  const MassProperties m = mass_properties(box(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 10, 5)));
  EXPECT_NEAR(m.volume, 3 * 8 * 2, 1e-12);
  EXPECT_LT((m.center_of_mass - Eigen::Vector3d(2.5, 6, 4)).norm(), 1e-12);
}

TEST(MassProperties, TessellatedCylinderMatchesPolygonPrism) {
  const int n = 24;
  const double r = 5, z0 = -3, z1 = 17;
  const double prism = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n) * (z1 - z0);
  for (const auto& rpy : kRpys) {
    const Eigen::Isometry3d pose = pose_of(rpy, kOffset);
    const MassProperties m = mass_properties(transformed(cylinder(r, z0, z1, n), pose));
    EXPECT_NEAR(m.volume, prism, 1e-9 * prism);
    const Eigen::Vector3d centre = pose * Eigen::Vector3d(0, 0, (z0 + z1) / 2);
    EXPECT_LT((m.center_of_mass - centre).norm(), 1e-9 * kOffset.norm());
  }
}

TEST(MassProperties, TessellatedTorusMatchesExactPolyhedralVolume) {
  const double major = 30, minor = 7;
  const int n = 48, m = 20;
  const double exact = testing::tessellated_torus_volume(major, minor, n, m);
  // Sanity of the reference itself: within 2 % of the smooth torus 2 pi^2 R r^2.
  EXPECT_NEAR(exact, 2 * std::numbers::pi * std::numbers::pi * major * minor * minor, 0.02 * exact);
  for (const auto& rpy : kRpys) {
    const Eigen::Isometry3d pose = pose_of(rpy, kOffset);
    const MassProperties props = mass_properties(transformed(testing::torus(major, minor, n, m), pose));
    EXPECT_NEAR(props.volume, exact, 1e-9 * exact);
    EXPECT_LT((props.center_of_mass - kOffset).norm(), 1e-9 * kOffset.norm());
  }
}

TEST(MassProperties, InsideOutMeshHasNegativeVolumeAndSameCentre) {
  Mesh inside_out = box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 2));
  flip_all(inside_out);
  const MassProperties m = mass_properties(inside_out);
  EXPECT_NEAR(m.volume, -8.0, 1e-12);
  EXPECT_LT((m.center_of_mass - Eigen::Vector3d(1, 1, 1)).norm(), 1e-12);
}

TEST(MassProperties, HollowTubeSubtractsTheBore) {
  const int n = 32;
  const double area = 0.5 * n * std::sin(2 * std::numbers::pi / n);
  const MassProperties m = mass_properties(tube(2.0, 5.0, 0.0, 10.0, n));
  EXPECT_NEAR(m.volume, area * (25.0 - 4.0) * 10.0, 1e-9);
  EXPECT_NEAR(m.center_of_mass.z(), 5.0, 1e-12);
}

}  // namespace
}  // namespace asmplan::geometry
