#pragma once
/// Exact 2-D overlap of two sets of convex polygons: the planar contact patch is the intersection of
/// the two faces' projections onto the common plane (SPEC 3: "the overlap of the two faces, not
/// either face whole"). CGAL (Epeck Boolean set operations, DESIGN) stays in the .cpp.
#include <Eigen/Core>
#include <vector>

namespace asmplan::relations {

/// A polygon with holes in a plane's 2-D coordinates: outer boundary counter-clockwise, holes
/// clockwise; `area` is the outer area minus the holes.
struct Polygon2 {
  std::vector<Eigen::Vector2d> outer;
  std::vector<std::vector<Eigen::Vector2d>> holes;
  double area = 0.0;
};

/**
 * (union of `a`) intersected with (union of `b`), computed exactly.
 * @param a, b convex polygons (any orientation; each is replaced by the exact convex hull of its
 *             vertices, so floating-point clipping noise cannot make it non-simple); polygons of
 *             zero area are ignored.
 * @return the connected components of the overlap, in CGAL's output order; empty when the overlap
 *         has no area.
 */
std::vector<Polygon2> overlap_of_unions(const std::vector<std::vector<Eigen::Vector2d>>& a,
                                        const std::vector<std::vector<Eigen::Vector2d>>& b);

}  // namespace asmplan::relations
