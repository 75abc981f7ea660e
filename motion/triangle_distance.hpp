#pragma once
/// Exact (double) distances between segments and triangles: the narrow phase of the collision
/// world's contacts and clearance (motion/collision_world.hpp). Closest points on triangles and
/// between segments come from geometry/closest_point.hpp.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

#include "geometry/closest_point.hpp"

namespace asmplan::motion {

using geometry::ClosestPair;

/** Whether segment [p, q] meets the closed triangle (a, b, c) off its plane: p and q on opposite
 *  sides (or one on it) and the line through the triangle (signed volumes). A segment lying in
 *  the plane gives false; its distance is then found by closest_segment_triangle's other terms. */
bool segment_crosses_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/** Closest points of segment [p, q] (first) and triangle (a, b, c) (second); distance 0 with the
 *  crossing point when the segment crosses the triangle. */
ClosestPair closest_segment_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/** Closest points of triangles (a0, a1, a2) (first) and (b0, b1, b2) (second): the best of the
 *  six edge-triangle pairs (closest_segment_triangle, the first strict minimum in the order A's
 *  edges against B, then B's against A), so 0 when they intersect. With a `cutoff`, terms whose
 *  bounding boxes are farther apart than it are skipped: the result is the same when the
 *  distance is at most cutoff, and some distance above cutoff otherwise (the contact query only
 *  keeps pairs within eps_c). */
ClosestPair closest_triangle_triangle(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                      const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2,
                                      double cutoff = std::numeric_limits<double>::infinity());

}  // namespace asmplan::motion
