#pragma once
/// The report's Algorithm 2 (SPEC 5.8, 4.1-4.2): for every part, check its grasps in its tray and
/// at every placement, plan its picking task with each usable grasp, its assembly task into every
/// subassembly of its context and the transport to each assembly task's start, and turn the
/// results into the `motion` section of relations.json (feasible, sets, uncertainty, reasons;
/// docs/formats.md).
///
/// Context: a part's contact neighbours and the parts whose boxes meet its insertion corridor
/// (the part's box swept from its assembled pose to its pre-insertion pose, grown by a margin).
/// Parts outside it neither touch the part's motion nor its grasp, so the subassemblies that
/// matter are the subsets of the context; each is planned once and shared by every order that
/// reaches it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "motion/cell.hpp"
#include "motion/grasps.hpp"
#include "motion/tasks.hpp"
#include "parallel/jobs.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::motion {

struct Algorithm2Options {
  std::string planner = "concerrt";  ///< make_planner name
  int placements = 4;                ///< N^f (SPEC 5.3)
  /// At most this many parts in a context (contact neighbours first, then by box distance):
  /// 2^max_context subassemblies are planned per part.
  int max_context = 6;
  double corridor_margin = 5.0;  ///< mm around the swept box
  double time_limit = 10.0;      ///< seconds per plan (a safety cap; see `iterations`)
  /// Expansions per plan; -1: none. With a limit every plan ends the same way on any machine and
  /// thread count (the time limit is then only a guard against a stuck plan).
  long iterations = 2000;
  /// When `planner` ends unsolved, this planner (same seed, fallback_iterations) decides whether the task
  /// is feasible at all; its plan scores US = 1, the score of a contact-free plan (SPEC 5.7). ""
  /// for none. Why: on the chainsaw a belief planner's expansion costs 0.1-1 s (20 particles, each
  /// swept against meshes of thousands of triangles), so in a budget that keeps Algorithm 2 at
  /// minutes ConCERRT solved 0 of 248 tasks and X^mf forbade every order, although 147 of them
  /// have a collision-free path; eq. 2 asks whether a motion exists, f_u how certain it is.
  std::string fallback = "rrtconnect";
  long fallback_iterations = 2000;  ///< the fallback's expansions (its own budget: RRT-Connect's are cheap)
  int particles = 20;  ///< N (SPEC 5.5)
  double gamma = -1.0;  ///< CERRT weight; < 0: the task's (SPEC 5.8)
  /// Contact tolerance of the grasp and task worlds, mm (SPEC 5.4: asm-motion passes the relations
  /// tolerance); 0: each part's default (scenes.hpp).
  double eps_c = 0.0;
  std::uint64_t seed = 1;  ///< each task's seed is derived from this and (task, part, subassembly, grasp class)
  /// Keep every plan's asmplan.policy text (PlannedSubassembly::policy); `input` names the
  /// assembly file in their headers.
  bool keep_policies = false;
  std::string input;
  /// Called after each finished plan (from a worker thread, serialised): done, total, seconds so far.
  std::function<void(std::size_t, std::size_t, double)> progress;
};

/// One planned picking or transport task of a part with one of its grasp classes (SPEC 5.8): the
/// grasps of a part that the same parts block, represented by the best of them at the first
/// placement where they occur (Algorithm2Result::grasps).
struct PlannedToolTask {
  int grasp = 0;          ///< the grasp class, index into Algorithm2Result::grasps[part]
  int placement = 0;      ///< transport: the fixture placement it was planned for (GraspClass::placements)
  bool solved = false;
  std::string planner;    ///< the planner whose policy this is; "" when nothing was planned
  double us = 1.0;        ///< SPEC 5.7 score when solved
  std::string why;        ///< "" when solved, else one line saying what failed
  std::string policy;       ///< asmplan.policy text (Algorithm2Options::keep_policies), else empty
  std::string policy_file;  ///< its file name when `policy` is kept, else empty
};

/// One planned assembly task: part into the subassembly `with` (a subset of its context), and the
/// transport of the part to that task's pre-insertion pose with each grasp class.
struct PlannedSubassembly {
  int part = 0;
  std::vector<int> with;  ///< present parts, ascending
  bool solved = false;
  std::string planner;    ///< the planner whose policy this is (Algorithm2Options::fallback when it was used); "" when blocked
  double us = 1.0;        ///< SPEC 5.7 score when solved
  double contact_share = 0.0;  ///< PolicyScore::contact_share when solved (the planner comparison, report Fig. 7)
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero();  ///< the unit direction the part moved in (product frame)
  std::string policy;     ///< asmplan.policy text (Algorithm2Options::keep_policies), else empty
  std::string policy_file;  ///< its file name (policy_file_name) when `policy` is kept, else empty
  /// Per grasp class of the part: the transport from above the tray to this plan's start at the
  /// class's placement, with `with` on the fixture. Planned only when the assembly is solved and
  /// no present part blocks the grasp (else unsolved, `why` says so).
  std::vector<PlannedToolTask> transports;
};

