#include "motion/algorithm2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "geometry/errors.hpp"
#include "motion/planners/planner.hpp"
#include "motion/policy_io.hpp"
#include "motion/product_grasps.hpp"
#include "motion/tasks.hpp"
#include "motion/uncertainty.hpp"
#include "parallel/bytes.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::motion {

namespace {

using relations::PartMask;

std::size_t words_for(std::size_t n) { return (n + 63) / 64; }

void set_bit(PartMask& mask, int i) { mask[static_cast<std::size_t>(i) / 64] |= std::uint64_t{1} << (i % 64); }
bool has_bit(const PartMask& mask, int i) { return (mask[static_cast<std::size_t>(i) / 64] >> (i % 64)) & 1U; }

/// Whether every bit of `a` is in `b`.
bool subset_of(const PartMask& a, const PartMask& b) {
  for (std::size_t w = 0; w < a.size(); ++w)
    if ((a[w] & ~b[w]) != 0) return false;
  return true;
}

/// The indices of the masks that are no superset of another (a superset can never help,
/// constraints.hpp) and no duplicate: the first of equal masks is kept, in input order.
std::vector<std::size_t> minimal_indices(const std::vector<PartMask>& masks) {
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < masks.size(); ++a) {
    bool dominated = false;
    for (std::size_t b = 0; b < masks.size() && !dominated; ++b)
      dominated = b != a && subset_of(masks[b], masks[a]) && (masks[b] != masks[a] || b < a);
    if (!dominated) out.push_back(a);
  }
  return out;
}

/// The classes whose blockers are minimal (minimal_indices).
std::vector<GraspClass> minimal_classes(const std::vector<GraspClass>& classes) {
  std::vector<PartMask> masks;
  for (const GraspClass& c : classes) masks.push_back(c.blockers);
  std::vector<GraspClass> out;
  for (std::size_t i : minimal_indices(masks)) out.push_back(classes[i]);
  return out;
}

relations::MotionData::SetDetail grasp_detail(int placement, Tool tool, const Eigen::Isometry3d& T_AG) {
  relations::MotionData::SetDetail d;
  d.placement = placement;
  d.tool = to_string(tool);
  d.grasp_translation = T_AG.translation();
  const Eigen::Quaterniond q(T_AG.rotation());
  d.grasp_quaternion = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  return d;
}

/// `<part>_<subassembly as hex mask>`: what the policy files of one (part, subassembly) begin with.
std::string plan_stem(const geometry::Assembly& assembly, const PlannedSubassembly& plan) {
  PartMask with(words_for(assembly.parts.size()), 0);
  for (int i : plan.with) set_bit(with, i);
  return assembly.parts[static_cast<std::size_t>(plan.part)].name + "_" + relations::mask_to_hex(with, assembly.parts.size());
}

/// splitmix64: decorrelated per-plan seeds from (seed, part, subset).
std::uint64_t plan_seed(std::uint64_t seed, int part, std::uint64_t subset) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(part) * 0x100000001B3ULL + subset + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The tasks a seed is derived for besides the assembly task (whose seed is plan_seed's).
enum class SeedTask : int { transport = 1, pick = 2 };

/// A picking or transport task's seed: decorrelated from the assembly plan's `plan` and per grasp class.
std::uint64_t tool_task_seed(std::uint64_t plan, SeedTask task, int grasp) {
  return plan_seed(plan, static_cast<int>(task), static_cast<std::uint64_t>(grasp));
}

/// Distance between two boxes (0 when they meet).
double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
  return gap.norm();
}

/// The grasps usable at a placement that are infeasible in the part's tray, for the reason a part
/// has no grasp class: how many collide there, how many the arm does not reach, and the first one's reason.
struct TrayFailures {
  std::set<std::size_t> grasps, unreachable;
  std::string first;
  void add(std::size_t grasp, const Feasibility& in_tray) {
    if (!grasps.insert(grasp).second) return;
    if (in_tray.unreachable) unreachable.insert(grasp);
    if (first.empty()) first = in_tray.reason();
  }
  [[nodiscard]] std::string reason() const {
    return "no grasp usable at a placement is feasible in its tray (of " + std::to_string(grasps.size()) + ": " +
           std::to_string(grasps.size() - unreachable.size()) + " collide there, " + std::to_string(unreachable.size()) +
           " out of the arm's reach; first: " + first + ")";
  }
};

/// A transport's `why` when a present part blocks its grasp class (tool_reaches_or_blocked reads it).
constexpr std::string_view kBlockedTransport = "transport: a present part blocks the grasp";

