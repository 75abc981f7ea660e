#include "motion/triangle_distance.hpp"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <random>

#include "geometry/closest_point.hpp"

namespace asmplan::motion {
namespace {

using Eigen::Vector3d;
using geometry::closest_segment_segment;

Vector3d random_point(std::mt19937_64& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

// Brute force: the minimum over a fine grid of points of both primitives is an upper bound that
// converges to the true distance; the exact answer is never above it and within the grid error.
double sampled_segment_segment(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0, const Vector3d& q1) {
  double best = std::numeric_limits<double>::infinity();
  constexpr int kSteps = 400;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j) {
      const Vector3d a = p0 + (p1 - p0) * (double(i) / kSteps), b = q0 + (q1 - q0) * (double(j) / kSteps);
      best = std::min(best, (a - b).norm());
    }
  return best;
}

TEST(TriangleDistance, SegmentSegmentMatchesDenseSampling) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 200; ++k) {
    const Vector3d p0 = random_point(rng, 1), p1 = random_point(rng, 1), q0 = random_point(rng, 1);
    const Vector3d q1 = k % 10 == 0 ? Vector3d(q0 + 0.7 * (p1 - p0)) : random_point(rng, 1);  // parallel cases too
    const ClosestPair c = closest_segment_segment(p0, p1, q0, q1);
    const double sampled = sampled_segment_segment(p0, p1, q0, q1);
    EXPECT_LE(c.distance, sampled + 1e-12);
    EXPECT_NEAR(c.distance, sampled, 2.0 * 2.0 / 400);
    EXPECT_NEAR((c.on_first - c.on_second).norm(), c.distance, 1e-12);
  }
}

TEST(TriangleDistance, KnownConfigurations) {
  // Crossing skew lines 2 apart.
  EXPECT_DOUBLE_EQ(closest_segment_segment({-1, 0, 0}, {1, 0, 0}, {0, -1, 2}, {0, 1, 2}).distance, 2.0);
  // A segment through a triangle crosses it; one beside it keeps its distance.
  const Vector3d a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
  EXPECT_TRUE(segment_crosses_triangle({1, 1, -1}, {1, 1, 1}, a, b, c));
  EXPECT_DOUBLE_EQ(closest_segment_triangle({1, 1, -1}, {1, 1, 1}, a, b, c).distance, 0.0);
  EXPECT_FALSE(segment_crosses_triangle({5, 5, -1}, {5, 5, 1}, a, b, c));
  EXPECT_NEAR(closest_segment_triangle({5, 5, -1}, {5, 5, 1}, a, b, c).distance, std::sqrt(2.0) * 3.0, 1e-12);
  // Parallel triangles 0.5 apart; one pierced by the other has distance 0.
  EXPECT_DOUBLE_EQ(closest_triangle_triangle(a, b, c, {0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}).distance, 0.5);
  EXPECT_DOUBLE_EQ(closest_triangle_triangle(a, b, c, {1, 1, -1}, {1, 1, 1}, {1.2, 1, 1}).distance, 0.0);
}

TEST(TriangleDistance, TriangleTriangleNeverAboveAnyPointPair) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 300; ++k) {
    const Vector3d a0 = random_point(rng, 1), a1 = random_point(rng, 1), a2 = random_point(rng, 1);
    const Vector3d shift = random_point(rng, 1.5);
    const Vector3d b0 = random_point(rng, 1) + shift, b1 = random_point(rng, 1) + shift, b2 = random_point(rng, 1) + shift;
    const ClosestPair c = closest_triangle_triangle(a0, a1, a2, b0, b1, b2);
    EXPECT_NEAR((c.on_first - c.on_second).norm(), c.distance, 1e-12);
    // A barycentric grid over each triangle against the other, exactly: within a grid step.
    double sampled = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 120;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double u = double(i) / kSteps, v = double(j) / kSteps;
        const Vector3d p = a0 + u * (a1 - a0) + v * (a2 - a0), q = b0 + u * (b1 - b0) + v * (b2 - b0);
        sampled = std::min(sampled, (geometry::closest_point_on_triangle(p, b0, b1, b2) - p).norm());
        sampled = std::min(sampled, (geometry::closest_point_on_triangle(q, a0, a1, a2) - q).norm());
      }
    EXPECT_LE(c.distance, sampled + 1e-12);
    EXPECT_NEAR(c.distance, sampled, 4.0 / kSteps);
  }
}

