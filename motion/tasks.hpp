#pragma once
/// Planning tasks of SPEC 5.8 for one part: picking (the open tool onto its grasp in the part's
/// tray), transport (tool and held part from above the tray to the pre-insertion pose at a
/// fixture placement) and assembly (the part from its pre-insertion pose to its assembled pose;
/// here the part alone is the moving body, in the product frame A: the tool is not attached to
/// it yet, and the placement, a rigid turn of everything present, does not change it).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "motion/cell.hpp"
#include "motion/grasps.hpp"
#include "motion/planners/planner.hpp"

namespace asmplan::motion {

struct AssemblyTaskOptions {
  Eigen::Vector3d insertion = -Eigen::Vector3d::UnitZ();  ///< direction the part moves in, A frame
  double clearance = 5.0;  ///< pre-insertion: this far beyond where the part comes clear, mm
  double margin = 20.0;    ///< workspace: the box around subassembly and part path grown by this, mm
  double gamma = 0.95;     ///< gamma^a (SPEC 5.8)
  /// Contact tolerance of the task's world, mm (SPEC 5.4: the relations tolerance, which
  /// asm-motion passes); 0: default_eps_c of the moving part (scenes.hpp).
  double eps_c = 0.0;
  /// The axial length over which the part screws into a present part (the span of both parts'
  /// threads in a thread patch of the relations, SPEC 3, whatever the part's label), mm; 0: none. A nut modelled with a helical
  /// thread cannot be pushed home or pulled out straight over that length.
  double thread_length = 0.0;
};

/// The shapes and world a task plans in; keep alive while planning (the problem points at it).
struct TaskWorld {
  std::vector<ShapePtr> shapes;
  std::unique_ptr<CollisionWorld> world;
};

/**
 * The assembly task (SPEC 5.8) of part `part` into the parts with present[i] set, all at their
 * assembled poses in A (= W here): the moving body is the part, the goal its assembled pose
 * (identity; for a screw, bolt, nut or `threaded` part that interferes there, as cosmetic threads
 * do, or on the straight way in, as modelled helical threads do, where its thread engages: the
 * first contact of the straight insertion), the goal contact state its
 * contacts there, the start the pre-insertion pose (the
 * assembled pose moved against `insertion`, by steps of 0.5 mm, until the part is out of its fit:
 * clear of the subassembly by the initial belief's 2-sigma reach plus eps_c; then by `clearance`
 * more; when the straight way out collides first, the start is where it does plus `clearance`,
 * which blocked_start reports), the
 * workspace the box around the present parts and both poses grown by `margin`, rho half the
 * part's bounding-box diagonal, eps_c options.eps_c (else the part's default, scenes.hpp).
 * @throws std::invalid_argument when `part` is present too or out of range.
 */
PlanningProblem assembly_task(const geometry::Assembly& assembly, int part, const std::vector<bool>& present,
                              const AssemblyTaskOptions& options, TaskWorld& world);

struct ToolTaskOptions {
  double approach = 50.0;  ///< pick: the start this far back from the grasp along the approach axis z_G, mm
  double lift = 10.0;      ///< transport: the held part's lowest point this far above its tray's rim at the start, mm
  double margin = 50.0;    ///< workspace: the box around the task's poses and bodies grown by this, mm
  double gamma_pick = 0.95, gamma_transport = 0.0;  ///< gamma^p, gamma^t (SPEC 5.8)
  /// The open gripper's pads: min(stroke, width + 2 this) apart (GraspOptions::open_clearance).
  double open_clearance = GraspOptions{}.open_clearance;
  double eps_c = 0.0;  ///< as AssemblyTaskOptions::eps_c
};

/**
 * The picking task (SPEC 5.8) of `part` by `grasp` (T_AG, motion/grasps.hpp): the cell with every
 * part resting in its tray (tray_scene); the moving body the open tool (gripper pads open as for
 * the grasp check, or the screwdriver); the goal the tool's TCP at the grasp, T_WT T_TA T_AG; the
 * start that pose moved `approach` back along its approach axis z_G; the workspace the box around
 * the part, its tray and the start, grown by `margin`; the goal contact state the tool's contacts
 * at the goal; rho half the part's box diagonal; gamma^p.
 * @throws std::invalid_argument when `part` is out of range or in no tray of `cell`.
 */
PlanningProblem pick_task(const geometry::Assembly& assembly, const Cell& cell, int part, const Grasp& grasp,
                          const ToolTaskOptions& options, TaskWorld& world);

/**
 * The transport task (SPEC 5.8) of `part` held by `grasp` into the subassembly `present` on the
 * fixture at placement `placement` (placements(base), SPEC 5.3; A at T_WA = T_WX T_X_A): the cell
 * with the other parts in their trays and the present parts at T_WA; the moving body the tool
 * closed on the part (gripper pads grasp.width apart) with the part attached at T_GP = T_AG^-1;
 * the start the picking goal lifted until the part's lowest point is `lift` above its tray's rim;
 * the goal the tool where the part is at its pre-insertion pose (assembly_task's start, with
 * `assembly_options`) at T_WA; no goal contact; the workspace the box around both poses and the
 * subassembly, grown by `margin`; gamma^t.
 * @throws std::invalid_argument for a bad part, a part in no tray, a present moving part, or a
 * placement the base part does not have.
 */
PlanningProblem transport_task(const geometry::Assembly& assembly, const Cell& cell, int part, const Grasp& grasp,
                               const std::vector<bool>& present, int placement, const AssemblyTaskOptions& assembly_options,
                               const ToolTaskOptions& options, TaskWorld& world);

/// The transport task as above, ending where the part is at `pre_insertion` (T_A, the start of
/// the assembly task it leads to, which a caller that planned that task already has).
PlanningProblem transport_task_to(const geometry::Assembly& assembly, const Cell& cell, int part, const Grasp& grasp,
                                  const std::vector<bool>& present, int placement, const Eigen::Isometry3d& pre_insertion,
                                  const ToolTaskOptions& options, TaskWorld& world);

/// Whether the problem's start pose collides (the straight approach into the part's fit is
/// blocked by a present part, assembly_task): no plan can begin there.
bool blocked_start(const PlanningProblem& problem);

/// Which end of the problem collides, "start" or "goal" (checked in that order), or "" when
/// neither does: no motion can begin or end there, so Algorithm 2 plans no such picking or
/// transport task and asm-motion plan warns about it.
std::string colliding_end(const PlanningProblem& problem);

}  // namespace asmplan::motion
