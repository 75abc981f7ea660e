// The distance queries' triangle hierarchy (motion/triangle_index.hpp) against brute force over
// every triangle: the box query keeps every triangle the box bound keeps, and the segment
// distance is the minimum of closest_segment_triangle over all triangles, to the bit.
#include "motion/triangle_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include "geometry/primitives.hpp"
#include "motion/triangle_distance.hpp"

namespace asmplan::motion {
namespace {

using Eigen::Vector3d;

Vector3d random_point(std::mt19937_64& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

double box_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (b.min() - a.max()).cwiseMax(a.min() - b.max()).cwiseMax(0.0).norm();
}

/// A sphere and a tube merged: 1000+ triangles, curved and flat, thin and long ones.
ShapePtr test_shape() {
  return make_shape("index", geometry::merged({geometry::sphere({0, 0, 0}, 20.0, 16, 24),
                                               geometry::tube(8.0, 12.0, -40.0, 40.0, 48)}));
}

TEST(TriangleIndex, BoxQueryKeepsEveryTriangleTheBoxBoundKeeps) {
  const ShapePtr shape = test_shape();
  const detail::TriangleIndex index(*shape);
  ASSERT_EQ(index.triangles().size(), shape->mesh().triangles.size());
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> size(0.0, 15.0), limit(0.0, 3.0);
  std::size_t kept = 0;
  for (int k = 0; k < 300; ++k) {
    const Vector3d centre = random_point(rng, 45.0);
    const Eigen::AlignedBox3d box(centre, centre + Vector3d(size(rng), size(rng), size(rng)));
    const double l = limit(rng);
    std::vector<const detail::IndexedTriangle*> found;
    index.near(box, l, found);
    std::set<int> ids;
    for (const detail::IndexedTriangle* t : found) ids.insert(t->triangle);
    EXPECT_EQ(ids.size(), found.size());  // no triangle twice
    const geometry::Mesh& mesh = shape->mesh();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      Eigen::AlignedBox3d tb(mesh.corner(t, 0));
      tb.extend(mesh.corner(t, 1));
      tb.extend(mesh.corner(t, 2));
      const bool wanted = box_gap(box, tb) <= l;
      if (wanted) {
        EXPECT_TRUE(ids.contains(static_cast<int>(t))) << "query " << k << " triangle " << t;
      }
      kept += wanted ? 1 : 0;
    }
    for (const detail::IndexedTriangle* t : found) EXPECT_LE(box_gap(box, t->box), l * (1.0 + 1e-9));  // and only near ones
  }
  EXPECT_GT(kept, 1000U);  // the queries do hit the shape
}

TEST(TriangleIndex, SegmentDistanceIsTheMinimumOverAllTrianglesToTheBit) {
  const ShapePtr shape = test_shape();
  const detail::TriangleIndex index(*shape);
  const geometry::Mesh& mesh = shape->mesh();
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> cap(0.5, 60.0);
  int below_cap = 0, crossing = 0;
  for (int k = 0; k < 400; ++k) {
    const Vector3d p0 = random_point(rng, 45.0), p1 = p0 + random_point(rng, 10.0);
    const double c = cap(rng);
    double brute = c;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      brute = std::min(brute, closest_segment_triangle(p0, p1, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)).distance);
    EXPECT_EQ(index.segment_distance(p0, p1, c), brute) << "segment " << k;
    below_cap += brute < c ? 1 : 0;
    crossing += brute == 0.0 ? 1 : 0;
  }
  EXPECT_GT(below_cap, 200);
  EXPECT_GT(crossing, 10);
}

}  // namespace
}  // namespace asmplan::motion
