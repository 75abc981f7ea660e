// Cone recognition in the shared surface analysis (relations::analyse_surface): SPEC 5.4's
// features are "a planar face group or a cylinder of the relations analysis", and a conical face
// (a countersink, a chamfer, a seat) must be one feature as a cylinder's facets are one. Ground
// truth comes from the generators: apex, axis and half-angle are those the solids are built with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "contact_fixtures.hpp"
#include "datasets/chainsaw.hpp"
#include "datasets/csg.hpp"
#include "datasets/shapes.hpp"
#include "geometry/primitives.hpp"
#include "relations/classification.hpp"
#include "relations/contacts.hpp"
#include "relations/cylinders.hpp"
#include "relations/surface_summary.hpp"

namespace asmplan::relations {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

/// A convex cone about +z with its apex at the origin and the given half-angle, from radius r0 at
/// the bottom (0: a pointed tip, its side a fan of triangles to the apex) to r1 > r0 at the top,
/// closed by flat caps. Ring vertices at angles phase + 2 pi i / segments.
geometry::Mesh cone_solid(double half_angle, double r0, double r1, int segments, double phase) {
  geometry::Mesh m;
  const double z0 = r0 / std::tan(half_angle), z1 = r1 / std::tan(half_angle);
  auto ring = [&](double r, double z) {
    const int first = static_cast<int>(m.vertices.size());
    for (int i = 0; i < segments; ++i) {
      const double a = phase + 2.0 * std::numbers::pi * i / segments;
      m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
    return first;
  };
  const int top = ring(r1, z1);
  const int top_centre = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, z1);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.triangles.push_back({top_centre, top + i, top + j});
  }
  if (r0 == 0.0) {
    const int apex = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0.0, 0.0, 0.0);
    for (int i = 0; i < segments; ++i) m.triangles.push_back({apex, top + (i + 1) % segments, top + i});
    return m;
  }
  const int bottom = ring(r0, z0);
  const int bottom_centre = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, z0);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.triangles.push_back({bottom_centre, bottom + j, bottom + i});
    m.triangles.push_back({bottom + i, bottom + j, top + j});
    m.triangles.push_back({bottom + i, top + j, top + i});
  }
  return m;
}

/// Every triangle with its own three vertices (an STL export: the seams are only positions).
geometry::Mesh unwelded(const geometry::Mesh& mesh) {
  geometry::Mesh out;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int base = static_cast<int>(out.vertices.size());
    for (int c = 0; c < 3; ++c) out.vertices.push_back(mesh.corner(t, c));
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

/// The triangles of `mesh` whose normal is neither +-z (the caps) nor radial (a cylinder's side).
std::set<int> slanted_triangles(const geometry::Mesh& mesh, const Vector3d& axis) {
  std::set<int> out;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double c = std::abs(geometry::triangle_normal_scaled(mesh, t).normalized().dot(axis));
    if (c > 1e-6 && c < 1.0 - 1e-6) out.insert(static_cast<int>(t));
  }
  return out;
}

void expect_cone(const ConeSurface& c, const Vector3d& apex, const Vector3d& axis, double half_angle, bool convex,
                 double scale, const std::string& what) {
  EXPECT_EQ(c.convex, convex) << what;
  EXPECT_NEAR((c.apex - apex).norm(), 0.0, 1e-9 * scale) << what;
  EXPECT_NEAR(c.axis.dot(axis), 1.0, 1e-12) << what;  // the axis points from the apex into the cone
  EXPECT_NEAR(c.half_angle, half_angle, 1e-9) << what;
}

TEST(AnalyseSurfaceCones, ConesOfSeveralAnglesFacetCountsAndPosesAreOneConeEach) {
  for (const double half_deg : {10.0, 35.0, 55.0, 80.0})
    for (const int segments : {12, 24, 48, 96})
      for (const auto& placement : testing::placements()) {
        const double half = half_deg * kDeg;
        const geometry::Mesh mesh = placement.apply(cone_solid(half, 2.0, 6.0, segments, 0.3));
        const std::string what = std::to_string(half_deg) + " deg, " + std::to_string(segments) + " segments, " +
                                 placement.describe();
        const MeshSurface surface = analyse_surface(mesh);
        ASSERT_EQ(surface.cones.size(), 1U) << what;
        EXPECT_TRUE(surface.cylinders.empty()) << what;
        const ConeSurface& c = surface.cones[0];
        expect_cone(c, placement.point(Vector3d::Zero()), placement.rotation.col(2), half, true, placement.scale, what);
        const double scale = placement.scale;
        EXPECT_NEAR(c.axis_min, scale * 2.0 / std::tan(half), 1e-9 * scale) << what;
        EXPECT_NEAR(c.axis_max, scale * 6.0 / std::tan(half), 1e-9 * scale) << what;
        EXPECT_EQ(c.triangles.size(), 2U * static_cast<std::size_t>(segments)) << what;  // the side, not the caps
        for (int t : c.triangles) EXPECT_EQ(surface.cone_of[static_cast<std::size_t>(t)], 0) << what;
      }
}

