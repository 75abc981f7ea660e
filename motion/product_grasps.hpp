#pragma once
/// The grasps of a product's parts in the contexts asm-motion reports (SPEC 5.2, 5.3, 5.9): each
/// part in its tray ("pick") and at its assembled pose in the complete product on the fixture at
/// each placement k ("assembled/k"). The complete product is the most crowded subassembly the
/// part is ever in: a grasp feasible there is collision-free in every subassembly j at placement
/// k too (fewer bodies, same tool pose, same arm answer); the planners (SPEC 5.8) check the
/// subassemblies of an order themselves.
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "motion/cell.hpp"
#include "motion/grasps.hpp"
#include "motion/ik.hpp"
#include "motion/placements.hpp"

namespace asmplan::motion {

/// IkOptions with 8 starts (ProductGraspOptions::ik).
inline IkOptions grasp_ik_options() {
  IkOptions ik;
  ik.starts = 8;
  return ik;
}

struct ProductGraspOptions {
  GraspOptions grasp;
  int placements = 4;  ///< N^f (SPEC 5.3), at least 1
  /// SPEC 5.9's tolerances; 8 local solves per pose (the first from the last configuration
  /// reached, Reachability::continuing_check), not solve_ik's 20: a part's candidates come in
  /// runs of nearby poses, and an unreachable pose costs every start.
  IkOptions ik = grasp_ik_options();
  /// Contact tolerance of every world, mm; 0: default_eps_c of each part (motion/scenes.hpp).
  double eps_c = 0.0;
};

/// One part's candidates and their feasibility in each context of ProductGrasps::contexts.
struct PartGrasps {
  std::size_t part = 0;  ///< index in the assembly
  Tool tool = Tool::gripper;
  double eps_c = 0.0;
  std::vector<Grasp> candidates;
  std::vector<std::vector<Feasibility>> feasibility;  ///< [context][candidate]
  [[nodiscard]] int feasible_count(std::size_t context) const;
};

struct ProductGrasps {
  std::vector<Placement> placements;  ///< of the base part, placements(base, N^f)
  std::vector<std::string> contexts;  ///< "pick", then "assembled/0" .. "assembled/(N-1)"
  std::vector<PartGrasps> parts;      ///< in the order asked for
};

/**
 * Candidates (grasp_candidates) of each part in `parts` and check_grasp in every context (in the
 * tray also at the picking task's start, GraspContext::approach = ToolTaskOptions::approach), the
 * arm's reach through Reachability::continuing_check on the cell's arm (IK seeded along each
 * part's sorted candidates within one context). The product stands on the fixture at T_WX
 * T_X_A of each placement; every part rests in its tray as the cell says. The candidates (one job
 * per part) and the checks (one job per (part, context)) are parallel::distribute jobs (issue 13):
 * over the ranks of an MPI run and their threads, merged in index order, so the result does not
 * depend on the rank or thread count. Collective: every rank calls it with the same arguments,
 * outside a distribute job; not recorded in a checkpoint (a resumed run computes it again).
 * @pre every index in `parts` < assembly.parts.size(); every part in a tray of `cell`.
 * @throws ArmError when the cell's arm cannot be built.
 */
ProductGrasps product_grasps(const geometry::Assembly& assembly, const Cell& cell, const std::vector<std::size_t>& parts,
                             const ProductGraspOptions& options = {});

}  // namespace asmplan::motion
