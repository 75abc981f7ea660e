// Trials, determinism across thread counts, availability analysis and the plan outputs.
#include <gtest/gtest.h>

#include <set>

#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "sequencing/availability.hpp"
#include "sequencing/plan.hpp"
#include "sequencing/trials.hpp"
#include "seq_fixtures.hpp"

namespace asmplan::sequencing {
namespace {

using testing::small_product;

relations::RelationSet chainsaw_like() {
  return relations::read_relations(ASMPLAN_SOURCE_DIR "/tests/data/chainsaw_like_relations.json");
}

std::string plan_text(const relations::RelationSet& rs, TrialOptions options) {
  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  const auto result = run_trials(problem, graph, options);
  return plan_json(problem, graph, options, result, "x.json").dump(2) + pareto_csv(problem, result);
}

TEST(Trials, SeedsDifferPerTrialAndRun) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed = 0; seed < 4; ++seed)
    for (std::size_t t = 0; t < 1000; ++t) seeds.insert(trial_seed(seed, t));
  EXPECT_EQ(seeds.size(), 4000U);
}

TEST(Trials, ResultsDoNotDependOnTheThreadCount) {
  TrialOptions options;
  options.trials = 12;
  options.generations = 60;
  for (Algorithm algorithm : {Algorithm::nsga3, Algorithm::nsga2, Algorithm::mopso}) {
    options.algorithm = algorithm;
    options.threads = 1;
    const std::string one = plan_text(chainsaw_like(), options);
    options.threads = 2;
    EXPECT_EQ(plan_text(chainsaw_like(), options), one) << to_string(algorithm);
  }
}

TEST(Trials, ChainsawLikeProductIsAlwaysSolvedByNsga3WithCcgi) {
  const auto rs = chainsaw_like();
  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  TrialOptions options;
  options.trials = 20;
  options.generations = 100;
  const auto result = run_trials(problem, graph, options);
  EXPECT_EQ(result.available_trials(), 20U);
  // The documented precedences of the fixture: motor before gear before chain before cover before
  // its screws; handle before its bolt before its nut; motor before housing before its screws.
  const Order& order = result.overall_best().order;
  auto at = [&](const std::string& name) {
    for (std::size_t p = 0; p < order.size(); ++p)
      if (rs.parts[static_cast<std::size_t>(order[p])].name == name) return p;
    return order.size();
  };
  for (auto [first, then] : std::vector<std::pair<std::string, std::string>>{
           {"motor", "gear"}, {"gear", "chain"}, {"bar", "chain"}, {"chain", "cover"}, {"cover", "cover_screw_1"},
           {"cover", "cover_screw_2"}, {"handle", "handle_bolt"}, {"handle_bolt", "handle_nut"}, {"motor", "housing"},
           {"housing", "housing_screw_1"}, {"housing", "housing_screw_2"}})
    EXPECT_LT(at(first), at(then)) << first << " before " << then;
}

TEST(Trials, ImpossibleOptionsAreInputErrors) {
  const auto rs = small_product();
  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  TrialOptions options;
  options.trials = 0;
  EXPECT_THROW(run_trials(problem, graph, options), InputError);
  options.trials = 1;
  options.population = 3;
  EXPECT_THROW(run_trials(problem, graph, options), InputError);
}

TEST(Trials, ProgressIsReportedEveryFivePercent) {
  const auto rs = small_product();
  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  TrialOptions options;
  options.trials = 40;
  options.generations = 5;
  std::vector<std::size_t> reported;
  options.progress = [&](std::size_t done, std::size_t available) {
    reported.push_back(done);
    EXPECT_LE(available, done);
  };
  run_trials(problem, graph, options);
  std::sort(reported.begin(), reported.end());
  std::vector<std::size_t> expected;
  for (std::size_t d = 2; d <= 40; d += 2) expected.push_back(d);
  EXPECT_EQ(reported, expected);
}

TEST(ParetoArchive, KeepsDistinctNonDominatedOrders) {
  ParetoArchive archive;
  EXPECT_TRUE(archive.offer({0, 1, 2}, {{0.5, 0.5}, 0}));
  EXPECT_FALSE(archive.offer({0, 1, 2}, {{0.5, 0.5}, 0}));  // duplicate
  EXPECT_TRUE(archive.offer({0, 2, 1}, {{0.5, 0.5}, 0}));   // same objectives, other order
  EXPECT_FALSE(archive.offer({0, 3, 1}, {{0.6, 0.5}, 0}));  // dominated
  EXPECT_TRUE(archive.offer({0, 3, 2}, {{0.2, 0.9}, 0}));
  EXPECT_TRUE(archive.offer({0, 4, 2}, {{0.4, 0.4}, 0}));   // dominates the first two
  const auto sorted = archive.sorted();
  ASSERT_EQ(sorted.size(), 2U);
  EXPECT_EQ(sorted[0].x, (Order{0, 3, 2}));
  EXPECT_EQ(sorted[1].x, (Order{0, 4, 2}));
}

