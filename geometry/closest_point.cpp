#include "geometry/closest_point.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace asmplan::geometry {

namespace {

// A triangle whose doubled area |ab x ac| is below this fraction of its squared longest edge is
// a sliver: its normal direction carries a relative rounding error of about 1e-16 / fraction, so
// at 1e-8 both that error and the sliver's width (the error of using its edges instead) stay
// below 1e-8 of the triangle's size.
constexpr double kSliverFraction = 1e-8;

Eigen::Vector3d nearer(const Eigen::Vector3d& p, const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  return (x - p).squaredNorm() <= (y - p).squaredNorm() ? x : y;
}

Eigen::Vector3d closest_point_on_edges(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return nearer(p, nearer(p, closest_point_on_segment(p, a, b), closest_point_on_segment(p, b, c)),
                closest_point_on_segment(p, c, a));
}

}  // namespace

Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return a;
  const double s = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + s * ab;
}

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d n = ab.cross(ac);
  const double longest2 = std::max({ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm()});
  if (n.norm() <= kSliverFraction * longest2) return closest_point_on_edges(p, a, b, c);

  // Voronoi regions of the corners and edges (Ericson 5.1.5).
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }

  // Face region: the orthogonal projection onto the plane, which (unlike Ericson's barycentric
  // division by |n|^2) keeps its accuracy on thin triangles.
  return p - (n.dot(ap) / n.squaredNorm()) * n;
}

ClosestPair closest_segment_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                    const Eigen::Vector3d& q1) {
  using Eigen::Vector3d;
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  // Lengths below this (relative to the segments' scale) are points.
  const double tiny = 1e-24 * std::max({1.0, a, e, r.squaredNorm()});
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) {
    s = t = 0.0;
  } else if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denominator = a * e - b * b;  // >= 0; 0 when parallel
      s = denominator > tiny * std::max(a, e) ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  ClosestPair out;
  out.on_first = p0 + s * d1;
  out.on_second = q0 + t * d2;
  out.distance = (out.on_first - out.on_second).norm();
  return out;
}

}  // namespace asmplan::geometry
