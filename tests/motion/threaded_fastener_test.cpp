// Cosmetic threads (SPEC 3) in the assembly task (SPEC 5.8): a nut at the minor diameter on a bolt
// at the major one interferes with it at the assembled pose, so the task ends where the thread
// engages (motion/tasks.hpp), on the generated joint of threaded_fastener_fixture.hpp.
#include <gtest/gtest.h>

#include "motion/planners/planner.hpp"
#include "motion/tasks.hpp"
#include "threaded_fastener_fixture.hpp"

namespace asmplan::motion {
namespace {

using J = testing::ThreadedJoint;

bool solved_by_rrtconnect(const PlanningProblem& p) {
  auto planner = make_planner("rrtconnect");
  planner->setup(p);
  return planner->solve(Termination::iterations(2000)).solved;
}

TEST(ThreadedFastener, TheNutOntoItsBoltEndsWhereItsBoreMeetsTheBoltsTip) {
  const geometry::Assembly a = testing::threaded_joint();
  AssemblyTaskOptions options;
  options.insertion = Eigen::Vector3d::UnitZ();  // from below, onto the bolt's tip
  TaskWorld world;
  const PlanningProblem p = assembly_task(a, J::kNut, {true, true, false}, options, world);
  ASSERT_TRUE(p.world->colliding(p.body, Eigen::Isometry3d::Identity()));  // the threads overlap 0.54 mm
  // The nut's top face reaches the bolt's tip 8 mm below its assembled pose: there the goal is,
  // in contact (within eps_c / 2, collision_world.hpp's first_contact), on the axis, unturned.
  EXPECT_NEAR(p.goal.translation().z(), J::kBoltTip - J::kNutTop, 0.5 * p.world->eps_c());
  EXPECT_NEAR(p.goal.translation().head<2>().norm(), 0.0, 1e-12);
  EXPECT_TRUE(p.goal.linear().isIdentity(1e-12));
  EXPECT_LT(p.start.translation().z(), p.goal.translation().z());
  EXPECT_FALSE(p.world->colliding(p.body, p.goal));
  EXPECT_FALSE(p.goal_contact.empty());  // touching the bolt's tip
  EXPECT_TRUE(solved_by_rrtconnect(p));
}

TEST(ThreadedFastener, TheBoltIntoThePlateAndItsNutEndsWhereItsTipMeetsTheNutsBore) {
  const geometry::Assembly a = testing::threaded_joint();
  TaskWorld world;
  const PlanningProblem p = assembly_task(a, J::kBolt, {true, false, true}, {}, world);  // down from above
  EXPECT_NEAR(p.goal.translation().z(), J::kNutTop - J::kBoltTip, 0.5 * p.world->eps_c());
  EXPECT_FALSE(p.world->colliding(p.body, p.goal));
  EXPECT_TRUE(solved_by_rrtconnect(p));
}

TEST(ThreadedFastener, WithoutInterferenceOrThreadTheGoalStaysTheAssembledPose) {
  geometry::Assembly a = testing::threaded_joint();
  AssemblyTaskOptions options;
  options.insertion = Eigen::Vector3d::UnitZ();
  {  // the nut against the plate alone: nothing interferes
    TaskWorld world;
    const PlanningProblem p = assembly_task(a, J::kNut, {true, false, false}, options, world);
    EXPECT_TRUE(p.goal.isApprox(Eigen::Isometry3d::Identity()));
  }
  // A part without a thread that interferes is no fastener turned home: its goal is not moved.
  a.parts[J::kNut].label = geometry::TaskLabel::graspable;
  TaskWorld world;
  const PlanningProblem p = assembly_task(a, J::kNut, {true, true, false}, options, world);
  EXPECT_TRUE(p.goal.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(p.world->colliding(p.body, p.goal));
}

}  // namespace
}  // namespace asmplan::motion
