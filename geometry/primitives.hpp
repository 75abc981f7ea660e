#pragma once
/// Closed, outward-oriented primitive meshes in millimetres: the building blocks of the dataset
/// generators and of test fixtures. Curved surfaces are tessellated with `segments` facets.
#include "geometry/mesh.hpp"

namespace asmplan::geometry {

/// Axis-aligned box [min, max]; 12 triangles.
Mesh box(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

/// Solid cylinder about the z axis through (0,0), from z0 to z1 > z0; polygon vertices at
/// angles 2 pi i / segments + phase (so the inscribed prism has circumradius `radius`).
Mesh cylinder(double radius, double z0, double z1, int segments, double phase = 0.0);

/// Hollow cylinder (tube) about the z axis, radii r_inner < r_outer, from z0 to z1.
Mesh tube(double r_inner, double r_outer, double z0, double z1, int segments);

/// UV sphere of `rings` latitude bands and `segments` longitude sectors.
Mesh sphere(const Eigen::Vector3d& center, double radius, int rings, int segments);

/// Concatenation of closed meshes into one vertex/triangle list (no welding, no Booleans).
Mesh merged(const std::vector<Mesh>& meshes);

}  // namespace asmplan::geometry
