#include "motion/grasps.hpp"

#include <gtest/gtest.h>

#include "datasets/csg.hpp"
#include "datasets/shapes.hpp"
#include "geometry/primitives.hpp"
#include "motion/cell.hpp"
#include "motion/scenes.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using namespace testing;

/// A table top z <= 0 and the part standing on it where its mesh puts it.
struct OnTable {
  geometry::Part part;
  ShapePtr table = make_shape("table", geometry::box({-300, -300, -20}, {300, 300, 0}));
  CollisionWorld world;
  GraspContext context;
  explicit OnTable(geometry::Part p, double eps = 0.2)
      : part(std::move(p)),
        world({{table, Isometry3d::Identity()}, {make_shape(part.name, part.mesh), Isometry3d::Identity()}}, eps),
        context{"table", &world, 1} {}
};

Vector3d approach(const Grasp& g, const GraspContext& c) { return (c.T_WA() * g.T_AG).linear().col(2); }

TEST(Grasps, ABoxOnTheTableHasNoGraspFromBelow) {
  const OnTable scene(make_part("box", geometry::box({-30, -20, 0}, {30, 20, 30})));
  const Gripper gripper;
  const Screwdriver screwdriver;
  const std::vector<Grasp> grasps = gripper_candidates(scene.part, gripper);
  int from_below = 0, feasible = 0;
  for (const Grasp& g : grasps) {
    const Feasibility f = check_grasp(g, scene.context, gripper, screwdriver);
    if (approach(g, scene.context).z() > 1e-9) {  // the approach points up: the palm is below the part
      ++from_below;
      EXPECT_FALSE(f.feasible());
      EXPECT_NE(f.reason().find("table"), std::string::npos) << f.reason();
    }
    feasible += f.feasible() ? 1 : 0;
  }
  EXPECT_GT(from_below, 10);
  EXPECT_GT(feasible, 10);
  // Every contact pair spans the box between opposite faces: 60, 40 or 30 mm.
  for (const Grasp& g : grasps) {
    const bool known = std::abs(g.width - 40) < 1e-6 || std::abs(g.width - 60) < 1e-6 || std::abs(g.width - 30) < 1e-6;
    EXPECT_TRUE(known) << g.width;
  }
}

TEST(Grasps, APartWiderThanTheStrokeHasNone) {
  const geometry::Part big = make_part("big", geometry::box({-100, -80, 0}, {100, 80, 150}));
  EXPECT_TRUE(gripper_candidates(big, Gripper()).empty());
  // A smaller gripper stroke rules out a part the default one takes.
  GripperSpec narrow;
  narrow.stroke = 30.0;
  narrow.palm.y() = 60.0;
  const geometry::Part box = make_part("box", geometry::box({-30, -20, 0}, {30, 20, 35}));
  EXPECT_FALSE(gripper_candidates(box, Gripper()).empty());
  EXPECT_TRUE(gripper_candidates(box, Gripper(narrow)).empty());
}

TEST(Grasps, ATwentyMillimetreCubeIsTakenTwentyWide) {
  const geometry::Part cube = make_part("cube", geometry::box({-10, -10, 0}, {10, 10, 20}));
  const std::vector<Grasp> grasps = gripper_candidates(cube, Gripper());
  ASSERT_FALSE(grasps.empty());
  for (const Grasp& g : grasps) {
    EXPECT_NEAR(g.width, 20.0, 1e-9);
    // The pads centred on opposite faces; the contact axis along a face normal.
    EXPECT_NEAR((g.contact_positive - g.contact_negative).norm(), 20.0, 1e-9);
    EXPECT_NEAR(std::abs(g.T_AG.linear().col(1).cwiseAbs().maxCoeff()), 1.0, 1e-12);
    // Quality: the centre of mass to the axis, at most half the face diagonal; the pad covers at
    // most the face (400 mm^2) and at least min_pad_area.
    EXPECT_LE(g.com_distance, std::sqrt(200.0) + 1e-9);
    EXPECT_LE(g.pad_area, 400.0 + 1e-9);
    EXPECT_GE(g.pad_area, GraspOptions{}.min_pad_area);
  }
  // Sorted by quality: the first grasps pass (almost) through the centre of mass.
  EXPECT_LT(grasps.front().com_distance, 2.5);
}

