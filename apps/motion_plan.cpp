// asm-motion plan: one policy for one part's task (SPEC 5.5-5.8, issue 9), format asmplan.policy.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/inputs.hpp"
#include "apps/motion_commands.hpp"
#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "motion/algorithm2.hpp"
#include "motion/cell.hpp"
#include "motion/placements.hpp"
#include "motion/policy_io.hpp"
#include "motion/tasks.hpp"
#include "motion/uncertainty.hpp"
#include "relations/analyze.hpp"

namespace asmplan::cli {

namespace {

struct PlanOptions {
  std::string input, part, with, task = "assembly", planner = "concerrt", output;
  int placement = 0;
  int grasp = 0;        // pick, transport: the index among the part's grasp candidates (best quality first)
  double gamma = -1.0;  // < 0: the task's gamma (SPEC 5.8); --gamma's callback checks what is given
  int particles = 20;
  double time_limit = 10.0;
  std::uint64_t seed = 1;
};

int part_index(const geometry::Assembly& a, const std::string& name, const std::string& option) {
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i].name == name) return static_cast<int>(i);
  throw InputError(option + ": no part named \"" + name + "\" in the assembly");
}

/// The parts present: --with's list, or every part but the moving one.
std::vector<bool> present_parts(const geometry::Assembly& a, const PlanOptions& o, int moving) {
  std::vector<bool> present(a.parts.size(), o.with.empty());
  if (!o.with.empty()) {
    std::stringstream list(o.with);
    for (std::string name; std::getline(list, name, ',');) present[static_cast<std::size_t>(part_index(a, name, "--with"))] = true;
  }
  if (present[static_cast<std::size_t>(moving)] && !o.with.empty())
    throw InputError("--with: the moving part \"" + o.part + "\" cannot be present already");
  present[static_cast<std::size_t>(moving)] = false;
  return present;
}

void validate(const PlanOptions& o) {
  if (o.task != "assembly" && o.task != "pick" && o.task != "transport")
    throw InputError("--task: expected pick, transport or assembly, got \"" + o.task + "\"");
  if (o.placement < 0) throw InputError("--placement: expected a placement index >= 0");
  if (o.grasp < 0) throw InputError("--grasp: expected a candidate index >= 0");
  if (o.particles < 1) throw InputError("--particles: expected at least 1");
  if (!(o.time_limit > 0.0 && std::isfinite(o.time_limit))) throw InputError("--time-limit: expected a positive number of seconds");
  bool known = false;
  for (const std::string& name : motion::planner_names()) known = known || name == o.planner;
  if (!known) throw InputError("--planner: unknown planner \"" + o.planner + "\"");
}

/// The part's grasp --grasp among its candidates (motion/grasps.hpp, best quality first), with
/// every other part as a neighbour as motion::product_grasps makes them: the same list, so the
/// index is that of `asm-motion grasps` and Algorithm 2.
motion::Grasp chosen_grasp(const PlanOptions& o, const geometry::Assembly& assembly, int moving, const motion::Cell& cell) {
  const auto index = static_cast<std::size_t>(moving);
  const std::vector<motion::Grasp> candidates =
      motion::grasp_candidates(assembly.parts[index], motion::Gripper(cell.gripper), {}, motion::other_parts(assembly, index));
  if (static_cast<std::size_t>(o.grasp) >= candidates.size())
    throw InputError("--grasp: part \"" + o.part + "\" has " + std::to_string(candidates.size()) + " grasp candidates, no " +
                     std::to_string(o.grasp));
  return candidates[static_cast<std::size_t>(o.grasp)];
}

