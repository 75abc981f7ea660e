// asm-sequence: optimised assembly orders from a relations.json (SPEC 4, issue 4).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "apps/cli.hpp"
#include "geometry/errors.hpp"
#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "sequencing/plan.hpp"
#include "sequencing/trials.hpp"

namespace {

using namespace asmplan;
using namespace asmplan::sequencing;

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

/// Fails before a long run rather than after it when an output cannot be written.
void check_writable(const std::string& path, const char* option) {
  if (!path.empty()) cli::require_output_directory(path, option);
}

void print_progress(std::size_t done, std::size_t total, std::size_t available) {
  char share[32];
  std::snprintf(share, sizeof share, "%.1f", 100.0 * static_cast<double>(available) / static_cast<double>(done));
  std::cerr << "asm-sequence: " << done << "/" << total << " trials, " << share << " % available\n";
}

int run(int argc, char** argv) {
  CLI::App app{"asm-sequence: optimised assembly orders (NSGA-III with CCGI) from a relations.json"};
  std::string input, output, pareto, algorithm = "nsga3", init = "ccgi", objectives = "d,e", feasibility = "strict";
  TrialOptions options;
  std::size_t threads = 0;
  bool threads_given = false;
  app.add_option("relations", input, "relations.json (asm-relations output or hand-written)")->required();
  app.add_option("-o,--output", output, "plan.json to write (default: standard output)");
  app.add_option("--pareto", pareto, "pareto.csv to write: the non-dominated available orders of all trials");
  app.add_option("--trials", options.trials, "independent trials T^i")->capture_default_str();
  app.add_option("--generations", options.generations, "generations per trial T^g")->capture_default_str();
  app.add_option("--population", options.population, "population (swarm) size")->capture_default_str();
  app.add_option("--algorithm", algorithm, "nsga3 | nsga2 | mopso")->capture_default_str();
  app.add_option("--init", init, "initial population: ccgi | random")->capture_default_str();
  app.add_option("--objectives", objectives, "objectives to minimise: any of d,e,u")->capture_default_str();
  app.add_option("--feasibility", feasibility, "sequence and motion feasibility: strict | pairwise")->capture_default_str();
  app.add_option("--seed", options.seed, "seed; trial t runs from (seed, t)")->capture_default_str();
  app.add_option("--threads", threads, "worker threads (default: all cores); results do not depend on it")
      ->each([&](const std::string&) { threads_given = true; });
  if (!cli::parse(app, argc, argv)) return 0;

  options.algorithm = parse_algorithm(algorithm);
  options.init = parse_init(init);
  if (options.trials == 0) throw InputError("--trials must be at least 1");
  if (options.population < 4) throw InputError("--population must be at least 4, got " + std::to_string(options.population));
  if (threads_given && threads == 0) throw InputError("--threads must be at least 1");
  options.threads = threads;
  check_writable(output, "-o");
  check_writable(pareto, "--pareto");
  ProblemOptions problem_options;
  problem_options.feasibility = parse_feasibility(feasibility);
  problem_options.objectives = parse_objectives(objectives);

  const relations::RelationSet relations = relations::read_relations(input);
  const AssemblyProblem problem(relations, problem_options);
  for (const auto& warning : problem.warnings()) std::cerr << "asm-sequence: warning: " << warning << "\n";
  const relations::PartGraph graph = relations::build_part_graph(relations);
  options.progress = [&](std::size_t done, std::size_t available) { print_progress(done, options.trials, available); };

  const TrialsResult result = run_trials(problem, graph, options);
  const std::string plan = plan_json(problem, graph, options, result, std::filesystem::path(input).filename().string()).dump(2) + "\n";
  if (!pareto.empty()) cli::write_atomically(pareto, pareto_csv(problem, result));
  if (output.empty()) std::cout << plan;
  else cli::write_atomically(output, plan);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return asmplan::cli::run("asm-sequence", [&] { return run(argc, argv); });
}
