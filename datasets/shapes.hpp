#pragma once
/// Closed, outward-oriented solids the dataset generators need beyond geometry/primitives.hpp:
/// prisms of simple polygons (L, U and C profiles) and solids of revolution (bolts, a motor, a
/// dumbbell). Curved surfaces use the vertex angles of geometry::cylinder (2 pi i / segments), so a
/// revolved shaft and a cylindrical cutter of the same radius and segment count share their facets
/// exactly: a shaft in a hole made that way touches it face on face.
#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.hpp"

namespace asmplan::datasets {

/**
 * Right prism of a simple polygon in the xy plane, extruded from z0 to z1 > z0.
 * @param polygon #P >= 3 vertices, counter-clockwise seen from +z, no repeated or collinear
 *        consecutive vertices. Caps are triangulated by ear clipping.
 * @throws std::invalid_argument for fewer than 3 vertices, a clockwise or degenerate polygon.
 */
geometry::Mesh prism(const std::vector<Eigen::Vector2d>& polygon, double z0, double z1);

/**
 * Prism of a polygon drawn in the xz plane (counter-clockwise with x to the right and z up),
 * extruded along y from y0 to y1 > y0: profiles of parts seen from the front.
 */
geometry::Mesh prism_along_y(const std::vector<Eigen::Vector2d>& polygon_xz, double y0, double y1);

/**
 * Solid of revolution about the z axis. `profile` is a polyline of (r, z) points, r > 0, walked
 * from the bottom cap to the top cap with the solid on its left (toward the axis when going up);
 * the bottom cap closes profile.front() to the axis facing -z, the top cap profile.back() facing +z.
 * Example, a bolt with its head on top: {{3, -20}, {3, 0}, {5.5, 0}, {5.5, 4}}.
 * @throws std::invalid_argument for fewer than 2 points, r <= 0, repeated points, a first point not
 *         below the last, or segments < 3.
 */
geometry::Mesh revolved(const std::vector<Eigen::Vector2d>& profile, int segments);

/**
 * Cylinder about the z axis with a vertex ring at every height of `levels` (increasing, >= 2):
 * the cutter of a round hole, with rings exactly on the faces the hole opens. Then no facet
 * diagonal crosses those faces: such crossings would be rounded off the rim line and leave
 * zero-area slivers in the Boolean result.
 */
geometry::Mesh stacked_cylinder(double radius, const std::vector<double>& levels, int segments);

/// The mesh moved by `offset` (plain addition, so equal inputs give bit-equal vertices).
geometry::Mesh translated(const geometry::Mesh& mesh, const Eigen::Vector3d& offset);

}  // namespace asmplan::datasets
