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

}  // namespace
}  // namespace asmplan::sequencing
