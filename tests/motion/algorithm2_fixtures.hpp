// Set-up shared by the Algorithm 2 tests on small hand-built products.
#pragma once

#include <vector>

#include "motion/algorithm2.hpp"

namespace asmplan::motion::testing {

/// RRT-Connect with a budget that solves the tests' free straight insertions on any load.
inline Algorithm2Options quick_options(int placements) {
  Algorithm2Options o;
  o.planner = "rrtconnect";
  o.iterations = 400;
  o.time_limit = 60.0;
  o.placements = placements;
  return o;
}

/// Eq. 2 (strict): some motion set of `part` is feasible with every part of `earlier`.
inline bool placeable(const relations::MotionData& m, int part, const std::vector<int>& earlier) {
  for (const relations::PartMask& set : m.set_masks[static_cast<std::size_t>(part)]) {
    bool all = true;
    for (int i : earlier) all = all && ((set[0] >> i) & 1U);
    if (all) return true;
  }
  return false;
}

}  // namespace asmplan::motion::testing