/// The task of SPEC 5.8 that --task names, built as Algorithm 2 builds it (the insertion from the
/// relations' removal directions, eps_c the relations tolerance: subassembly_task_options); pick
/// and transport in the default cell.
motion::PlanningProblem task_problem(const PlanOptions& o, const geometry::Assembly& assembly, int moving,
                                     motion::TaskWorld& world) {
  const std::vector<bool> present = present_parts(assembly, o, moving);
  std::vector<int> with;
  for (std::size_t i = 0; i < present.size(); ++i)
    if (present[i]) with.push_back(static_cast<int>(i));
  const relations::RelationSet relations = relations::analyze(assembly, {});
  const double eps_c = motion_eps_c(relations, o.input);
  const motion::AssemblyTaskOptions assembly_options = motion::subassembly_task_options(relations, moving, with, eps_c);
  if (o.task == "assembly") return motion::assembly_task(assembly, moving, present, assembly_options, world);
  const motion::Cell cell = motion::default_cell(assembly, relations);
  const motion::Grasp grasp = chosen_grasp(o, assembly, moving, cell);
  motion::ToolTaskOptions tool_options;
  tool_options.eps_c = eps_c;
  if (o.task == "pick") return motion::pick_task(assembly, cell, moving, grasp, tool_options, world);
  const auto count = motion::placements(assembly.parts[assembly.base_index()], o.placement + 1).size();
  if (static_cast<std::size_t>(o.placement) >= count)
    throw InputError("--placement: the base part has " + std::to_string(count) + " placements, no " + std::to_string(o.placement));
  return motion::transport_task(assembly, cell, moving, grasp, present, o.placement, assembly_options, tool_options, world);
}

std::string summary(const PlanOptions& o, const motion::Policy& policy, const motion::PolicyScore& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s %s of %s: %s in %.2f s (%ld iterations), %d beliefs on the policy, %.0f %% of the main "
                "branch in contact, US %.4g, final spread %.3f mm, reachability %.2f.\n",
                o.planner.c_str(), o.task.c_str(), o.part.c_str(), policy.solved ? "solved" : "not solved",
                policy.planning_time, policy.iterations, s.beliefs, 100.0 * s.contact_share, s.us, s.final_spread,
                s.reachability);
  return line;
}

int run_plan(const PlanOptions& o) {
  validate(o);
  cli::OutputSet outputs({o.input});
  outputs.claim(o.output, "-o");
  const geometry::Assembly assembly = geometry::load_assembly(o.input);
  const int moving = part_index(assembly, o.part, "--part");
  motion::TaskWorld world;
  motion::PlanningProblem problem = task_problem(o, assembly, moving, world);
  if (const std::string end = motion::colliding_end(problem); !end.empty())
    std::cerr << "asm-motion: warning: the " << end << " pose of " << o.part << " collides (asm-motion data does not plan such a task)\n";
  if (o.gamma >= 0.0) problem.gamma = o.gamma;
  problem.particles = o.particles;
  problem.seed = o.seed;
  auto planner = motion::make_planner(o.planner);
  planner->setup(problem);
  const motion::Policy policy = planner->solve(motion::Termination::seconds(o.time_limit));
  const motion::PolicyScore s = motion::score(policy, problem.gamma, problem.rho);
  const motion::PolicyHeader header{o.input, o.part, o.task, o.placement, problem.gamma, o.particles, o.seed};
  outputs.set(o.output, motion::policy_json(header, policy, s));
  outputs.commit();
  std::cout << summary(o, policy, s);
  return 0;  // an unsolved policy is a result (solved: false), not an error
}

}  // namespace

Subcommand add_plan_command(CLI::App& parent) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* app = parent.add_subcommand("plan", "plan one part's task: a policy (asmplan.policy, SPEC 5.5-5.8)");
  app->add_option("input", o->input, "assembly (manifest, mesh or STEP)")->required();
  app->add_option("--part", o->part, "the moving part")->required();
  app->add_option("--with", o->with, "parts present, comma-separated (default: every other part)");
  app->add_option("--task", o->task, "pick | transport | assembly")->capture_default_str();
  app->add_option("--placement", o->placement, "fixture placement index (transport; SPEC 5.3)")->capture_default_str();
  app->add_option("--grasp", o->grasp, "pick, transport: grasp candidate index, best first")->capture_default_str();
  app->add_option("--planner", o->planner, "concerrt | cerrt | rrt | rrtconnect | rrtstar | rrtstarconnect")
      ->capture_default_str();
  app->add_option_function<double>(
      "--gamma",
      [o](double gamma) {
        if (!(gamma >= 0.0 && gamma <= 1.0)) throw InputError("--gamma: expected a value in [0, 1]");
        o->gamma = gamma;
      },
      "CERRT weight in [0, 1] (default: the task's, SPEC 5.8)");
  app->add_option("--particles", o->particles, "particles per belief N")->capture_default_str();
  app->add_option("--time-limit", o->time_limit, "seconds")->capture_default_str();
  add_seed(*app, o->seed, "random seed");
  app->add_option("-o,--output", o->output, "policy.json to write")->required();
  return {app, [o] { return run_plan(*o); }};
}

}  // namespace asmplan::cli
