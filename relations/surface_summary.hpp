#pragma once
/// What the contact analysis recognises on one part (SPEC 3.2: planes, and cylinders "recognised as
/// a cylinder, not as its facets"), for `asm-relations --inspect`: a researcher sees why a contact
/// came out as it did.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "geometry/mesh.hpp"

namespace asmplan::relations {

/// A flat facet (MeshSurface::facet_of): edge-connected triangles within 0.05 degrees.
struct PlaneSummary {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, outward
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< area-weighted, mm
  double area = 0.0;                                 ///< mm^2
  int triangles = 0;
};

/// A recognised cylinder (CylinderSurface) with its angular extent.
struct CylinderSummary {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  double radius = 0.0, length = 0.0;  ///< mm
  double arc_deg = 0.0;  ///< covered angle about the axis: 360 minus the largest gap between its vertices
  bool shaft = true;     ///< convex (a shaft, a pin) or not (a hole, a bore)
  /// A modelled helical thread (relations/threads.hpp): its signed lead, mm per turn; 0 for a plain
  /// cylinder. Cosmetic threads are a property of a pair (SPEC 3), shown on its contact patch.
  double thread_lead = 0.0;
  int triangles = 0;
};

/// A recognised cone (ConeSurface): a countersink, chamfer, conical seat or tip.
struct ConeSummary {
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, from the apex into the cone
  double half_angle_deg = 0.0;
  double axis_min = 0.0, axis_max = 0.0;  ///< extent along the axis from the apex, mm
  double arc_deg = 0.0;  ///< covered angle about the axis, as a cylinder's
  bool convex = true;    ///< the solid inside (a tip, a countersunk head) or outside (a countersink, a seat)
  int triangles = 0;
};

struct SurfaceSummary {
  std::vector<PlaneSummary> planes;        ///< largest area first (ties: lower first triangle)
  std::vector<CylinderSummary> cylinders;  ///< in analyse_surface's order
  std::vector<ConeSummary> cones;          ///< in analyse_surface's order
};

/// The planes, cylinders and cones analyse_surface (relations/cylinders.hpp) finds on `mesh` (mm).
/// Facets that belong to a cylinder or a cone are not listed as planes.
SurfaceSummary summarise_surfaces(const geometry::Mesh& mesh, double parallel_angle_deg = 5.0);

/// {"planes": [{normal, centroid, area, triangles}], "cylinders": [{axis_point, axis, radius, length,
/// arc_deg, shaft, thread_lead, triangles}], "cones": [{apex, axis, half_angle_deg, axis_min,
/// axis_max, arc_deg, convex, triangles}]}, mm (docs/formats.md, asmplan.inspect).
nlohmann::json surfaces_json(const SurfaceSummary& surfaces);

/// Indented lines: every cylinder and cone, then the `max_planes` largest planes and how many more.
void print_surfaces(const SurfaceSummary& surfaces, std::ostream& out, std::size_t max_planes = 6);

}  // namespace asmplan::relations