TEST(AnalyseSurfaceCones, APointedTipIsOneConeWhetherWeldedOrNot) {
  const double half = 30.0 * kDeg;
  const geometry::Mesh tip = cone_solid(half, 0.0, 5.0, 40, 0.0);
  for (const geometry::Mesh& mesh : {tip, unwelded(tip)}) {
    const MeshSurface surface = analyse_surface(mesh);
    ASSERT_EQ(surface.cones.size(), 1U);
    expect_cone(surface.cones[0], Vector3d::Zero(), Vector3d::UnitZ(), half, true, 1.0, "tip");
    EXPECT_EQ(surface.cones[0].triangles.size(), 40U);
    EXPECT_NEAR(surface.cones[0].axis_min, 0.0, 1e-12);
  }
}

TEST(AnalyseSurfaceCones, ADraftedPegIsOneConeNotACylinder) {
  // cylinders_test's cone: a 48-gon peg of radius 5 from z = 0 to 10 with its top ring shrunk to
  // 4: half-angle atan(1 / 10), apex above at z = 50, the axis pointing down from it.
  geometry::Mesh peg = geometry::cylinder(5.0, 0.0, 10.0, 48);
  for (auto& v : peg.vertices)
    if (v.z() > 5.0) v.head<2>() *= 0.8;
  const MeshSurface surface = analyse_surface(peg);
  ASSERT_EQ(surface.cones.size(), 1U);
  expect_cone(surface.cones[0], Vector3d(0, 0, 50), -Vector3d::UnitZ(), std::atan(0.1), true, 1.0, "drafted peg");
  EXPECT_NEAR(surface.cones[0].axis_min, 40.0, 1e-9);
  EXPECT_NEAR(surface.cones[0].axis_max, 50.0, 1e-9);
}

TEST(AnalyseSurfaceCones, ACountersunkHoleIsOneConcaveConeOverABore) {
  // A 10 mm plate with a 3 mm bore and a countersink 2.5 mm radial at 35 degrees from the top face
  // (as the chainsaw's): the cone's generators are 55 degrees from the axis.
  const double radial = 2.5, axial = radial * std::tan(35.0 * kDeg), r = 3.0;
  const geometry::Mesh plate = geometry::box(Vector3d(-10, -10, -10), Vector3d(10, 10, 0));
  const std::vector<Vector2d> cutter{{r, -11.0}, {r, -axial}, {r + radial, 0.0}, {r + radial, 1.0}};
  const geometry::Mesh mesh = datasets::difference(plate, {datasets::revolved(cutter, 48)});
  const MeshSurface surface = analyse_surface(mesh);
  ASSERT_EQ(surface.cones.size(), 1U);
  const double half = std::atan(radial / axial);
  EXPECT_NEAR(half, 55.0 * kDeg, 1e-12);
  expect_cone(surface.cones[0], Vector3d(0, 0, -axial - r / std::tan(half)), Vector3d::UnitZ(), half, false, 1.0,
              "countersink");
  const std::set<int> slanted = slanted_triangles(mesh, Vector3d::UnitZ());
  EXPECT_EQ(std::set<int>(surface.cones[0].triangles.begin(), surface.cones[0].triangles.end()), slanted);
  ASSERT_EQ(surface.cylinders.size(), 1U);  // the bore stays a cylinder
  EXPECT_FALSE(surface.cylinders[0].convex);
  EXPECT_NEAR(surface.cylinders[0].radius, r, 1e-9);

  // --inspect lists it as a cone all round, and none of its facets as a plane.
  const SurfaceSummary summary = summarise_surfaces(mesh);
  ASSERT_EQ(summary.cones.size(), 1U);
  EXPECT_NEAR(summary.cones[0].half_angle_deg, 55.0, 1e-9);
  EXPECT_NEAR(summary.cones[0].arc_deg, 360.0, 1e-9);
  EXPECT_FALSE(summary.cones[0].convex);
  EXPECT_NEAR(summary.cones[0].axis_max - summary.cones[0].axis_min, axial, 1e-9);
  for (const PlaneSummary& p : summary.planes) EXPECT_NEAR(std::abs(p.normal.z()) * (1.0 - std::abs(p.normal.z())), 0.0, 1e-9);
  EXPECT_EQ(surfaces_json(summary)["cones"].size(), 1U);
}

TEST(AnalyseSurfaceCones, AChamferedShaftIsACylinderPlusACone) {
  // A shaft of radius 4, its bottom edge chamfered 45 degrees by 1 mm, 20 mm long.
  const geometry::Mesh shaft = datasets::revolved({{3.0, 0.0}, {4.0, 1.0}, {4.0, 20.0}}, 32);
  const MeshSurface surface = analyse_surface(shaft);
  ASSERT_EQ(surface.cylinders.size(), 1U);
  EXPECT_TRUE(surface.cylinders[0].convex);
  EXPECT_NEAR(surface.cylinders[0].radius, 4.0, 1e-9);
  EXPECT_NEAR(surface.cylinders[0].axis_max - surface.cylinders[0].axis_min, 19.0, 1e-9);
  ASSERT_EQ(surface.cones.size(), 1U);
  expect_cone(surface.cones[0], Vector3d(0, 0, -3.0), Vector3d::UnitZ(), 45.0 * kDeg, true, 1.0, "chamfer");
  for (std::size_t t = 0; t < shaft.triangles.size(); ++t)
    EXPECT_FALSE(surface.cylinder_of[t] >= 0 && surface.cone_of[t] >= 0) << t;
}

