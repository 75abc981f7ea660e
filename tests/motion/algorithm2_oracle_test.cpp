// The whole chain on a 5-part product: relations (asm-relations' analysis), the motion section
// (Algorithm 2), and asm-sequence's optimiser with f_d, f_e, f_u under eq. 1-3; the best order
// the trials find must be the best of all 4! orders after the base (enumerated).
#include <gtest/gtest.h>


#include "motion/algorithm2.hpp"
#include "relations/analyze.hpp"
#include "relations/part_graph.hpp"
#include "sequencing/problem.hpp"
#include "sequencing/trials.hpp"
#include "algorithm2_fixtures.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

/// B the base plate; P a block under the cap C, which rests on the post Q; R a block aside. C is
/// 30 mm thick: the gripper's 40 mm pads, centred on the contacts, pinch a thinner plate lying in
/// its tray only by reaching into the tray floor (SPEC 5.8: the grasp must be feasible at pick).
geometry::Assembly capped_product() {
  geometry::Assembly a;
  a.parts = {testing::box_part("B", {-50, -50, -10}, {50, 50, 0}), testing::box_part("P", {-10, -10, 0}, {10, 10, 20}),
             testing::box_part("Q", {20, -10, 0}, {30, 10, 40}), testing::box_part("C", {-30, -20, 40}, {30, 20, 70}),
             testing::box_part("R", {-45, -10, 0}, {-30, 10, 15})};
  a.parts[0].is_base = true;
  return a;
}

constexpr int kB = 0;

TEST(Algorithm2Oracle, TrialsFindTheEnumeratedBestOrderWithThreeObjectives) {
  const geometry::Assembly assembly = capped_product();
  relations::RelationSet rs = relations::analyze(assembly, {});
  const Algorithm2Result r = run_algorithm2(assembly, rs, default_cell(assembly), testing::quick_options(2));
  rs.motion = r.motion;

  const sequencing::AssemblyProblem problem(
      rs, {sequencing::Feasibility::strict,
           {sequencing::ObjectiveKind::difficulty, sequencing::ObjectiveKind::efficiency,
            sequencing::ObjectiveKind::uncertainty}});
  ASSERT_TRUE(problem.constraints().has_motion());
  // Enumeration: the base first (SPEC 4.1), every order of the other four.
  sequencing::Order rest = {1, 2, 3, 4}, best_order;
  sequencing::Evaluation best;
  int available = 0;
  do {
    sequencing::Order order = {kB};
    order.insert(order.end(), rest.begin(), rest.end());
    const sequencing::Evaluation e = problem.evaluate(order);
    available += e.violation <= 0.0 ? 1 : 0;
    if (best_order.empty() || sequencing::better_solution(e, best)) best = e, best_order = order;
  } while (std::next_permutation(rest.begin(), rest.end()));
  ASSERT_LE(best.violation, 0.0);
  // C touches only Q (eq. 3: Q first) and P slides in sideways under C (its removal directions).
  // P is taken from above, where the cap meets the fingers once it is in place, or from the side
  // by a tilted grasp whose palm (170 mm across the closing direction) spans the post Q: every
  // grasp class of P is blocked by C or by Q, and Q precedes C, so P precedes C. With P, Q and R
  // in, C comes last: the 3! orders of P, Q, R. R, beside the cap, is also taken with C in place:
  // from above and 22.5 deg off vertical, leaning away from C, its fingertips 1 mm short of B (the
  // fingertip depth against a neighbour, motion/grasps): R comes last after P, Q, C as well, 2 more.
  ASSERT_FALSE(r.grasps[1].empty());
  for (const GraspClass& g : r.grasps[1]) EXPECT_NE(g.blockers[0] & ((1u << 3) | (1u << 2)), 0u);
  bool r_with_c = false;
  for (const GraspClass& g : r.grasps[4]) r_with_c = r_with_c || (g.blockers[0] & (1u << 3)) == 0;
  EXPECT_TRUE(r_with_c);
  EXPECT_EQ(available, 6 + 2);

  sequencing::TrialOptions trials;
  trials.trials = 8;
  trials.generations = 40;
  trials.population = 20;
  const sequencing::TrialsResult result = sequencing::run_trials(problem, relations::build_part_graph(rs), trials);
  const sequencing::TrialBest& found = result.overall_best();
  ASSERT_TRUE(found.available());
  ASSERT_EQ(found.e.f.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(found.e.f[j], best.f[j], 1e-12) << "objective " << j;
  EXPECT_FALSE(sequencing::better_solution(best, found.e));
}

}  // namespace
}  // namespace asmplan::motion
