// The grasps of a part do not depend on how it is tessellated (issue 10; motion/grasps.hpp): one
// rod (radius 5 mm, 100 mm along x) meshed as CAD kernels mesh a cylinder, with other facet counts,
// the seam (the angle of the first vertex) turned and the side split into strips along the axis,
// gets the contact axes of one lattice and the same best grasp in its tray. The facet normals of
// these meshes are never the radial directions the lattice needs: a grasp on a facet's normal tilts
// its approach by up to half a facet angle and its open finger meets the tray floor
// (rod_brackets_bspline and _extrusion had no grasp of the rod in its tray).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <tuple>
#include <vector>

#include "motion/cell.hpp"
#include "motion/grasps.hpp"
#include "motion/product_grasps.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using namespace testing;

constexpr double kRadius = 5.0, kLength = 100.0;

/// One way of meshing the rod: `segments` vertices per ring from the angle `seam` (about x, from
/// y towards z), rings at the x of `cuts` (the side split into strips between them), fan caps.
struct Tessellation {
  int segments = 24;
  double seam = 0.0;
  std::vector<double> cuts = {0.0, kLength};
};

geometry::Mesh rod(const Tessellation& t) {
  geometry::Mesh m;
  const int n = t.segments;
  for (const double x : t.cuts)
    for (int i = 0; i < n; ++i) {
      const double a = t.seam + 2.0 * std::numbers::pi * i / n;
      m.vertices.emplace_back(x, kRadius * std::cos(a), kRadius * std::sin(a));
    }
  const auto at = [n](std::size_t ring, int i) { return static_cast<int>(ring) * n + (i % n); };
  for (std::size_t j = 0; j + 1 < t.cuts.size(); ++j)
    for (int i = 0; i < n; ++i) {  // outward: the angle grows from the first to the second corner
      m.triangles.push_back({at(j, i), at(j, i + 1), at(j + 1, i + 1)});
      m.triangles.push_back({at(j, i), at(j + 1, i + 1), at(j + 1, i)});
    }
  const int low = static_cast<int>(m.vertices.size()), high = low + 1;
  m.vertices.emplace_back(0.0, 0.0, 0.0);
  m.vertices.emplace_back(kLength, 0.0, 0.0);
  const std::size_t last = t.cuts.size() - 1;
  for (int i = 0; i < n; ++i) {
    m.triangles.push_back({low, at(0, i + 1), at(0, i)});
    m.triangles.push_back({high, at(last, i), at(last, i + 1)});
  }
  return m;
}

/// A 24-gon and a 64-gon with a vertex at angle 0 (facet normals 7.5 and 2.8 deg off y), a 37-gon
/// with its seam turned 0.3 rad, and a 30-gon split into three uneven strips along the axis.
std::vector<Tessellation> tessellations() {
  return {{24, 0.0, {0.0, kLength}}, {37, 0.3, {0.0, kLength}}, {64, 0.0, {0.0, kLength}}, {30, 0.11, {0.0, 13.0, 61.5, kLength}}};
}

/// The nearest point of the rod's axis (y = z = 0) to the grasp's contact axis, as x.
double contact_x(const Grasp& g) { return 0.5 * (g.contact_positive + g.contact_negative).x(); }