TEST(Grasps, APartInATightPocketIsTakenOnlyFromAbove) {
  // A 60 x 30 x 40 block flush in a pocket 2 mm wider along x (no room for a 10 mm finger there)
  // and 50 mm wider along y: fingers (opened 10 mm past the part) fit only into the gaps along y,
  // from above.
  geometry::Assembly assembly;
  assembly.parts.push_back(make_part("block", geometry::box({-30, -15, 0}, {30, 15, 40})));
  Cell cell;
  Tray tray;
  tray.name = "tight";
  tray.pocket = Vector3d(62, 80, 40);
  tray.parts.push_back({"block", Isometry3d::Identity()});
  cell.trays.push_back(tray);
  cell.fixture.T_WX = pose({400, 0, 60});
  const std::vector<StaticBody> bodies = cell_bodies(cell);
  const CollisionWorld world(tray_scene(cell, bodies, assembly, part_shapes(assembly)), 0.2);
  const GraspContext pick{"pick", &world, static_cast<int>(bodies.size())};
  const Gripper gripper;
  const Screwdriver screwdriver;
  int feasible = 0, side = 0, straight_down = 0;
  for (const Grasp& g : gripper_candidates(assembly.parts[0], gripper)) {
    const Feasibility f = check_grasp(g, pick, gripper, screwdriver);
    const Vector3d a = approach(g, pick);
    if (a.z() > -1e-9) {  // sideways or from below
      ++side;
      EXPECT_FALSE(f.feasible()) << a.transpose();
    }
    if (!f.feasible()) continue;
    ++feasible;
    EXPECT_NEAR(std::abs((pick.T_WA() * g.T_AG).linear().col(1).y()), 1.0, 1e-9) << (pick.T_WA() * g.T_AG).matrix() << " width " << g.width;  // closing along y
    straight_down += a.z() < -1.0 + 1e-9 ? 1 : 0;
  }
  EXPECT_GT(side, 0);
  EXPECT_GT(feasible, 0);
  EXPECT_GT(straight_down, 0);
}

TEST(Grasps, ABoltInAPlateGetsAScrewdriverPoseOnItsAxisFromTheHeadSide) {
  // Bolt: shank r 3 z -20..0, head r 5.5 z 0..4 (head up); plate 10 mm thick with a 3 mm hole.
  const geometry::Mesh bolt_mesh = datasets::revolved({{3, -20}, {3, 0}, {5.5, 0}, {5.5, 4}}, 32);
  const geometry::Mesh plate_mesh = datasets::difference(geometry::box({-40, -40, -10}, {40, 40, 0}),
                                                         {datasets::stacked_cylinder(3.0, {-11, -10, 0, 1}, 32)});
  const Gripper gripper;
  const Screwdriver screwdriver;
  for (const bool upside_down : {false, true}) {
    // Upside down: the whole product turned over, the head underneath.
    const Isometry3d T = upside_down ? pose({0, 0, 0}, Eigen::AngleAxisd(std::numbers::pi, Vector3d::UnitX()).toRotationMatrix())
                                     : Isometry3d::Identity();
    const geometry::Part bolt = make_part("bolt", geometry::transformed(bolt_mesh, T), geometry::TaskLabel::bolt);
    const std::vector<Grasp> poses = grasp_candidates(bolt, gripper);
    ASSERT_EQ(poses.size(), 8u);
    const Vector3d head_top = T * Vector3d(0, 0, 4), into = T.linear() * Vector3d(0, 0, -1);
    for (const Grasp& g : poses) {
      EXPECT_EQ(g.tool, Tool::screwdriver);
      EXPECT_NEAR((g.T_AG.translation() - head_top).norm(), 0.0, 1e-6);
      EXPECT_NEAR(g.T_AG.linear().col(2).dot(into), 1.0, 1e-6);
    }
    const CollisionWorld world({{make_shape("plate", geometry::transformed(plate_mesh, T)), Isometry3d::Identity()},
                                {make_shape("bolt", bolt.mesh), Isometry3d::Identity()}},
                               0.1);
    const GraspContext assembled{"assembled", &world, 1};
    for (const Grasp& g : poses) EXPECT_TRUE(check_grasp(g, assembled, gripper, screwdriver).feasible());
  }
}