TEST(Availability, IsolatedPartIsACulprit) {
  auto rs = small_product();
  rs.contact.row(4).setZero();  // s2 touches nothing
  rs.contact.col(4).setZero();
  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  const auto report = analyse_availability(problem, graph);
  ASSERT_TRUE(report.exists.has_value());
  EXPECT_FALSE(*report.exists);
  ASSERT_EQ(report.culprits.size(), 1U);
  EXPECT_EQ(report.culprits[0].part, 4);
  EXPECT_NE(report.culprits[0].reason.find("not connected"), std::string::npos);

  TrialOptions options;
  options.trials = 4;
  options.generations = 10;
  const auto result = run_trials(problem, graph, options);
  EXPECT_EQ(result.available_trials(), 0U);
  const auto plan = plan_json(problem, graph, options, result, "isolated.json");
  EXPECT_FALSE(plan["available"].get<bool>());
  EXPECT_EQ(plan["available_order_exists"], false);
  ASSERT_EQ(plan["culprits"].size(), 1U);
  EXPECT_EQ(plan["culprits"][0]["part"], "s2");
  EXPECT_EQ(plan["objectives"]["difficulty"], 1.0);
}

TEST(Availability, PrecedenceCycleNamesBothParts) {
  auto rs = small_product();
  // s1 and s2 each block the other completely: whichever comes second cannot be inserted.
  rs.removal[4].free_mask[3] = {0};
  rs.free(3, 4) = 0;
  const AssemblyProblem problem(rs, {});
  const auto report = analyse_availability(problem, relations::build_part_graph(rs));
  ASSERT_TRUE(report.exists.has_value());
  EXPECT_FALSE(*report.exists);
  ASSERT_EQ(report.culprits.size(), 2U);
  EXPECT_EQ(report.culprits[0].part, 3);
  EXPECT_EQ(report.culprits[1].part, 4);
  EXPECT_NE(report.culprits[0].reason.find("precedence cycle"), std::string::npos);
}

TEST(Availability, PartBlockedEverywhereIsNamed) {
  auto rs = small_product();
  rs.removal[3].free_mask[2] = {0};  // s1 touches only b and s2; s2 already blocks it
  rs.free(2, 3) = 0;
  const AssemblyProblem problem(rs, {});
  const auto report = analyse_availability(problem, relations::build_part_graph(rs));
  ASSERT_EQ(report.culprits.size(), 1U);
  EXPECT_EQ(report.culprits[0].part, 3);
  EXPECT_NE(report.culprits[0].reason.find("cannot be placed after any set"), std::string::npos);
}

TEST(Plan, StepsNameInsertionDirectionAndTouchedParts) {
  const auto rs = small_product();
  const Order order{0, 2, 1, 3, 4};
  EXPECT_FALSE(insertion_direction(rs, order, 0));
  // b after the base: d0 = +z is the one free direction, inserted along -z.
  EXPECT_EQ(*insertion_direction(rs, order, 1), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(*insertion_direction(rs, order, 2), Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(insertion_direction(rs, Order{0, 1, 2, 3, 4}, 2));  // only pairwise feasible

  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  TrialOptions options;
  options.trials = 3;
  options.generations = 20;
  const auto result = run_trials(problem, graph, options);
  const auto plan = plan_json(problem, graph, options, result, "small.json");
  EXPECT_EQ(plan["format"], "asmplan.plan");
  EXPECT_EQ(plan["version"], 2);
  EXPECT_TRUE(plan["available"].get<bool>());
  EXPECT_EQ(plan["order"].size(), 5U);
  EXPECT_EQ(plan["order"][0], "base");
  EXPECT_TRUE(plan["objectives"]["uncertainty"].is_null());
  EXPECT_EQ(plan["feasibility"], "strict");
  ASSERT_EQ(plan["steps"].size(), 5U);
  EXPECT_TRUE(plan["steps"][0]["insertion"].is_null());
  for (std::size_t p = 1; p < 5; ++p) {
    EXPECT_FALSE(plan["steps"][p]["touches"].empty());
    EXPECT_EQ(plan["steps"][p]["insertion"].size(), 3U);
    EXPECT_TRUE(plan["steps"][p]["motion"].is_null());  // no motion section
  }
  EXPECT_EQ(plan["statistics"]["difficulty"]["std"], 0.0);
  const std::string csv = pareto_csv(problem, result);
  EXPECT_EQ(csv.rfind("order,difficulty,efficiency\nbase ", 0), 0U) << csv;
}

TEST(Plan, AStepComesInTheWayItsMotionSetWasPlanned) {
  // Part 1 (b) is removable along +z only, so the relations say "inserted along -z"; a motion set
  // planned from the other side (a part free both ways, Algorithm 2) records +z, and the step says so.
  auto rs = small_product();
  const auto n = static_cast<Eigen::Index>(rs.parts.size());
  relations::MotionData motion;
  motion.feasible = relations::IntMatrix::Ones(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    motion.set_masks.push_back({relations::PartMask{(std::uint64_t{1} << n) - 1}});
    motion.set_details.push_back({relations::MotionData::SetDetail{}});
  }
  motion.set_details[1][0].insertion = Eigen::Vector3d::UnitZ();
  rs.motion = motion;
  const AssemblyProblem problem(rs, {});
  const nlohmann::json steps = plan_steps_json(problem, Order{0, 2, 1, 3, 4});
  EXPECT_EQ(steps[2]["insertion"], nlohmann::json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(steps[1]["insertion"], nlohmann::json::array({0.0, 0.0, -1.0}));  // no recorded way: the relations'
  EXPECT_EQ(steps[2]["motion"]["set"], 0);
}

}  // namespace
}  // namespace asmplan::sequencing