// analyse_surface_near (the contact search) seeds cones where another part is and grows them over
// the whole part: a box touching one side of the chamfer finds the whole cone, a box at the
// shaft's other end none; the cylinder is the whole part's either way.
TEST(AnalyseSurfaceCones, NearAnotherPartTheConeIsFoundWholeFarFromItNone) {
  const geometry::Mesh shaft = datasets::revolved({{3.0, 0.0}, {4.0, 1.0}, {4.0, 20.0}}, 32);
  const MeshSurface whole = analyse_surface(shaft);
  ASSERT_EQ(whole.cones.size(), 1U);
  const MeshSurface near = analyse_surface_near(shaft, {Eigen::AlignedBox3d(Vector3d(3.4, -0.5, 0.2), Vector3d(5, 0.5, 0.8))});
  ASSERT_EQ(near.cones.size(), 1U);
  EXPECT_EQ(near.cones[0].triangles, whole.cones[0].triangles);
  EXPECT_EQ(near.cones[0].apex, whole.cones[0].apex);
  EXPECT_EQ(near.cone_of, whole.cone_of);
  const MeshSurface far = analyse_surface_near(shaft, {Eigen::AlignedBox3d(Vector3d(-5, -5, 19.5), Vector3d(5, 5, 21))});
  EXPECT_TRUE(far.cones.empty());
  ASSERT_EQ(far.cylinders.size(), 1U);
  EXPECT_EQ(far.cylinders[0].triangles, whole.cylinders[0].triangles);
}

TEST(AnalyseSurfaceCones, PlanesCylindersAndPrismsMakeNoCone) {
  EXPECT_TRUE(analyse_surface(testing::box(0, 0, 0, 1, 2, 3)).cones.empty());
  EXPECT_TRUE(analyse_surface(geometry::cylinder(5.0, 0.0, 10.0, 48)).cones.empty());
  EXPECT_TRUE(analyse_surface(geometry::cylinder(5.0, 0.0, 10.0, 6)).cones.empty());  // hex bar
  EXPECT_TRUE(analyse_surface(geometry::tube(5.0, 15.0, 0.0, 10.0, 96)).cones.empty());
}

TEST(AnalyseSurfaceCones, TheChainsawsCountersinksAreOneConeEach) {
  // datasets/chainsaw.cpp: P1's bore and P3's opening each have a 2.5 mm countersink at 35 degrees
  // from the face (55 degrees from the axis), revolved with 48 segments about the motor's axis.
  const datasets::Dataset chainsaw = datasets::chainsaw();
  for (const char* name : {"P1", "P3"}) {
    const auto part = std::find_if(chainsaw.parts.begin(), chainsaw.parts.end(),
                                   [&](const datasets::DatasetPart& p) { return p.name == name; });
    ASSERT_NE(part, chainsaw.parts.end());
    const MeshSurface surface = analyse_surface(part->mesh);
    ASSERT_EQ(surface.cones.size(), 1U) << name;
    const ConeSurface& c = surface.cones[0];
    EXPECT_FALSE(c.convex) << name;
    EXPECT_NEAR(c.half_angle, 55.0 * kDeg, 1e-9) << name;
    EXPECT_NEAR(std::abs(c.axis.z()), 1.0, 1e-12) << name;
    std::set<int> facets;
    for (int t : c.triangles) facets.insert(surface.facet_of[static_cast<std::size_t>(t)]);
    EXPECT_EQ(facets.size(), 48U) << name;
  }
}

// docs/architecture.md, "Cones in the surface analysis": the relations keep their categories, and a
// cone seated in a matching conical seat is SPEC 3.2's `other` (cones are listed there) through
// the direction count of its facets' planar patches: 48 facets at 30 degrees from the axis.
TEST(AnalyseSurfaceCones, AConeInAConicalSeatIsOther) {
  const double half = 30.0 * kDeg, t = std::tan(half);
  const geometry::Mesh plug = cone_solid(half, 2.0, 6.0, 48, 0.0);
  const double z0 = 2.0 / t, z1 = 6.0 / t;
  const geometry::Mesh plate = geometry::box(Vector3d(-12, -12, z0), Vector3d(12, 12, z1));
  const std::vector<Vector2d> seat{{2.0 - t, z0 - 1.0}, {6.0 + t, z1 + 1.0}};
  const geometry::Mesh seated = datasets::difference(plate, {datasets::revolved(seat, 48)});
  ASSERT_EQ(analyse_surface(seated).cones.size(), 1U);
  EXPECT_FALSE(analyse_surface(seated).cones[0].convex);
  const ContactResult result = find_contacts(testing::two_parts(seated, plug));
  ASSERT_EQ(result.pairs.size(), 1U);
  EXPECT_EQ(classify(result.pairs[0], false), Category::other);
}

}  // namespace
}  // namespace asmplan::relations