/// The grasp that stands for the class of `blockers` among `classes` (candidates in quality order,
/// placements in order): SPEC 5.8 picks from the approach pose above the tray, so the first whose
/// approach axis z_G, with the part in its tray (R_WA), points down within 30 deg of the vertical;
/// else the one pointing down the most. A side approach starts 50 mm back inside the tray's wall.
/// Among the steep ones, those closing across the part's removal axis `removal_A` (more than 60 deg
/// from it) come first: a grasp closing along it has a pad ahead of the part on its way into the
/// fit (a rod held by its end faces drags a finger through the bores it is pushed into; the
/// assembly task moves the part alone, so only the transport's goal would catch it).
GraspClass picked_from_above(const std::vector<GraspClass>& classes, const PartMask& blockers, const Eigen::Matrix3d& R_WA,
                             const Eigen::Vector3d& removal_A) {
  const double steep = std::cos(30.0 * std::numbers::pi / 180.0), along = std::cos(60.0 * std::numbers::pi / 180.0);
  const GraspClass* best = nullptr;
  const GraspClass* first_steep = nullptr;
  double best_down = -2.0;
  for (const GraspClass& c : classes) {
    if (c.blockers != blockers) continue;
    const double down = -(R_WA * c.grasp.T_AG.linear().col(2)).z();
    if (down >= steep && std::abs(c.grasp.T_AG.linear().col(1).dot(removal_A)) < along) return c;
    if (down >= steep && first_steep == nullptr) first_steep = &c;
    if (down > best_down) best = &c, best_down = down;
  }
  return first_steep != nullptr ? *first_steep : *best;
}

/// Per part, its usable grasp classes at any placement: the parts its grasps hit in the complete
/// product, minimal sets only, each represented by picked_from_above. A grasp that is infeasible in the part's tray (SPEC 5.8: the arm
/// reaches the grasp at pick), hits the part itself, a cell body or the base part (in every
/// subassembly, SPEC 4.1), or is out of reach at the placement is no grasp at all. `why[k]` says
/// why part k has no class ("" when it has one).
std::vector<std::vector<GraspClass>> grasp_classes(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                                   const Cell& cell, const ProductGrasps& grasps, std::vector<std::string>& why) {
  const std::size_t n = assembly.parts.size();
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < n; ++i) index[assembly.parts[i].name] = static_cast<int>(i);
  std::vector<std::vector<GraspClass>> out(n);
  why.assign(n, "");
  const auto base = static_cast<int>(assembly.base_index());
  for (const PartGrasps& pg : grasps.parts) {
    std::vector<GraspClass> classes;
    TrayFailures tray;  // of the grasps usable at a placement
    std::set<std::size_t> base_hits;  // grasps meeting the base at a placement (for the reason)
    for (std::size_t c = 1; c < pg.feasibility.size(); ++c)  // context 0 is "pick"
      for (std::size_t g = 0; g < pg.feasibility[c].size(); ++g) {
        const Feasibility& f = pg.feasibility[c][g];
        if (f.hits_part || f.unreachable) continue;
        PartMask mask(words_for(n), 0);
        bool only_parts = true, hits_base = false;
        for (const std::string& body : f.obstacles) {
          const auto it = index.find(body);
          hits_base = hits_base || (it != index.end() && it->second == base);
          only_parts = only_parts && it != index.end() && it->second != base;
          if (it != index.end()) set_bit(mask, it->second);
        }
        if (hits_base) base_hits.insert(g);
        if (!only_parts) continue;
        const Feasibility& in_tray = pg.feasibility[0][g];
        if (!in_tray.feasible()) {
          tray.add(g, in_tray);
          continue;
        }
        classes.push_back({std::move(mask), pg.candidates[g], grasp_detail(static_cast<int>(c) - 1, pg.tool, pg.candidates[g].T_AG), {}});
      }
    out[pg.part] = minimal_classes(classes);
    Eigen::Isometry3d T_TA;
    const int tray_index = cell.tray_of(assembly.parts[pg.part].name, &T_TA);
    if (tray_index >= 0) {
      const Eigen::Matrix3d R_WA = (cell.trays[static_cast<std::size_t>(tray_index)].T_WT * T_TA).linear();
      const Eigen::Vector3d removal_A = removal_direction(relations, static_cast<int>(pg.part), {});
      for (GraspClass& c : out[pg.part]) c = picked_from_above(classes, c.blockers, R_WA, removal_A);
    }
    for (GraspClass& c : out[pg.part])
      for (const GraspClass& member : classes)
        if (member.blockers == c.blockers && member.grasp.T_AG.matrix() == c.grasp.T_AG.matrix())
          c.placements.push_back(member.detail.placement);
    if (out[pg.part].empty() && tray.grasps.empty())
      why[pg.part] = base_hits.empty() ? "no grasp usable at any placement"
                                       : "no grasp usable at any placement (" + std::to_string(base_hits.size()) + " of " +
                                             std::to_string(pg.candidates.size()) + " hit the base part '" +
                                             assembly.parts[static_cast<std::size_t>(base)].name + "', present in every subassembly)";
    else if (out[pg.part].empty()) why[pg.part] = tray.reason();
  }
  return out;
}

