#pragma once
/// ConCERRT (Pall, Sieverling, Brock, "Contingent contact-based motion planning", IROS 2018):
/// CERRT whose actions may split a belief by contact state into sibling beliefs (reachability =
/// share of particles, resampled to N); the most probable goes on in the main tree, every other
/// sibling of a solution path (share >= 10 %; rarer ones are left unplanned and counted as lost
/// mass) is planned by its own tree to the goal or to a belief of an earlier solution path. At most
/// K = 5 splits on a path; a vertex with more than 50 failed expansions is not expanded again (the
/// main root excepted, as in CERRT's reference code: belief_planners.cpp). The
/// result is a policy graph (planner.hpp), solved when every branch ends (SPEC 5.6).
#include <memory>

#include "motion/planners/planner.hpp"

namespace asmplan::motion {
std::unique_ptr<Planner> make_concerrt();
}  // namespace asmplan::motion
