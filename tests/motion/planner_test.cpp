// The six planners of SPEC 5.6 on small scenes with answers checked independently: RRT-family
// paths are collision-free by a dense check and detour around a wall that blocks the straight
// line; CERRT and ConCERRT localise a cube into a corner by contact (every particle within
// eps_goal, in the goal contact state) with US < 1; same seed, same policy whatever the threads.
#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include "motion/planners/planner.hpp"
#include "motion/tasks.hpp"
#include "motion/uncertainty.hpp"
#include "peg_fixture.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using namespace testing;
using geometry::box;

constexpr double kEps = 0.4;

ShapePtr cube() { return make_shape("cube", box({-10, -10, -10}, {10, 10, 10})); }

// A floor z <= 0 and a wall x in [-5, 5], y in [-60, 60], z up to 80 between start and goal.
struct WallScene {
  CollisionWorld world{{{make_shape("floor", box({-150, -150, -20}, {150, 150, 0})), Isometry3d::Identity()},
                        {make_shape("wall", box({-5, -60, 0}, {5, 60, 80})), Isometry3d::Identity()}},
                       kEps};
  PlanningProblem problem() const {
    PlanningProblem p;
    p.world = &world;
    p.body = body_of(cube());
    p.rho = p.body.radius();
    p.workspace = Eigen::AlignedBox3d(Vector3d(-120, -120, 10.5), Vector3d(120, 120, 60));
    p.start = pose({-60, 0, 30});
    p.goal = pose({60, 0, 30});
    p.gamma = 0.0;
    return p;
  }
};

/// Whether the path's poses and every pose 0.1 mm apart between them are collision-free.
bool dense_valid(const CollisionWorld& world, const MovingBody& body, const Policy& policy) {
  const std::vector<int>& path = policy.branches.front().path;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Isometry3d& a = policy.vertices[static_cast<std::size_t>(path[i])].belief.particles[0].T_WB;
    const Isometry3d& b = policy.vertices[static_cast<std::size_t>(path[i + 1])].belief.particles[0].T_WB;
    const int n = std::max(1, static_cast<int>(std::ceil((b.translation() - a.translation()).norm() / 0.1)));
    for (int k = 0; k <= n; ++k)
      if (world.colliding(body, interpolate(a, b, double(k) / n))) return false;
  }
  return true;
}

class GeometricPlanners : public ::testing::TestWithParam<const char*> {};

TEST_P(GeometricPlanners, DetourAroundTheWallCollisionFree) {
  const WallScene scene;
  const PlanningProblem problem = scene.problem();
  // The straight line is blocked: the wall stands between start and goal.
  ASSERT_TRUE(scene.world.first_contact(problem.body, problem.start, Vector3d(120, 0, 0)).hit);
  auto planner = make_planner(GetParam());
  planner->setup(problem);
  const Policy policy = planner->solve(Termination::iterations(3000));
  ASSERT_TRUE(policy.solved) << GetParam();
  const std::vector<int>& path = policy.branches.front().path;
  ASSERT_GE(path.size(), 3u);
  EXPECT_TRUE(policy.vertices[static_cast<std::size_t>(path.front())].belief.particles[0].T_WB.isApprox(problem.start));
  EXPECT_TRUE(policy.vertices[static_cast<std::size_t>(path.back())].belief.particles[0].T_WB.isApprox(problem.goal));
  EXPECT_TRUE(dense_valid(scene.world, problem.body, policy));
  const PolicyScore s = score(policy, problem.gamma, problem.rho);
  EXPECT_EQ(s.us, 1.0);  // no contact state: US = 1 (SPEC 5.7)
  EXPECT_EQ(s.contact_share, 0.0);
}

TEST_P(GeometricPlanners, SameSeedSamePath) {
  const WallScene scene;
  const auto run = [&] {
    auto planner = make_planner(GetParam());
    planner->setup(scene.problem());
    return planner->solve(Termination::iterations(400));
  };
  const Policy a = run(), b = run();
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_TRUE(a.vertices[i].belief.particles[0].T_WB.isApprox(b.vertices[i].belief.particles[0].T_WB, 0.0));
}

INSTANTIATE_TEST_SUITE_P(Rrt, GeometricPlanners, ::testing::Values("rrt", "rrtconnect", "rrtstar", "rrtstarconnect"));