struct Job {
  int part = 0;
  std::uint64_t subset = 0;  // bit j: context[j] present
  bool pick = false;         // the part's picking tasks instead of an assembly plan
};

/// A task's policy by options.planner, else (unsolved) by the fallback; `planner` names the one used.
Policy solve_task(const PlanningProblem& problem, const Algorithm2Options& options, std::string& planner) {
  const auto solve = [&](const std::string& name, long iterations) {
    auto p = make_planner(name);
    p->setup(problem);
    Termination termination = Termination::seconds(options.time_limit);
    termination.max_iterations = iterations;
    return p->solve(termination);
  };
  planner = options.planner;
  Policy policy = solve(options.planner, options.iterations);
  if (!policy.solved && !options.fallback.empty() && options.fallback != options.planner) {
    planner = options.fallback;
    policy = solve(options.fallback, options.fallback_iterations);
  }
  return policy;
}

/// The options' overrides on a task's problem: gamma (when given), particles, seed.
void apply_options(PlanningProblem& problem, const Algorithm2Options& options, std::uint64_t seed) {
  if (options.gamma >= 0.0) problem.gamma = options.gamma;
  problem.particles = options.particles;
  problem.seed = seed;
}

/// A picking or transport task planned (SPEC 5.8): not planned when its start or goal pose
/// collides (no motion can begin or end there), else solved by solve_task; `file` names its
/// policy when policies are kept.
PlannedToolTask plan_tool_task(const PlanningProblem& problem, int grasp, const Algorithm2Options& options,
                               const PolicyHeader& header, const std::string& file) {
  PlannedToolTask out;
  out.grasp = grasp;
  if (const std::string end = colliding_end(problem); !end.empty()) {
    out.why = header.task + ": the " + end + " pose collides";
    return out;
  }
  const Policy policy = solve_task(problem, options, out.planner);
  out.solved = policy.solved;
  const PolicyScore s = score(policy, problem.gamma, problem.rho);
  if (out.solved) out.us = s.us;
  else out.why = header.task + ": not solved by " + out.planner;
  if (options.keep_policies) {
    out.policy_file = file;
    out.policy = policy_json(header, policy, s);
  }
  return out;
}

ToolTaskOptions tool_task_options(const Algorithm2Options& options) {
  ToolTaskOptions tool;
  tool.eps_c = options.eps_c;
  return tool;
}

/// `<part>_<subassembly mask>_transport<grasp class>.json`, `<part>_pick<grasp class>.json`.
std::string tool_policy_file(const std::string& stem, const char* task, int grasp) {
  return stem + "_" + task + std::to_string(grasp) + ".json";
}

/// Per grasp class, the transport of the part (SPEC 5.8) to the assembly task's start `problem`
/// with the parts of `plan` on the fixture at the class's placement; only for a solved plan.
std::vector<PlannedToolTask> plan_transports(const geometry::Assembly& assembly, const Cell& cell,
                                             const std::vector<GraspClass>& grasps, const PlannedSubassembly& plan,
                                             const std::vector<bool>& present, const PlanningProblem& problem,
                                             const Algorithm2Options& options) {
  std::vector<PlannedToolTask> out;
  const std::string stem = plan_stem(assembly, plan);
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const int grasp = static_cast<int>(g);
    std::string blockers;  // the present parts the grasp hits, named for the reason
    for (int i : plan.with)
      if (has_bit(grasps[g].blockers, i)) blockers += (blockers.empty() ? "" : ", ") + assembly.parts[static_cast<std::size_t>(i)].name;
    if (!plan.solved || !blockers.empty()) {
      PlannedToolTask skipped;
      skipped.grasp = grasp;
      skipped.why = plan.solved ? std::string(kBlockedTransport) + " (" + blockers + ")"
                                : "transport: the assembly task is not solved";
      out.push_back(std::move(skipped));
      continue;
    }
    PlannedToolTask kept;  // the first solved transport, else the first placement's failure
    kept.grasp = grasp;
    for (std::size_t i = 0; i < grasps[g].placements.size() && !kept.solved; ++i) {
      const int placement = grasps[g].placements[i];
      TaskWorld world;
      PlanningProblem transport = transport_task_to(assembly, cell, plan.part, grasps[g].grasp, present, placement,
                                                    problem.start, tool_task_options(options), world);
      apply_options(transport, options, tool_task_seed(problem.seed, SeedTask::transport, grasp));
      const PolicyHeader header{options.input, assembly.parts[static_cast<std::size_t>(plan.part)].name, "transport",
                                placement, transport.gamma, transport.particles, transport.seed};
      PlannedToolTask task = plan_tool_task(transport, grasp, options, header, tool_policy_file(stem, "transport", grasp));
      task.placement = placement;
      if (i == 0 || task.solved) kept = std::move(task);
    }
    out.push_back(std::move(kept));
  }
  return out;
}

