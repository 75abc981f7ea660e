// Fingertip grasps of thin parts (motion/grasps.hpp, GraspOptions::tip_clearance): a plate lying
// in its tray is taken with the pads ending tip_clearance above the pocket floor, by the same grasp
// at its assembled pose (SPEC 5.8), and a thick block keeps the grasps it had.
#include <gtest/gtest.h>

#include <limits>

#include "motion/cell.hpp"
#include "motion/grasps.hpp"
#include "motion/scenes.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using namespace testing;

/// Where along the pads a grasp's contact axis lies: its depth towards the fingertips, mm.
double depth_of(const Grasp& g) { return (g.T_AG.inverse() * g.contact_positive).z(); }

bool listed_depth(const Grasp& g, const GraspOptions& options) {
  for (const double d : options.depths)
    if (std::abs(depth_of(g) - d) < 1e-9) return true;
  return false;
}

/// The options of the grasps before fingertip grasps: no overlap is enough for them.
GraspOptions without_fingertips() {
  GraspOptions o;
  o.min_tip_overlap = std::numeric_limits<double>::infinity();
  return o;
}

/// One part resting in a tray whose pocket leaves `room` mm beside it on every side (the open
/// finger, 10 mm off the part and 10 mm thick, needs 20), the pocket floor at z = 0 of the tray
/// placed at (400, 0, 0); fixture and arm elsewhere (no reach check here).
struct InTray {
  geometry::Assembly assembly;
  Cell cell;
  std::vector<StaticBody> bodies;
  CollisionWorld world;
  GraspContext pick;
  Gripper gripper;
  Screwdriver screwdriver;
  [[nodiscard]] const geometry::Part& part() const { return assembly.parts[0]; }
  [[nodiscard]] bool feasible(const Grasp& g) const { return check_grasp(g, pick, gripper, screwdriver).feasible(); }
  InTray(geometry::Part part, double room, double pocket_depth)
      : assembly{}, cell{}, bodies{}, world({}, 0.1), pick{}, gripper{}, screwdriver{} {
    const Vector3d size = part.bbox.sizes();
    assembly.parts.push_back(std::move(part));
    Tray tray;
    tray.name = "tray";
    tray.T_WT = pose({400, 0, 0});
    tray.pocket = Vector3d(size.x() + 2 * room, size.y() + 2 * room, pocket_depth);
    const Eigen::AlignedBox3d& box = assembly.parts[0].bbox;
    tray.parts.push_back({assembly.parts[0].name, pose(-Vector3d(box.center().x(), box.center().y(), box.min().z()))});
    cell.trays.push_back(tray);
    cell.fixture.T_WX = pose({0, 0, 60});
    bodies = cell_bodies(cell);
    world = CollisionWorld(tray_scene(cell, bodies, assembly, part_shapes(assembly)), 0.1);
    pick = GraspContext{"pick", &world, static_cast<int>(bodies.size())};
  }
};

TEST(FingertipGrasps, AThinPlateInItsTrayIsTakenWithThePadsEndingAboveTheFloor) {
  // 100 x 60 x 3 mm, lying flat in a 5 mm deep pocket with 25 mm beside it.
  const InTray scene(box_part("plate", {-50, -30, 0}, {50, 30, 3}), 25.0, 5.0);
  const GraspOptions options;
  const double half_pad = 0.5 * scene.gripper.spec().pad_length;

  // Before: the pads centred on the contact or 12 mm towards the tips end 20 or 8 mm past a
  // contact axis at most 3 mm above the floor, so every grasp reaches into the tray.
  const std::vector<Grasp> before = gripper_candidates(scene.part(), scene.gripper, without_fingertips());
  ASSERT_FALSE(before.empty());
  for (const Grasp& g : before) EXPECT_FALSE(scene.feasible(g));

  const std::vector<Grasp> after = gripper_candidates(scene.part(), scene.gripper, options);
  int feasible = 0;
  for (const Grasp& g : after) {
    if (!scene.feasible(g)) continue;
    ++feasible;
    EXPECT_FALSE(listed_depth(g, options)) << depth_of(g);
    const Isometry3d T_WG = scene.pick.T_WA() * g.T_AG;
    // Straight down across the plate's 60 or 100 mm, closing along a side's normal.
    EXPECT_NEAR(T_WG.linear().col(2).z(), -1.0, 1e-9);
    EXPECT_TRUE(std::abs(g.width - 60.0) < 1e-6 || std::abs(g.width - 100.0) < 1e-6) << g.width;
    // The fingertips (the pads' ends, half a pad ahead of the TCP) tip_clearance above the floor.
    const double tips = T_WG.translation().z() - half_pad;
    EXPECT_NEAR(tips, options.tip_clearance, 1e-9);
    // The contact axis lies at least min_tip_overlap above the tips, so at h in [2, 3] mm; the
    // depth is what puts the tips there: half a pad + tip_clearance - h.
    const double h = g.contact_positive.z();
    EXPECT_GE(h, options.tip_clearance + options.min_tip_overlap - 1e-9);
    EXPECT_LE(h, 3.0 + 1e-9);
    EXPECT_NEAR(depth_of(g), half_pad + options.tip_clearance - h, 1e-9);
    // Quality: the pads touch only the face's band from the tips to the top (3 - 1 = 2 mm by the
    // 27 mm pad): at most two rows of the 2 mm raster, 13 points each, against ~1000 mm^2 of a
    // centred pad on a tall face.
    EXPECT_LE(g.pad_area, 2 * 13 * options.pad_grid * options.pad_grid + 1e-9);
    EXPECT_GE(g.pad_area, options.min_pad_area);
  }
  EXPECT_GT(feasible, 0);
}