// A floor and two walls meeting in a corner at x = -80, y = -80: the goal is the cube in the
// corner, touching all three. Its position is known to eps_goal only through those contacts.
struct CornerScene {
  CollisionWorld world{{{make_shape("floor", box({-150, -150, -20}, {150, 150, 0})), Isometry3d::Identity()},
                        {make_shape("wall_x", box({-100, -150, 0}, {-80, 150, 60})), Isometry3d::Identity()},
                        {make_shape("wall_y", box({-80, -100, 0}, {150, -80, 60})), Isometry3d::Identity()}},
                       kEps};
  PlanningProblem problem(const char* planner) const {
    PlanningProblem p;
    p.world = &world;
    p.body = body_of(cube());
    p.rho = p.body.radius();
    p.workspace = Eigen::AlignedBox3d(Vector3d(-75, -75, 5), Vector3d(60, 60, 60));
    p.start = pose({0, 0, 40});
    p.goal = pose({-70 + kEps / 8, -70 + kEps / 8, 10 + kEps / 8});
    p.goal_contact = world.contact_state(p.body, p.goal);
    p.noise.sigma_angle = 0.0;  // orientation exact: no action here can localise it
    p.sample_angle = 0.0;
    p.gamma = 0.95;
    p.seed = 5;
    (void)planner;
    return p;
  }
};

class BeliefPlanners : public ::testing::TestWithParam<const char*> {};

TEST_P(BeliefPlanners, LocaliseIntoTheCornerByContact) {
  const CornerScene scene;
  const PlanningProblem problem = scene.problem(GetParam());
  ASSERT_EQ(problem.goal_contact.pairs.size(), 3u);  // floor, wall_x, wall_y
  auto planner = make_planner(GetParam());
  planner->setup(problem);
  const Policy policy = planner->solve(Termination::iterations(4000));
  ASSERT_TRUE(policy.solved) << GetParam() << " after " << policy.iterations << " iterations";
  for (const PolicyBranch& b : policy.branches) {
    if (!b.reaches_goal) continue;
    const Belief& last = policy.vertices[static_cast<std::size_t>(b.path.back())].belief;
    for (const Particle& p : last.particles) {
      EXPECT_LE((p.T_WB.translation() - problem.goal.translation()).norm(), problem.goal_position);
      EXPECT_EQ(p.contact.pairs.size(), 3u);
    }
  }
  const PolicyScore s = score(policy, problem.gamma, problem.rho);
  EXPECT_LT(s.us, 1.0);
  EXPECT_GT(s.contact_share, 0.0);
  EXPECT_LE(s.final_spread, problem.goal_position);
  // The start belief is free and spread; the policy ends tighter than it started.
  EXPECT_LT(s.final_spread, position_spread(policy.vertices[0].belief));
}

TEST_P(BeliefPlanners, SameSeedSamePolicyWhateverTheThreadCount) {
  const CornerScene scene;
  const auto run = [&] {
    auto planner = make_planner(GetParam());
    planner->setup(scene.problem(GetParam()));
    return planner->solve(Termination::iterations(300));
  };
  Policy one;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = run();
  }
  const Policy many = run();
  ASSERT_EQ(one.vertices.size(), many.vertices.size());
  for (std::size_t i = 0; i < one.vertices.size(); ++i)
    for (std::size_t k = 0; k < one.vertices[i].belief.particles.size(); ++k)
      EXPECT_TRUE(one.vertices[i].belief.particles[k].T_WB.isApprox(many.vertices[i].belief.particles[k].T_WB, 0.0));
}


// A pin of radius 1 mm above a blind round hole of radius 1.6 mm, 5 mm deep, in a plate (a
// tube on a floor): with sigma_0 = 0.5 mm about 60 % of the particles fit and the rest land on
// the plate, so a guarded move down splits the belief by contact state. CERRT rejects such a
// move; ConCERRT plans each sibling.
struct HoleScene {
  static constexpr double kRadius = 1.6, kDepth = 5.0;
  CollisionWorld world{{{make_shape("floor", box({-40, -40, -15}, {40, 40, -kDepth})), Isometry3d::Identity()},
                        {make_shape("plate", geometry::tube(kRadius, 30.0, -kDepth, 0.0, 48)), Isometry3d::Identity()}},
                       0.2};
  PlanningProblem problem() const {
    PlanningProblem p;
    p.world = &world;
    p.body = body_of(make_shape("pin", geometry::cylinder(1.0, -10.0, 10.0, 24)));
    p.rho = p.body.radius();
    p.workspace = Eigen::AlignedBox3d(Vector3d(-20, -20, 0), Vector3d(20, 20, 40));
    p.start = pose({0, 0, 15});
    p.goal = pose({0, 0, 10 - kDepth + 0.2 / 8});
    p.goal_contact = world.contact_state(p.body, p.goal);
    p.noise.sigma_angle = 0.0;
    p.sample_angle = 0.0;
    p.gamma = 0.95;
    p.seed = 3;
    return p;
  }
};