TEST(GraspTessellation, EveryMeshOfTheRodHasTheContactAxesOfOneLattice) {
  // The lattice (motion/grasps.hpp), derived by hand: spacing max(5, sqrt(area / 192)) = 5 mm (the
  // area is 2 pi r (L + r) = 3299 mm^2 at most); rings every 5 mm from the middle while 2.5 mm or
  // more inside the ends, x = 5, 10, .., 95, and one 1 mm inside each end, x = 1 and 99: 21 rings;
  // meridians 4 ceil(2 pi r / 20) = 8, 45 degrees apart from y (the frame's axis most
  // perpendicular to the rod's, y before z on the tie) towards z. Every contact axis through the
  // rod's axis is on it: its closing direction y_G is radial within 1e-9 and its x a ring's.
  std::vector<double> rings = {1.0, 99.0};
  for (int k = 1; k <= 19; ++k) rings.push_back(5.0 * k);
  std::set<std::tuple<long, long, long>> expected;
  for (const double x : rings)
    for (int m = 0; m < 8; ++m) {
      const double phi = m * std::numbers::pi / 4.0;
      expected.insert({std::lround(x * 100), std::lround(std::cos(phi) * 1000), std::lround(std::sin(phi) * 1000)});
    }
  ASSERT_EQ(expected.size(), 21U * 8U);
  for (const Tessellation& t : tessellations()) {
    const geometry::Part part = make_part("rod", rod(t));
    std::set<std::tuple<long, long, long>> found;
    for (const Grasp& g : gripper_candidates(part, Gripper())) {
      const Vector3d y = g.T_AG.linear().col(1);
      if (std::abs(y.x()) > 1e-9) continue;  // an end-to-end grasp (width 100 mm)
      // Across the diameter: both contacts on the circle within its sagitta, r (1 - cos(pi / 24)) = 0.043 mm.
      EXPECT_NEAR(g.width, 2.0 * kRadius, 0.09) << t.segments;
      EXPECT_NEAR(g.contact_positive.x(), g.contact_negative.x(), 1e-9);
      EXPECT_NEAR(std::hypot(y.y(), y.z()), 1.0, 1e-9);
      found.insert({std::lround(contact_x(g) * 100), std::lround(y.y() * 1000), std::lround(y.z() * 1000)});
    }
    EXPECT_EQ(found, expected) << t.segments << "-gon, seam " << t.seam << ", " << t.cuts.size() - 1 << " strips";
  }
}

TEST(GraspTessellation, EveryMeshOfTheRodIsPickedFromItsTrayByTheSameGrasp) {
  // The rod lying in its tray of the default cell, the arm's reach checked (product_grasps). The
  // best grasp feasible there, for every mesh: straight down across the diameter at the rod's centre
  // of mass (x = 50, com_distance 0, ring 10 of the lattice), closing along y (the tie between +y and
  // -y goes to -y, the pose's order), the fingertips 1 mm above the rod's lowest point. Equal up to
  // the meshes' differences: the contacts lie on chords up to a sagitta inside the circle and the
  // lowest vertex up to a sagitta above the circle's bottom (0.043 mm on the 24-gon), hence 0.1 mm.
  std::vector<Grasp> best;
  for (const Tessellation& t : tessellations()) {
    geometry::Assembly a;
    a.parts.push_back(make_part("rod", rod(t)));
    a.parts[0].is_base = true;
    ProductGraspOptions options;
    options.placements = 1;
    const ProductGrasps grasps = product_grasps(a, default_cell(a), {0}, options);
    const PartGrasps& rod_grasps = grasps.parts[0];
    const Grasp* first = nullptr;
    for (std::size_t k = 0; k < rod_grasps.candidates.size() && first == nullptr; ++k)
      if (rod_grasps.feasibility[0][k].feasible()) first = &rod_grasps.candidates[k];
    ASSERT_NE(first, nullptr) << t.segments << "-gon: no grasp in the tray";
    best.push_back(*first);
  }
  for (std::size_t i = 0; i < best.size(); ++i) {
    const Grasp& g = best[i];
    // In the tray the rod keeps the orientation of its frame (default_cell), so z_G = -z is down.
    EXPECT_NEAR(g.T_AG.linear().col(2).z(), -1.0, 1e-9) << i;
    EXPECT_NEAR(g.T_AG.linear().col(1).y(), -1.0, 1e-9) << i;
    EXPECT_NEAR(contact_x(g), 50.0, 1e-9) << i;
    EXPECT_NEAR(g.com_distance, 0.0, 0.01) << i;
    EXPECT_TRUE(g.T_AG.linear().isApprox(best[0].T_AG.linear(), 1e-9)) << i;
    EXPECT_LT((g.T_AG.translation() - best[0].T_AG.translation()).norm(), 0.1) << i;
    // The pads (40 mm long) end tip_clearance = 1 mm above the lowest point, z = -5: TCP z = -4 + 20.
    EXPECT_NEAR(g.T_AG.translation().z(), -5.0 + 1.0 + 20.0, 0.1) << i;
  }
}

}  // namespace
}  // namespace asmplan::motion
