#pragma once
/// Per-part surface analysis and cylinder-in-cylinder contacts. SPEC 3.2: "a cylindrical region
/// (shaft in hole, recognised as a cylinder, not as its facets)"; a 96-gon hole and a 40-gon peg
/// must make one cylindrical contact even though no two of their facets are parallel.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "geometry/mesh.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::relations {

/// A tessellated cylindrical surface of one part (full ring or partial arc).
struct CylinderSurface {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  ///< on the axis, mid-way along the surface
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       ///< unit; its sign carries no meaning
  double radius = 0.0;                   ///< circle through the tessellation vertices, mm
  double axis_min = 0.0, axis_max = 0.0; ///< extent along `axis` from `axis_point`, mm
  bool convex = true;                    ///< true: a shaft (normals leave the axis); false: a hole
  /// 0 for a plain cylinder; for a modelled helical thread its lead (axial advance per turn, mm),
  /// positive for a right-hand thread about `axis`; `radius` is then the pitch radius (mid-way
  /// between root and crest) and `depth` the radial distance from root to crest.
  double lead = 0.0;
  double depth = 0.0;
  std::vector<int> triangles;            ///< indices into the part's mesh, ascending
};

/// A tessellated conical surface of one part (a countersink, a chamfer, a conical seat or tip; full
/// ring or partial arc). SPEC 5.4's features: one conical face is one feature, as a cylinder's
/// facets are one. The relations' categories do not use it (SPEC 3.2 puts cones in `other`; see
/// docs/architecture.md, "Cones in the surface analysis").
struct ConeSurface {
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();   ///< where the generator lines meet, mm
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, from the apex towards the surface (it widens that way)
  double half_angle = 0.0;               ///< between the axis and a generator line, radians
  double axis_min = 0.0, axis_max = 0.0; ///< extent along `axis` from `apex`, mm (0 <= min < max)
  bool convex = true;                    ///< true: the solid is inside (a chamfered tip, a countersunk head); false: a countersink, a seat
  std::vector<int> triangles;            ///< indices into the part's mesh, ascending
};

/// What the contact search needs to know about each triangle of a part.
struct MeshSurface {
  std::vector<Eigen::Vector3d> normals;  ///< unit outward normal per triangle; zero when degenerate
  std::vector<double> areas;             ///< per triangle, mm^2
  std::vector<CylinderSurface> cylinders;
  std::vector<int> cylinder_of;          ///< per triangle: index into `cylinders`, or -1
  std::vector<ConeSurface> cones;
  std::vector<int> cone_of;              ///< per triangle: index into `cones`, or -1 (never also a cylinder's)
  /// per triangle: its flat facet (edge-connected triangles whose normals differ by < 0.05 deg),
  /// numbered in order of the facets' lowest triangle; -1 for degenerate triangles.
  std::vector<int> facet_of;
  std::vector<int> welded;               ///< per vertex: welded_ids (relations/mesh_topology.hpp)
};

/**
 * Normals, areas and the cylindrical and conical surfaces of a closed mesh.
 *
 * Cones are found first and their facets are taken from the cylinder search: a countersink's
 * facets would otherwise pass, three by three, for thin cylinders about its generator lines. A tessellated cone's facets are planes through
 * its apex (each holds two generator lines), so the search seeds at a curved joint (a, b) with a
 * third facet c curved-joined to either, takes the apex as the least-squares point of the facet
 * planes (rejected when they nearly share a line: a cylinder's facets do), the axis as the normal
 * of the plane the facet normals' tips lie in (the normals make one angle with the axis:
 * smallest eigenvector of their centred scatter) and the half-angle from the vertices (per facet
 * the largest atan(rho / t), its rim; averaged), then grows over curved joints keeping facets
 * whose plane passes within 1 % of the cone radius of the apex, whose vertices lie between the
 * cone and the polygon inscribed at 31 degrees steps (1 % of the radius), spanning at most 31
 * degrees about the axis, facing away from the axis for a convex cone and towards it for a
 * concave one, and leaning from the radial plane as the cone inscribed through their chord does
 * (within 0.5 degrees); refits and grows again. Four facets or more (any three planes meet at a
 * point, so any three facets fit some cone) with a half-angle between 1 and 89
 * degrees make a cone (below 1 degree a drafted bore reads as a cylinder's tilt noise, above 89
 * as a plane). A UV sphere's bands and polar fans are cones too (they are tessellated as cones).
 *
 * Method: vertices are welded by exact position; edge-adjacent triangles whose normals differ by
 * less than 0.05 degrees form flat facets. Two facets meeting at 0.05..31 degrees are a candidate
 * curved joint (31 degrees admits a 12-gon; a hexagon or octagon stays a prism of planes). From each
 * joint, a cylinder is hypothesised (axis = cross product of the two facet normals, circle through
 * the facets' extreme vertices) and grown over neighbouring facets whose normals are perpendicular
 * to the axis within 0.5 degrees (or `parallel_angle_deg` if smaller) and radial within
 * `parallel_angle_deg`, whose extreme vertices lie on the circle
 * within 1 % of the radius, whose inner vertices (subdivision points) lie no deeper than the
 * facet's sagitta, and whose vertices all project onto the facet's chord within 0.1 % of the radius
 * (the facet is a strip parallel to the axis: rejects cones and sphere zones); then axis (smallest eigenvector of the area-weighted sum of n n^T) and circle
 * (algebraic least squares) are refitted and the growth repeated. Three facets or more, with
 * chords no longer than 2.5 times the median (a flat face continued by the fine facets of a rounded
 * edge is no arc of huge radius), that fill
 * at least 80 % of the band between their lowest and highest vertex (cylinder facets span the same
 * axial range; a sphere's meridian, which passes the other tests, fills 2 / pi) and that are not a
 * short strip of a doubly curved surface (facets beyond both rims tilting away from the axis with
 * a meridional radius above r / 4, length below r: sphere and torus zones) make a cylinder. Fillets become partial cylinders of their own; cones, spheres and tori fail the
 * perpendicular-normal or on-circle tests.
 */
