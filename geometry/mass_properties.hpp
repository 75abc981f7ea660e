#pragma once
/// Volume, centre of mass and inertia of a closed triangle mesh (uniform unit density).
#include "geometry/assembly.hpp"
#include "geometry/mesh.hpp"

namespace asmplan::geometry {

/**
 * Divergence theorem over the tetrahedra (r, a, b, c) of every triangle (a, b, c) with a reference
 * point r near the mesh (the bbox centre, for conditioning). Second moments per tetrahedron use the
 * canonical covariance C = det(A)/120 * A [[2,1,1],[1,2,1],[1,1,2]] A^T (A = edge vectors from r as
 * columns; J. Blow, A. Binstock, "How to find the inertia tensor (or other mass properties) of a 3D
 * solid body represented by a triangle mesh", 2004), shifted to the centre of mass by the parallel
 * axis theorem; inertia = trace(C) I - C.
 * @pre mesh outward-oriented; an open mesh gives an approximation (clean_mesh reports it `open`).
 * @return volume (signed: negative for an inside-out mesh) in unit^3, centre in unit, inertia in unit^5.
 */
MassProperties mass_properties(const Mesh& mesh);

}  // namespace asmplan::geometry
