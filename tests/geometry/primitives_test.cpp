#include "geometry/primitives.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/geometry/mesh_measures.hpp"

namespace asmplan::geometry {
namespace {

// Measures of the test's own, independent of the library's mass properties on purpose.
using testing::closed_and_oriented;
using testing::divergence_volume;
using testing::ngon_area;

TEST(Primitives, BoxIsClosedWithExactVolume) {
  const Mesh m = box({-1, 0, 2}, {3, 2, 7});
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(divergence_volume(m), 4.0 * 2.0 * 5.0, 1e-12);
}

TEST(Primitives, CylinderVolumeIsItsPrism) {
  const Mesh m = cylinder(2.0, -1.0, 3.0, 40);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(divergence_volume(m), ngon_area(2.0, 40) * 4.0, 1e-9);
}

TEST(Primitives, TubeVolumeIsDifferenceOfPrisms) {
  const Mesh m = tube(1.0, 2.5, 0.0, 2.0, 32);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(divergence_volume(m), (ngon_area(2.5, 32) - ngon_area(1.0, 32)) * 2.0, 1e-9);
}

TEST(Primitives, SphereApproachesBallVolume) {
  const Mesh m = sphere({1, 2, 3}, 2.0, 64, 128);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(divergence_volume(m), 4.0 / 3.0 * std::numbers::pi * 8.0, 0.01 * 4.0 / 3.0 * std::numbers::pi * 8.0);
}

TEST(Primitives, RejectsDegenerateParameters) {
  EXPECT_THROW(box({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(cylinder(1.0, 0.0, 1.0, 2), std::invalid_argument);
  EXPECT_THROW(tube(2.0, 1.0, 0.0, 1.0, 8), std::invalid_argument);
}

}  // namespace
}  // namespace asmplan::geometry
