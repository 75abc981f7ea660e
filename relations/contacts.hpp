#pragma once
/// Contact detection between the parts of an assembly (SPEC 3): planar patches as the exact overlap
/// of opposed faces within `eps`, cylindrical patches for shafts in holes, separate regions, and
/// interference findings.
#include <optional>
#include <vector>

#include "geometry/assembly.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::relations {

struct ContactOptions {
  std::optional<double> tolerance;  ///< eps in mm; default per pair: 0.5 % of the smaller part's bbox diagonal (SPEC 3)
  double parallel_angle_deg = 5.0;  ///< normals closer than this are one direction (SPEC 3.2)
};

/// Contact between parts reference < moving: patches with normals from reference into moving.
struct PairContact {
  int reference = 0, moving = 0;
  double tolerance = 0.0;   ///< eps used for this pair, mm
  std::vector<Patch> patches;
  std::vector<int> region;  ///< region index per patch (separate contact regions, SPEC 3.2), 0-based, by first patch
};

struct ContactResult {
  std::vector<PairContact> pairs;         ///< ascending (reference, moving)
  std::vector<RelationFinding> findings;  ///< "interference" naming both parts and the depth (mm)
};

/// The default eps of a pair (SPEC 3): 0.5 % of the smaller of the two bounding-box diagonals.
double default_tolerance(const geometry::Part& a, const geometry::Part& b);

/**
 * Contacts of every pair of parts whose bounding boxes, grown by eps, overlap.
 *
 * Planar patches: triangle pairs whose eps-grown boxes overlap (CGAL box_intersection_d), with
 * opposed normals (n_a . n_b < -cos(parallel angle)) and a projected overlap of positive area where
 * the gap is within [-eps, eps], are grouped by the reference triangle's plane (direction within
 * the parallel angle, offset within eps). Per plane, the patch polygons are the exact intersection
 * (Epeck) of the union of the reference triangles and the union of the moving triangles projected
 * onto that plane; each connected component is one patch, its `points` the outer boundary
 * (counter-clockwise about the normal) on the reference face, its area net of holes.
 * Cylindrical patches: see cylinder_contact (relations/cylinders.hpp). The triangles of the
 * cylinders that make a cylinder patch in this pair form no planar patches (their facets are
 * explained by the cylinder). Patch order: cylinders first, then planes, by the lowest triangle indices involved
 * (independent of pose and scale). Regions: patches closer than eps (vertices and edge midpoints
 * against the other patch's polygon or cylinder band) are one region.
 * Interference (relations/interference.hpp): a vertex of one part, or a probe between two
 * consecutive crossings of one of its edges with the other's surface, deeper than eps inside the
 * other part gives a finding "interference" with the largest depth; the pair's contacts, if any,
 * are still reported.
 * Pairs are analysed in parallel (oneTBB); the output does not depend on the thread count.
 */
ContactResult find_contacts(const geometry::Assembly& assembly, const ContactOptions& options = {});

/// The same contact seen with the roles swapped: normals and cylinder axes flipped (axis_min/max
/// follow), moving_is_shaft flipped, polygon order reversed so it stays counter-clockwise.
PairContact reversed(const PairContact& contact);

}  // namespace asmplan::relations