// The definition closest_triangle_triangle computes with shared terms: the first strict minimum
// of the six edge-triangle distances, A's edges against B, then B's against A.
ClosestPair six_edge_triangle_terms(const Vector3d& a0, const Vector3d& a1, const Vector3d& a2, const Vector3d& b0,
                                    const Vector3d& b1, const Vector3d& b2) {
  ClosestPair best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::array<Vector3d, 3> a = {a0, a1, a2}, b = {b0, b1, b2};
  for (std::size_t k = 0; k < 3 && best.distance > 0.0; ++k) {
    const ClosestPair c = closest_segment_triangle(a[k], a[(k + 1) % 3], b0, b1, b2);
    if (c.distance < best.distance) best = c;
  }
  for (std::size_t k = 0; k < 3 && best.distance > 0.0; ++k) {
    const ClosestPair c = closest_segment_triangle(b[k], b[(k + 1) % 3], a0, a1, a2);
    if (c.distance < best.distance) best = {c.on_second, c.on_first, c.distance};
  }
  return best;
}

void expect_same_bits(const ClosestPair& x, const ClosestPair& y) {
  EXPECT_EQ(x.distance, y.distance);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(x.on_first[k], y.on_first[k]);
    EXPECT_EQ(x.on_second[k], y.on_second[k]);
  }
}

// Contact-query configurations: a triangle of a face resting on another (parallel, 0-0.3 apart,
// tilted by up to a degree, shared edges and crossings), and random ones; with and without the
// cutoff the contact query passes (eps_c): within it the result is the definition's to the bit,
// beyond it the result stays beyond.
TEST(TriangleDistance, TriangleTriangleIsItsSixEdgeTriangleTermsToTheBitWithAndWithoutCutoff) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> gap(-0.05, 0.3), tilt(-0.017, 0.017);
  int within = 0, beyond = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vector3d a0 = random_point(rng, 10), a1 = random_point(rng, 10), a2 = random_point(rng, 10);
    Vector3d b0, b1, b2;
    if (k % 2 == 0) {  // resting: A's plane moved along its normal, tilted, corners moved in plane
      const Vector3d n = (a1 - a0).cross(a2 - a0).normalized();
      const Eigen::AngleAxisd turn(tilt(rng), random_point(rng, 1).normalized());
      const Vector3d shift = gap(rng) * n + random_point(rng, 4) - n * n.dot(random_point(rng, 4));
      b0 = turn * (k % 6 == 0 ? a0 : a1) + shift;
      b1 = turn * a2 + shift;
      b2 = turn * (a0 + random_point(rng, 5)) + shift;
      if (k % 10 == 0) b1 = a1;  // a shared corner
    } else {
      const Vector3d shift = random_point(rng, 15);
      b0 = random_point(rng, 10) + shift, b1 = random_point(rng, 10) + shift, b2 = random_point(rng, 10) + shift;
    }
    const ClosestPair reference = six_edge_triangle_terms(a0, a1, a2, b0, b1, b2);
    expect_same_bits(closest_triangle_triangle(a0, a1, a2, b0, b1, b2), reference);
    for (const double cutoff : {0.0, 0.31, 2.0}) {
      const ClosestPair culled = closest_triangle_triangle(a0, a1, a2, b0, b1, b2, cutoff);
      if (reference.distance <= cutoff) {
        expect_same_bits(culled, reference);
        ++within;
      } else {
        EXPECT_GT(culled.distance, cutoff);
        ++beyond;
      }
    }
  }
  EXPECT_GT(within, 2000);  // both branches exercised
  EXPECT_GT(beyond, 2000);
}

}  // namespace
}  // namespace asmplan::motion
