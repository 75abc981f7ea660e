// The picking and transport tasks (SPEC 5.8) on a block on a plate in the default cell, and the
// assembly task (SPEC 5.8) on the Factory round peg and on the chainsaw's P2, P3 and P14 in
// the product's order, planned by RRT-Connect, and the asmplan.policy files written from them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <limits>
#include <numbers>

#include "geometry/load.hpp"
#include "motion/policy_io.hpp"
#include "motion/placements.hpp"
#include "motion/tasks.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

const std::filesystem::path kFactory = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "datasets" / "factory_insertion";
const std::filesystem::path kChainsaw = std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json";

int index_of(const geometry::Assembly& a, const std::string& name) {
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i].name == name) return static_cast<int>(i);
  return -1;
}

Isometry3d lifted(double z) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = Vector3d(0, 0, z);
  return T;
}

/// The pre-insertion pose is `clearance` (5 mm) beyond where the part comes out of its fit: there
/// it is clear of everything by the initial belief's 2-sigma reach (2 x 0.5 mm, 2 x 0.5 deg at
/// rho) plus eps_c, and 0.5 mm lower than that first such pose it is not.
void expect_pre_insertion(const PlanningProblem& p) {
  const double slack = 2.0 * 0.5 + 2.0 * (0.5 * std::numbers::pi / 180.0) * p.rho + p.world->eps_c();
  const double clear_at = p.start.translation().z() - 5.0;
  EXPECT_GE(p.world->clearance(p.body, lifted(clear_at), slack).distance, slack);
  if (clear_at > 0.0) {
    EXPECT_LT(p.world->clearance(p.body, lifted(clear_at - 0.5), slack).distance, slack);
  }
  EXPECT_FALSE(blocked_start(p));
}

/// Plans with RRT-Connect and checks the policy and its file: from the start to the assembled
/// pose, US = 1 (SPEC 5.7), the file's path and beliefs those of the policy.
void plan_and_check(const PlanningProblem& p, const std::string& part) {
  auto planner = make_planner("rrtconnect");
  planner->setup(p);
  const Policy policy = planner->solve(Termination::iterations(2000));
  ASSERT_TRUE(policy.solved) << part;
  const PolicyScore s = score(policy, 0.0, p.rho);
  EXPECT_EQ(s.us, 1.0);
  const nlohmann::json doc = nlohmann::json::parse(policy_json({"assembly.json", part, "assembly", 0, 0.0, 1, 1}, policy, s));
  EXPECT_EQ(doc["format"], "asmplan.policy");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["planner"], "rrtconnect");
  EXPECT_EQ(doc["solved"], true);
  EXPECT_EQ(doc["beliefs"].size(), policy.vertices.size());
  EXPECT_EQ(doc["score"]["us"], 1.0);
  const auto& path = doc["mean_path"];
  ASSERT_GE(path.size(), 2u);
  EXPECT_NEAR(path.front()["translation"][2].get<double>(), p.start.translation().z(), 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(path.back()["translation"][k].get<double>(), 0.0, 1e-9) << part;
  EXPECT_NEAR(path.back()["quaternion"][0].get<double>(), 1.0, 1e-9);
}

TEST(AssemblyTask, FactoryRoundPegIntoItsHole) {
  const geometry::Assembly a = geometry::load_assembly(kFactory / "round_peg.json");
  TaskWorld world;
  const PlanningProblem p = assembly_task(a, 1, {true, false}, {}, world);
  EXPECT_FALSE(p.goal_contact.empty());  // the assembled peg touches its bore
  EXPECT_FALSE(p.world->colliding(p.body, p.goal));
  // 3 mm off the axis the way down is blocked by the plate.
  EXPECT_TRUE(p.world->first_contact(p.body, p.start, Vector3d(3, 0, -p.start.translation().z())).hit);
  expect_pre_insertion(p);
  plan_and_check(p, "peg");
}

