#include "motion/triangle_distance.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "geometry/closest_point.hpp"

namespace asmplan::motion {

using Eigen::Vector3d;

namespace {

double volume(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a);
}

}  // namespace

bool segment_crosses_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b,
                              const Vector3d& c) {
  const double vp = volume(a, b, c, p), vq = volume(a, b, c, q);
  if ((vp > 0.0 && vq > 0.0) || (vp < 0.0 && vq < 0.0) || (vp == 0.0 && vq == 0.0)) return false;
  const double u = volume(p, q, a, b), v = volume(p, q, b, c), w = volume(p, q, c, a);
  return (u >= 0.0 && v >= 0.0 && w >= 0.0) || (u <= 0.0 && v <= 0.0 && w <= 0.0);
}

ClosestPair closest_segment_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b,
                                     const Vector3d& c) {
  ClosestPair best;
  if (segment_crosses_triangle(p, q, a, b, c)) {
    const double vp = volume(a, b, c, p), vq = volume(a, b, c, q);
    const Vector3d x = p + (vp / (vp - vq)) * (q - p);
    return {x, x, 0.0};
  }
  best.distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const ClosestPair& candidate) {
    if (candidate.distance < best.distance) best = candidate;
  };
  for (const Vector3d* end : {&p, &q}) {
    const Vector3d on_triangle = geometry::closest_point_on_triangle(*end, a, b, c);
    consider({*end, on_triangle, (*end - on_triangle).norm()});
  }
  const std::array<const Vector3d*, 3> corners = {&a, &b, &c};
  for (std::size_t k = 0; k < 3; ++k) consider(geometry::closest_segment_segment(p, q, *corners[k], *corners[(k + 1) % 3]));
  return best;
}

ClosestPair closest_triangle_triangle(const Vector3d& a0, const Vector3d& a1, const Vector3d& a2, const Vector3d& b0,
                                      const Vector3d& b1, const Vector3d& b2) {
  ClosestPair best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::array<const Vector3d*, 3> a = {&a0, &a1, &a2}, b = {&b0, &b1, &b2};
  for (std::size_t k = 0; k < 3 && best.distance > 0.0; ++k) {
    const ClosestPair c = closest_segment_triangle(*a[k], *a[(k + 1) % 3], b0, b1, b2);
    if (c.distance < best.distance) best = c;
  }
  for (std::size_t k = 0; k < 3 && best.distance > 0.0; ++k) {
    const ClosestPair c = closest_segment_triangle(*b[k], *b[(k + 1) % 3], a0, a1, a2);
    if (c.distance < best.distance) best = {c.on_second, c.on_first, c.distance};
  }
  return best;
}

}  // namespace asmplan::motion
