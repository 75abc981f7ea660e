// Issue 10's grasp case: a part whose every grasp is blocked once a neighbour is in place. The
// block P (30 x 20 x 30) stands on the plate B inside the frame N, 2 mm from N's inner walls on
// all four sides. A gripper finger is 10 mm thick (motion/tools.hpp), so with N present no finger
// fits beside P (its side pairs are blocked by N, its top-bottom pair by B); N itself is taken at
// its outer faces, 80 mm apart, whatever is inside. Both go straight down, so every path is free:
// only the grasps decide, and X^mf (SPEC 4.1 eq. 2) must forbid placing N before P.
#include <gtest/gtest.h>

#include "datasets/csg.hpp"
#include "motion/algorithm2.hpp"
#include "relations/analyze.hpp"
#include "sequencing/plan.hpp"
#include "algorithm2_fixtures.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

constexpr int kB = 0, kP = 1, kN = 2;

geometry::Assembly framed_block() {
  geometry::Assembly a;
  geometry::Part frame = testing::box_part("N", {-40, -40, 0}, {40, 40, 30});
  // The frame's opening: 2 mm around P, the cutter overshooting both faces (csg.hpp).
  frame.mesh = datasets::difference(frame.mesh, {geometry::box({-17, -12, -1}, {17, 12, 31})});
  frame.mass = geometry::mass_properties(frame.mesh);
  a.parts = {testing::box_part("B", {-60, -60, -10}, {60, 60, 0}), testing::box_part("P", {-15, -10, 0}, {15, 10, 30}),
             frame};
  a.parts[0].is_base = true;
  return a;
}

TEST(Algorithm2Grasps, ABlockWhoseGraspsTheFrameBlocksMustComeBeforeTheFrame) {
  const geometry::Assembly assembly = framed_block();
  relations::RelationSet rs = relations::analyze(assembly, {});
  const Algorithm2Result r = run_algorithm2(assembly, rs, default_cell(assembly), testing::quick_options(1));
  rs.motion = r.motion;

  // The paths are not what forbids anything: P's assembly into {B, N} is planned and solved.
  bool planned_with_frame = false;
  for (const PlannedSubassembly& p : r.plans)
    if (p.part == kP && p.with == std::vector<int>{kB, kN}) planned_with_frame = p.solved;
  EXPECT_TRUE(planned_with_frame);

  EXPECT_TRUE(testing::placeable(r.motion, kP, {kB}));
  EXPECT_FALSE(testing::placeable(r.motion, kP, {kB, kN}));  // every grasp of P hits N
  EXPECT_TRUE(testing::placeable(r.motion, kN, {kB, kP}));   // N's outer faces are free with P inside
  EXPECT_EQ(r.motion.feasible(kN, kP), 0);          // pairwise too: N alone blocks P
  EXPECT_EQ(r.motion.feasible(kP, kN), 1);

  const sequencing::AssemblyProblem problem(rs, {sequencing::Feasibility::strict, {sequencing::ObjectiveKind::difficulty}});
  const nlohmann::json good = sequencing::plan_steps_json(problem, {kB, kP, kN});
  EXPECT_TRUE(good[1]["violates"].empty()) << good[1];
  EXPECT_TRUE(good[2]["violates"].empty()) << good[2];
  EXPECT_EQ(good[1]["motion"]["tool"], "gripper");
  // B, N, P: P's step names the frame as what blocks it.
  const nlohmann::json bad = sequencing::plan_steps_json(problem, {kB, kN, kP});
  EXPECT_EQ(bad[2]["violates"], nlohmann::json::array({"motion"}));
  EXPECT_TRUE(bad[2]["motion"]["set"].is_null());
  EXPECT_EQ(bad[2]["motion"]["blocked_by"], nlohmann::json::array({"N"}));
}

}  // namespace
}  // namespace asmplan::motion
