// asm-sequence: optimised assembly orders from a relations.json (SPEC 4, issue 4).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "apps/cli.hpp"
#include "apps/inputs.hpp"
#include "apps/trial_limits.hpp"
#include "geometry/errors.hpp"
#include "parallel/checkpoint.hpp"
#include "parallel/jobs.hpp"
#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "sequencing/plan.hpp"
#include "sequencing/trials.hpp"

namespace {

using namespace asmplan;
using namespace asmplan::sequencing;
using cli::kMaxEvaluationsPerTrial;
using cli::kMaxGenerations;
using cli::kMaxPopulation;
using cli::kMaxTrials;

Algorithm parse_algorithm(const std::string& text) {
  if (text == "nsga3") return Algorithm::nsga3;
  if (text == "nsga2") return Algorithm::nsga2;
  if (text == "mopso") return Algorithm::mopso;
  throw InputError("--algorithm: unknown algorithm \"" + text + "\", expected nsga3, nsga2 or mopso");
}

Init parse_init(const std::string& text) {
  if (text == "ccgi") return Init::ccgi;
  if (text == "random") return Init::random;
  throw InputError("--init: unknown initialisation \"" + text + "\", expected ccgi or random");
}

Feasibility parse_feasibility(const std::string& text) {
  if (text == "strict") return Feasibility::strict;
  if (text == "pairwise") return Feasibility::pairwise;
  throw InputError("--feasibility: unknown mode \"" + text + "\", expected strict or pairwise");
}

/// The bound no single option carries: one trial's evaluations.
void check_evaluations(const TrialOptions& options) {
  if (options.generations * options.population > kMaxEvaluationsPerTrial)
    throw InputError("--generations x --population is " + std::to_string(options.generations * options.population) +
                     " evaluations per trial, more than " + std::to_string(kMaxEvaluationsPerTrial) + " (one trial would run for hours)");
}

/// `what`: empty for the run itself, "--compare-algorithms nsga2: " for a comparison run.
void print_progress(const std::string& what, std::size_t done, std::size_t total, std::size_t available) {
  cli::print_trial_progress("asm-sequence: " + what, done, total, available);
}

/// Every algorithm run with `options` otherwise unchanged, in a fixed order; the run already made
/// (`options.algorithm`, `result`) is reused, so its row is the plan's available rate.
std::vector<std::pair<Algorithm, TrialsResult>> compare_algorithms(const AssemblyProblem& problem,
                                                                   const relations::PartGraph& graph,
                                                                   const TrialOptions& options, const TrialsResult& result) {
  std::vector<std::pair<Algorithm, TrialsResult>> runs;
  for (const Algorithm algorithm : {Algorithm::nsga3, Algorithm::nsga2, Algorithm::mopso}) {
    if (algorithm == options.algorithm) {
      runs.emplace_back(algorithm, result);
      continue;
    }
    TrialOptions other = options;
    other.algorithm = algorithm;
    const std::string what = std::string("--compare-algorithms ") + to_string(algorithm) + ": ";
    other.progress = [&](std::size_t done, std::size_t available) { print_progress(what, done, options.trials, available); };
    runs.emplace_back(algorithm, run_trials(problem, graph, other));
  }
  return runs;
}

/// The inputs and options a trial's result depends on (not --threads, not the outputs).
std::uint64_t run_key(const std::string& input, const TrialOptions& o, const std::string& objectives,
                      const std::string& feasibility) {
  return parallel::RunKey()
      .file(input, "relations")
      .option("trials", std::to_string(o.trials))
      .option("generations", std::to_string(o.generations))
      .option("population", std::to_string(o.population))
      .option("algorithm", to_string(o.algorithm))
      .option("init", o.init == Init::ccgi ? "ccgi" : "random")
      .option("objectives", objectives)
      .option("feasibility", feasibility)
      .option("seed", std::to_string(o.seed))
      .value();
}

int run(int argc, char** argv) {
  CLI::App app{"asm-sequence: optimised assembly orders (NSGA-III with CCGI) from a relations.json"};
  std::string input, output, pareto, compare, algorithm = "nsga3", init = "ccgi", objectives = "d,e", feasibility = "strict";
  TrialOptions options;
  app.add_option("relations", input, "relations.json (asm-relations output or hand-written)")->required();
  app.add_option("-o,--output", output, "plan.json to write (default: standard output)");
  app.add_option("--pareto", pareto, "pareto.csv to write: the non-dominated available orders of all trials");
  app.add_option("--compare-algorithms", compare,
                 "asmplan.comparison file to write: the available rate of nsga3, nsga2 and mopso run with the same options");
  cli::add_whole_number(app, "--trials", options.trials, 1, kMaxTrials, "independent trials T^i");
  cli::add_whole_number(app, "--generations", options.generations, 1, kMaxGenerations, "generations per trial T^g");
  cli::add_whole_number(app, "--population", options.population, 4, kMaxPopulation, "population (swarm) size");
  app.add_option("--algorithm", algorithm, "nsga3 | nsga2 | mopso")->capture_default_str();
  app.add_option("--init", init, "initial population: ccgi | random")->capture_default_str();
  app.add_option("--objectives", objectives, "objectives to minimise: any of d,e,u")->capture_default_str();
  app.add_option("--feasibility", feasibility, "sequence and motion feasibility: strict | pairwise")->capture_default_str();
  cli::add_seed(app, options.seed, "seed; trial t runs from (seed, t)");
  cli::add_threads(app, options.threads);
  std::string checkpoint;
  app.add_option("--checkpoint", checkpoint, "file recording finished trials; a run started again with it resumes");
  if (!cli::parse(app, argc, argv)) return 0;

  options.algorithm = parse_algorithm(algorithm);
  options.init = parse_init(init);
  check_evaluations(options);
  // Checked before the run: an output that is the input or the other output, or cannot be written.
  cli::OutputSet outputs({input});
  parallel::on_root([&] {  // the root alone writes: the outputs are its paths
    if (!output.empty()) outputs.claim(output, "-o");
    if (!pareto.empty()) outputs.claim(pareto, "--pareto");
    if (!checkpoint.empty()) outputs.add_inputs({checkpoint}, "--checkpoint");
    if (!compare.empty()) outputs.claim(compare, "--compare-algorithms");
  });
  ProblemOptions problem_options;
  problem_options.feasibility = parse_feasibility(feasibility);
  problem_options.objectives = parse_objectives(objectives);

  const relations::RelationSet relations = cli::read_relations_on_root(input);
  const AssemblyProblem problem(relations, problem_options);
  for (const auto& warning : problem.warnings())
    if (parallel::is_root()) std::cerr << "asm-sequence: warning: " << warning << "\n";
  const relations::PartGraph graph = relations::build_part_graph(relations);
  options.progress = [&](std::size_t done, std::size_t available) { print_progress("", done, options.trials, available); };

  std::unique_ptr<parallel::Checkpoint> record;
  parallel::on_root([&] {
    if (checkpoint.empty()) return;
    record = std::make_unique<parallel::Checkpoint>(checkpoint, "asm-sequence", run_key(input, options, objectives, feasibility),
                                                    options.trials);
    if (record->recorded() > 0)
      std::cerr << "asm-sequence: " << checkpoint << ": resuming, " << record->recorded() << " of " << options.trials
                << " trials done\n";
  });
  const TrialsResult result = run_trials(problem, graph, options, record ? record->records() : parallel::Records{});
  // Every rank runs the comparison's trials (they are distributed like the run's own).
  const auto comparison = compare.empty() ? std::vector<std::pair<Algorithm, TrialsResult>>{}
                                          : compare_algorithms(problem, graph, options, result);
  if (!parallel::is_root()) return 0;  // the root writes the outputs
  const std::string source = std::filesystem::path(input).filename().string();
  const std::string plan = plan_json(problem, graph, options, result, source).dump(2) + "\n";
  if (!compare.empty()) outputs.set(compare, comparison_json(problem, options, comparison, source).dump(2) + "\n");
  if (!pareto.empty()) outputs.set(pareto, pareto_csv(problem, result));
  if (!output.empty()) outputs.set(output, plan);
  outputs.commit();
  if (output.empty()) std::cout << plan;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const asmplan::parallel::Session session(argc, argv);
  return asmplan::cli::run("asm-sequence", [&] { return run(argc, argv); });
}
