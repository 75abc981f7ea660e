#pragma once
/// Broad-phase test for straight-line sweeps (SPEC 3.3): cheap enough to run before any ray.
#include <Eigen/Geometry>
#include <optional>
#include <utility>

namespace asmplan::geometry {

/** True when box `moving`, swept by [0, length] * direction, cannot touch box `fixed`.
 *  Separating-axis test: both sets are convex (a box and a zonotope), so the axes e_j and
 *  e_j x direction are all that is needed. Conservative: false means "may touch". */
bool sweep_misses_box(const Eigen::AlignedBox3d& fixed, const Eigen::AlignedBox3d& moving,
                      const Eigen::Vector3d& direction, double length);

/** How far box `moving` must travel along unit `direction` until it lies wholly beyond box
 *  `fixed` (SPEC 3.3: the sweep length that clears both boxes): the furthest corner of `fixed`
 *  along the direction less the nearest corner of `moving`; <= 0 when it already lies beyond. */
double clearing_length(const Eigen::AlignedBox3d& fixed, const Eigen::AlignedBox3d& moving, const Eigen::Vector3d& direction);

/** The part [t0, t1] of [lo, hi] over which origin + t * direction lies in the closed `box`
 *  (slab clipping), or nullopt when the segment misses it. Components of `direction` below
 *  1e-300 in magnitude count as zero (the line then needs its origin inside that slab). */
std::optional<std::pair<double, double>> clip_to_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                                     const Eigen::AlignedBox3d& box, double lo, double hi);

}  // namespace asmplan::geometry
