// asm-motion compare-planners: the report's Fig. 7 (motion/planner_comparison.hpp). For every
// planner, Algorithm 2's motion section on the same tasks and seeds (as `asm-motion data` makes
// it), then asm-sequence's trials on that section (three objectives, strict eq. 1-3, the
// sequencing library): available rate, share of contact states, US and f_u per planner; the table
// on stdout, progress on stderr, the asmplan.planner_comparison file written atomically.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "apps/cli.hpp"
#include "apps/motion_commands.hpp"
#include "apps/trial_limits.hpp"
#include "geometry/errors.hpp"
#include "motion/algorithm2.hpp"
#include "motion/planner_comparison.hpp"
#include "motion/planners/planner.hpp"
#include "parallel/jobs.hpp"
#include "relations/part_graph.hpp"
#include "sequencing/problem.hpp"
#include "sequencing/trials.hpp"

namespace asmplan::cli {

namespace {

/// Fig. 7's planners, the report's proposal first.
constexpr const char* kDefaultPlanners = "concerrt,cerrt,rrt,rrtconnect,rrtstar,rrtstarconnect";

/// The comparison's default trials: 100 x 200, asm-plan's (the report's Fig. 7 orders).
sequencing::TrialOptions fig7_trials() {
  sequencing::TrialOptions t;
  t.trials = 100;
  t.generations = 200;
  return t;
}

struct CompareOptions {
  std::string input, relations, cell, output, planners = kDefaultPlanners;
  std::optional<std::string> unit;
  motion::Algorithm2Options algorithm;
  sequencing::TrialOptions trials = fig7_trials();
};

/// `--planners a,b,c`: known, distinct, at least one.
std::vector<std::string> parse_planners(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream list(text);
  for (std::string name; std::getline(list, name, ',');) {
    const auto& known = motion::planner_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError("--planners: unknown planner \"" + name + "\"");
    if (std::find(out.begin(), out.end(), name) != out.end()) throw InputError("--planners: \"" + name + "\" given twice");
    out.push_back(name);
  }
  if (out.empty()) throw InputError("--planners: expected a comma-separated list of planners");
  return out;
}

/// asm-sequence's trials on the section (SPEC 4.3): available rate and f_u of the available bests.
motion::OrderSummary optimise_orders(const sequencing::AssemblyProblem& problem, const sequencing::TrialOptions& options) {
  const sequencing::TrialsResult result = sequencing::run_trials(problem, relations::build_part_graph(problem.relations()), options);
  motion::OrderSummary out;
  out.available_rate = result.available_rate();
  out.available_trials = result.available_trials();
  out.trials = result.best.size();
  std::vector<double> f_u;
  for (const sequencing::TrialBest& best : result.best)
    if (best.available()) f_u.push_back(problem.objective(sequencing::ObjectiveKind::uncertainty, best.order));
  if (!f_u.empty()) out.f_u = motion::mean_and_std(f_u);
  return out;
}

int run_compare(const CompareOptions& o) {
  const std::vector<std::string> planners = parse_planners(o.planners);
  for (const std::string& planner : planners) {
    motion::Algorithm2Options checked = o.algorithm;
    checked.planner = planner;
    motion::check_options(checked);
  }
  sequencing::TrialOptions trials = o.trials;
  trials.seed = o.algorithm.seed;  // one --seed for plans and trials, as asm-plan
  OutputSet outputs({o.input});
  parallel::on_root([&] {  // the root alone writes: the outputs are its paths
    outputs.add_inputs({o.relations}, "--relations");
    if (!o.cell.empty()) outputs.add_inputs({o.cell}, "--cell");
    outputs.claim(o.output, "-o");
  });
  std::optional<tbb::global_control> threads;
  if (trials.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, trials.threads);

  const MotionInputs in = read_motion_inputs(o.input, o.unit, o.relations, o.cell);
  const bool root = parallel::is_root();  // under mpirun every rank computes, the root reports and writes
  const sequencing::ProblemOptions problem_options{
      sequencing::Feasibility::strict,
      {sequencing::ObjectiveKind::difficulty, sequencing::ObjectiveKind::efficiency, sequencing::ObjectiveKind::uncertainty}};
  std::vector<motion::PlannerRow> rows;
  for (const std::string& planner : planners) {
    motion::Algorithm2Options options = o.algorithm;
    options.planner = planner;
    options.eps_c = in.eps_c;
    options.progress = cli::plan_progress_printer("asm-motion: " + planner + ": ");
    motion::Algorithm2Result result = motion::run_algorithm2(in.assembly, in.relations, in.cell, options);
    for (const std::string& warning : result.warnings)
      if (root) std::cerr << "asm-motion: " << planner << ": warning: " << warning << "\n";
    motion::PlannerRow row{planner, motion::summarise_section(result, planner), {}};
    relations::RelationSet section = in.relations;
    section.motion = std::move(result.motion);
    const sequencing::AssemblyProblem problem(section, problem_options);
    const std::string what = "asm-motion: " + planner + ": ";
    trials.progress = [&](std::size_t done, std::size_t available) { print_trial_progress(what, done, trials.trials, available); };
    row.orders = optimise_orders(problem, trials);
    rows.push_back(std::move(row));
  }
  if (!root) return 0;

  motion::ComparisonRun run;
  run.input = std::filesystem::path(o.input).filename().string();
  run.relations = std::filesystem::path(o.relations).filename().string();
  run.motion = o.algorithm;
  run.trials = trials.trials;
  run.generations = trials.generations;
  run.population = trials.population;
  run.seed = trials.seed;
  for (sequencing::ObjectiveKind kind : problem_options.objectives) run.optimised.emplace_back(sequencing::to_string(kind));
  run.feasibility = "strict";
  outputs.set(o.output, motion::planner_comparison_json(run, rows));
  outputs.commit();
  std::cout << motion::planner_comparison_table(rows);
  return 0;
}

}  // namespace

Subcommand add_compare_command(CLI::App& parent) {
  auto o = std::make_shared<CompareOptions>();
  // Each planner is compared on its own: no fallback unless asked for.
  o->algorithm.fallback = "";
  CLI::App* app = parent.add_subcommand(
      "compare-planners", "the report's Fig. 7: Algorithm 2 and the optimised orders per planner (SPEC 5.6-5.8, 4.3)");
  app->add_option("input", o->input, "the product: mesh file, directory, manifest or STEP file")->required();
  app->add_option("--relations", o->relations, "relations.json of the same product (asm-relations)")->required();
  app->add_option("--cell", o->cell, "asmplan.cell manifest (default: a cell built around the product)");
  app->add_option("--unit", o->unit, "the input's unit when its files do not say: m, cm, mm, in");
  app->add_option("--planners", o->planners, "planners to compare, comma-separated")->capture_default_str();
  add_algorithm2_options(*app, o->algorithm);
  add_whole_number(*app, "--trials", o->trials.trials, 1, kMaxTrials, "sequencing trials T^i per planner");
  add_whole_number(*app, "--generations", o->trials.generations, 1, kMaxGenerations, "generations per trial T^g");
  add_threads(*app, o->trials.threads);
  app->add_option("-o,--output", o->output, "asmplan.planner_comparison file to write")->required();
  return {app, [o] { return run_compare(*o); }};
}

}  // namespace asmplan::cli
