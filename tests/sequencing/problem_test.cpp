// Constraints (SPEC 4.1) and objectives (SPEC 4.2) against values computed by hand on the
// five-part product of seq_fixtures.hpp.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/errors.hpp"
#include "sequencing/problem.hpp"
#include "reference_evaluator.hpp"
#include "seq_fixtures.hpp"

namespace asmplan::sequencing {
namespace {

using testing::small_product;

AssemblyProblem make(Feasibility feasibility, std::vector<ObjectiveKind> objectives = {ObjectiveKind::difficulty,
                                                                                         ObjectiveKind::efficiency},
                     bool motion = false) {
  return AssemblyProblem(small_product(motion), {feasibility, std::move(objectives)});
}

TEST(Constraints, StrictNeedsOneDirectionFreeFromAllEarlierParts) {
  const auto strict = make(Feasibility::strict);
  const auto pairwise = make(Feasibility::pairwise);
  // b after {base, a}: d0 is free from the base only, d1 from a only.
  EXPECT_EQ(strict.constraints().violations(Order{0, 1, 2, 3, 4}), 1);
  EXPECT_EQ(pairwise.constraints().violations(Order{0, 1, 2, 3, 4}), 0);
  EXPECT_EQ(strict.constraints().violations(Order{0, 2, 1, 3, 4}), 0);
}

TEST(Constraints, CountsEveryViolatedStep) {
  const auto strict = make(Feasibility::strict);
  const auto pairwise = make(Feasibility::pairwise);
  // s1 after s2 (s2 blocks s1), then b after base and a (strict only).
  EXPECT_EQ(strict.constraints().violations(Order{0, 1, 4, 3, 2}), 2);
  EXPECT_EQ(pairwise.constraints().violations(Order{0, 1, 4, 3, 2}), 1);
  // s1 right after the base touches nothing placed (eq. 3).
  PartSet base_only(5);
  base_only.insert(0);
  const StepViolations v = strict.constraints().check(3, base_only);
  EXPECT_TRUE(v.connection);
  EXPECT_FALSE(v.sequence);
  EXPECT_EQ(strict.constraints().violations(Order{0, 3, 2, 1, 4}), 1);
}

TEST(Constraints, InfeasibleOrdersGetAllObjectivesOne) {
  const auto strict = make(Feasibility::strict);
  const Evaluation e = strict.evaluate(Order{0, 1, 4, 3, 2});
  EXPECT_EQ(e.violation, 2.0);
  EXPECT_EQ(e.f, (std::vector<double>{1.0, 1.0}));
}

TEST(Constraints, StrictWithoutRemovalMasksFallsBackToPairwiseWithAWarning) {
  auto rs = small_product();
  rs.removal.clear();
  const AssemblyProblem problem(rs, {Feasibility::strict, {ObjectiveKind::difficulty}});
  EXPECT_EQ(problem.constraints().sequence_feasibility(), Feasibility::pairwise);
  ASSERT_EQ(problem.warnings().size(), 1U);
  EXPECT_NE(problem.warnings()[0].find("pairwise"), std::string::npos);
  EXPECT_EQ(problem.constraints().violations(Order{0, 1, 2, 3, 4}), 0);
}

TEST(Constraints, MasksThatDisagreeWithTheFreeMatrixAreReported) {
  auto rs = small_product();
  rs.free(4, 3) = 1;  // the masks say s2 blocks s1 completely
  const AssemblyProblem problem(rs, {Feasibility::strict, {ObjectiveKind::difficulty}});
  ASSERT_EQ(problem.warnings().size(), 1U);
  EXPECT_NE(problem.warnings()[0].find("\"s1\" w.r.t. \"s2\""), std::string::npos);
}

TEST(Constraints, MotionFeasibilityStrictAndPairwise) {
  const auto strict = make(Feasibility::strict, {ObjectiveKind::difficulty}, true);
  const auto pairwise = make(Feasibility::pairwise, {ObjectiveKind::difficulty}, true);
  ASSERT_TRUE(strict.constraints().has_motion());
  EXPECT_EQ(strict.constraints().motion_feasibility(), Feasibility::strict);
  // a after {base, b}: its first set is infeasible with b, its second with the base.
  PartSet earlier(5);
  earlier.insert(0);
  earlier.insert(2);
  EXPECT_TRUE(strict.constraints().check(1, earlier).motion);
  EXPECT_FALSE(pairwise.constraints().check(1, earlier).motion);
  EXPECT_EQ(strict.constraints().violations(Order{0, 2, 1, 3, 4}), 1);
  EXPECT_EQ(pairwise.constraints().violations(Order{0, 2, 1, 3, 4}), 0);
}

TEST(Objectives, DifficultyIsTheLargestSummedDocOfOneStep) {
  const auto p = make(Feasibility::pairwise);
  const auto& f = p.objective_functions();
  // (0,1,2,3,4): steps 5, 5+8, 10, 10+8 -> H = 18; (0,4,3,2,1): 10, 8, 5+10, 5+8 -> H = 15.
  EXPECT_EQ(f.max_constraint(Order{0, 1, 2, 3, 4}), 18);
  EXPECT_EQ(f.max_constraint(Order{0, 4, 3, 2, 1}), 15);
  EXPECT_DOUBLE_EQ(f.difficulty(Order{0, 1, 2, 3, 4}), 18.0 / (12.0 * 4));
  EXPECT_DOUBLE_EQ(f.difficulty(Order{0, 4, 3, 2, 1}), 15.0 / 48.0);
}

TEST(Objectives, EfficiencyCountsLabelChangesAndTravel) {
  const auto p = make(Feasibility::pairwise);
  const auto& f = p.objective_functions();
  // Labels plate, g, g, screw, screw: two changes; plate, g, screw, g, screw: four.
  EXPECT_EQ(f.task_changes(Order{0, 1, 2, 3, 4}), 2);
  EXPECT_EQ(f.task_changes(Order{0, 1, 4, 2, 3}), 4);
  // Path 10 + 10 + 10 + |(0,-10,10)|; D_max = |(10,10,-10)| between b and s2.
  EXPECT_DOUBLE_EQ(f.travel(Order{0, 1, 2, 3, 4}), 30.0 + std::sqrt(200.0));
  EXPECT_DOUBLE_EQ(f.max_distance(), std::sqrt(300.0));
  EXPECT_DOUBLE_EQ(f.efficiency(Order{0, 1, 2, 3, 4}), (2.0 / 4 + (30.0 + std::sqrt(200.0)) / (5 * std::sqrt(300.0))) / 2);
  EXPECT_DOUBLE_EQ(f.efficiency(Order{0, 2, 1, 3, 4}),
                   (2.0 / 4 + (10.0 + 3 * std::sqrt(200.0)) / (5 * std::sqrt(300.0))) / 2);
}

TEST(Objectives, EvaluateReturnsTheSelectedObjectivesInCanonicalOrder) {
  const auto p = make(Feasibility::strict, parse_objectives("e,d"));
  const Order order{0, 2, 1, 3, 4};
  const Evaluation e = p.evaluate(order);
  EXPECT_EQ(e.violation, 0.0);
  ASSERT_EQ(e.f.size(), 2U);
  EXPECT_DOUBLE_EQ(e.f[0], 18.0 / 48.0);
  EXPECT_DOUBLE_EQ(e.f[1], p.objective_functions().efficiency(order));
}

TEST(Objectives, UncertaintyLooksUpTheSubassemblyOfEachStep) {
  const auto p = make(Feasibility::pairwise, {ObjectiveKind::uncertainty}, true);
  const auto& f = p.objective_functions();
  ASSERT_TRUE(f.has_uncertainty());
  // pick / 4: 9/4 in all; transport / 1: 4; assembly / 8 per step.
  // (0,2,1,3,4): {} 1, b|{0} 3, a|{0,2} 4, s1|{2} 2, s2|{0,3} 2 -> 12/8.
  EXPECT_DOUBLE_EQ(f.uncertainty(Order{0, 2, 1, 3, 4}), (2.25 + 4.0 + 1.5) / 15.0);
  // (0,1,2,3,4): 1, a|{0} 2, b|{0,1} 1, s1|{2} 2, s2|{0,3} 2 -> 8/8.
  EXPECT_DOUBLE_EQ(f.uncertainty(Order{0, 1, 2, 3, 4}), (2.25 + 4.0 + 1.0) / 15.0);
  // (0,4,3,2,1): 1, s2|{0} 8, s1|{} no entry -> 1 (worst), b|{0} 3, a|{0,2} 4 -> 1/8 + 1 + 1 + 3/8 + 4/8.
  EXPECT_DOUBLE_EQ(f.uncertainty(Order{0, 4, 3, 2, 1}), (2.25 + 4.0 + 3.0) / 15.0);
}

TEST(Objectives, UncertaintyTakesTheTransportOfTheSubassemblysEntry) {
  // SPEC 5.8: the transport ends at the assembly task's pre-insertion pose, so its score is per
  // subassembly entry (relations.json v2) when given, else the part's. a|{0}: transport 3;
  // s2|{0,3}: transport 2; every other entry has none. transport_max = max(0, 1, 1, 1, 1, 3, 2) = 3.
  relations::RelationSet rs = testing::small_product(true);
  rs.motion->uncertainty[1].assembly[0].transport = 3.0;
  rs.motion->uncertainty[4].assembly[0].transport = 2.0;
  const AssemblyProblem p(rs, {Feasibility::pairwise, {ObjectiveKind::uncertainty}});
  const auto& f = p.objective_functions();
  // pick / 4: 9/4 in all; assembly / 8 as in UncertaintyLooksUpTheSubassemblyOfEachStep.
  // (0,2,1,3,4) transport: 0 (base's 0), b|{0} 1, a|{0,2} 1, s1|{2} 1, s2|{0,3} 2 -> 5/3.
  EXPECT_DOUBLE_EQ(f.uncertainty(Order{0, 2, 1, 3, 4}), (2.25 + 5.0 / 3.0 + 1.5) / 15.0);
  // (0,1,2,3,4): 0, a|{0} 3, b|{0,1} 1, s1 1, s2|{0,3} 2 -> 7/3.
  EXPECT_DOUBLE_EQ(f.uncertainty(Order{0, 1, 2, 3, 4}), (2.25 + 7.0 / 3.0 + 1.0) / 15.0);
  // (0,4,3,2,1): 0, s2|{0} 1, s1|{} no entry: the part's 1, b|{0} 1, a|{0,2} 1 -> 4/3.
  EXPECT_DOUBLE_EQ(f.uncertainty(Order{0, 4, 3, 2, 1}), (2.25 + 4.0 / 3.0 + 3.0) / 15.0);
  // The reference evaluator (written apart from Objectives) agrees.
  EXPECT_DOUBLE_EQ(testing::reference_uncertainty(rs, {0, 1, 2, 3, 4}), (2.25 + 7.0 / 3.0 + 1.0) / 15.0);
}

TEST(Objectives, ParseObjectives) {
  EXPECT_EQ(parse_objectives("d,e,u"), (std::vector{ObjectiveKind::difficulty, ObjectiveKind::efficiency, ObjectiveKind::uncertainty}));
  EXPECT_EQ(parse_objectives("efficiency"), (std::vector{ObjectiveKind::efficiency}));
  EXPECT_THROW(parse_objectives(""), InputError);
  EXPECT_THROW(parse_objectives("d,x"), InputError);
  EXPECT_THROW(parse_objectives("d,d"), InputError);
  EXPECT_THROW(parse_objectives("d,"), InputError);
}

TEST(Problem, UncertaintyWithoutDataIsAnInputError) {
  EXPECT_THROW(make(Feasibility::strict, {ObjectiveKind::uncertainty}), InputError);
  EXPECT_THROW(make(Feasibility::strict, {}), InputError);
}

TEST(Problem, BetterSolutionOrdersBySumThenMax) {
  const Evaluation a{{0.25, 0.5}, 0}, b{{0.375, 0.375}, 0}, c{{0.125, 0.5}, 0}, bad{{1, 1}, 1}, worse{{1, 1}, 2};
  EXPECT_TRUE(better_solution(b, a));  // same sum 0.75, smaller max
  EXPECT_FALSE(better_solution(a, b));
  EXPECT_TRUE(better_solution(c, b));  // smaller sum
  EXPECT_TRUE(better_solution(a, bad));
  EXPECT_TRUE(better_solution(bad, worse));
  EXPECT_FALSE(better_solution(bad, a));
}

}  // namespace
}  // namespace asmplan::sequencing
