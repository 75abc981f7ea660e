#pragma once
// A generated peg-in-hole pair with known geometry (issue 9's "generated peg with 0.1 mm
// clearance"), shared by planner_test and bench_planners: a round peg of radius 4 mm, 60 mm long,
// its tip chamfered 0.3 mm radially over 0.6 mm, assembled into a blind hole of radius 4.1 mm
// (0.1 mm radial clearance) 10 mm deep, whose countersink rises at 35 degrees from the bore at
// z = -1.75 to radius 6.6 mm at the plate's top (z = 0), in a round plate of radius 20 mm from
// z = -14 to 0. Assembled, the peg's tip rests on the hole's bottom (z = -10). Both are revolved
// with the same 24 segments, so their facets face each other 0.1 mm apart (0.099 at mid-facet).
//
// Why these angles: contact pairs count when the faces' normals are opposed within 45 degrees
// (CollisionWorld::contacts), so no cone here is at 45 degrees (the countersink's normal is 55
// degrees from the peg's side, the chamfer's 27 degrees from the bore's), and the peg's eps_c
// (0.005 of its box diagonal, 0.31 mm) exceeds twice the clearance: every particle in the bore has
// the same contact state. The countersink is steeper than the friction cone (35 > 26.6 degrees),
// so a compliant connect slides down it into the bore (motion/actions.hpp).
#include <Eigen/Core>
#include <vector>

#include "datasets/shapes.hpp"
#include "geometry/assembly.hpp"
#include "geometry/mass_properties.hpp"

namespace asmplan::motion::testing {

struct GeneratedPeg {
  static constexpr double kPegRadius = 4.0, kPegLength = 60.0, kChamferRadial = 0.3, kChamferAxial = 0.6;
  static constexpr double kClearance = 0.1, kDepth = 10.0;
  static constexpr double kCountersinkRadius = 6.6, kCountersinkDepth = 1.75;  // (6.6 - 4.1) tan 35 deg
  static constexpr double kPlateRadius = 20.0, kPlateBottom = -14.0;
  static constexpr int kSegments = 24;
};

inline geometry::Part generated_part(const char* name, geometry::Mesh mesh) {
  geometry::Part p;
  p.name = name;
  p.mesh = std::move(mesh);
  p.mass = geometry::mass_properties(p.mesh);
  p.bbox = geometry::bounding_box(p.mesh);
  return p;
}

/// The plate (part 0, the base) and the peg (part 1) at their assembled poses, mm.
inline geometry::Assembly generated_peg_assembly() {
  using G = GeneratedPeg;
  const double r_hole = G::kPegRadius + G::kClearance;
  const geometry::Mesh plate = datasets::revolved({{G::kPlateRadius, G::kPlateBottom},
                                                   {G::kPlateRadius, 0.0},
                                                   {G::kCountersinkRadius, 0.0},
                                                   {r_hole, -G::kCountersinkDepth},
                                                   {r_hole, -G::kDepth}},
                                                  G::kSegments);
  const geometry::Mesh peg = datasets::translated(
      datasets::revolved({{G::kPegRadius - G::kChamferRadial, 0.0}, {G::kPegRadius, G::kChamferAxial}, {G::kPegRadius, G::kPegLength}},
                         G::kSegments),
      Eigen::Vector3d(0, 0, -G::kDepth));
  geometry::Assembly a;
  a.parts.push_back(generated_part("plate", plate));
  a.parts.push_back(generated_part("peg", peg));
  return a;
}

}  // namespace asmplan::motion::testing