TEST(FingertipGrasps, ThePlatesTrayGraspHoldsAtItsAssembledPoseOnABase) {
  // SPEC 5.8: the grasp must be feasible in the tray and at the assembly. The plate lies on a
  // 20 mm base as wide as itself: the fingertips end 1 mm above the base's top, beside the plate.
  const InTray scene(box_part("plate", {-50, -30, 0}, {50, 30, 3}), 25.0, 5.0);
  const CollisionWorld assembled_world({{make_shape("base", geometry::box({-50, -30, -20}, {50, 30, 0})), Isometry3d::Identity()},
                                        {make_shape("plate", scene.part().mesh), Isometry3d::Identity()}},
                                       0.1);
  const GraspContext assembled{"assembled", &assembled_world, 1};
  int both = 0;
  for (const Grasp& g : gripper_candidates(scene.part(), scene.gripper)) {
    if (!scene.feasible(g)) continue;
    const Feasibility there = check_grasp(g, assembled, scene.gripper, scene.screwdriver);
    EXPECT_TRUE(there.feasible()) << there.reason();
    both += there.feasible() ? 1 : 0;
  }
  EXPECT_GT(both, 0);
}

TEST(FingertipGrasps, AThickBlockKeepsItsGrasps) {
  // 60 x 40 x 30 mm: the grasps without fingertips are kept, in the same order, and the best grasp
  // in its tray is the same; fingertip grasps are added only where both listed depths reach past
  // the block's far end less tip_clearance: contact axes within 20 - 12 + 1 = 9 mm of it.
  const InTray scene(box_part("block", {-30, -20, 0}, {30, 20, 30}), 25.0, 9.0);
  const GraspOptions options;
  const std::vector<Grasp> before = gripper_candidates(scene.part(), scene.gripper, without_fingertips());
  const std::vector<Grasp> after = gripper_candidates(scene.part(), scene.gripper, options);
  std::vector<Grasp> kept;
  for (const Grasp& g : after) {
    if (listed_depth(g, options)) {
      kept.push_back(g);
      continue;
    }
    // The far end along the approach: the largest coordinate of a box corner along z.
    const Vector3d z = g.T_AG.linear().col(2), middle = 0.5 * (g.contact_positive + g.contact_negative);
    double reach = -1e9;
    for (const double x : {-30.0, 30.0})
      for (const double y : {-20.0, 20.0})
        for (const double zz : {0.0, 30.0}) reach = std::max(reach, (Vector3d(x, y, zz) - middle).dot(z));
    EXPECT_LT(reach, 9.0 + 1e-9);
    EXPECT_NEAR(depth_of(g), 0.5 * scene.gripper.spec().pad_length + options.tip_clearance - reach, 1e-9);
  }
  EXPECT_GT(after.size(), before.size());
  ASSERT_EQ(kept.size(), before.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_TRUE(kept[i].T_AG.isApprox(before[i].T_AG, 0.0)) << i;
    EXPECT_EQ(kept[i].pad_area, before[i].pad_area) << i;
  }
  const auto first_feasible = [&](const std::vector<Grasp>& grasps) {
    for (const Grasp& g : grasps)
      if (scene.feasible(g)) return g.T_AG;
    return Isometry3d(Eigen::Matrix4d::Zero());
  };
  const Isometry3d best_before = first_feasible(before);
  EXPECT_FALSE(best_before.matrix().isZero());
  EXPECT_TRUE(first_feasible(after).isApprox(best_before, 0.0));
}