/// Per grasp class, the picking task of part k (SPEC 5.8).
std::vector<PlannedToolTask> plan_picks(const geometry::Assembly& assembly, const Cell& cell, int part,
                                        const std::vector<GraspClass>& grasps, const Algorithm2Options& options) {
  std::vector<PlannedToolTask> out;
  const std::string& name = assembly.parts[static_cast<std::size_t>(part)].name;
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const int grasp = static_cast<int>(g);
    TaskWorld world;
    PlanningProblem pick = pick_task(assembly, cell, part, grasps[g].grasp, tool_task_options(options), world);
    apply_options(pick, options, tool_task_seed(plan_seed(options.seed, part, 0), SeedTask::pick, grasp));
    const PolicyHeader header{options.input, name, "pick", 0, pick.gamma, pick.particles, pick.seed};
    out.push_back(plan_tool_task(pick, grasp, options, header, tool_policy_file(name, "pick", grasp)));
  }
  return out;
}

/// The plan of `job` with the part inserted along `insertion` (A): the assembly task, then its
/// transports (SPEC 5.8).
PlannedSubassembly plan_along(const geometry::Assembly& assembly, const Cell& cell, const std::vector<GraspClass>& grasps,
                              const Job& job, const std::vector<int>& with, const AssemblyTaskOptions& task,
                              const Algorithm2Options& options) {
  PlannedSubassembly out;
  out.part = job.part;
  out.with = with;
  out.insertion = task.insertion;
  std::vector<bool> present(assembly.parts.size(), false);
  for (int i : out.with) present[static_cast<std::size_t>(i)] = true;
  TaskWorld world;
  PlanningProblem problem = assembly_task(assembly, job.part, present, task, world);
  apply_options(problem, options, plan_seed(options.seed, job.part, job.subset));
  // A start inside a present part (the straight approach into the fit is blocked, tasks.hpp) is
  // no plan: planners would only spend their initial belief's redraws and every expansion on it.
  if (!blocked_start(problem)) {
    const Policy policy = solve_task(problem, options, out.planner);
    out.solved = policy.solved;
    const PolicyScore s = score(policy, problem.gamma, problem.rho);
    if (out.solved) {
      out.us = s.us;
      out.contact_share = s.contact_share;
    }
    if (options.keep_policies) {
      out.policy_file = policy_file_name(assembly, out);
      out.policy = policy_json({options.input, assembly.parts[static_cast<std::size_t>(job.part)].name, "assembly", 0,
                                problem.gamma, problem.particles, problem.seed},
                               policy, s);
    }
  }
  out.transports = plan_transports(assembly, cell, grasps, out, present, problem, options);
  return out;
}

/// Whether a plan's tool can bring the part: some transport solved, or every one skipped because
/// a present part blocks its grasp (which no other way in mends).
bool tool_reaches_or_blocked(const PlannedSubassembly& plan) {
  const bool blocked = !plan.transports.empty() && std::all_of(plan.transports.begin(), plan.transports.end(), [](const PlannedToolTask& t) {
    return t.why.rfind(kBlockedTransport, 0) == 0;
  });
  return blocked || std::any_of(plan.transports.begin(), plan.transports.end(), [](const PlannedToolTask& t) { return t.solved; });
}

PlannedSubassembly plan_one(const geometry::Assembly& assembly, const relations::RelationSet& relations, const Cell& cell,
                            const std::vector<int>& context, const std::vector<GraspClass>& grasps, const Job& job,
                            const Algorithm2Options& options) {
  std::vector<int> with;
  for (std::size_t j = 0; j < context.size(); ++j)
    if ((job.subset >> j) & 1U) with.push_back(context[j]);
  AssemblyTaskOptions task = subassembly_task_options(relations, job.part, with, options.eps_c);
  PlannedSubassembly first = plan_along(assembly, cell, grasps, job, with, task, options);
  // A part free both ways along its insertion line (a shaft through a hub, a pin) comes from the
  // side its tool reaches: held by the end that stands out above, it cannot come up from below.
  // Which side that is shows only in the transports, so the other way is planned when they fail
  // and the part can leave along the insertion direction (so come in against it).
  if (tool_reaches_or_blocked(first) || !free_along(relations, job.part, with, task.insertion)) return first;
  task.insertion = -task.insertion;
  PlannedSubassembly second = plan_along(assembly, cell, grasps, job, with, task, options);
  return tool_reaches_or_blocked(second) ? second : first;
}