TEST(AssemblyTask, ChainsawMotorCoverAndMotorCoverInTheProductsOrder) {
  const geometry::Assembly a = geometry::load_assembly(kChainsaw);
  const std::vector<std::pair<std::string, std::vector<std::string>>> steps = {
      {"P2", {"P1"}}, {"P3", {"P1", "P2"}}, {"P14", {"P1", "P2", "P3"}}};
  for (const auto& [part, with] : steps) {
    std::vector<bool> present(a.parts.size(), false);
    for (const std::string& w : with) present[static_cast<std::size_t>(index_of(a, w))] = true;
    TaskWorld world;
    const PlanningProblem p = assembly_task(a, index_of(a, part), present, {}, world);
    EXPECT_FALSE(p.goal_contact.empty()) << part;
    expect_pre_insertion(p);
    plan_and_check(p, part);
  }
}

/// A 30 mm block P on a 100 mm plate B (the base), in the default cell.
geometry::Assembly block_on_plate() {
  geometry::Assembly a;
  a.parts = {testing::box_part("B", {-50, -50, -10}, {50, 50, 0}), testing::box_part("P", {-15, -15, 0}, {15, 15, 30})};
  a.parts[0].is_base = true;
  return a;
}

/// P's best grasp that is collision-free in its tray (no arm check: the tasks do not need one).
Grasp tray_grasp(const geometry::Assembly& a, const Cell& cell) {
  const Gripper gripper(cell.gripper);
  TaskWorld probe;
  for (const Grasp& g : gripper_candidates(a.parts[1], gripper)) {
    const PlanningProblem p = pick_task(a, cell, 1, g, {}, probe);
    if (!p.world->colliding(p.body, p.goal) && !p.world->colliding(p.body, p.start)) return g;
  }
  throw std::logic_error("no grasp of P fits its tray");
}

void expect_same_pose(const Isometry3d& a, const Isometry3d& b) {
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9);
  EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9);
}

TEST(AssemblyTask, EpsCIsTheGivenToleranceElseThePartsDefault) {
  // SPEC 5.4. P (30 mm cube) on B: rho = 15 sqrt(3), slack = 1 + 2 (0.5 deg) rho + eps_c; the gap
  // at lift d is d. eps_c 0.6: slack 2.053, clear at 2.5, start 7.5. Default (0.5 % of P's
  // 51.96 mm diagonal, 0.26): slack 1.713, clear at 2.0, start 7.0.
  const geometry::Assembly a = block_on_plate();
  AssemblyTaskOptions given;
  given.eps_c = 0.6;
  TaskWorld w0, w1;
  const PlanningProblem with_tolerance = assembly_task(a, 1, {true, false}, given, w0);
  EXPECT_DOUBLE_EQ(with_tolerance.world->eps_c(), 0.6);
  EXPECT_NEAR(with_tolerance.start.translation().z(), 7.5, 1e-9);
  const PlanningProblem by_default = assembly_task(a, 1, {true, false}, {}, w1);
  EXPECT_DOUBLE_EQ(by_default.world->eps_c(), 0.005 * std::sqrt(3.0) * 30.0);
  EXPECT_NEAR(by_default.start.translation().z(), 7.0, 1e-9);
  // The tool tasks' worlds take it too.
  const Cell cell = default_cell(a);
  const Grasp grasp = tray_grasp(a, cell);
  ToolTaskOptions tool;
  tool.eps_c = 0.6;
  TaskWorld w2, w3;
  EXPECT_DOUBLE_EQ(pick_task(a, cell, 1, grasp, tool, w2).world->eps_c(), 0.6);
  EXPECT_DOUBLE_EQ(transport_task(a, cell, 1, grasp, {true, false}, 0, given, tool, w3).world->eps_c(), 0.6);
}

