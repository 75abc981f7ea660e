#include "relations/cylinders.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact_fixtures.hpp"
#include "datasets/realcad.hpp"
#include "geometry/primitives.hpp"

namespace asmplan::relations {
namespace {

using testing::cradle;
using testing::placements;

constexpr double kPi = std::numbers::pi;

TEST(AnalyseSurface, PegIsOneConvexCylinderAtAnyPose) {
  for (const auto& placement : placements()) {
    const geometry::Mesh peg = placement.apply(geometry::cylinder(5.0, -5.0, 20.0, 40));
    const MeshSurface surface = analyse_surface(peg);
    ASSERT_EQ(surface.cylinders.size(), 1U) << placement.describe();
    const CylinderSurface& c = surface.cylinders[0];
    EXPECT_TRUE(c.convex);
    EXPECT_NEAR(c.radius, 5.0 * placement.scale, 1e-9 * placement.scale);
    EXPECT_NEAR(std::abs(c.axis.dot(placement.rotation.col(2))), 1.0, 1e-12);
    EXPECT_NEAR(c.axis_max - c.axis_min, 25.0 * placement.scale, 1e-9 * placement.scale);
    const Eigen::Vector3d centre = placement.point({0.0, 0.0, 7.5});
    EXPECT_NEAR((c.axis_point - centre).norm(), 0.0, 1e-9 * placement.scale);
    EXPECT_EQ(c.triangles.size(), 80U);  // the side quads; caps are planes
    for (int t : c.triangles) EXPECT_EQ(surface.cylinder_of[static_cast<std::size_t>(t)], 0);
  }
}

TEST(AnalyseSurface, TubeHasAConcaveHoleAndAConvexOutside) {
  const MeshSurface surface = analyse_surface(geometry::tube(5.0, 15.0, 0.0, 10.0, 96));
  ASSERT_EQ(surface.cylinders.size(), 2U);
  int holes = 0;
  for (const auto& c : surface.cylinders) {
    if (!c.convex) {
      ++holes;
      EXPECT_NEAR(c.radius, 5.0, 1e-9);
    } else {
      EXPECT_NEAR(c.radius, 15.0, 1e-9);
    }
  }
  EXPECT_EQ(holes, 1);
}

// Issue 12: the contact search looks for cylinders near the other part only. A box against one side
// of a tube's outside meets 3 of its 96 facets: the outside is still found whole, bit for bit as on
// the whole part (grown again from its seed once growth met fitting facets beyond the box); the
// hole, no facet of which is near, is left out.
TEST(AnalyseSurfaceNear, CylinderMeetingTheBoxIsFoundWholeOthersAreLeftOut) {
  const geometry::Mesh tube = geometry::tube(5.0, 15.0, 0.0, 10.0, 96);
  const MeshSurface whole = analyse_surface(tube);
  const std::vector<Eigen::AlignedBox3d> near = {
      Eigen::AlignedBox3d(Eigen::Vector3d(14.99, -0.5, 2.0), Eigen::Vector3d(20.0, 0.5, 8.0))};
  const MeshSurface part = analyse_surface_near(tube, near);
  ASSERT_EQ(part.cylinders.size(), 1U);
  const CylinderSurface& found = part.cylinders[0];
  const auto outside = std::find_if(whole.cylinders.begin(), whole.cylinders.end(),
                                    [](const CylinderSurface& c) { return c.convex; });
  ASSERT_NE(outside, whole.cylinders.end());
  EXPECT_TRUE(found.convex);
  EXPECT_EQ(found.triangles, outside->triangles);
  EXPECT_EQ(found.triangles.size(), 192U);
  EXPECT_EQ(found.radius, outside->radius);
  EXPECT_EQ(found.axis, outside->axis);
  EXPECT_EQ(found.axis_point, outside->axis_point);
  EXPECT_EQ(found.axis_min, outside->axis_min);
  EXPECT_EQ(found.axis_max, outside->axis_max);
  EXPECT_EQ(part.normals, whole.normals);
  EXPECT_EQ(part.facet_of, whole.facet_of);
  // Nothing near: no cylinder at all.
  const std::vector<Eigen::AlignedBox3d> far = {
      Eigen::AlignedBox3d(Eigen::Vector3d(30.0, 30.0, 30.0), Eigen::Vector3d(31.0, 31.0, 31.0))};
  EXPECT_TRUE(analyse_surface_near(tube, far).cylinders.empty());
}

TEST(AnalyseSurface, PrismsBoxesSpheresAndConesAreNotCylinders) {
  EXPECT_TRUE(analyse_surface(testing::box(0, 0, 0, 1, 2, 3)).cylinders.empty());
  EXPECT_TRUE(analyse_surface(geometry::cylinder(5.0, 0.0, 10.0, 6)).cylinders.empty());  // hex bar
  EXPECT_TRUE(analyse_surface(geometry::cylinder(5.0, 0.0, 10.0, 8)).cylinders.empty());  // octagon
  EXPECT_EQ(analyse_surface(geometry::cylinder(5.0, 0.0, 10.0, 12)).cylinders.size(), 1U);
  EXPECT_TRUE(analyse_surface(geometry::sphere({0, 0, 0}, 10.0, 32, 64)).cylinders.empty());
  // A cone: a cylinder whose top ring is shrunk to 80 %.
  geometry::Mesh cone = geometry::cylinder(5.0, 0.0, 10.0, 48);
  for (auto& v : cone.vertices)
    if (v.z() > 5.0) v.head<2>() *= 0.8;
  EXPECT_TRUE(analyse_surface(cone).cylinders.empty());
}

TEST(AnalyseSurface, SubdividedFacetsStillMakeOneCylinder) {
  // Split every side quad of a 32-gon peg into 3 x 3 coplanar pieces (as "subdiv" CAD exports do).
  const geometry::Mesh source = geometry::cylinder(4.0, 0.0, 9.0, 32);
  geometry::Mesh mesh;
  mesh.vertices = source.vertices;
  // cylinder() emits per segment the side quad (a b c d as triangles a b c, a c d), then one
  // triangle of each cap.
  for (std::size_t t = 0; t < source.triangles.size(); t += 4) {
    const auto q0 = source.triangles[t], q1 = source.triangles[t + 1];
    auto at = [&](int v) { return source.vertices[static_cast<std::size_t>(v)]; };
    const Eigen::Vector3d a = at(q0[0]), b = at(q0[1]), c = at(q0[2]), d = at(q1[2]);
    const int base = static_cast<int>(mesh.vertices.size());
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; j <= 3; ++j) {
        const double u = i / 3.0, w = j / 3.0;
        mesh.vertices.push_back((1 - w) * ((1 - u) * a + u * b) + w * ((1 - u) * d + u * c));
      }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int p = base + i * 4 + j, right = p + 4;
        mesh.triangles.push_back({p, right, right + 1});
        mesh.triangles.push_back({p, right + 1, p + 1});
      }
    mesh.triangles.push_back(source.triangles[t + 2]);
    mesh.triangles.push_back(source.triangles[t + 3]);
  }
  const MeshSurface surface = analyse_surface(mesh);
  ASSERT_EQ(surface.cylinders.size(), 1U);
  EXPECT_NEAR(surface.cylinders[0].radius, 4.0, 1e-9);
  EXPECT_EQ(surface.cylinders[0].triangles.size(), 32U * 18U);
}

