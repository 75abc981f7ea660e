#pragma once
/// Exact (double precision) closest points on triangles and segments: the CGAL-free reference
/// distance used by RayScene::closest_point and by the tests that check Embree against it.
#include <Eigen/Core>

namespace asmplan::geometry {

/** The point of segment [a, b] nearest to p. A zero-length segment gives a.
 *  @param p query point; @param a, b segment ends. */
Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b);

/** The point of the closed triangle (a, b, c) nearest to p, by Voronoi-region classification
 *  (Ericson, Real-Time Collision Detection, 5.1.5). Degenerate triangles (collinear or coincident
 *  corners, area below 1e-12 of the squared longest edge) are treated as the union of their
 *  three edges, so the result is always a point of the triangle's closure and never NaN.
 *  @param p query point; @param a, b, c triangle corners in any winding. */
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Two closest points, one on each primitive, and their distance.
struct ClosestPair {
  Eigen::Vector3d on_first = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_second = Eigen::Vector3d::Zero();
  double distance = 0.0;
};

/** Closest points of segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection,
 *  5.1.9, with the parallel case clamped); zero-length segments are points. */
ClosestPair closest_segment_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                    const Eigen::Vector3d& q1);

}  // namespace asmplan::geometry
