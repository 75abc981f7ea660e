#include "motion/algorithm2.hpp"

#include <algorithm>
#include <chrono>
#include <map>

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

/// A usable grasp class of a part: the parts that block it and the grasp that stands for it (the
/// first, i.e. best-quality, candidate of the first placement with these blockers).
struct GraspClass {
  PartMask blockers;
  relations::MotionData::SetDetail detail;  // placement, tool, grasp; no policy
};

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

/// splitmix64: decorrelated per-plan seeds from (seed, part, subset).
std::uint64_t plan_seed(std::uint64_t seed, int part, std::uint64_t subset) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(part) * 0x100000001B3ULL + subset + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Distance between two boxes (0 when they meet).
double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
  return gap.norm();
}

/// Per part, its usable grasp classes at any placement: the parts its grasps hit in the complete
/// product, minimal sets only. A grasp that hits the part itself, a cell body or is out of reach
/// is no grasp at all.
std::vector<std::vector<GraspClass>> grasp_classes(const geometry::Assembly& assembly, const ProductGrasps& grasps) {
  const std::size_t n = assembly.parts.size();
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < n; ++i) index[assembly.parts[i].name] = static_cast<int>(i);
  std::vector<std::vector<GraspClass>> out(n);
  for (const PartGrasps& pg : grasps.parts) {
    std::vector<GraspClass> classes;
    for (std::size_t c = 1; c < pg.feasibility.size(); ++c)  // context 0 is "pick"
      for (std::size_t g = 0; g < pg.feasibility[c].size(); ++g) {
        const Feasibility& f = pg.feasibility[c][g];
        if (f.hits_part || f.unreachable) continue;
        PartMask mask(words_for(n), 0);
        bool only_parts = true;
        for (const std::string& body : f.obstacles) {
          const auto it = index.find(body);
          only_parts = only_parts && it != index.end();
          if (it != index.end()) set_bit(mask, it->second);
        }
        if (only_parts)
          classes.push_back({std::move(mask), grasp_detail(static_cast<int>(c) - 1, pg.tool, pg.candidates[g].T_AG)});
      }
    out[pg.part] = minimal_classes(classes);
  }
  return out;
}

struct Job {
  int part = 0;
  std::uint64_t subset = 0;  // bit j: context[j] present
};

PlannedSubassembly plan_one(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                            const std::vector<int>& context, const Job& job, const Algorithm2Options& options) {
  PlannedSubassembly out;
  out.part = job.part;
  for (std::size_t j = 0; j < context.size(); ++j)
    if ((job.subset >> j) & 1U) out.with.push_back(context[j]);
  std::vector<bool> present(assembly.parts.size(), false);
  for (int i : out.with) present[static_cast<std::size_t>(i)] = true;
  AssemblyTaskOptions task;
  task.insertion = -removal_direction(relations, job.part, out.with);
  TaskWorld world;
  PlanningProblem problem = assembly_task(assembly, job.part, present, task, world);
  if (options.gamma >= 0.0) problem.gamma = options.gamma;
  problem.particles = options.particles;
  problem.seed = plan_seed(options.seed, job.part, job.subset);
  // A start inside a present part (the straight approach into the fit is blocked, tasks.hpp) is
  // no plan: planners would only spend their initial belief's redraws and every expansion on it.
  if (blocked_start(problem)) return out;
  const auto solve = [&](const std::string& name, long iterations) {
    auto planner = make_planner(name);
    planner->setup(problem);
    Termination termination = Termination::seconds(options.time_limit);
    termination.max_iterations = iterations;
    return planner->solve(termination);
  };
  out.planner = options.planner;
  Policy policy = solve(options.planner, options.iterations);
  if (!policy.solved && !options.fallback.empty() && options.fallback != options.planner) {
    out.planner = options.fallback;
    policy = solve(options.fallback, options.fallback_iterations);
  }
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
  return out;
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
  out.text(p.policy);
  out.text(p.policy_file);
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
  p.policy = in.text();
  p.policy_file = in.text();
  return p;
}

/// A plan's expected cost: the triangles its collision checks meet (the moving part and those present).
double expected_cost(const geometry::Assembly& assembly, const std::vector<int>& context, const Job& job) {
  double triangles = static_cast<double>(assembly.parts[static_cast<std::size_t>(job.part)].mesh.triangles.size());
  for (std::size_t j = 0; j < context.size(); ++j)
    if ((job.subset >> j) & 1U) triangles += static_cast<double>(assembly.parts[static_cast<std::size_t>(context[j])].mesh.triangles.size());
  return triangles;
}

