// The assembly task (SPEC 5.8) on the Factory round peg and on the chainsaw's P2, P3 and P14 in
// the product's order, planned by RRT-Connect, and the asmplan.policy files written from them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>

#include "geometry/load.hpp"
#include "motion/policy_io.hpp"
#include "motion/tasks.hpp"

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

}  // namespace
}  // namespace asmplan::motion
