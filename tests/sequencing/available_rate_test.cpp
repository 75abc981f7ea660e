// The table "available rate x algorithm x init" in its CI size (100 trials per cell, 500
// generations, population 92) on the 14-part chainsaw-like fixture; the benchmark runs 1000.
// Goal of issue 4: NSGA-III with CCGI at 100 % available.
#include <gtest/gtest.h>

#include <cstdio>

#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "sequencing/trials.hpp"

namespace asmplan::sequencing {
namespace {

TEST(AvailableRate, TableOverAlgorithmsAndInits) {
  const auto rs = relations::read_relations(ASMPLAN_SOURCE_DIR "/tests/data/chainsaw_like_relations.json");
  const AssemblyProblem problem(rs, {});
  const auto graph = relations::build_part_graph(rs);
  TrialOptions options;
  options.trials = 100;
  options.generations = 500;
  double nsga3_ccgi = 0.0;
  std::printf("available rate over %zu trials | ccgi    | random\n", options.trials);
  for (Algorithm algorithm : {Algorithm::nsga3, Algorithm::nsga2, Algorithm::mopso}) {
    options.algorithm = algorithm;
    double rates[2] = {};
    for (Init init : {Init::ccgi, Init::random}) {
      options.init = init;
      rates[init == Init::ccgi ? 0 : 1] = run_trials(problem, graph, options).available_rate();
    }
    std::printf("%-30s | %5.1f %% | %5.1f %%\n", to_string(algorithm), 100 * rates[0], 100 * rates[1]);
    if (algorithm == Algorithm::nsga3) nsga3_ccgi = rates[0];
  }
  EXPECT_EQ(nsga3_ccgi, 1.0);
}

}  // namespace
}  // namespace asmplan::sequencing