/// Every part's context and the (part, subset) jobs over them, in (part, subset) order.
std::vector<Job> context_jobs(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                              const Algorithm2Options& options, Algorithm2Result& result) {
  std::vector<Job> jobs;
  for (int k = 0; k < static_cast<int>(assembly.parts.size()); ++k) {
    bool cut = false;
    result.contexts.push_back(motion_context(assembly, relations, k, removal_direction(relations, k, {}), options, cut));
    if (cut)
      result.warnings.push_back("part '" + assembly.parts[static_cast<std::size_t>(k)].name + "': context cut to the " +
                                std::to_string(options.max_context) + " nearest parts (--max-context)");
    const std::uint64_t subsets = std::uint64_t{1} << result.contexts.back().size();
    for (std::uint64_t s = 0; s < subsets; ++s) jobs.push_back({k, s});
  }
  return jobs;
}

/// A solved plan as a motion-set ingredient: the context parts it was not planned with.
struct PlanClass {
  PartMask lacking;
  std::string policy;  // its policy file, "" when none is written
};

/// The motion section from the plans (grouped by part, (part, subset) order) and grasp classes:
/// per part one set per minimal (plan blockers | grasp blockers), described by its grasp and plan.
relations::MotionData motion_data(std::size_t n, const std::vector<std::vector<int>>& contexts,
                                  const std::vector<PlannedSubassembly>& plans,
                                  const std::vector<std::vector<GraspClass>>& grasps) {
  relations::MotionData data;
  data.feasible = relations::IntMatrix::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  data.set_masks.resize(n);
  data.set_details.resize(n);
  data.uncertainty.resize(n);
  std::vector<std::vector<PlanClass>> plan_classes(n);
  for (const PlannedSubassembly& p : plans) {
    const auto k = static_cast<std::size_t>(p.part);
    if (!p.solved) continue;
    PartMask with(words_for(n), 0), lacking(words_for(n), 0);
    for (int i : p.with) set_bit(with, i);
    for (int i : contexts[k])
      if (!has_bit(with, i)) set_bit(lacking, i);
    plan_classes[k].push_back({lacking, p.policy_file});
    data.uncertainty[k].assembly.push_back({with, p.us});
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<PartMask> plan_masks;
    for (const PlanClass& c : plan_classes[k]) plan_masks.push_back(c.lacking);
    std::vector<PartMask> blockers;
    std::vector<relations::MotionData::SetDetail> details;
    for (std::size_t plan : minimal_indices(plan_masks))
      for (const GraspClass& grasp : grasps[k]) {
        PartMask both = plan_masks[plan];
        for (std::size_t w = 0; w < both.size(); ++w) both[w] |= grasp.blockers[w];
        blockers.push_back(std::move(both));
        details.push_back(grasp.detail);
        details.back().policy = plan_classes[k][plan].policy;
      }
    for (std::size_t b : minimal_indices(blockers)) {
      PartMask feasible_with(words_for(n), 0);
      for (int i = 0; i < static_cast<int>(n); ++i)
        if (i != static_cast<int>(k) && !has_bit(blockers[b], i)) {
          set_bit(feasible_with, i);
          data.feasible(i, static_cast<Eigen::Index>(k)) = 1;
        }
      data.set_masks[k].push_back(std::move(feasible_with));
      data.set_details[k].push_back(details[b]);
    }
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
  PartMask with(words_for(assembly.parts.size()), 0);
  for (int i : plan.with) set_bit(with, i);
  return assembly.parts[static_cast<std::size_t>(plan.part)].name + "_" + relations::mask_to_hex(with, assembly.parts.size()) +
         ".json";
}

Eigen::Vector3d removal_direction(const relations::RelationSet& relations, int part, const std::vector<int>& present) {
  if (relations.removal.empty()) return Eigen::Vector3d::UnitZ();
  const relations::Removal& removal = relations.removal[static_cast<std::size_t>(part)];
  if (removal.directions.empty()) return Eigen::Vector3d::UnitZ();
  for (std::size_t d = 0; d < removal.directions.size(); ++d)
    if (std::all_of(present.begin(), present.end(), [&](int i) { return removal.free(i, d); }))
      return removal.directions[d];
  return removal.directions.front();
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
  const std::vector<std::vector<GraspClass>> grasps = grasp_classes(assembly, product_grasps(assembly, cell, all, grasp_options));
  for (std::size_t k = 0; k < n; ++k)
    if (grasps[k].empty() && k != assembly.base_index())
      result.warnings.push_back("part '" + assembly.parts[k].name + "': no grasp usable at any placement");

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
    return encode_plan(plan_one(assembly, relations, result.contexts[static_cast<std::size_t>(jobs[j].part)], jobs[j], options));
  };
  for (const std::string& plan : parallel::distribute(plans, tracked)) result.plans.push_back(decode_plan(plan));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.motion = motion_data(n, result.contexts, result.plans, grasps);
  return result;
}

}  // namespace asmplan::motion