MeshSurface analyse_surface(const geometry::Mesh& mesh, double parallel_angle_deg = 5.0);

/**
 * analyse_surface with the cylinder search seeded and grown only on the facets having a triangle
 * whose bounding box meets one of `near` (the contact search: the other parts' boxes grown by eps,
 * where a cylinder contact's surfaces lie). Issue 12: a 1M-triangle sphere touching another part
 * costs its few facets near the contact, not a failed growth along every meridian.
 *
 * A candidate whose growth meets a fitting facet outside (and that makes a cylinder there, or has
 * too few facets there to judge) is judged again over the whole part and seeded at its first
 * curved joint in discovery order, where analyse_surface seeds it, so it has the members, axis,
 * radius and extent analyse_surface gives it; cylinders with no facet near are left out (also
 * from the join of coaxial arcs: a split bore's arc far from every other part adds no extent).
 * A candidate failing a shape test near is not judged again. Cones are seeded at the curved joints
 * with a facet near and grown over the whole part (they are found before the cylinders, so a cone
 * meeting the region has its facets withheld from the cylinder search as in analyse_surface).
 * Normals, areas, facets, welded ids and the helical threads are those of the whole part.
 */
MeshSurface analyse_surface_near(const geometry::Mesh& mesh, const std::vector<Eigen::AlignedBox3d>& near,
                                 double parallel_angle_deg = 5.0);

/**
 * The cylindrical contact between a surface of the reference part and one of the moving part, or
 * nullopt when they are not a shaft in a hole within `eps`.
 *
 * Conditions: one convex and one concave surface; axes parallel within `parallel_angle_deg`; the
 * shaft's axis within `eps` of the hole's over the common length (modelled threads: a quarter of
 * the thread depth, if larger); radii that engage (threaded_engagement: a fit within eps or a
 * thread, then `thread` is set and `radius` is the mean, the pitch radius); a
 * positive common length and a positive common angle (the angular intervals of both surfaces'
 * triangles about the hole's axis, intersected).
 * The patch: axis = the hole's axis, axis_point at the middle of the common length, axis_min/max
 * = -+ half of it, radius = mean of both radii, angular_extent = common angle (2 pi for a full
 * ring), area = angle * radius * length, moving_is_shaft, and points sampled on the contact surface
 * every 5 degrees or closer at both ends of the common length. `normal` stays zero.
 */
std::optional<Patch> cylinder_contact(const CylinderSurface& reference, const geometry::Mesh& reference_mesh,
                                      const CylinderSurface& moving, const geometry::Mesh& moving_mesh,
                                      double eps, double parallel_angle_deg = 5.0);

/**
 * Whether a hole and a shaft (coaxial, checked by the caller) engage, and how: nullopt when they
 * do not, false for a plain fit (|r_hole - r_shaft| <= eps), true for a threaded engagement
 * (SPEC 3): a cosmetic thread (the shaft overlaps the hole radially by more than eps and at most
 * a quarter of its radius) or modelled helical threads (both helical with leads equal within 5 %
 * and of one hand, or one helical and the other plain; radii within half a thread depth + eps).
 */
std::optional<bool> threaded_engagement(const CylinderSurface& hole, const CylinderSurface& shaft, double eps);

/// Whether a penetration `depth` between two parts is the overlap of a thread among `patches`
/// (SPEC 3: "the overlap is a note in the findings, not an interference warning"): some thread
/// patch whose quarter radius + eps covers it.
bool thread_explains(const std::vector<Patch>& patches, double depth, double eps);

/// Distance from `p` to the cylinder patch's surface band (radius, [axis_min, axis_max]), ignoring
/// its angular extent.
double distance_to_cylinder_band(const Patch& cylinder, const Eigen::Vector3d& p);

}  // namespace asmplan::relations
