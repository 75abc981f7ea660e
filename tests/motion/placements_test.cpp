#include "motion/placements.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "geometry/load.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/primitives.hpp"

namespace asmplan::motion {
namespace {

constexpr double kPi = std::numbers::pi;

geometry::Part part_of(const geometry::Mesh& mesh) {
  geometry::Part part;
  part.name = "base";
  part.is_base = true;
  part.mesh = mesh;
  part.mass = geometry::mass_properties(mesh);
  return part;
}

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b) > 1.0 - 1e-9; }

/// Holds for every placement: the base's centre of mass on the fixture's z axis, the base above
/// z = 0 and touching it, and for a resting pose its face on z = 0.
void expect_on_fixture(const geometry::Part& base, const Placement& placement) {
  const Eigen::Vector3d com_X = placement.T_X_A * base.mass.center_of_mass;
  EXPECT_NEAR(com_X.x(), 0.0, 1e-9);
  EXPECT_NEAR(com_X.y(), 0.0, 1e-9);
  double lowest = 1e300;
  for (const Eigen::Vector3d& v : base.mesh.vertices) lowest = std::min(lowest, (placement.T_X_A * v).z());
  EXPECT_NEAR(lowest, 0.0, 1e-9);
  EXPECT_TRUE(parallel(placement.T_X_A.linear() * placement.down_A, -Eigen::Vector3d::UnitZ()));
  if (placement.kind == Placement::Kind::resting) {
    EXPECT_NEAR(com_X.z(), placement.face.height, 1e-9);
    for (const Eigen::Vector3d& corner : placement.face.polygon_A) EXPECT_NEAR((placement.T_X_A * corner).z(), 0.0, 1e-9);
  }
}

// A 10 x 20 x 40 box, centre of mass at its centre. Tipping angle = atan(margin / height):
// on a 20 x 40 face (normal x) margin 10, height 5 -> 63.4 deg; on a 10 x 40 face (normal y)
// margin 5, height 10 -> 26.6 deg; on a 10 x 20 face (normal z) margin 5, height 20 -> 14.0 deg.
TEST(RestingPoses, BoxFacesOrderedByTippingAngle) {
  const geometry::Part box = part_of(geometry::box({0, 0, 0}, {10, 20, 40}));
  const std::vector<RestingPose> poses = resting_poses(box.mesh, box.mass.center_of_mass);
  ASSERT_EQ(poses.size(), 6u);
  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const double margin[3] = {10, 5, 5}, height[3] = {5, 10, 20}, area[3] = {800, 400, 200};
  for (std::size_t i = 0; i < 6; ++i) {
    const std::size_t axis = i / 2;
    EXPECT_NEAR(std::abs(poses[i].down_A.dot(axes[axis])), 1.0, 1e-12) << i;
    EXPECT_NEAR(poses[i].margin, margin[axis], 1e-9) << i;
    EXPECT_NEAR(poses[i].height, height[axis], 1e-9) << i;
    EXPECT_NEAR(poses[i].area, area[axis], 1e-9) << i;
    EXPECT_NEAR(poses[i].tipping_angle, std::atan2(margin[axis], height[axis]), 1e-12) << i;
    EXPECT_EQ(poses[i].polygon_A.size(), 4u) << i;  // the two triangles of each face merged
  }
  EXPECT_FALSE(parallel(poses[0].down_A, poses[1].down_A));  // both 20 x 40 faces, not one twice
}