TEST(PickTask, TheOpenGripperFromFiftyMillimetresBackOntoTheGraspInTheTray) {
  const geometry::Assembly a = block_on_plate();
  const Cell cell = default_cell(a);
  const Grasp grasp = tray_grasp(a, cell);
  TaskWorld world;
  const PlanningProblem p = pick_task(a, cell, 1, grasp, {}, world);
  Isometry3d T_TA;
  const int tray = cell.tray_of("P", &T_TA);
  ASSERT_GE(tray, 0);
  expect_same_pose(p.goal, cell.trays[static_cast<std::size_t>(tray)].T_WT * T_TA * grasp.T_AG);
  // The start: 50 mm back along the approach axis, same orientation.
  EXPECT_NEAR((p.start.translation() - p.goal.translation()).dot(-p.goal.linear().col(2)), 50.0, 1e-9);
  EXPECT_NEAR((p.start.translation() - p.goal.translation()).norm(), 50.0, 1e-9);
  EXPECT_TRUE(p.workspace.contains(p.start.translation()));
  EXPECT_TRUE(p.workspace.contains(p.goal.translation()));
  EXPECT_EQ(p.body.links.size(), 3u);  // palm and two fingers, nothing held
  EXPECT_DOUBLE_EQ(p.gamma, 0.95);
  auto planner = make_planner("rrtconnect");
  planner->setup(p);
  EXPECT_TRUE(planner->solve(Termination::iterations(2000)).solved);
}

TEST(TransportTask, ThePartInTheGripperFromAboveItsTrayToItsPreInsertionPoseAtEachPlacement) {
  const geometry::Assembly a = block_on_plate();
  const Cell cell = default_cell(a);
  const Grasp grasp = tray_grasp(a, cell);
  TaskWorld assembly_world;
  const Isometry3d pre_insertion = assembly_task(a, 1, {true, false}, {}, assembly_world).start;
  const std::vector<Placement> fixture = placements(a.parts[0], 2);
  ASSERT_EQ(fixture.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    TaskWorld world;
    const PlanningProblem p = transport_task(a, cell, 1, grasp, {true, false}, k, {}, {}, world);
    // The held part is the body's last link, at T_AG^-1 from the TCP: at the goal it is at its
    // pre-insertion pose in the product on the fixture at placement k.
    ASSERT_EQ(p.body.links.size(), 4u);
    const Isometry3d T_WA = cell.fixture.T_WX * fixture[static_cast<std::size_t>(k)].T_X_A;
    expect_same_pose(p.goal * p.body.links.back().T_BL, T_WA * pre_insertion);
    // At the start it is above its tray by 10 mm: its lowest point 10 mm over the rim.
    Isometry3d T_TA;
    const Tray& tray = cell.trays[static_cast<std::size_t>(cell.tray_of("P", &T_TA))];
    const Isometry3d held = p.start * p.body.links.back().T_BL;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vector3d& v : a.parts[1].mesh.vertices) lowest = std::min(lowest, (held * v).z());
    EXPECT_NEAR(lowest, (tray.T_WT * Vector3d(0, 0, tray.pocket.z())).z() + 10.0, 1e-9);
    EXPECT_LT((held.linear() - (tray.T_WT * T_TA).linear()).norm(), 1e-9);  // lifted, not turned
    EXPECT_DOUBLE_EQ(p.gamma, 0.0);
    EXPECT_FALSE(p.world->colliding(p.body, p.start)) << k;
    if (k == 1) {
      // Placement 1 rests the plate on its top face: P's pre-insertion pose, above the plate in A,
      // is then below it, inside the fixture, and no transport can end there.
      EXPECT_LT((fixture[1].down_A - Vector3d::UnitZ()).norm(), 1e-9);
      EXPECT_TRUE(p.world->colliding(p.body, p.goal));
      continue;
    }
    EXPECT_FALSE(p.world->colliding(p.body, p.goal));
    auto planner = make_planner("rrtconnect");
    planner->setup(p);
    EXPECT_TRUE(planner->solve(Termination::iterations(4000)).solved);
  }
  // The two placements put the part's pre-insertion pose in different places.
  TaskWorld w0, w1;
  EXPECT_GT((transport_task(a, cell, 1, grasp, {true, false}, 0, {}, {}, w0).goal.translation() -
             transport_task(a, cell, 1, grasp, {true, false}, 1, {}, {}, w1).goal.translation()).norm(), 1.0);
}

}  // namespace
}  // namespace asmplan::motion