TEST(Grasps, ANutUnderAPlateIsDrivenFromItsLowerFaceBySocketOverTheBoltsEnd) {
  // Plate z 0..8 with a 3 mm hole, a bolt r 3 from its head on top (z 8..12) down to z -10, and a
  // nut r 5 with a 2.5 mm bore (a cosmetic thread: 0.5 mm of overlap, SPEC 3) at z -7..0 under the
  // plate. The bolt's end stands 3 mm out of the nut's lower face.
  const geometry::Mesh plate = datasets::difference(geometry::box({-40, -40, 0}, {40, 40, 8}),
                                                    {datasets::stacked_cylinder(3.0, {-1, 0, 8, 9}, 32)});
  const geometry::Mesh bolt = datasets::revolved({{3, -10}, {3, 8}, {5.5, 8}, {5.5, 12}}, 32);
  const geometry::Part nut = make_part("nut", geometry::tube(2.5, 5.0, -7.0, 0.0, 32), geometry::TaskLabel::nut);
  const std::vector<Grasp> poses = grasp_candidates(nut, Gripper{});
  ASSERT_EQ(poses.size(), 16u);  // 8 turns on each face
  const Screwdriver screwdriver;
  const CollisionWorld world({{make_shape("plate", plate), Isometry3d::Identity()},
                              {make_shape("bolt", bolt), Isometry3d::Identity()},
                              {make_shape("nut", nut.mesh), Isometry3d::Identity()}},
                             0.1);
  const GraspContext assembled{"assembled", &world, 2};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Grasp& g = poses[i];
    EXPECT_EQ(g.tool, Tool::screwdriver);
    EXPECT_NEAR(g.socket_radius, 1.3 * 2.5, 1e-3);  // clears the bolt's r 3
    const bool upper = i < 8;  // the face towards +z first
    EXPECT_NEAR(g.T_AG.translation().z(), upper ? 0.0 : -7.0, 1e-6);
    EXPECT_NEAR(g.T_AG.linear().col(2).z(), upper ? -1.0 : 1.0, 1e-6);
    // The upper face clamps the plate; the socket on the lower one takes the bolt's end inside.
    const Feasibility f = check_grasp(g, assembled, Gripper{}, screwdriver);
    EXPECT_EQ(f.feasible(), !upper) << i;
  }
  // A solid bit on the lower face meets the bolt's end.
  Grasp solid = poses[8];
  solid.socket_radius = 0.0;
  EXPECT_FALSE(check_grasp(solid, assembled, Gripper{}, screwdriver).feasible());
}

TEST(Grasps, FeasibilityNamesWhatTheToolHits) {
  // A 20 mm cube beside a wall 8 mm away: grasps closing towards the wall put a finger into it.
  const geometry::Part cube = make_part("cube", geometry::box({-10, -10, 0}, {10, 10, 20}));
  const CollisionWorld world({{make_shape("table", geometry::box({-300, -300, -20}, {300, 300, 0})), Isometry3d::Identity()},
                              {make_shape("wall", geometry::box({18, -100, 0}, {40, 100, 100})), Isometry3d::Identity()},
                              {make_shape("cube", cube.mesh), Isometry3d::Identity()}},
                             0.1);
  const GraspContext context{"wall", &world, 2};
  const Gripper gripper;
  const Screwdriver screwdriver;
  const std::vector<Grasp> grasps = gripper_candidates(cube, gripper);
  bool wall = false;
  for (const Grasp& g : grasps) {
    const Feasibility f = check_grasp(g, context, gripper, screwdriver);
    const bool closes_along_x = std::abs(g.T_AG.linear().col(1).x()) > 0.99;
    if (closes_along_x) {
      EXPECT_FALSE(f.feasible());
    }
    if (closes_along_x && f.reason().find("wall") != std::string::npos) wall = true;
  }
  EXPECT_TRUE(wall);
  // An unreachable arm rules out every collision-free grasp and says so with its residual; the
  // arm is asked only about collision-free grasps.
  int asked = 0;
  const ReachCheck nowhere = [&asked](const Isometry3d&, Tool) {
    ++asked;
    IkResult r;
    r.position_error_mm = 12.5;
    r.rotation_error_deg = 3.25;
    return r;
  };
  int collision_free = 0;
  for (const Grasp& g : grasps) {
    const Feasibility f = check_grasp(g, context, gripper, screwdriver, {}, nowhere);
    EXPECT_FALSE(f.feasible());
    if (f.obstacles.empty() && !f.hits_part) {
      ++collision_free;
      EXPECT_EQ(f.reason(), "unreachable (IK residual 12.50 mm, 3.25 deg)");
      ASSERT_TRUE(f.reach.has_value());
    } else {
      EXPECT_FALSE(f.reach.has_value());
    }
  }
  EXPECT_GT(collision_free, 0);
  EXPECT_EQ(asked, collision_free);
}

TEST(Grasps, CandidatesAreDeterministic) {
  const geometry::Part p = make_part("p", geometry::box({-25, -15, 0}, {25, 15, 30}));
  const auto a = gripper_candidates(p, Gripper()), b = gripper_candidates(p, Gripper());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].T_AG.isApprox(b[i].T_AG, 0.0));
}

}  // namespace
}  // namespace asmplan::motion