void encode_tool_tasks(parallel::ByteWriter& out, const std::vector<PlannedToolTask>& tasks) {
  out.u64(tasks.size());
  for (const PlannedToolTask& t : tasks) {
    out.i64(t.grasp);
    out.i64(t.placement);
    out.u64(t.solved ? 1 : 0);
    out.text(t.planner);
    out.f64(t.us);
    out.text(t.why);
    out.text(t.policy);
    out.text(t.policy_file);
  }
}

std::vector<PlannedToolTask> decode_tool_tasks(parallel::ByteReader& in) {
  std::vector<PlannedToolTask> tasks(in.u64());
  for (PlannedToolTask& t : tasks) {
    t.grasp = static_cast<int>(in.i64());
    t.placement = static_cast<int>(in.i64());
    t.solved = in.u64() != 0;
    t.planner = in.text();
    t.us = in.f64();
    t.why = in.text();
    t.policy = in.text();
    t.policy_file = in.text();
  }
  return tasks;
}

/// A plan's outcome as the bytes parallel::distribute moves and a checkpoint keeps.
std::string encode_plan(const PlannedSubassembly& p) {
  parallel::ByteWriter out;
  out.i64(p.part);
  out.ints(p.with);
  out.u64(p.solved ? 1 : 0);
  out.text(p.planner);
  out.f64(p.us);
  out.f64(p.contact_share);
  for (Eigen::Index i = 0; i < 3; ++i) out.f64(p.insertion[i]);
  out.text(p.policy);
  out.text(p.policy_file);
  encode_tool_tasks(out, p.transports);
  return std::move(out).bytes();
}

PlannedSubassembly decode_plan(const std::string& bytes) {
  parallel::ByteReader in(bytes);
  PlannedSubassembly p;
  p.part = static_cast<int>(in.i64());
  p.with = in.ints<int>();
  p.solved = in.u64() != 0;
  p.planner = in.text();
  p.us = in.f64();
  p.contact_share = in.f64();
  for (Eigen::Index i = 0; i < 3; ++i) p.insertion[i] = in.f64();
  p.policy = in.text();
  p.policy_file = in.text();
  p.transports = decode_tool_tasks(in);
  return p;
}

std::string encode_picks(const std::vector<PlannedToolTask>& picks) {
  parallel::ByteWriter out;
  encode_tool_tasks(out, picks);
  return std::move(out).bytes();
}

std::vector<PlannedToolTask> decode_picks(const std::string& bytes) {
  parallel::ByteReader in(bytes);
  return decode_tool_tasks(in);
}

/// A job's expected cost: the triangles its collision checks meet (assembly: the moving part and
/// those present; picking: every part, all in their trays).
double expected_cost(const geometry::Assembly& assembly, const std::vector<int>& context, const Job& job) {
  const auto triangles = [&](std::size_t i) { return static_cast<double>(assembly.parts[i].mesh.triangles.size()); };
  double sum = triangles(static_cast<std::size_t>(job.part));
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    if (job.pick && static_cast<int>(i) != job.part) sum += triangles(i);
  for (std::size_t j = 0; j < context.size(); ++j)
    if (!job.pick && ((job.subset >> j) & 1U)) sum += triangles(static_cast<std::size_t>(context[j]));
  return sum;
}

/// The subsets of part k's context an order can present: every order starts with the base
/// (SPEC 4.3), so the base itself goes in alone and any other part finds the base in place
/// whenever it is in the part's context; a subset without it would be planned for no order.
std::vector<std::uint64_t> reachable_subsets(int k, int base, const std::vector<int>& context) {
  if (k == base) return {0};
  const auto at = std::find(context.begin(), context.end(), base);
  const std::uint64_t needed = at == context.end() ? 0 : std::uint64_t{1} << (at - context.begin());
  std::vector<std::uint64_t> out;
  for (std::uint64_t s = 0; s < (std::uint64_t{1} << context.size()); ++s)
    if ((s & needed) == needed) out.push_back(s);
  return out;
}

