#pragma once
/// Boolean operations on closed triangle meshes for the dataset generators (holes, pockets,
/// grooves, bores). Implemented with CGAL Polygon_mesh_processing corefinement in csg.cpp only;
/// this header speaks geometry::Mesh.
#include <vector>

#include "geometry/mesh.hpp"

namespace asmplan::datasets {

/**
 * The solid `body` minus the solids `cutters` (CGAL::Polygon_mesh_processing::
 * corefine_and_compute_difference, Epick kernel).
 * @pre body and every cutter closed, outward-oriented, not self-intersecting; cutters pairwise
 *      disjoint (they are cut in one pass as one multi-component mesh). Cutters should overshoot
 *      the faces they open so that no cutter face is coplanar with a face of `body`.
 * @return a closed, outward-oriented triangle mesh (shared vertices).
 * @throws std::runtime_error when CGAL reports a self-intersection or a non-manifold result.
 */
geometry::Mesh difference(const geometry::Mesh& body, const std::vector<geometry::Mesh>& cutters);

/// True when two triangles of `mesh` that share no vertex intersect (CGAL::Polygon_mesh_processing::
/// does_self_intersect); the dataset tests check every generated part with it.
bool self_intersects(const geometry::Mesh& mesh);

}  // namespace asmplan::datasets