TEST(FingertipGrasps, TheDefaultCellLeavesTheOpenFingersRoomBesideALowPart) {
  // The default trays (motion/cell.cpp): every gripped part gets 25 mm beside it (open finger:
  // 10 mm off, 10 mm thick, 5 to spare), a low one as a tall one. The 3 mm plate's pocket is 5 mm
  // deep (the minimum), the 40 mm block's 12 mm (30 %): it rises 28 mm above the rim.
  geometry::Assembly assembly;
  assembly.parts = {box_part("base", {-80, -80, -20}, {80, 80, 0}), box_part("plate", {-50, -30, 0}, {50, 30, 3}),
                    box_part("block", {-10, -10, 3}, {10, 10, 43})};
  assembly.parts[0].is_base = true;
  const Cell cell = default_cell(assembly);
  const Tray& plate = cell.trays[static_cast<std::size_t>(cell.tray_of("plate"))];
  EXPECT_NEAR(plate.pocket.x(), 100 + 2 * 25.0, 1e-9);
  EXPECT_NEAR(plate.pocket.y(), 60 + 2 * 25.0, 1e-9);
  EXPECT_NEAR(plate.pocket.z(), 5.0, 1e-9);
  const Tray& block = cell.trays[static_cast<std::size_t>(cell.tray_of("block"))];
  EXPECT_NEAR(block.pocket.x(), 20 + 2 * 25.0, 1e-9);
  EXPECT_NEAR(block.pocket.z(), 12.0, 1e-9);
  // In that tray the plate is taken by its fingertips (reach aside: the arm is not asked here).
  const std::vector<StaticBody> bodies = cell_bodies(cell);
  const CollisionWorld world(tray_scene(cell, bodies, assembly, part_shapes(assembly)), 0.1);
  const GraspContext pick{"pick", &world, static_cast<int>(bodies.size()) + 1};
  const Gripper gripper(cell.gripper);
  const Screwdriver screwdriver(cell.screwdriver);
  int feasible = 0;
  for (const Grasp& g : gripper_candidates(assembly.parts[1], gripper))
    feasible += check_grasp(g, pick, gripper, screwdriver).feasible() ? 1 : 0;
  EXPECT_GT(feasible, 0);
}

TEST(FingertipGrasps, AKeyStandingOutOfItsBlockIsTakenWithTheFingertipsAboveTheBlock) {
  // realcad/tilted_key with square faces: a 20 x 20 key, z -5 .. 45, through a 50 x 50 x 40 block
  // (z 0 .. 40) with a 20 x 20 hole. Without the block the fingertips end only against the key's own
  // far end or at a listed depth: coming down (z = -z), the tip lies at c - 20 (depth 0) or c - 8
  // (depth 12) for a contact axis at height c <= 45, never at 41, or at -4. With the block as a
  // neighbour one more depth ends them tip_clearance (1 mm) above its top face, at 41, with the
  // contact axis at least min_tip_overlap above that (c >= 42); from below, at -1.
  const geometry::Part key = box_part("key", {-10, -10, -5}, {10, 10, 45});
  const std::vector<geometry::Part> block = {
      box_part("front", {-25, -25, 0}, {25, -10, 40}), box_part("back", {-25, 10, 0}, {25, 25, 40}),
      box_part("left", {-25, -10, 0}, {-10, 10, 40}), box_part("right", {10, -10, 0}, {25, 10, 40})};
  std::vector<const geometry::Mesh*> neighbours;
  for (const geometry::Part& p : block) neighbours.push_back(&p.mesh);
  const Gripper gripper;
  const double half_length = 0.5 * gripper.spec().pad_length;
  // Fingertip height of the grasps approaching along `down` (-1: from above, +1: from below).
  const auto tips = [&](const std::vector<Grasp>& grasps, double down) {
    std::vector<std::pair<double, double>> out;  // (tip height, contact axis height)
    for (const Grasp& g : grasps) {
      const Eigen::Vector3d z = g.T_AG.linear().col(2);
      if (z.z() * down < 1.0 - 1e-9) continue;
      out.emplace_back(g.T_AG.translation().z() + half_length * z.z(), g.contact_positive.z());
    }
    return out;
  };
  const std::vector<Grasp> alone = gripper_candidates(key, gripper);
  const std::vector<Grasp> in_block = gripper_candidates(key, gripper, {}, neighbours);
  for (const auto& [tip, axis] : tips(alone, -1.0)) EXPECT_GT(std::abs(tip - 41.0), 0.5) << axis;
  for (const auto& [tip, axis] : tips(alone, 1.0)) EXPECT_GT(std::abs(tip + 1.0), 0.5) << axis;
  int above = 0, below = 0;
  for (const auto& [tip, axis] : tips(in_block, -1.0))
    if (std::abs(tip - 41.0) < 1e-6) {
      ++above;
      EXPECT_GE(axis, 42.0 - 1e-6);
    }
  for (const auto& [tip, axis] : tips(in_block, 1.0))
    if (std::abs(tip + 1.0) < 1e-6) {
      ++below;
      EXPECT_LE(axis, -2.0 + 1e-6);
    }
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
  // The grasps of the key alone are all still there.
  EXPECT_GT(in_block.size(), alone.size());
  for (const Grasp& g : alone) {
    bool kept = false;
    for (const Grasp& h : in_block) kept = kept || (g.T_AG.matrix() - h.T_AG.matrix()).norm() < 1e-9;
    EXPECT_TRUE(kept);
  }
}

}  // namespace
}  // namespace asmplan::motion
