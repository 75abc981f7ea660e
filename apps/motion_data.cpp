// asm-motion data: the report's Algorithm 2 over every part (SPEC 5.8, motion/algorithm2.hpp):
// relations.json copied with its `motion` section (feasible, sets, uncertainty; docs/formats.md)
// filled in, progress and an estimate of the time left on stderr, a summary on stdout.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <tbb/global_control.h>

#include "apps/cli.hpp"
#include "apps/inputs.hpp"
#include "apps/motion_commands.hpp"
#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "motion/algorithm2.hpp"
#include "parallel/checkpoint.hpp"
#include "parallel/jobs.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::cli {

namespace {

/// The driver indexes parts as the assembly does: relations.json must list them in that order.
void check_part_order(const relations::RelationSet& relations, const geometry::Assembly& assembly, const std::string& file) {
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    if (relations.parts[i].name != assembly.parts[i].name)
      throw InputError("--relations: " + file + ": part " + std::to_string(i) + " is '" + relations.parts[i].name +
                       "', the input's is '" + assembly.parts[i].name + "' (run asm-relations on this input)");
}

/// Picking or transport tasks planned (a planner ran) and solved, for the summary line.
struct TaskCount {
  std::size_t planned = 0, solved = 0;
  void add(const std::vector<motion::PlannedToolTask>& tasks) {
    for (const motion::PlannedToolTask& t : tasks) {
      planned += t.planner.empty() ? 0 : 1;
      solved += t.solved ? 1 : 0;
    }
  }
};

}  // namespace

MotionInputs read_motion_inputs(const std::string& input, const std::optional<std::string>& unit,
                                const std::string& relations_file, const std::string& cell_file) {
  geometry::Assembly assembly = load_assembly_on_root(input, geometry::LoadOptions{unit, {}});
  relations::RelationSet relations = read_relations_on_root(relations_file);
  const double eps_c = apply_relations(relations, relations_file, assembly);
  check_part_order(relations, assembly, relations_file);
  motion::Cell cell = cell_on_root(cell_file, assembly, relations);
  return {std::move(assembly), std::move(relations), std::move(cell), eps_c};
}

void add_algorithm2_options(CLI::App& app, motion::Algorithm2Options& a) {
  app.add_option("--fallback", a.fallback, "planner deciding feasibility when --planner fails (US 1); \"\" none")->capture_default_str();
  app.add_option("--fallback-iterations", a.fallback_iterations, "expansions of the fallback planner, -1 none")->capture_default_str();
  app.add_option("--placements", a.placements, "fixture placements N^f (SPEC 5.3)")->capture_default_str();
  app.add_option("--max-context", a.max_context, "parts in a context at most (2^N subassemblies per part)")->capture_default_str();
  app.add_option("--time-limit", a.time_limit, "seconds per plan (a guard; --iterations ends plans reproducibly)")->capture_default_str();
  app.add_option("--iterations", a.iterations, "expansions per plan, -1 none")->capture_default_str();
  app.add_option("--particles", a.particles, "particles per belief N")->capture_default_str();
  app.add_option("--gamma", a.gamma, "CERRT weight in [0, 1] (default: the task's, SPEC 5.8)");
  add_seed(app, a.seed, "random seed");
}

