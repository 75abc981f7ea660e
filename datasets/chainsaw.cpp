#include "datasets/chainsaw.hpp"

#include <array>
#include <cmath>
#include <string>

#include "datasets/csg.hpp"
#include "datasets/shapes.hpp"
#include "geometry/primitives.hpp"

namespace asmplan::datasets {

namespace {

using geometry::Mesh;
using geometry::TaskLabel;
using Eigen::Vector2d;
using Eigen::Vector3d;

// Dimensions in mm (datasets/chainsaw/README.md draws them). x: length, y: width, z: up.
constexpr double kHousingTop = 50.0;          // P1 is [0,200] x [0,100] x [0,50] ...
constexpr double kStepX = 140.0;              // ... with the rear step x in [140,200] down to z = 30
constexpr double kStepFloor = 30.0;
const Vector3d kMotorAxis(70.0, 50.0, 0.0);   // vertical motor axis through (70, 50)
constexpr double kBoreRadius = 20.0, kBoreBottom = 25.0;
constexpr double kFlangeRadius = 32.0, kFlangeTop = 56.0;
constexpr double kBodyRadius = 26.0, kMotorTop = 100.0;
constexpr double kRecessRadius = 34.0;        // P3's underside recess clears the flange rim by 2 mm
constexpr double kCoverTop = 64.0;            // P3 is a 14 mm plate on P1's top face
constexpr double kFootTop = 42.0;             // P14's foot is 12 mm thick on the step floor
constexpr double kShankRadius = 3.0, kHeadRadius = 5.5, kHeadHeight = 4.0;
constexpr double kBlindHoleDepth = 15.0;
constexpr double kTipClearance = 3.0;         // bolts end above the bottom of their blind holes
// Lead-in countersinks at the entries of the motor's two fits (P1's bore at its top face, P3's
// opening at the recess ceiling): 2.5 mm radial at 35 degrees from the face, as
// tests/motion/peg_fixture.hpp's, steeper than the friction cone (26.6 degrees) so that a compliant
// move slides down the cone into the fit (SPEC 5.5), and not at 45 degrees, where contact pairs are
// counted (CollisionWorld::contacts). They lie under the flange / over the flange top, so every
// contact keeps its category, DoC and removal directions; only the shoulder areas shrink.
constexpr double kLeadInRadial = 2.5;
// Radial play of the motor's two fits, as a drawing's clearance fit has: with none, a particle off
// the axis by less than eps_c touches the bore all round and jams at the countersink's foot (every
// horizontal normal is a touching surface). 0.2 mm: more than the touching tolerance of the
// compliant moves (eps_c / 4 = 0.14 mm for P2's eps_c 0.57; with 0.1 mm the cone's facets at the
// sides of a particle off the axis count as touching and wedge it at the foot), and inside the
// relations tolerance (0.25 mm), so the pairs stay cylinder contacts.
constexpr double kFitClearance = 0.2;
const double kLeadInAxial = kLeadInRadial * std::tan(35.0 * static_cast<double>(EIGEN_PI) / 180.0);
// P14's y stop: a locating rib on the step floor along the wall, against the -y side of P14's foot
// (y = 20), so that P14 is located in y as in x and z. Its top stays under P1's convex hull (the
// slanted hull face over the step reaches z = 50 - (x - 140) / 3 = 38.3 at x = 175), so P1's
// stable placements are unchanged.
constexpr double kRibX1 = 175.0, kRibY0 = 14.0, kRibY1 = 20.0, kRibTop = 38.0;

// Bolt axes (x, y): P4-P8 through P3, outside the recess and outside P14's arm shadow (y in [20,80]
// for x >= 40), so they can be driven after P14; P9-P13 through P14's foot (x >= 160).
const std::array<Vector2d, 5> kCoverBolts{Vector2d(15, 12), Vector2d(15, 88), Vector2d(120, 10), Vector2d(120, 90), Vector2d(15, 50)};
const std::array<Vector2d, 5> kMotorCoverBolts{Vector2d(172, 28), Vector2d(172, 72), Vector2d(190, 28), Vector2d(190, 72),
                                               Vector2d(181, 50)};

struct Tessellation {
  int bolt;   ///< segments of bolts and bolt holes
  int motor;  ///< segments of the motor, its bore and P3's opening
};

Vector3d at(const Vector2d& xy, double z = 0.0) { return {xy.x(), xy.y(), z}; }

/// Cutter of a bolt hole: radius = shank radius so the shank touches the wall; vertex rings at
/// `levels`, which include the faces the hole opens (stacked_cylinder).
Mesh bolt_hole(const Vector2d& xy, const std::vector<double>& levels, int segments) {
  return translated(stacked_cylinder(kShankRadius, levels, segments), at(xy));
}

Mesh housing(const Tessellation& tess) {
  const Mesh block = geometry::box(Vector3d(0, 0, 0), Vector3d(200, 100, kHousingTop));
  // The step cutter leaves the rib standing full height against the wall (a notch in its outline,
  // counter-clockwise from +z); the second pass trims the rib to its height.
  const std::vector<Vector2d> step{{kStepX, -1}, {201, -1},      {201, 101},     {kStepX, 101},
                                   {kStepX, kRibY1}, {kRibX1, kRibY1}, {kRibX1, kRibY0}, {kStepX, kRibY0}};
  // The bore with its play and countersink: r 20.2 up to the cone, r 22.7 at the top face.
  const double r = kBoreRadius + kFitClearance;
  const std::vector<Vector2d> bore{
      {r, kBoreBottom}, {r, kHousingTop - kLeadInAxial}, {r + kLeadInRadial, kHousingTop}, {r + kLeadInRadial, kHousingTop + 1}};
  std::vector<Mesh> cutters{prism(step, kStepFloor, kHousingTop + 1), translated(revolved(bore, tess.motor), kMotorAxis)};
  for (const auto& xy : kCoverBolts)
    cutters.push_back(bolt_hole(xy, {kHousingTop - kBlindHoleDepth, kHousingTop, kHousingTop + 1}, tess.bolt));
  // The rib's trim and the step's blind holes overlap the step cutter, so they go in a second pass.
  std::vector<Mesh> second{geometry::box(Vector3d(kStepX, kRibY0 - 1, kRibTop), Vector3d(kRibX1 + 1, kRibY1 + 1, kHousingTop + 1))};
  for (const auto& xy : kMotorCoverBolts)
    second.push_back(bolt_hole(xy, {kStepFloor - kBlindHoleDepth, kStepFloor, kStepFloor + 1}, tess.bolt));
  return difference(difference(block, cutters), second);
}

Mesh motor(const Tessellation& tess) {
  // Boss in the bore (5 mm above its bottom), flange on P1's top face, body up to P14's arm.
  const std::vector<Vector2d> profile{{kBoreRadius, kBoreBottom + 5}, {kBoreRadius, kHousingTop}, {kFlangeRadius, kHousingTop},
                                      {kFlangeRadius, kFlangeTop},    {kBodyRadius, kFlangeTop},  {kBodyRadius, kMotorTop}};
  return translated(revolved(profile, tess.motor), kMotorAxis);
}

Mesh cover(const Tessellation& tess) {
  const Mesh plate = geometry::box(Vector3d(0, 0, kHousingTop), Vector3d(kStepX, 100, kCoverTop));
  // One stepped cutter: the recess over the flange (its ceiling rests on the flange) and the
  // opening the motor body passes through, with its countersink at the ceiling, where the body
  // enters; rings on the plate's bottom and top faces.
  const std::vector<Vector2d> opening{{kRecessRadius, kHousingTop - 1},
                                      {kRecessRadius, kHousingTop},
                                      {kRecessRadius, kFlangeTop},
                                      {kBodyRadius + kFitClearance + kLeadInRadial, kFlangeTop},
                                      {kBodyRadius + kFitClearance, kFlangeTop + kLeadInAxial},
                                      {kBodyRadius + kFitClearance, kCoverTop},
                                      {kBodyRadius + kFitClearance, kCoverTop + 1}};
  std::vector<Mesh> cutters{translated(revolved(opening, tess.motor), kMotorAxis)};
  for (const auto& xy : kCoverBolts)
    cutters.push_back(bolt_hole(xy, {kHousingTop - 1, kHousingTop, kCoverTop, kCoverTop + 1}, tess.bolt));
  return difference(plate, cutters);
}

Mesh motor_cover(const Tessellation& tess) {
  // C profile seen from the front (x right, z up), y in [20, 80]: a foot in the step against its
  // wall, a column up the wall and P3's end face, and an arm resting on the motor's top.
  const std::vector<Vector2d> profile{{kStepX, kStepFloor}, {200, kStepFloor}, {200, kFootTop},      {160, kFootTop},
                                      {160, 110},           {40, 110},         {40, kMotorTop},      {kStepX, kMotorTop}};
  std::vector<Mesh> cutters;
  for (const auto& xy : kMotorCoverBolts)
    cutters.push_back(bolt_hole(xy, {kStepFloor - 1, kStepFloor, kFootTop, kFootTop + 1}, tess.bolt));
  return difference(prism_along_y(profile, 20, 80), cutters);
}

/// A bolt in its own frame: axis z, head-bearing face at z = 0, shank of `length` below.
Mesh bolt(double length, const Tessellation& tess) {
  return revolved({{kShankRadius, -length}, {kShankRadius, 0}, {kHeadRadius, 0}, {kHeadRadius, kHeadHeight}}, tess.bolt);
}

Eigen::Isometry3d placed_at(const Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  return pose;
}

std::string bolt_name(std::size_t i) {
  std::string name = "P";  // appended, not "P" + ...: GCC 12 reports a false -Wrestrict on operator+
  name += std::to_string(4 + i);
  return name;
}

ExpectedRemoval tight(const std::string& part, const std::string& reference, const Vector3d& direction) {
  return {part, reference, true, {direction}, {}};
}
/// Free along several directions; `cone` the half-space normals when they form a convex cone.
ExpectedRemoval loose(const std::string& part, const std::string& reference, std::vector<Vector3d> cone = {}) {
  return {part, reference, true, {}, std::move(cone)};
}

/// Ground truth derived from the geometry above (datasets/chainsaw/README.md gives the reasoning).
Expected ground_truth() {
  const Vector3d up(0, 0, 1), down(0, 0, -1);
  Expected e;
  // Kinematic DoC: shaft + shoulder 9 (+Tz, +-Rz free), a plane 5, the corner seat 9 (+Tx, +Ty,
  // +Tz free), a bare shank 8.
  e.contacts = {{"P1", "P2", "cylinder", 8, 9, {}, {}},      {"P1", "P3", "plane", 5, 5, {}, {}},
                {"P1", "P14", "three_planes", 9, 9, {}, {}}, {"P2", "P3", "cylinder", 8, 9, {}, {}},
                {"P2", "P14", "plane", 5, 5, {}, {}},      {"P3", "P14", "plane", 5, 5, {}, {}}};
  e.precedences = {{"P2", "P3"}, {"P2", "P14"}, {"P3", "P14"}};
  e.witnesses = {{"P2", {"P1", "P3"}}, {"P2", {"P1", "P14"}}, {"P3", {"P1", "P2", "P14"}}};
  // P3 on P1's top face: the upper half-space; P14 in its corner seat (floor, wall, rib): the octant
  // v_x, v_y, v_z >= 0 (README: removal); the reverse entries are the same cones negated.
  const Vector3d off_wall(1, 0, 0), off_rib(0, 1, 0);
  e.removal = {tight("P2", "P1", up),
               tight("P1", "P2", down),
               loose("P3", "P1", {up}),
               loose("P1", "P3", {down}),
               loose("P14", "P1", {off_wall, off_rib, up}),
               loose("P1", "P14", {-off_wall, -off_rib, down}),
               tight("P3", "P2", up),
               tight("P2", "P3", down),
               loose("P14", "P2"),     loose("P2", "P14"),      loose("P14", "P3"),  loose("P3", "P14")};
  for (std::size_t i = 0; i < 10; ++i) {
    const std::string b = bolt_name(i);
    const std::string plate = i < 5 ? "P3" : "P14";
    e.contacts.push_back({"P1", b, "screw_hole", 10, 8, {}, {}});   // shank only: the tip clears the bottom
    e.contacts.push_back({plate, b, "screw_hole", 10, 9, {}, {}});  // shank + head on the plate
    e.precedences.push_back({plate, b});
    e.witnesses.push_back({plate, {"P1", b}});
    for (const auto& reference : {std::string("P1"), plate}) {
      e.removal.push_back(tight(b, reference, up));
      e.removal.push_back(tight(reference, b, down));
    }
  }
  return e;
}

Dataset build(const std::string& name, const Tessellation& tess) {
  Dataset d;
  d.name = name;
  d.unit = "mm";
  d.base = "P1";
  d.summary = "14-part chainsaw-like product after Kiyokawa et al. (CASE 2024) Fig. 3, bolts " + std::to_string(tess.bolt) +
              " and motor " + std::to_string(tess.motor) + " segments; see datasets/chainsaw/README.md";
  d.parts.push_back({"P1", TaskLabel::graspable, housing(tess), {}});
  d.parts.push_back({"P2", TaskLabel::graspable, motor(tess), {}});
  d.parts.push_back({"P3", TaskLabel::plate, cover(tess), {}});
  const Mesh cover_bolt = bolt(kCoverTop - (kHousingTop - kBlindHoleDepth + kTipClearance), tess);
  const Mesh foot_bolt = bolt(kFootTop - (kStepFloor - kBlindHoleDepth + kTipClearance), tess);
  for (std::size_t i = 0; i < 10; ++i) {
    // Bolt meshes in their own frame, placed by manifest poses as CAD exports instances.
    const bool on_cover = i < 5;
    const Vector3d seat = on_cover ? at(kCoverBolts[i], kCoverTop) : at(kMotorCoverBolts[i - 5], kFootTop);
    d.parts.push_back({bolt_name(i), TaskLabel::bolt, on_cover ? cover_bolt : foot_bolt, placed_at(seat)});
  }
  d.parts.push_back({"P14", TaskLabel::graspable, motor_cover(tess), {}});
  d.expected = ground_truth();
  return d;
}

}  // namespace

Dataset chainsaw() { return build("chainsaw", {32, 48}); }

Dataset chainsaw_fine() { return build("chainsaw_fine", {320, 480}); }

}  // namespace asmplan::datasets
