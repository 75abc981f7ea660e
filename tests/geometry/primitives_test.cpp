#include "geometry/primitives.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace asmplan::geometry {
namespace {

// Signed volume by the divergence theorem; independent of the library's mass properties on purpose.
double signed_volume(const Mesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) v += m.corner(t, 0).dot(m.corner(t, 1).cross(m.corner(t, 2)));
  return v / 6.0;
}

// Every directed edge appears once and its reverse once: closed and consistently oriented.
bool closed_and_oriented(const Mesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) ++directed[{t[static_cast<std::size_t>(c)], t[static_cast<std::size_t>((c + 1) % 3)]}];
  for (const auto& [edge, count] : directed)
    if (count != 1 || directed.count({edge.second, edge.first}) != 1) return false;
  return true;
}

double prism_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n); }

TEST(Primitives, BoxIsClosedWithExactVolume) {
  const Mesh m = box({-1, 0, 2}, {3, 2, 7});
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(signed_volume(m), 4.0 * 2.0 * 5.0, 1e-12);
}

TEST(Primitives, CylinderVolumeIsItsPrism) {
  const Mesh m = cylinder(2.0, -1.0, 3.0, 40);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(signed_volume(m), prism_area(2.0, 40) * 4.0, 1e-9);
}

TEST(Primitives, TubeVolumeIsDifferenceOfPrisms) {
  const Mesh m = tube(1.0, 2.5, 0.0, 2.0, 32);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(signed_volume(m), (prism_area(2.5, 32) - prism_area(1.0, 32)) * 2.0, 1e-9);
}

TEST(Primitives, SphereApproachesBallVolume) {
  const Mesh m = sphere({1, 2, 3}, 2.0, 64, 128);
  EXPECT_TRUE(closed_and_oriented(m));
  EXPECT_NEAR(signed_volume(m), 4.0 / 3.0 * std::numbers::pi * 8.0, 0.01 * 4.0 / 3.0 * std::numbers::pi * 8.0);
}

TEST(Primitives, RejectsDegenerateParameters) {
  EXPECT_THROW(box({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(cylinder(1.0, 0.0, 1.0, 2), std::invalid_argument);
  EXPECT_THROW(tube(2.0, 1.0, 0.0, 1.0, 8), std::invalid_argument);
}

}  // namespace
}  // namespace asmplan::geometry