TEST(Placements, BoxAssembledThenLongFacesThenSide) {
  const geometry::Part box = part_of(geometry::box({0, 0, 0}, {10, 20, 40}));
  const std::vector<Placement> four = placements(box);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(four[0].kind, Placement::Kind::assembled);
  EXPECT_TRUE(four[0].T_X_A.linear().isIdentity(0.0));
  EXPECT_TRUE(four[0].T_X_A.translation().isApprox(Eigen::Vector3d(-5, -10, 0)));
  EXPECT_NEAR(std::abs(four[1].down_A.x()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(four[2].down_A.x()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(four[3].down_A.y()), 1.0, 1e-12);
  for (const Placement& p : four) expect_on_fixture(box, p);

  // All of them: the bottom face (-z) is the assembled orientation already, so 1 + 5.
  const std::vector<Placement> all = placements(box, 10);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_TRUE(parallel(all[5].down_A, Eigen::Vector3d::UnitZ()));  // upside down, last (14.0 deg)
  // The half turn that puts +z down is about x_A (documented choice).
  EXPECT_TRUE(all[5].T_X_A.linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12));
  for (const Placement& p : all) expect_on_fixture(box, p);
  EXPECT_EQ(placements(box, 1).size(), 1u);
}

// Facets of each face that differ by float32 rounding (vertices jittered by 1e-4 mm, face centres
// lifted by 1e-5 mm: several slightly tilted triangles per face) still make one face each.
TEST(RestingPoses, NearlyCoplanarFacetsMerge) {
  geometry::Mesh mesh = geometry::box({0, 0, 0}, {30, 30, 30});
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  for (Eigen::Vector3d& v : mesh.vertices) v += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      Eigen::Vector3d centre = Eigen::Vector3d::Constant(15.0);
      centre[axis] += side * (15.0 + 1e-5);
      mesh.vertices.push_back(centre);
    }
  const std::vector<RestingPose> poses = resting_poses(mesh, Eigen::Vector3d::Constant(15.0));
  ASSERT_EQ(poses.size(), 6u);
  for (const RestingPose& pose : poses) {
    EXPECT_NEAR(pose.area, 900.0, 0.1);
    EXPECT_NEAR(pose.tipping_angle, kPi / 4, 1e-4);
  }
}

// Tessellated cylinder r 10, z 0..40, 32 facets: a side facet tips at pi/32 = 5.6 deg (below
// kMinTippingAngle: a round side is no resting face); each disc has margin 10 cos(pi/32), height
// 20 -> 26.4 deg. The bottom disc is the assembled orientation, so the placements are two.
TEST(Placements, CylinderRestsOnlyOnItsDiscs) {
  const geometry::Part cylinder = part_of(geometry::cylinder(10.0, 0.0, 40.0, 32));
  const std::vector<RestingPose> poses = resting_poses(cylinder.mesh, cylinder.mass.center_of_mass);
  ASSERT_EQ(poses.size(), 2u);
  for (const RestingPose& pose : poses) {
    EXPECT_NEAR(std::abs(pose.down_A.z()), 1.0, 1e-12);
    EXPECT_NEAR(pose.tipping_angle, std::atan2(10.0 * std::cos(kPi / 32), 20.0), 1e-9);
    EXPECT_EQ(pose.polygon_A.size(), 32u);
  }
  const std::vector<Placement> result = placements(cylinder);
  ASSERT_EQ(result.size(), 2u);
  EXPECT_TRUE(parallel(result[1].down_A, Eigen::Vector3d::UnitZ()));
  for (const Placement& p : result) expect_on_fixture(cylinder, p);
}

// A hexagonal prism (circumradius 10, height 40) keeps its sides: each tips at pi/6 = 30 deg
// (margin 10 sin(pi/6) = 5, height 10 cos(pi/6)), before the hexagons (margin 8.66, height 20,
// 23.4 deg).
TEST(RestingPoses, HexagonalPrismSidesBeforeEnds) {
  const geometry::Part prism = part_of(geometry::cylinder(10.0, 0.0, 40.0, 6));
  const std::vector<RestingPose> poses = resting_poses(prism.mesh, prism.mass.center_of_mass);
  ASSERT_EQ(poses.size(), 8u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(poses[i].down_A.z(), 0.0, 1e-12);
    EXPECT_NEAR(poses[i].tipping_angle, kPi / 6, 1e-9);
  }
  EXPECT_NEAR(poses[6].tipping_angle, std::atan2(10.0 * std::cos(kPi / 6), 20.0), 1e-9);
}