/// A usable grasp class of a part (SPEC 5.2): a grasp feasible in the part's tray and at its
/// assembled pose at `detail.placement`, standing for all grasps that the same parts block there.
struct GraspClass {
  relations::PartMask blockers;  ///< the parts whose presence makes the grasp collide
  Grasp grasp;
  relations::MotionData::SetDetail detail;  ///< placement (placements' first), tool, grasp; no policies
  /// The placements where `grasp` is feasible with these blockers, ascending: a transport that
  /// fails at one (the tool at the pre-insertion pose meets the fixture or the table there) is
  /// planned at the next.
  std::vector<int> placements;
};

/// `<part>_<subassembly as hex mask>.json`: the policy file of one planned (part, subassembly).
std::string policy_file_name(const geometry::Assembly& assembly, const PlannedSubassembly& plan);

struct Algorithm2Result {
  relations::MotionData motion;
  std::vector<std::vector<int>> contexts;  ///< per part, its context parts, ascending
  std::vector<PlannedSubassembly> plans;   ///< in (part, subset) order
  std::vector<std::vector<GraspClass>> grasps;       ///< per part, its grasp classes
  std::vector<std::vector<PlannedToolTask>> picks;   ///< per part, the picking task per grasp class
  std::vector<std::string> warnings;       ///< contexts cut to max_context, parts without a usable grasp
  double seconds = 0.0;                    ///< wall time of the planning
};

/// Checks the options a command line sets; throws InputError naming the option (`--planner`,
/// `--placements`, `--fallback`, `--max-context` 0..16, `--iterations`, `--time-limit`, `--particles`, `--gamma`).
void check_options(const Algorithm2Options& options);

/// The context of part k (ascending indices): contact neighbours (relations.contact) and the
/// parts whose boxes meet the corridor along `removal` (unit, A frame), at most `max_context`.
/// @param cut set to true when parts were left out by the cap.
std::vector<int> motion_context(const geometry::Assembly& assembly, const relations::RelationSet& relations, int part,
                                const Eigen::Vector3d& removal, const Algorithm2Options& options, bool& cut);

/// The direction part k leaves along when the parts `present` are in place: the first of its
/// removal candidates (relations.removal) free from every one of them; the first candidate when
/// none is; +z when the relations hold no removal data.
Eigen::Vector3d removal_direction(const relations::RelationSet& relations, int part, const std::vector<int>& present);
/// Whether part k can leave along `removal` (one of its candidates within 1e-9, free from every
/// part of `present`); false without removal data.
bool free_along(const relations::RelationSet& relations, int part, const std::vector<int>& present, const Eigen::Vector3d& removal);

/// The options of part k's assembly task into the parts `with` (ascending), the one way Algorithm 2
/// and asm-motion plan build it: inserted against removal_direction(relations, part, with), so
/// the pre-insertion pose, and the transport's goal there, lie on the side the part leaves by
/// (a nut under a plate: below it); eps_c as given (0: each part's default).
AssemblyTaskOptions subassembly_task_options(const relations::RelationSet& relations, int part, const std::vector<int>& with,
                                             double eps_c);

/**
 * Algorithm 2 over every part (SPEC 5.8): grasps of every part in its tray and at every placement
 * (product_grasps, in the complete product, whose obstacles say which parts block each grasp;
 * only grasps feasible in the tray too form grasp classes), then as parallel jobs (TBB, per-task
 * seeds, results merged in job order, so the output does not depend on the thread count when
 * `iterations` ends the plans): per (part, subset of its context) the assembly task and, when it
 * is solved, the transport to its start with each grasp class at the class's placement; per part
 * the picking task with each grasp class. The motion section: motion set = (grasp class, solved
 * assembly plan) whose pick and transport are solved, feasible with every part outside its
 * blockers (the context parts it was not planned with and the parts its grasp hits), described
 * in set_details by its placement, tool, grasp and policy files; per part the reason when it has
 * no set; US per task (pick: the best grasp's; transport: per subassembly, the best grasp's).
 * The jobs are parallel::distribute jobs (issue 13): over the ranks of an MPI run, the most
 * expensive (most triangles present) first; `records` holds jobs already done (a checkpoint,
 * indexed as the jobs: (part, subset) order, then one picking job per part) and a hook for each
 * new one. Collective under MPI.
 * @pre relations describe `assembly` (same parts, same order).
 */
Algorithm2Result run_algorithm2(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                const Cell& cell, const Algorithm2Options& options, const parallel::Records& records = {});

/// The number of jobs run_algorithm2 runs (the job count of its checkpoint): the (part, subset)
/// plans and one picking job per part.
std::size_t algorithm2_plan_count(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                  const Algorithm2Options& options);

}  // namespace asmplan::motion
