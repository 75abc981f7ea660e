// The grasps of a whole product in its default cell (SPEC 5.2, 5.3, 5.9; issue 8's acceptance on
// the chainsaw): every part can be picked from its tray and taken at its assembled pose in the
// complete product; the motor (P2) has feasible and infeasible grasps at every placement, as the
// report's Fig. 8 draws; the answer does not depend on the thread count.
#include "motion/product_grasps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <tbb/global_control.h>

#include "geometry/load.hpp"
#include "geometry/mass_properties.hpp"
#include "motion/reach.hpp"
#include "motion/urdf_arm.hpp"

namespace asmplan::motion {
namespace {

const geometry::Assembly& chainsaw() {
  static const geometry::Assembly assembly =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json");
  return assembly;
}

std::vector<std::size_t> all_parts(const geometry::Assembly& a) {
  std::vector<std::size_t> out(a.parts.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = i;
  return out;
}

std::size_t index_of(const geometry::Assembly& a, const std::string& name) {
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i].name == name) return i;
  throw std::invalid_argument(name);
}

const ProductGrasps& chainsaw_grasps() {
  static const ProductGrasps grasps = product_grasps(chainsaw(), default_cell(chainsaw()), all_parts(chainsaw()));
  return grasps;
}

/// The chainsaw as a CAD system exporting it with y up would: every mesh turned 90 degrees about x.
geometry::Assembly chainsaw_y_up() {
  geometry::Assembly a = chainsaw();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (geometry::Part& p : a.parts) {
    for (Eigen::Vector3d& v : p.mesh.vertices) v = R * v;
    p.mass = geometry::mass_properties(p.mesh);
    p.bbox = geometry::bounding_box(p.mesh);
  }
  return a;
}

TEST(ProductGrasps, BoltsOfAProductExportedYUpStandHeadUpInTheirTraysAndCanBePicked) {
  // Lying in its tray as assembled, a bolt of the y-up export lay on its side: the screwdriver,
  // which takes it along its axis from the head, met the tray and the table in all 8 poses.
  const geometry::Assembly a = chainsaw_y_up();
  const Cell cell = default_cell(a);
  const std::vector<std::size_t> bolts{index_of(a, "P4"), index_of(a, "P9")};
  ProductGraspOptions options;
  options.placements = 1;
  const ProductGrasps g = product_grasps(a, cell, bolts, options);
  for (const PartGrasps& p : g.parts) {
    const geometry::Part& bolt = a.parts[p.part];
    EXPECT_EQ(p.feasible_count(0), 8) << bolt.name << " in its tray";
    Eigen::Isometry3d T_TA;
    const int tray = cell.tray_of(bolt.name, &T_TA);
    ASSERT_GE(tray, 0);
    const Eigen::Isometry3d T_WA = cell.trays[static_cast<std::size_t>(tray)].T_WT * T_TA;
    // Head to tip (assembled: +y, from the head's top at y = -68 to the tip at y = -38) points straight down.
    EXPECT_NEAR((T_WA.linear() * Eigen::Vector3d::UnitY()).dot(-Eigen::Vector3d::UnitZ()), 1.0, 1e-9) << bolt.name;
  }
  // Exported z up, nothing turns: every part lies in its tray as assembled.
  for (const Tray& t : default_cell(chainsaw()).trays)
    for (const TrayPart& p : t.parts) EXPECT_TRUE(p.T_TA.linear().isIdentity(0.0)) << p.part;
}

TEST(ProductGrasps, ContextsArePickThenEveryPlacement) {
  const ProductGrasps& g = chainsaw_grasps();
  ASSERT_EQ(g.placements.size(), 4U);
  EXPECT_EQ(g.contexts, (std::vector<std::string>{"pick", "assembled/0", "assembled/1", "assembled/2", "assembled/3"}));
  ASSERT_EQ(g.parts.size(), chainsaw().parts.size());
  for (const PartGrasps& p : g.parts) {
    ASSERT_EQ(p.feasibility.size(), g.contexts.size());
    for (const auto& column : p.feasibility) EXPECT_EQ(column.size(), p.candidates.size());
    EXPECT_EQ(p.tool, tool_for(chainsaw().parts[p.part].label));
  }
}

TEST(ProductGrasps, EveryChainsawPartIsGraspableAtPickAndAssembled) {
  for (const PartGrasps& p : chainsaw_grasps().parts) {
    const std::string& name = chainsaw().parts[p.part].name;
    EXPECT_GE(p.feasible_count(0), 1) << name << " in its tray";
    EXPECT_GE(p.feasible_count(1), 1) << name << " at its assembled pose, CAD orientation";
  }
}

TEST(ProductGrasps, TheMotorsFeasibleGraspsChangeWithThePlacement) {
  // The report's Fig. 8: per placement, the motor's grasps drawn green (feasible) and red. In the
  // complete product the motor is boxed in by P1 below, P3 around its flange and P14's arm on
  // top, so only side grasps in the 36 mm band between P3 and the arm remain.
  const ProductGrasps& g = chainsaw_grasps();
  const PartGrasps& motor = g.parts[index_of(chainsaw(), "P2")];
  ASSERT_EQ(motor.tool, Tool::gripper);
  const int total = static_cast<int>(motor.candidates.size());
  EXPECT_GT(motor.feasible_count(1), 0);  // the CAD orientation: green and red
  EXPECT_LT(motor.feasible_count(1), total);
  int placements_with_green = 0;
  for (std::size_t c = 1; c < g.contexts.size(); ++c) {
    EXPECT_LT(motor.feasible_count(c), total) << g.contexts[c];
    placements_with_green += motor.feasible_count(c) > 0 ? 1 : 0;
    bool hits_neighbour = false;
    for (const Feasibility& f : motor.feasibility[c])
      for (const std::string& o : f.obstacles) hits_neighbour |= o == "P1" || o == "P3" || o == "P14";
    EXPECT_TRUE(hits_neighbour) << g.contexts[c];
  }
  EXPECT_GE(placements_with_green, 2);
  // A grasp green at one placement is red at another: the placement decides, not the grasp alone.
  bool changes = false;
  for (std::size_t k = 0; k < motor.candidates.size() && !changes; ++k)
    for (std::size_t c = 2; c < g.contexts.size(); ++c)
      changes |= motor.feasibility[1][k].feasible() != motor.feasibility[c][k].feasible();
  EXPECT_TRUE(changes);
  // Every feasible side grasp of the CAD placement lies in the band and approaches horizontally.
  for (std::size_t k = 0; k < motor.candidates.size(); ++k) {
    if (!motor.feasibility[1][k].feasible()) continue;
    const Eigen::Isometry3d& T_AG = motor.candidates[k].T_AG;
    // A grasp at a listed depth approaches horizontally; a fingertip grasp whose tips end 1 mm short
    // of a neighbour's face (GraspOptions::tip_clearance) may come one step of the 16 approach
    // rotations (22.5 deg) from above.
    const double depth = (T_AG.inverse() * motor.candidates[k].contact_positive).z();
    const bool listed = std::abs(depth) < 1e-9 || std::abs(depth - 12.0) < 1e-9;
    EXPECT_NEAR(T_AG.linear().col(2).z(), 0.0, listed ? 0.2 : std::sin(std::numbers::pi / 8) + 1e-9) << k;
    if (!listed) {
      EXPECT_LT(T_AG.linear().col(2).z(), 0.0) << k;
    }
    EXPECT_GT(T_AG.translation().z(), 64.0 + 13.5 - 1.0) << k;   // fingers (27 wide) above P3's top, z 64
    EXPECT_LT(T_AG.translation().z(), 100.0 - 13.5 + 1.0) << k;  // and below P14's arm, z 100
  }
}

TEST(ProductGrasps, ReachIsCheckedOnlyForCollisionFreeGraspsAndWithinTolerance) {
  const IkOptions ik;
  for (const PartGrasps& p : chainsaw_grasps().parts)
    for (const auto& column : p.feasibility)
      for (const Feasibility& f : column) {
        ASSERT_EQ(f.reach.has_value(), f.obstacles.empty() && !f.hits_part && f.approach_obstacles.empty());
        if (!f.reach) continue;
        EXPECT_EQ(f.unreachable, !f.reach->reachable());
        if (f.reach->reachable()) {
          EXPECT_LT(f.reach->position_error_mm, ik.position_tolerance_mm);
          EXPECT_LT(f.reach->rotation_error_deg, ik.rotation_tolerance_deg);
        }
      }
}

TEST(ProductGrasps, AnArmFarAwayReachesNothingAndSaysHowFar) {
  Cell cell = default_cell(chainsaw());
  cell.arm.T_W_B.translation() += Eigen::Vector3d(0.0, -3000.0, 0.0);
  const std::size_t motor = index_of(chainsaw(), "P2");
  const ProductGrasps g = product_grasps(chainsaw(), cell, {motor});
  int asked = 0;
  for (const auto& column : g.parts[0].feasibility)
    for (const Feasibility& f : column) {
      EXPECT_FALSE(f.feasible());
      if (!f.reach) continue;
      ++asked;
      EXPECT_EQ(f.reach->status, IkStatus::out_of_reach);
      // The base moved 3 m: the grasp is at least 3000 - (cell's own distance + reach) beyond it.
      EXPECT_GT(f.reach->position_error_mm, 1000.0);
      EXPECT_EQ(f.reason().rfind("out of reach (", 0), 0U) << f.reason();
    }
  EXPECT_GT(asked, 0);
}

TEST(ProductGrasps, TheCellsUrdfArmDecidesReach) {
  // The Panda written as a URDF (tests/motion/data/panda_dh.urdf, the same kinematics) in the
  // cell's arm entry answers as the built-in Panda does: the cell's arm is what IK asks.
  Cell cell = default_cell(chainsaw());
  cell.arm.model = ArmDescription::Model::urdf;
  cell.arm.urdf = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "tests/motion/data/panda_dh.urdf";
  cell.arm.urdf_xml = read_urdf(cell.arm.urdf);
  cell.arm.base_link = "panda_link0";
  cell.arm.tip_link = "panda_link8";
  const std::size_t motor = index_of(chainsaw(), "P2");
  const ProductGrasps urdf = product_grasps(chainsaw(), cell, {motor});
  const PartGrasps& panda = chainsaw_grasps().parts[motor];
  ASSERT_EQ(urdf.parts[0].candidates.size(), panda.candidates.size());
  for (std::size_t c = 0; c < urdf.contexts.size(); ++c) {
    // Equal up to IK's last digits deciding a pose at the tolerance's edge: how many poses lie at
    // that edge depends on the cell's layout, which follows the product (the tray ring and the
    // arm move with P1's centre of mass); 6 of 489 picks since the chainsaw's 0.2 mm play, so
    // 1.5 % of the count (at least 2).
    const double edge = std::max(2.0, 0.015 * static_cast<double>(panda.feasible_count(c)));
    EXPECT_NEAR(urdf.parts[0].feasible_count(c), panda.feasible_count(c), edge) << urdf.contexts[c];
  }
  // And a URDF arm standing 3 m away reaches nothing.
  cell.arm.T_W_B.translation() += Eigen::Vector3d(3000.0, 0.0, 0.0);
  const ProductGrasps far = product_grasps(chainsaw(), cell, {motor});
  for (std::size_t c = 0; c < far.contexts.size(); ++c) EXPECT_EQ(far.parts[0].feasible_count(c), 0);
}

TEST(ProductGrasps, SameResultOnOneThread) {
  const std::vector<std::size_t> parts = {index_of(chainsaw(), "P2"), index_of(chainsaw(), "P4")};
  const ProductGrasps many = product_grasps(chainsaw(), default_cell(chainsaw()), parts);
  ProductGrasps one;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = product_grasps(chainsaw(), default_cell(chainsaw()), parts);
  }
  ASSERT_EQ(one.parts.size(), many.parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    ASSERT_EQ(one.parts[p].candidates.size(), many.parts[p].candidates.size());
    for (std::size_t c = 0; c < one.contexts.size(); ++c)
      for (std::size_t g = 0; g < one.parts[p].candidates.size(); ++g) {
        EXPECT_EQ(one.parts[p].feasibility[c][g].reason(), many.parts[p].feasibility[c][g].reason());
        EXPECT_EQ(one.parts[p].feasibility[c][g].feasible(), many.parts[p].feasibility[c][g].feasible());
      }
  }
}

}  // namespace
}  // namespace asmplan::motion