// Tetrahedron A (0,0,0), B (10,0,0), C (0,10,0), D (40,0,10), centre of mass (12.5, 2.5, 2.5).
// On ABC (z = 0) its projection (12.5, 2.5) is 5/sqrt 2 beyond the edge BC (x + y = 10): it tips.
// ACD, normal (-1, 0, 4)/sqrt 17: height 2.5/sqrt 17, margin 2.5 (edge AC) -> atan(sqrt 17) = 76.4 deg.
// BCD, normal (1, 1, -3)/sqrt 11: height 2.5/sqrt 11 -> 75.2 deg.
// ABD (y = 0): height 2.5, margin 2.5/sqrt 17 (edge AD, x = 4 z) -> atan(1/sqrt 17) = 13.6 deg.
TEST(RestingPoses, TetrahedronTipsOffTheFaceItsMassOverhangs) {
  geometry::Mesh tetra;
  tetra.vertices = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {40, 0, 10}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const Eigen::Vector3d com(12.5, 2.5, 2.5);
  const std::vector<RestingPose> poses = resting_poses(tetra, com);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_TRUE(parallel(poses[0].down_A, Eigen::Vector3d(-1, 0, 4).normalized()));
  EXPECT_NEAR(poses[0].tipping_angle, std::atan(std::sqrt(17.0)), 1e-9);
  EXPECT_NEAR(poses[0].margin, 2.5, 1e-9);
  EXPECT_TRUE(parallel(poses[1].down_A, Eigen::Vector3d(1, 1, -3).normalized()));
  EXPECT_NEAR(poses[1].height, 2.5 / std::sqrt(11.0), 1e-9);
  EXPECT_TRUE(parallel(poses[2].down_A, -Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(poses[2].margin, 2.5 / std::sqrt(17.0), 1e-9);
  EXPECT_NEAR(poses[2].tipping_angle, std::atan(1.0 / std::sqrt(17.0)), 1e-9);
  for (const RestingPose& pose : poses) EXPECT_FALSE(parallel(pose.down_A, -Eigen::Vector3d::UnitZ()));
}

TEST(RestingPoses, FlatMeshHasNone) {
  geometry::Mesh flat;
  flat.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_TRUE(resting_poses(flat, {5, 5, 0}).empty());
}

// The chainsaw's base housing P1 (datasets/chainsaw/README.md: 200 x 100 x 50, the rear step
// x 140..200 lowered to z = 30, so the top face is x 0..140), centre of mass c. Its hull's faces:
// underside (margin min(c_y, 100 - c_y), about the half width; height c_z), top (margin 140 - c_x,
// height 50 - c_z), the two sides (margin c_z, height c_y on y = 0, 100 - c_y on y = 100), the front
// end (margin c_z, height c_x); the rear end and the slope down to the step do not hold c (P14's
// locating rib on the step, y 14..20, stays inside the hull but moves c_y off 50 by 0.07 mm).
// Placements: assembled (on the underside), top, sides.
TEST(Placements, ChainsawBaseHasFourDistinctPlacements) {
  const std::filesystem::path file = std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets/chainsaw/assembly.json";
  const geometry::Assembly chainsaw = geometry::load_assembly(file);
  const geometry::Part& base = chainsaw.parts[chainsaw.base_index()];
  ASSERT_EQ(base.name, "P1");
  const Eigen::Vector3d c = base.mass.center_of_mass;

  const std::vector<RestingPose> poses = resting_poses(base.mesh, c);
  ASSERT_EQ(poses.size(), 5u);
  const Eigen::Vector3d down[5] = {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX()};
  const double margin[5] = {std::min(c.y(), 100.0 - c.y()), 140.0 - c.x(), c.z(), c.z(), c.z()};
  for (std::size_t i = 0; i < 5; ++i) {
    // The two sides tie in margin; either may come first.
    EXPECT_TRUE(parallel(poses[i].down_A, down[i]) || (i == 2 && parallel(poses[i].down_A, down[3])) ||
                (i == 3 && parallel(poses[i].down_A, down[2]))) << i;
    const double side_height = poses[i].down_A.y() > 0 ? 100.0 - c.y() : c.y();
    const double height[5] = {c.z(), 50.0 - c.z(), side_height, side_height, c.x()};
    EXPECT_NEAR(poses[i].margin, margin[i], 1e-6) << i;
    EXPECT_NEAR(poses[i].height, height[i], 1e-6) << i;
  }
  EXPECT_NEAR(c.y(), 50.0, 0.1);  // the rib's 1680 mm^3 at y = 17 against ~0.8e6 mm^3

  const std::vector<Placement> result = placements(base);
  ASSERT_EQ(result.size(), 4u);
  EXPECT_EQ(result[0].kind, Placement::Kind::assembled);
  EXPECT_TRUE(parallel(result[1].down_A, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(std::abs(result[2].down_A.y()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(result[3].down_A.y()), 1.0, 1e-9);
  for (std::size_t i = 0; i < result.size(); ++i) {
    expect_on_fixture(base, result[i]);
    for (std::size_t j = 0; j < i; ++j) EXPECT_LT(result[i].down_A.dot(result[j].down_A), 0.99) << i << " " << j;
  }
}

}  // namespace
}  // namespace asmplan::motion