TEST(AnalyseSurface, CradleGrooveIsAHalfCylinderHole) {
  const MeshSurface surface = analyse_surface(cradle(12.0, 10.0, 5.0, 0.0, 20.0, 24));
  ASSERT_EQ(surface.cylinders.size(), 1U);
  EXPECT_FALSE(surface.cylinders[0].convex);
  EXPECT_NEAR(surface.cylinders[0].radius, 5.0, 1e-9);
  EXPECT_EQ(surface.cylinders[0].triangles.size(), 48U);
}

TEST(CylinderContact, PegIn96GonHoleIsOneFullRing) {
  const geometry::Mesh hole_mesh = geometry::tube(5.0, 15.0, 0.0, 10.0, 96);
  const geometry::Mesh peg_mesh = geometry::cylinder(5.0, -5.0, 20.0, 40);
  const MeshSurface hole = analyse_surface(hole_mesh), peg = analyse_surface(peg_mesh);
  const CylinderSurface* inner = nullptr;
  for (const auto& c : hole.cylinders)
    if (!c.convex) inner = &c;
  ASSERT_NE(inner, nullptr);
  const auto patch = cylinder_contact(*inner, hole_mesh, peg.cylinders[0], peg_mesh, 0.1);
  ASSERT_TRUE(patch);
  EXPECT_EQ(patch->kind, Patch::Kind::cylinder);
  EXPECT_TRUE(patch->moving_is_shaft);
  EXPECT_DOUBLE_EQ(patch->angular_extent, 2 * kPi);
  EXPECT_NEAR(patch->radius, 5.0, 1e-9);
  EXPECT_NEAR(patch->axis_max - patch->axis_min, 10.0, 1e-9);  // the hole's length, not the peg's
  EXPECT_NEAR(patch->area, 2 * kPi * 5.0 * 10.0, 1e-6);
  EXPECT_NEAR((patch->axis_point - Eigen::Vector3d(0, 0, 5)).norm(), 0.0, 1e-9);
  for (const auto& p : patch->points) EXPECT_NEAR(distance_to_cylinder_band(*patch, p), 0.0, 1e-9);

  // Roles swapped: the hole is the moving part.
  const auto swapped = cylinder_contact(peg.cylinders[0], peg_mesh, *inner, hole_mesh, 0.1);
  ASSERT_TRUE(swapped);
  EXPECT_FALSE(swapped->moving_is_shaft);
}

