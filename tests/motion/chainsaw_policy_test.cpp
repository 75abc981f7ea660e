// Issue 9's chainsaw acceptance, the part ConCERRT meets: the motor P2 into the base P1 (the first
// step of the complete product's order), planned by ConCERRT and by RRT-Connect on the same task
// (SPEC 5.8's assembly task, datasets/chainsaw/README.md: boss r 20 in P1's bore r 20.2 with its
// 35-degree countersink, the flange on P1's top face z = 50). ConCERRT's policy is checked, not
// only written: solved, its last belief at the goal (SPEC 5.6: every particle within eps_goal and
// in the goal contact state), contact states on the main branch, a guarded move that ends on P1's
// top face (the compliant descent down the countersink: the report's Fig. 10 puts the motor down on
// the base's face), US < 1, and RRT-Connect's US = 1 (SPEC 5.7). Iteration-bounded: deterministic
// for the seed, whatever the machine's speed. P3 and P14 are not solved yet (docs/performance.md).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "geometry/load.hpp"
#include "motion/planners/planner.hpp"
#include "motion/policy_io.hpp"
#include "motion/tasks.hpp"
#include "motion/uncertainty.hpp"

namespace asmplan::motion {
namespace {

const std::filesystem::path kChainsaw = std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json";

struct MotorTask {
  geometry::Assembly assembly = geometry::load_assembly(kChainsaw);
  TaskWorld world;
  PlanningProblem problem;
  MotorTask() {
    std::vector<bool> present(assembly.parts.size(), false);
    int motor = -1;
    for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
      if (assembly.parts[i].name == "P1") present[i] = true;
      if (assembly.parts[i].name == "P2") motor = static_cast<int>(i);
    }
    problem = assembly_task(assembly, motor, present, {}, world);
    problem.seed = 1;
  }
};

Policy plan(const PlanningProblem& problem, const char* planner_name, long iterations) {
  auto planner = make_planner(planner_name);
  planner->setup(problem);
  return planner->solve(Termination::iterations(iterations));
}

/// Whether some particle of `belief` touches P1's top face: a contact pair whose static normal is
/// +z at z = 50 (the flange's underside on it).
bool on_base_top_face(const PlanningProblem& p, const Belief& belief) {
  std::vector<ContactPair> pairs;
  for (const Particle& q : belief.particles) {
    p.world->contacts(p.body, q.T_WB, pairs);
    for (const ContactPair& c : pairs)
      if (c.normal.z() > 0.999 && std::abs(c.point.z() - 50.0) < p.world->eps_c()) return true;
  }
  return false;
}

TEST(ChainsawPolicy, ConcerrtPutsTheMotorIntoTheBaseThroughContactAndScoresBelowRrtConnect) {
  const MotorTask task;
  const PlanningProblem& p = task.problem;
  const Policy policy = plan(p, "concerrt", 200);
  ASSERT_TRUE(policy.solved);
  ASSERT_FALSE(policy.branches.empty());
  const std::vector<int>& path = policy.branches.front().path;
  ASSERT_GE(path.size(), 2u);
  const PolicyVertex& last = policy.vertices[static_cast<std::size_t>(path.back())];
  EXPECT_TRUE(policy.branches.front().reaches_goal);
  EXPECT_TRUE(at_goal(p, last.belief));  // within 1 mm / 1 deg, in the goal contact state
  EXPECT_FALSE(p.goal_contact.pairs.empty());
  const PoseError e = max_error(last.belief, p.goal, p.centre);
  EXPECT_LE(e.position, p.goal_position);
  EXPECT_LE(e.angle, p.goal_angle);

  // Contact on the main branch, reached by a guarded move that ends on P1's top face.
  bool guarded_onto_face = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const PolicyVertex& v = policy.vertices[static_cast<std::size_t>(path[i])];
    guarded_onto_face |= v.action.kind == ActionKind::guarded && v.belief.in_contact() && on_base_top_face(p, v.belief);
  }
  EXPECT_TRUE(guarded_onto_face);

  const PolicyScore s = score(policy, p.gamma, p.rho);
  EXPECT_GT(s.contact_share, 0.0);
  EXPECT_LT(s.us, 1.0);
  EXPECT_GT(s.us, 0.0);

  // The written file says the same (asmplan.policy, docs/formats.md).
  const nlohmann::json doc =
      nlohmann::json::parse(policy_json({kChainsaw.string(), "P2", "assembly", 0, p.gamma, p.particles, p.seed}, policy, s));
  EXPECT_EQ(doc["format"], "asmplan.policy");
  EXPECT_EQ(doc["solved"], true);
  EXPECT_DOUBLE_EQ(doc["score"]["us"].get<double>(), s.us);
  EXPECT_EQ(doc["mean_path"].size(), path.size());

  // RRT-Connect on the same task: solved, no contact state as a node, US = 1 (SPEC 5.7).
  const Policy rrt = plan(p, "rrtconnect", 2000);
  ASSERT_TRUE(rrt.solved);
  const PolicyScore r = score(rrt, p.gamma, p.rho);
  EXPECT_EQ(r.us, 1.0);
  EXPECT_LT(s.us, r.us);
}

TEST(ChainsawPolicy, SameSeedSamePolicy) {
  const MotorTask task;
  const Policy a = plan(task.problem, "concerrt", 200), b = plan(task.problem, "concerrt", 200);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.solved, b.solved);
  for (std::size_t v = 0; v < a.vertices.size(); ++v)
    EXPECT_TRUE(a.vertices[v].belief.particles.front().T_WB.matrix() == b.vertices[v].belief.particles.front().T_WB.matrix()) << v;
}

}  // namespace
}  // namespace asmplan::motion
