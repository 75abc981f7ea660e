// asm-sequence (the built binary) on relations.json files of 9- and 10-part products against
// exhaustive enumeration by the reference evaluator (reference_evaluator.hpp, SPEC 4 in plain
// loops): the plan's order must be available by SPEC 4.1, its objectives the enumerated best, and
// pareto.csv the enumerated front, with a trial budget a tenth of the order count or less. A wrong
// rule anywhere between the file and the plan (reading, constraints, objectives, trials, output)
// shows here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "relations/relations_io.hpp"
#include "random_product.hpp"
#include "reference_evaluator.hpp"
#include "tests/apps/cli_harness.hpp"

namespace asmplan::sequencing {
namespace {

using cli_testing::Result;
using cli_testing::slurp;

using testing::same_objectives;
using testing::sum_of;

class SequenceCliOracle : public cli_testing::CliHarness {
 protected:
  SequenceCliOracle() : CliHarness(cli_testing::tool("asm-sequence"), "seq-oracle") {}
};

TEST_F(SequenceCliOracle, PlanAndFrontAreTheEnumeratedOnesOfNineAndTenPartProducts) {
  std::mt19937_64 rng(31);
  int checked = 0;
  for (int attempt = 0; checked < 2 && attempt < 40; ++attempt) {
    const int n = 9 + checked;
    const relations::RelationSet rs = testing::random_product(n, rng);
    const testing::Enumeration truth = testing::enumerate_by_reference(rs, {}, [](const auto&, const auto&) {});
    if (!truth.any_available()) continue;
    const std::string where = std::to_string(n) + " parts, attempt " + std::to_string(attempt);
    // 9 parts: 4 x 16 x 60 = 3,840 evaluations for 40,320 orders; 10 parts: 8 x 24 x 180 = 34,560 for 362,880.
    const std::string budget = n == 9 ? "--trials 4 --population 16 --generations 60" : "--trials 8 --population 24 --generations 180";
    input("relations.json", relations::to_json(rs).dump());
    const Result r = run("relations.json -o plan.json --pareto pareto.csv --threads 2 --seed 3 " + budget);
    ASSERT_EQ(r.exit_code, 0) << where << ": " << r.err;

    const auto plan = nlohmann::json::parse(slurp(work("plan.json")));
    ASSERT_TRUE(plan["available"].get<bool>()) << where;
    std::vector<int> order;
    for (const auto& name : plan["order"])
      for (const auto& p : rs.parts)
        if (p.name == name.get<std::string>()) order.push_back(p.index);
    ASSERT_EQ(order.size(), static_cast<std::size_t>(n)) << where;
    const auto reference = testing::reference_evaluate(rs, order, {});
    EXPECT_EQ(reference.violations, 0) << where << ": the plan's order breaks SPEC 4.1";
    EXPECT_TRUE(same_objectives(reference.f, truth.best)) << where << ": plan sum " << sum_of(reference.f) << ", enumerated best " << sum_of(truth.best);
    EXPECT_NEAR(plan["objectives"]["difficulty"].get<double>(), truth.best[0], 1e-12) << where;
    EXPECT_NEAR(plan["objectives"]["efficiency"].get<double>(), truth.best[1], 1e-12) << where;

    // pareto.csv: order,difficulty,efficiency; the same points as the enumerated front.
    std::istringstream csv(slurp(work("pareto.csv")));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "order,difficulty,efficiency");
    std::vector<std::vector<double>> found;
    while (std::getline(csv, line)) {
      const auto first = line.find(','), second = line.find(',', first + 1);
      found.push_back({std::stod(line.substr(first + 1, second - first - 1)), std::stod(line.substr(second + 1))});
    }
    EXPECT_EQ(found.size(), truth.front.size()) << where;
    for (const auto& f : truth.front)
      EXPECT_TRUE(std::any_of(found.begin(), found.end(), [&](const auto& g) { return same_objectives(f, g); }))
          << where << ": enumerated Pareto point (" << f[0] << ", " << f[1] << ") missing from pareto.csv";
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

/// An uncertainty section for `rs` (docs/formats.md, `motion.uncertainty`) without motion sets:
/// per part an entry for every subset of its first three contact neighbours, scores drawn from
/// (0.05, 1], pick and transport 1 (as Algorithm 2 writes them today).
void add_uncertainty(relations::RelationSet& rs, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> score(0.05, 1.0);
  const auto n = static_cast<std::size_t>(rs.size());
  relations::MotionData motion;
  for (int k = 0; k < rs.size(); ++k) {
    std::vector<int> context;
    for (int i = 0; i < rs.size() && context.size() < 3; ++i)
      if (rs.contact(i, k) == 1) context.push_back(i);
    relations::MotionData::Scores scores;
    for (std::uint64_t subset = 0; subset < (std::uint64_t{1} << context.size()); ++subset) {
      relations::PartMask with((n + 63) / 64, 0);
      for (std::size_t j = 0; j < context.size(); ++j)
        if ((subset >> j) & 1U) with[0] |= std::uint64_t{1} << context[j];
      scores.assembly.push_back({with, score(rng), std::nullopt});
    }
    motion.uncertainty.push_back(std::move(scores));
  }
  rs.motion = std::move(motion);
}

/// pareto.csv's rows as objective vectors (the order column dropped).
std::vector<std::vector<double>> front_of(const std::string& csv_text) {
  std::istringstream csv(csv_text);
  std::string line;
  std::getline(csv, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> f;
    for (std::size_t at = line.find(','); at != std::string::npos; at = line.find(',', at + 1)) f.push_back(std::stod(line.substr(at + 1)));
    rows.push_back(std::move(f));
  }
  return rows;
}

// Why the chainsaw's front is one point (docs/performance.md): f_d is the same for all its
// available orders and f_u is 1 for every order when every US is 1, so f_e alone ranks them. When
// the scores differ, f_u and f_e conflict and the front has several points; asm-sequence's
// pareto.csv must be exactly the enumerated one then too.
TEST_F(SequenceCliOracle, ThreeObjectiveFrontOfSeveralPointsIsTheEnumeratedOne) {
  std::mt19937_64 rng(47);
  int checked = 0;
  for (int attempt = 0; checked < 2 && attempt < 40; ++attempt) {
    relations::RelationSet rs = testing::random_product(9, rng);
    add_uncertainty(rs, rng);
    testing::ReferenceOptions three;
    three.uncertainty = true;
    const testing::Enumeration truth = testing::enumerate_by_reference(rs, three, [](const auto&, const auto&) {});
    // Several points, but few enough that a budget under half the order count finds them all.
    if (truth.front.size() < 2 || truth.front.size() > 8) continue;
    const std::string where = "attempt " + std::to_string(attempt) + ", " + std::to_string(truth.front.size()) + " points";
    input("relations.json", relations::to_json(rs).dump());
    // 8 x 24 x 100 = 19,200 evaluations for 40,320 orders.
    const Result r = run("relations.json --objectives d,e,u -o plan.json --pareto pareto.csv --threads 2 --seed 3 "
                         "--trials 8 --population 24 --generations 100");
    ASSERT_EQ(r.exit_code, 0) << where << ": " << r.err;
    const std::string csv = slurp(work("pareto.csv"));
    EXPECT_THAT(csv, ::testing::StartsWith("order,difficulty,efficiency,uncertainty\n"));
    const std::vector<std::vector<double>> found = front_of(csv);
    EXPECT_EQ(found.size(), truth.front.size()) << where << "\n" << csv;
    for (const auto& f : truth.front)
      EXPECT_TRUE(std::any_of(found.begin(), found.end(), [&](const auto& g) { return same_objectives(f, g); }))
          << where << ": enumerated Pareto point (" << f[0] << ", " << f[1] << ", " << f[2] << ") missing from pareto.csv";
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

}  // namespace
}  // namespace asmplan::sequencing