TEST(CylinderContact, RejectsLooseFitsOffsetAxesAndDisjointExtents) {
  const geometry::Mesh hole_mesh = geometry::tube(5.0, 15.0, 0.0, 10.0, 96);
  const MeshSurface hole = analyse_surface(hole_mesh);
  const CylinderSurface& inner = hole.cylinders[0].convex ? hole.cylinders[1] : hole.cylinders[0];
  auto contact_with = [&](const geometry::Mesh& peg_mesh) {
    const MeshSurface peg = analyse_surface(peg_mesh);
    return cylinder_contact(inner, hole_mesh, peg.cylinders.at(0), peg_mesh, 0.1);
  };
  EXPECT_FALSE(contact_with(geometry::cylinder(4.8, -5.0, 20.0, 40)));   // radial gap 0.2 > eps
  EXPECT_FALSE(contact_with(geometry::cylinder(5.0, 10.0, 20.0, 40)));   // end to end, no common length
  geometry::Mesh shifted = geometry::cylinder(5.0, -5.0, 20.0, 40);
  for (auto& v : shifted.vertices) v.x() += 0.3;
  EXPECT_FALSE(contact_with(shifted));                                   // axis 0.3 off
}


// SPEC 3.2 real tessellations: rims of 24 and 25 vertices zipped into side triangles that lean
// (by up to atan(10 (1 - cos 7.5 deg) / h): 0.08 deg at h = 60, 2.4 deg at h = 2), whose vertices
// are all on the circle but not on their facet's chord.
TEST(AnalyseSurface, RimsOfDifferentVertexCountsMakeOneCylinder) {
  for (const double height : {60.0, 2.0}) {
    const auto rim = [](int n, double phase) {
      std::vector<double> a;
      for (int i = 0; i < n; ++i) a.push_back(2 * kPi * i / n + phase);
      return a;
    };
    const geometry::Mesh shaft = datasets::zipped_cylinder(10.0, rim(24, 0.0), rim(25, 0.05), 0.0, height);
    const MeshSurface surface = analyse_surface(shaft);
    ASSERT_EQ(surface.cylinders.size(), 1U) << height;
    const CylinderSurface& c = surface.cylinders[0];
    EXPECT_TRUE(c.convex);
    EXPECT_NEAR(c.radius, 10.0, 1e-6);
    EXPECT_NEAR(std::abs(c.axis.z()), 1.0, 1e-9);
    EXPECT_NEAR(c.axis_max - c.axis_min, height, 1e-9);
    EXPECT_EQ(c.triangles.size(), 49U) << height;  // every side triangle; the caps are planes
  }
}

// A split clamp bore (datasets realcad split_clamp: a slit and a relief groove) is two arcs of one
// circle; SPEC 3.2: "coaxial arcs of one radius are one surface".
TEST(AnalyseSurface, SplitClampBoreIsOneSurface) {
  const auto suite = datasets::realcad_suite();
  const auto clamp = std::find_if(suite.begin(), suite.end(), [](const datasets::Dataset& d) { return d.name == "split_clamp"; });
  ASSERT_NE(clamp, suite.end());
  const MeshSurface surface = analyse_surface(clamp->parts[0].mesh);
  int holes = 0;
  for (const CylinderSurface& c : surface.cylinders) {
    if (c.convex) continue;
    ++holes;
    EXPECT_NEAR(c.radius, 10.0, 1e-3);  // the facets cut by the slit end inside the circle
    EXPECT_NEAR(c.axis_max - c.axis_min, 20.0, 1e-6);
    // Both arcs: the slit (+x) and the groove (-x) leave one arc above y = 0 and one below.
    bool above = false, below = false;
    for (int t : c.triangles) {
      const double y = clamp->parts[0].mesh.corner(static_cast<std::size_t>(t), 0).y();
      (y > 0 ? above : below) = true;
    }
    EXPECT_TRUE(above && below);
  }
  EXPECT_EQ(holes, 1);
}

}  // namespace
}  // namespace asmplan::relations