/// Every part's context and the jobs over them: the (part, subset) plans in (part, subset) order,
/// then one picking job per part.
std::vector<Job> context_jobs(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                              const Algorithm2Options& options, Algorithm2Result& result) {
  std::vector<Job> jobs;
  for (int k = 0; k < static_cast<int>(assembly.parts.size()); ++k) {
    bool cut = false;
    result.contexts.push_back(motion_context(assembly, relations, k, removal_direction(relations, k, {}), options, cut));
    if (cut)
      result.warnings.push_back("part '" + assembly.parts[static_cast<std::size_t>(k)].name + "': context cut to the " +
                                std::to_string(options.max_context) + " nearest parts (--max-context)");
    for (std::uint64_t s : reachable_subsets(k, static_cast<int>(assembly.base_index()), result.contexts.back()))
      jobs.push_back({k, s, false});
  }
  for (int k = 0; k < static_cast<int>(assembly.parts.size()); ++k) jobs.push_back({k, 0, true});
  return jobs;
}

/// A candidate motion set: its blockers and what it is.
struct SetCandidate {
  PartMask blockers;
  relations::MotionData::SetDetail detail;
};

/// The lowest US of the solved tasks, or nothing when none is solved.
std::optional<double> best_us(const std::vector<const PlannedToolTask*>& tasks) {
  std::optional<double> best;
  for (const PlannedToolTask* t : tasks)
    if (t->solved) best = std::min(best.value_or(t->us), t->us);
  return best;
}

/// Why part k has no motion set, from its first failure along pick, assembly, transport. A
/// transport's failure is told for the solved plan with the most parts present (the last of
/// them in subset order): the subassembly an order reaches with the part's surroundings in place,
/// where the empty one's failure (the base is in every order) says least.
std::string no_set_reason(const std::string& grasp_why, const std::vector<PlannedToolTask>& picks,
                          const std::vector<const PlannedSubassembly*>& plans) {
  if (!grasp_why.empty()) return grasp_why;
  if (std::none_of(picks.begin(), picks.end(), [](const PlannedToolTask& t) { return t.solved; }))
    return "picking failed with every grasp (first: " + picks.front().why + ")";
  const PlannedSubassembly* fullest = nullptr;
  for (const PlannedSubassembly* p : plans)
    if (p->solved && (fullest == nullptr || p->with.size() >= fullest->with.size())) fullest = p;
  if (fullest == nullptr) return "no assembly task into a subassembly of its context was solved";
  for (const PlannedToolTask& t : fullest->transports)
    if (!t.solved)
      return "no solved assembly task has a solved transport and pick (with the most parts present: " + t.why + ")";
  return "no grasp class with a solved pick has a solved transport";
}

/// The motion section from the plans (grouped by part, (part, subset) order), picks and grasp
/// classes: per part one set per minimal (plan blockers | grasp blockers) over the (plan, grasp
/// class) pairs whose assembly, transport and pick are solved, described by its grasp and
/// policies; US per task; the reason for every part without a set.
relations::MotionData motion_data(std::size_t n, const std::vector<std::vector<int>>& contexts,
                                  const std::vector<PlannedSubassembly>& plans, const std::vector<std::vector<GraspClass>>& grasps,
                                  const std::vector<std::vector<PlannedToolTask>>& picks, const std::vector<std::string>& grasp_why) {
  relations::MotionData data;
  data.feasible = relations::IntMatrix::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  data.set_masks.resize(n);
  data.set_details.resize(n);
  data.uncertainty.resize(n);
  data.reasons.resize(n);
  std::vector<std::vector<const PlannedSubassembly*>> by_part(n);
  for (const PlannedSubassembly& p : plans) by_part[static_cast<std::size_t>(p.part)].push_back(&p);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<const PlannedToolTask*> all_picks;
    for (const PlannedToolTask& t : picks[k]) all_picks.push_back(&t);
    data.uncertainty[k].pick = best_us(all_picks).value_or(1.0);
    std::optional<double> transport;
    std::vector<SetCandidate> candidates;
    for (const PlannedSubassembly* p : by_part[k]) {
      if (!p->solved) continue;
      PartMask with(words_for(n), 0), lacking(words_for(n), 0);
      for (int i : p->with) set_bit(with, i);
      for (int i : contexts[k])
        if (!has_bit(with, i)) set_bit(lacking, i);
      std::vector<const PlannedToolTask*> usable;  // transports whose grasp is picked too
      for (const PlannedToolTask& t : p->transports) {
        const auto g = static_cast<std::size_t>(t.grasp);
        if (!t.solved || !picks[k][g].solved) continue;
        usable.push_back(&t);
        SetCandidate c{lacking, grasps[k][g].detail};
        c.detail.placement = t.placement;
        for (std::size_t w = 0; w < c.blockers.size(); ++w) c.blockers[w] |= grasps[k][g].blockers[w];
        c.detail.policy = p->policy_file;
        c.detail.pick_policy = picks[k][g].policy_file;
        c.detail.transport_policy = t.policy_file;
        c.detail.insertion = p->insertion;
        candidates.push_back(std::move(c));
      }
      const std::optional<double> entry_transport = best_us(usable);
      if (entry_transport) transport = std::min(transport.value_or(*entry_transport), *entry_transport);
      data.uncertainty[k].assembly.push_back({with, p->us, entry_transport});
    }
    data.uncertainty[k].transport = transport.value_or(1.0);
    std::vector<PartMask> masks;
    for (const SetCandidate& c : candidates) masks.push_back(c.blockers);
    for (std::size_t b : minimal_indices(masks)) {
      PartMask feasible_with(words_for(n), 0);
      for (int i = 0; i < static_cast<int>(n); ++i)
        if (i != static_cast<int>(k) && !has_bit(masks[b], i)) {
          set_bit(feasible_with, i);
          data.feasible(i, static_cast<Eigen::Index>(k)) = 1;
        }
      data.set_masks[k].push_back(std::move(feasible_with));
      data.set_details[k].push_back(candidates[b].detail);
    }
    if (data.set_masks[k].empty()) data.reasons[k] = no_set_reason(grasp_why[k], picks[k], by_part[k]);
  }
  return data;
}

}  // namespace