TEST(ConCerrt, SplitsAtTheHoleAndPlansEverySibling) {
  const HoleScene scene;
  const PlanningProblem problem = scene.problem();
  ASSERT_GE(problem.goal_contact.pairs.size(), 1u);  // the pin's end on the hole's bottom
  auto planner = make_planner("concerrt");
  planner->setup(problem);
  const Policy policy = planner->solve(Termination::iterations(3000));
  ASSERT_TRUE(policy.solved) << policy.iterations;
  ASSERT_GE(policy.branches.size(), 2u);  // the main branch and at least one contingency
  // Every split's siblings: distinct contact states, shares in twentieths, together at most 1.
  bool split_on_policy = false;
  for (const PolicyBranch& b : policy.branches) {
    for (int v : b.path) {
      const PolicyVertex& x = policy.vertices[static_cast<std::size_t>(v)];
      if (x.split < 0) continue;
      split_on_policy = true;
      double total = x.reachability;
      for (int s : policy.siblings(v)) {
        const PolicyVertex& y = policy.vertices[static_cast<std::size_t>(s)];
        EXPECT_NE(y.belief.particles[0].contact, x.belief.particles[0].contact);
        EXPECT_EQ(y.parent, x.parent);
        total += y.reachability;
      }
      EXPECT_LE(total, 1.0 + 1e-12);
      EXPECT_NEAR(x.reachability * 20, std::round(x.reachability * 20), 1e-9);
    }
    // Each branch ends at the goal (every particle in the hole, on its bottom) or joins a belief.
    const Belief& last = policy.vertices[static_cast<std::size_t>(b.path.back())].belief;
    if (b.reaches_goal) EXPECT_TRUE(at_goal(problem, last));
    else EXPECT_GE(b.joins, 0);
  }
  EXPECT_TRUE(split_on_policy);
  const PolicyScore s = score(policy, problem.gamma, problem.rho);
  EXPECT_LT(s.us, 1.0);
  EXPECT_GT(s.reachability, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Cerrt, BeliefPlanners, ::testing::Values("cerrt", "concerrt"));

// The generated peg of peg_fixture.hpp (0.1 mm clearance, blind countersunk hole) as SPEC 5.8's
// assembly task, sigma_0 = 0.5 mm and 0.5 deg, N = 20, gamma 0.95: CERRT and ConCERRT reach the
// goal (every particle within 1 mm and 1 deg of the assembled pose and in its contact state) with
// US < 1 within 40 iterations on at least 4 of seeds 1-5 (deterministic: iterations, not time;
// both miss seed 4, whose 40 iterations land no goal-directed guarded move). Without the
// compliant actions (actions.hpp) no belief reaches the bore, and before the contact-cone yield
// and the guarded move past its target CERRT solved no seed (its particles ended in two contact
// states). The 20-seed table in 10 s: docs/performance.md (planners).
TEST_P(BeliefPlanners, GeneratedPegWithPoint1mmClearance) {
  const geometry::Assembly assembly = generated_peg_assembly();
  TaskWorld world;
  PlanningProblem problem = assembly_task(assembly, 1, {true, false}, {}, world);
  ASSERT_FALSE(problem.goal_contact.empty());
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    problem.seed = seed;
    auto planner = make_planner(GetParam());
    planner->setup(problem);
    const Policy policy = planner->solve(Termination::iterations(40));
    if (!policy.solved) continue;
    ++solved;
    for (const PolicyBranch& b : policy.branches) {
      const Belief& last = policy.vertices[static_cast<std::size_t>(b.path.back())].belief;
      if (b.reaches_goal) {
        EXPECT_TRUE(at_goal(problem, last));
      } else {
        EXPECT_GE(b.joins, 0);
      }
    }
    const PolicyScore s = score(policy, problem.gamma, problem.rho);
    EXPECT_LE(s.final_spread, problem.goal_position);
    EXPECT_GT(s.contact_share, 0.0);
    EXPECT_LT(s.us, 1.0);
  }
  EXPECT_GE(solved, 4) << GetParam();
}

}  // namespace
}  // namespace asmplan::motion
