// asm-plan: CAD to plan in one run (issue 10): relations (SPEC 3), the motion section by
// Algorithm 2 (SPEC 5.8, motion/algorithm2) and the optimised order with f_d, f_e, f_u under
// eq. 1-3 (SPEC 4), written as DIR/relations.json, DIR/plan.json and DIR/pareto.csv, and the
// report page of those (issue 11) as DIR/report.html.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <tbb/global_control.h>

#include "apps/cli.hpp"
#include "apps/inputs.hpp"
#include "apps/report/inputs.hpp"
#include "apps/report/page.hpp"
#include "apps/trial_limits.hpp"
#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "motion/algorithm2.hpp"
#include "parallel/jobs.hpp"
#include "relations/analyze.hpp"
#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "sequencing/plan.hpp"
#include "sequencing/problem.hpp"
#include "sequencing/trials.hpp"

namespace asmplan::cli {
namespace {

struct PlanRun {
  std::string input, output = "out", cell;
  std::optional<std::string> unit;
  motion::Algorithm2Options motion;
  sequencing::TrialOptions trials;
  std::size_t threads = 0;
};

int run_plan(PlanRun& o) {
  const auto started = std::chrono::steady_clock::now();
  motion::check_options(o.motion);
  const std::filesystem::path dir(o.output);
  cli::OutputSet outputs({o.input});
  parallel::on_root([&] {  // the root alone writes: the outputs are its paths
    if (!o.cell.empty()) outputs.add_inputs({o.cell}, "--cell");
    outputs.claim_directory(dir, "-o");
    for (const char* name : {"relations.json", "plan.json", "pareto.csv", "report.html"}) outputs.claim(dir / name, "-o");
  });
  std::optional<tbb::global_control> threads;
  if (o.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.threads);

  const geometry::Assembly assembly = load_assembly_on_root(o.input, geometry::LoadOptions{o.unit, {}});
  relations::RelationSet relations = relations::analyze(assembly, {});
  const bool root = parallel::is_root();  // under mpirun every rank computes, the root reports and writes
  if (root) std::cerr << "asm-plan: relations: " << relations.contacts.size() << " ordered contacts\n";
  const motion::Cell cell = cell_on_root(o.cell, assembly, relations);
  o.motion.progress = cli::plan_progress_printer("asm-plan: motion: ");
  o.motion.eps_c = motion_eps_c(relations, o.input);
  motion::Algorithm2Result motion = motion::run_algorithm2(assembly, relations, cell, o.motion);
  for (const std::string& warning : motion.warnings)
    if (root) std::cerr << "asm-plan: warning: " << warning << "\n";
  relations.motion = std::move(motion.motion);

  const sequencing::AssemblyProblem problem(
      relations, {sequencing::Feasibility::strict,
                  {sequencing::ObjectiveKind::difficulty, sequencing::ObjectiveKind::efficiency,
                   sequencing::ObjectiveKind::uncertainty}});
  for (const auto& warning : problem.warnings())
    if (root) std::cerr << "asm-plan: warning: " << warning << "\n";
  const relations::PartGraph graph = relations::build_part_graph(relations);
  const sequencing::TrialsResult result = sequencing::run_trials(problem, graph, o.trials);
  if (!root) return 0;
  const std::string source = std::filesystem::path(o.input).filename().string();
  const report::PendingFiles written{
      {"relations.json", relations::to_json(relations).dump(1) + "\n"},
      {"plan.json", sequencing::plan_json(problem, graph, o.trials, result, source).dump(2) + "\n"},
      {"pareto.csv", sequencing::pareto_csv(problem, result)}};
  // The page asm-report DIR --input INPUT makes from the written folder (one page builder).
  const std::string page = report::report_html(report::read_report_inputs(dir, written, assembly));
  for (const auto& [name, content] : written) outputs.set(dir / name, content);
  outputs.set(dir / "report.html", page);
  outputs.commit();
  std::printf("%s: %zu parts, %zu motion plans in %.1f s, %.1f %% of %zu trials available\n", source.c_str(),
              assembly.parts.size(), motion.plans.size(), motion.seconds, 100.0 * result.available_rate(), o.trials.trials);
  // The split a cluster run scales by (docs/performance.md: Beyond one machine).
  std::fprintf(stderr, "asm-plan: %d ranks: %.2f s in distributed jobs (grasps, motion plans, trials), %.2f s in all\n", parallel::ranks(),
               parallel::distributed_seconds(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return 0;
}

}  // namespace
}  // namespace asmplan::cli

int main(int argc, char** argv) {
  using namespace asmplan;
  const parallel::Session session(argc, argv);  // motion plans and trials are distributed under mpirun
  return cli::run("asm-plan", [&] {
    CLI::App app{"asm-plan: relations, motion (Algorithm 2) and the optimised order of a product in one run"};
    cli::PlanRun o;
    o.trials.trials = 100;
    o.trials.generations = 200;
    app.add_option("input", o.input, "the product: mesh file, directory, manifest or STEP file")->required();
    app.add_option("-o,--output", o.output, "folder for relations.json, plan.json, pareto.csv, report.html")->capture_default_str();
    app.add_option("--cell", o.cell, "asmplan.cell manifest (default: a cell built around the product)");
    app.add_option("--unit", o.unit, "the input's unit when its files do not say: m, cm, mm, in");
    app.add_option("--planner", o.motion.planner, "motion planner (asm-motion data)")->capture_default_str();
    app.add_option("--fallback", o.motion.fallback, "motion planner deciding feasibility when --planner fails")->capture_default_str();
    app.add_option("--fallback-iterations", o.motion.fallback_iterations, "expansions of the fallback planner")->capture_default_str();
    app.add_option("--placements", o.motion.placements, "fixture placements N^f")->capture_default_str();
    app.add_option("--max-context", o.motion.max_context, "parts in a motion context at most")->capture_default_str();
    app.add_option("--iterations", o.motion.iterations, "expansions per motion plan, -1 none")->capture_default_str();
    app.add_option("--time-limit", o.motion.time_limit, "seconds per motion plan (a guard)")->capture_default_str();
    app.add_option("--particles", o.motion.particles, "particles per belief N (SPEC 5.5)")->capture_default_str();
    cli::add_whole_number(app, "--trials", o.trials.trials, 1, cli::kMaxTrials, "sequencing trials T^i");
    cli::add_whole_number(app, "--generations", o.trials.generations, 1, cli::kMaxGenerations, "generations per trial T^g");
    cli::add_seed(app, o.motion.seed, "seed of the motion plans and the trials");
    cli::add_threads(app, o.threads);
    if (!cli::parse(app, argc, argv)) return 0;
    o.trials.seed = o.motion.seed;
    return cli::run_plan(o);
  });
}