void check_options(const Algorithm2Options& a) {
  const auto& names = planner_names();
  if (std::find(names.begin(), names.end(), a.planner) == names.end())
    throw InputError("--planner: unknown planner \"" + a.planner + "\"");
  if (!a.fallback.empty() && std::find(names.begin(), names.end(), a.fallback) == names.end())
    throw InputError("--fallback: unknown planner \"" + a.fallback + "\" (or \"\" for none)");
  if (a.placements < 1) throw InputError("--placements: expected at least 1, got " + std::to_string(a.placements));
  if (a.max_context < 0 || a.max_context > 16) throw InputError("--max-context: expected 0..16, got " + std::to_string(a.max_context));
  if (!(a.time_limit > 0.0)) throw InputError("--time-limit: expected a positive number of seconds");
  if (a.iterations < -1 || a.iterations == 0) throw InputError("--iterations: expected a positive count or -1 (none)");
  if (a.fallback_iterations < -1 || a.fallback_iterations == 0)
    throw InputError("--fallback-iterations: expected a positive count or -1 (none)");
  if (a.particles < 1) throw InputError("--particles: expected at least 1");
  if (a.gamma > 1.0) throw InputError("--gamma: expected a value in [0, 1]");
}

std::string policy_file_name(const geometry::Assembly& assembly, const PlannedSubassembly& plan) {
  return plan_stem(assembly, plan) + ".json";
}

Eigen::Vector3d removal_direction(const relations::RelationSet& relations, int part, const std::vector<int>& present) {
  if (relations.removal.empty()) return Eigen::Vector3d::UnitZ();
  const relations::Removal& removal = relations.removal[static_cast<std::size_t>(part)];
  if (removal.directions.empty()) return Eigen::Vector3d::UnitZ();
  for (std::size_t d = 0; d < removal.directions.size(); ++d)
    if (removal.free_from(present, d)) return removal.directions[d];
  return removal.directions.front();
}

bool free_along(const relations::RelationSet& relations, int part, const std::vector<int>& present, const Eigen::Vector3d& removal) {
  if (relations.removal.empty()) return false;
  const relations::Removal& r = relations.removal[static_cast<std::size_t>(part)];
  const Eigen::Vector3d u = removal.normalized();
  for (std::size_t d = 0; d < r.directions.size(); ++d)
    if (r.directions[d].dot(u) > 1.0 - 1e-9 && r.free_from(present, d)) return true;
  return false;
}

AssemblyTaskOptions subassembly_task_options(const relations::RelationSet& relations, int part, const std::vector<int>& with,
                                             double eps_c) {
  AssemblyTaskOptions task;
  task.insertion = -removal_direction(relations, part, with);
  task.eps_c = eps_c;
  for (const relations::Contact& c : relations.contacts) {
    const int other = c.moving == part ? c.reference : c.reference == part ? c.moving : -1;
    if (other < 0 || std::find(with.begin(), with.end(), other) == with.end()) continue;
    for (const relations::Patch& p : c.patches)
      if (p.thread) task.thread_length = std::max(task.thread_length, p.thread_max - p.thread_min);
  }
  return task;
}

