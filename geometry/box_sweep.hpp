#pragma once
/// Broad-phase test for straight-line sweeps (SPEC 3.3): cheap enough to run before any ray.
#include <Eigen/Geometry>

namespace asmplan::geometry {

/** True when box `moving`, swept by [0, length] * direction, cannot touch box `fixed`.
 *  Separating-axis test: both sets are convex (a box and a zonotope), so the axes e_j and
 *  e_j x direction are all that is needed. Conservative: false means "may touch". */
bool sweep_misses_box(const Eigen::AlignedBox3d& fixed, const Eigen::AlignedBox3d& moving,
                      const Eigen::Vector3d& direction, double length);

}  // namespace asmplan::geometry
