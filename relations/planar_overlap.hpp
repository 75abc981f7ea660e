#pragma once
/// Exact 2-D overlap of two planar regions: the planar contact patch is the intersection of the two
/// faces' projections onto the common plane (SPEC 3: "the overlap of the two faces, not either face
/// whole"). CGAL (Epeck Boolean set operations, DESIGN) stays in the .cpp.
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

/// A planar region: the union of convex `pieces` (triangles, clipped triangles; any orientation,
/// each replaced by the exact convex hull of its vertices), optionally also given by the oriented
/// boundary `loops` of that union (counter-clockwise outer boundaries, clockwise holes, none
/// crossing another), which are cheaper to combine and used when every loop is simple.
struct Region2 {
  std::vector<std::vector<Eigen::Vector2d>> pieces;
  std::vector<std::vector<Eigen::Vector2d>> loops;
};

/**
 * The intersection of two regions, computed exactly.
 * @return its connected components, in CGAL's output order; empty when the overlap has no area.
 */
std::vector<Polygon2> overlap(const Region2& a, const Region2& b);

}  // namespace asmplan::relations
