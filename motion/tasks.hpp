#pragma once
/// Planning tasks of SPEC 5.8 for one part. Implemented so far: the assembly task with the
/// held part as the moving body (the tool is not attached yet; picking and transport, which
/// need the cell's trays and a grasp, are not built).
#include <Eigen/Geometry>
#include <vector>

#include "geometry/assembly.hpp"
#include "motion/planners/planner.hpp"

namespace asmplan::motion {

struct AssemblyTaskOptions {
  Eigen::Vector3d insertion = -Eigen::Vector3d::UnitZ();  ///< direction the part moves in, A frame
  double clearance = 5.0;  ///< pre-insertion: this far beyond where the part comes clear, mm
  double margin = 20.0;    ///< workspace: the box around subassembly and part path grown by this, mm
  double gamma = 0.95;     ///< gamma^a (SPEC 5.8)
};

/// The shapes and world a task plans in; keep alive while planning (the problem points at it).
struct TaskWorld {
  std::vector<ShapePtr> shapes;
  std::unique_ptr<CollisionWorld> world;
};

/**
 * The assembly task (SPEC 5.8) of part `part` into the parts with present[i] set, all at their
 * assembled poses in A (= W here): the moving body is the part, the goal its assembled pose
 * (identity), the goal contact state its contacts there, the start the pre-insertion pose (the
 * assembled pose moved against `insertion`, by steps of 0.5 mm, until the part is out of its fit:
 * clear of the subassembly by the initial belief's 2-sigma reach plus eps_c; then by `clearance`
 * more; when the straight way out collides first, the start is where it does plus `clearance`,
 * which blocked_start reports), the
 * workspace the box around the present parts and both poses grown by `margin`, rho half the
 * part's bounding-box diagonal, eps_c the part's default (scenes.hpp).
 * @throws std::invalid_argument when `part` is present too or out of range.
 */
PlanningProblem assembly_task(const geometry::Assembly& assembly, int part, const std::vector<bool>& present,
                              const AssemblyTaskOptions& options, TaskWorld& world);

/// Whether the problem's start pose collides (the straight approach into the part's fit is
/// blocked by a present part, assembly_task): no plan can begin there.
bool blocked_start(const PlanningProblem& problem);

}  // namespace asmplan::motion
