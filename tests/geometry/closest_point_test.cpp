#include "geometry/closest_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace asmplan::geometry {
namespace {

using Eigen::Vector3d;

void expect_near(const Vector3d& actual, const Vector3d& expected, double tolerance = 1e-12) {
  EXPECT_LE((actual - expected).norm(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

TEST(ClosestPointOnSegment, ClampsToTheEndsAndProjectsBetween) {
  const Vector3d a(1, 0, 0), b(3, 0, 0);
  expect_near(closest_point_on_segment({0, 5, 0}, a, b), a);
  expect_near(closest_point_on_segment({4, -1, 2}, a, b), b);
  expect_near(closest_point_on_segment({2.5, 1, -1}, a, b), {2.5, 0, 0});
  expect_near(closest_point_on_segment({7, 7, 7}, a, a), a);  // zero length
}

// Triangle in the z = 1 plane; each Voronoi region of Ericson's classification gets a point.
class TriangleRegions : public ::testing::Test {
 protected:
  const Vector3d a{0, 0, 1}, b{4, 0, 1}, c{0, 3, 1};
};

TEST_F(TriangleRegions, CornersEdgesAndFace) {
  expect_near(closest_point_on_triangle({-1, -1, 5}, a, b, c), a);
  expect_near(closest_point_on_triangle({6, -1, 0}, a, b, c), b);
  expect_near(closest_point_on_triangle({-0.5, 5, 2}, a, b, c), c);
  expect_near(closest_point_on_triangle({2, -3, 4}, a, b, c), {2, 0, 1});       // edge ab
  expect_near(closest_point_on_triangle({-2, 1.5, -1}, a, b, c), {0, 1.5, 1});  // edge ca
  // Edge bc: from (4,0) to (0,3), outward normal (3,4)/5; a point 5 beyond its midpoint (2,1.5).
  expect_near(closest_point_on_triangle({2 + 3, 1.5 + 4, 7}, a, b, c), {2, 1.5, 1});
  expect_near(closest_point_on_triangle({1, 1, -6}, a, b, c), {1, 1, 1});  // face, below
  expect_near(closest_point_on_triangle({1, 1, 1}, a, b, c), {1, 1, 1});   // on the face
}

TEST_F(TriangleRegions, WindingDoesNotMatter) {
  for (const Vector3d& p : {Vector3d(2, -3, 4), Vector3d(1, 1, -6), Vector3d(5, 5, 5)}) {
    expect_near(closest_point_on_triangle(p, a, c, b), closest_point_on_triangle(p, a, b, c));
    expect_near(closest_point_on_triangle(p, b, c, a), closest_point_on_triangle(p, a, b, c));
  }
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesAreTheirEdges) {
  // Collinear corners: the segment from (0,0,0) to (2,0,0) with (1,0,0) between.
  expect_near(closest_point_on_triangle({1.5, 2, 0}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0}), {1.5, 0, 0});
  expect_near(closest_point_on_triangle({-3, 1, 1}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0}), {0, 0, 0});
  // All corners coincide.
  expect_near(closest_point_on_triangle({1, 2, 3}, {5, 5, 5}, {5, 5, 5}, {5, 5, 5}), {5, 5, 5});
  // A sliver 1e-10 wide: the answer stays on it, finite.
  const Vector3d q = closest_point_on_triangle({0.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0.5, 1e-10, 0});
  ASSERT_TRUE(q.allFinite());
  EXPECT_NEAR(q.x(), 0.5, 1e-9);
  EXPECT_NEAR(q.y(), 0.0, 2e-10);
}

// Brute force: the result is a point of the triangle, no sample of the triangle (interior and
// edges) is nearer, and neither is any point of the triangle right around it (the distance to
// a convex set has no other local minimum, so that makes it the nearest).
TEST(ClosestPointOnTriangle, NoPointOfTheTriangleIsNearer) {
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> nudge(-1e-4, 1e-4);
  const auto random_point = [&](double scale) -> Vector3d {
    return Vector3d(normal(rng), normal(rng), normal(rng)) * scale;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d a = random_point(1.0), b = random_point(1.0), c = random_point(1.0);
    const Vector3d p = random_point(2.0);
    const Vector3d q = closest_point_on_triangle(p, a, b, c);
    const auto at = [&](double beta, double gamma) -> Vector3d {
      return a + beta * (b - a) + gamma * (c - a);
    };

    // On the triangle: barycentric coordinates in [0, 1] that reproduce q.
    const Vector3d n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    const double beta = (q - a).cross(c - a).dot(n) / area2;
    const double gamma = (b - a).cross(q - a).dot(n) / area2;
    EXPECT_GE(beta, -1e-9);
    EXPECT_GE(gamma, -1e-9);
    EXPECT_LE(beta + gamma, 1.0 + 1e-9);
    expect_near(at(beta, gamma), q, 1e-9);

    const double distance = (q - p).norm();
    for (int s = 0; s < 2000; ++s) {
      double u = unit(rng), v = unit(rng);
      if (u + v > 1.0) {  // fold the unit square onto the triangle
        u = 1.0 - u;
        v = 1.0 - v;
      }
      if (s % 4 == 0) v = 0.0;      // edge ab
      if (s % 4 == 1) u = 0.0;      // edge ac
      if (s % 4 == 2) v = 1.0 - u;  // edge bc
      EXPECT_GE((at(u, v) - p).norm(), distance - 1e-12);

      // A point of the triangle within 1e-4 (barycentric) of q.
      double u_near = std::max(0.0, beta + nudge(rng)), v_near = std::max(0.0, gamma + nudge(rng));
      if (u_near + v_near > 1.0) {
        const double sum = u_near + v_near;
        u_near /= sum;
        v_near /= sum;
      }
      EXPECT_GE((at(u_near, v_near) - p).norm(), distance - 1e-12);
    }
  }
}

}  // namespace
}  // namespace asmplan::geometry