namespace {

struct DataOptions {
  std::string input, relations, cell, output, policies, checkpoint;
  std::optional<std::string> unit;
  motion::Algorithm2Options algorithm;
  std::size_t threads = 0;
};

/// The inputs and options a plan's result depends on (not --threads, not the outputs).
std::uint64_t run_key(const DataOptions& o) {
  const motion::Algorithm2Options& a = o.algorithm;
  parallel::RunKey key;
  key.file(o.input, "input").file(o.relations, "--relations");
  if (!o.cell.empty()) key.file(o.cell, "--cell");
  char time_limit[32];
  std::snprintf(time_limit, sizeof time_limit, "%.17g", a.time_limit);
  char gamma[32];
  std::snprintf(gamma, sizeof gamma, "%.17g", a.gamma);
  return key.option("unit", o.unit.value_or(""))
      .option("planner", a.planner)
      .option("placements", std::to_string(a.placements))
      .option("max-context", std::to_string(a.max_context))
      .option("time-limit", time_limit)
      .option("iterations", std::to_string(a.iterations))
      .option("particles", std::to_string(a.particles))
      .option("gamma", gamma)
      .option("fallback", a.fallback)
      .option("fallback-iterations", std::to_string(a.fallback_iterations))
      .option("seed", std::to_string(a.seed))
      .option("policies", o.policies.empty() ? "no" : "yes")
      .option("tasks", "pick,transport,assembly")  // the jobs' results since issue 10's picking and transport
      .value();
}

int run_data(const DataOptions& o) {
  motion::check_options(o.algorithm);
  cli::OutputSet outputs({o.input});
  parallel::on_root([&] {  // the root alone writes: the outputs are its paths
    outputs.add_inputs({o.relations}, "--relations");
    if (!o.cell.empty()) outputs.add_inputs({o.cell}, "--cell");
    outputs.claim(o.output, "-o");
    if (!o.policies.empty()) outputs.claim_directory(o.policies, "--policies");
    if (!o.checkpoint.empty()) outputs.add_inputs({o.checkpoint}, "--checkpoint");
  });
  std::optional<tbb::global_control> threads;
  if (o.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.threads);

  MotionInputs in = read_motion_inputs(o.input, o.unit, o.relations, o.cell);
  const geometry::Assembly& assembly = in.assembly;
  relations::RelationSet& relations = in.relations;
  const motion::Cell& cell = in.cell;
  motion::Algorithm2Options options = o.algorithm;
  options.eps_c = in.eps_c;
  options.progress = cli::plan_progress_printer("asm-motion: ");
  options.keep_policies = !o.policies.empty();
  options.input = std::filesystem::path(o.input).filename().string();

  std::unique_ptr<parallel::Checkpoint> record;
  parallel::on_root([&] {
    if (o.checkpoint.empty()) return;
    const std::size_t plans = motion::algorithm2_plan_count(assembly, relations, options);
    record = std::make_unique<parallel::Checkpoint>(o.checkpoint, "asm-motion data", run_key(o), plans);
    if (record->recorded() > 0)
      std::fprintf(stderr, "asm-motion: %s: resuming, %zu of %zu plans done\n", o.checkpoint.c_str(), record->recorded(), plans);
  });

  motion::Algorithm2Result result =
      motion::run_algorithm2(assembly, relations, cell, options, record ? record->records() : parallel::Records{});
  if (!parallel::is_root()) return 0;  // the root writes the outputs
  for (const std::string& warning : result.warnings) std::cerr << "asm-motion: warning: " << warning << "\n";
  relations.motion = std::move(result.motion);
  const auto write_policy = [&](const std::string& name, const std::string& text) {
    if (!options.keep_policies || name.empty()) return;  // empty: nothing was planned (a blocked start)
    const std::filesystem::path file = std::filesystem::path(o.policies) / name;
    outputs.claim(file, "--policies");
    outputs.set(file, text);
  };
  for (const motion::PlannedSubassembly& p : result.plans) {
    write_policy(p.policy_file, p.policy);
    for (const motion::PlannedToolTask& t : p.transports) write_policy(t.policy_file, t.policy);
  }
  for (const auto& picks : result.picks)
    for (const motion::PlannedToolTask& t : picks) write_policy(t.policy_file, t.policy);
  outputs.set(o.output, relations::to_json(relations).dump(1) + "\n");
  outputs.commit();

  std::size_t solved = 0, context_parts = 0;
  TaskCount picks, transports;
  for (const motion::PlannedSubassembly& p : result.plans) {
    solved += p.solved ? 1 : 0;
    transports.add(p.transports);
  }
  for (const auto& part_picks : result.picks) picks.add(part_picks);
  for (const auto& c : result.contexts) context_parts += c.size();
  std::printf("%zu parts, %zu subassemblies planned (%zu solved), %zu picks (%zu solved), %zu transports (%zu solved) "
              "in %.1f s, %.1f plans/s, mean context %.1f parts\n",
              assembly.parts.size(), result.plans.size(), solved, picks.planned, picks.solved, transports.planned,
              transports.solved, result.seconds,
              static_cast<double>(result.plans.size() + picks.planned + transports.planned) / std::max(result.seconds, 1e-9),
              static_cast<double>(context_parts) / static_cast<double>(assembly.parts.size()));
  return 0;
}

}  // namespace

Subcommand add_data_command(CLI::App& parent) {
  auto o = std::make_shared<DataOptions>();
  motion::Algorithm2Options& a = o->algorithm;
  CLI::App* app = parent.add_subcommand("data", "Algorithm 2: the motion section of relations.json (SPEC 5.8, 4.1-4.2)");
  app->add_option("input", o->input, "the product: mesh file, directory, manifest or STEP file")->required();
  app->add_option("--relations", o->relations, "relations.json of the same product (asm-relations)")->required();
  app->add_option("--cell", o->cell, "asmplan.cell manifest (default: a cell built around the product)");
  app->add_option("--unit", o->unit, "the input's unit when its files do not say: m, cm, mm, in");
  app->add_option("--planner", a.planner, "concerrt | cerrt | rrt | rrtconnect | rrtstar | rrtstarconnect")->capture_default_str();
  add_algorithm2_options(*app, a);
  add_threads(*app, o->threads);
  app->add_option("--policies", o->policies, "folder for every plan's asmplan.policy file, PART_WITHMASK.json");
  app->add_option("-o,--output", o->output, "relations.json to write (a copy with the motion section)")->required();
  app->add_option("--checkpoint", o->checkpoint, "file recording finished plans; a run started again with it resumes");
  return {app, [o] { return run_data(*o); }};
}

}  // namespace asmplan::cli