std::vector<int> motion_context(const geometry::Assembly& assembly, const relations::RelationSet& relations, int part,
                                const Eigen::Vector3d& removal, const Algorithm2Options& options, bool& cut) {
  const geometry::Part& moving = assembly.parts[static_cast<std::size_t>(part)];
  // The corridor: the part's box at its assembled pose and at its pre-insertion pose (tasks.hpp:
  // its width along the direction plus the task's clearance), and all between.
  const Eigen::Vector3d u = removal.normalized();
  const double travel = moving.bbox.sizes().cwiseProduct(u.cwiseAbs()).sum() + AssemblyTaskOptions{}.clearance;
  Eigen::AlignedBox3d corridor = moving.bbox;
  corridor.extend(moving.bbox.min() + travel * u);
  corridor.extend(moving.bbox.max() + travel * u);
  corridor = Eigen::AlignedBox3d(corridor.min().array() - options.corridor_margin,
                                 corridor.max().array() + options.corridor_margin);
  // Candidates ranked: contact neighbours first, then by box distance to the part.
  std::vector<std::pair<std::pair<int, double>, int>> ranked;
  for (int i = 0; i < static_cast<int>(assembly.parts.size()); ++i) {
    if (i == part) continue;
    const bool touching = relations.contact.size() != 0 && relations.contact(i, part) == 1;
    const Eigen::AlignedBox3d& box = assembly.parts[static_cast<std::size_t>(i)].bbox;
    if (!touching && box_distance(box, corridor) > 0.0) continue;
    ranked.push_back({{touching ? 0 : 1, box_distance(box, moving.bbox)}, i});
  }
  std::sort(ranked.begin(), ranked.end());
  cut = ranked.size() > static_cast<std::size_t>(options.max_context);
  if (cut) ranked.resize(static_cast<std::size_t>(options.max_context));
  std::vector<int> out;
  for (const auto& r : ranked) out.push_back(r.second);
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t algorithm2_plan_count(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                  const Algorithm2Options& options) {
  Algorithm2Result ignored;
  return context_jobs(assembly, relations, options, ignored).size();
}

Algorithm2Result run_algorithm2(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                const Cell& cell, const Algorithm2Options& options, const parallel::Records& records) {
  const std::size_t n = assembly.parts.size();
  Algorithm2Result result;
  const std::vector<Job> jobs = context_jobs(assembly, relations, options, result);

  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  ProductGraspOptions grasp_options;
  grasp_options.placements = options.placements;
  grasp_options.eps_c = options.eps_c;
  std::vector<std::string> grasp_why;
  result.grasps = grasp_classes(assembly, relations, cell, product_grasps(assembly, cell, all, grasp_options), grasp_why);
  for (std::size_t k = 0; k < n; ++k)
    if (!grasp_why[k].empty() && k != assembly.base_index())
      result.warnings.push_back("part '" + assembly.parts[k].name + "': " + grasp_why[k]);

  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0;
  for (const auto& known : records.known) done += known ? 1 : 0;
  const parallel::Records tracked{records.known, [&](std::size_t j, const std::string& plan) {
                                    if (records.on_result) records.on_result(j, plan);
                                    if (options.progress)
                                      options.progress(++done, jobs.size(),
                                                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
                                  }};
  parallel::Jobs plans;
  plans.count = jobs.size();
  for (const Job& job : jobs) plans.cost.push_back(expected_cost(assembly, result.contexts[static_cast<std::size_t>(job.part)], job));
  plans.run = [&](std::size_t j) {
    const Job& job = jobs[j];
    const auto k = static_cast<std::size_t>(job.part);
    if (job.pick) return encode_picks(plan_picks(assembly, cell, job.part, result.grasps[k], options));
    return encode_plan(plan_one(assembly, relations, cell, result.contexts[k], result.grasps[k], job, options));
  };
  const std::vector<std::string> outcomes = parallel::distribute(plans, tracked);
  result.picks.resize(n);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j].pick) result.picks[static_cast<std::size_t>(jobs[j].part)] = decode_picks(outcomes[j]);
    else result.plans.push_back(decode_plan(outcomes[j]));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.motion = motion_data(n, result.contexts, result.plans, result.grasps, result.picks, grasp_why);
  for (std::size_t k = 0; k < n; ++k)
    if (!result.motion.reasons[k].empty() && grasp_why[k].empty() && k != assembly.base_index())
      result.warnings.push_back("part '" + assembly.parts[k].name + "': no motion set: " + result.motion.reasons[k]);
  return result;
}

}  // namespace asmplan::motion
