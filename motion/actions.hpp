#pragma once
/// The actions of SPEC 5.5 (CERRT, Sieverling et al. IROS 2017): connect, guarded and slide,
/// executed by every particle of a belief under motion noise, with the rejection rules.
///
/// Each particle executes the commanded displacement of the belief's mean (mean -> target:
/// dp = p_target - p_mean, dR = R_target R_mean^T) from its own pose (CERRT's parallel-shifted
/// target), disturbed by one draw n ~ N(0, sigma_m) per component in proportion to what is
/// commanded: position noise n |dp| (2 mm per 100 mm), rotation noise n angle(dR) (0.02 rad per
/// rho of rotational travel rho angle(dR)), so a translation adds no rotation error.
/// Particles draw from their own streams (particle_rng), so results do not depend on threads.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "motion/belief.hpp"
#include "motion/collision_world.hpp"

namespace asmplan::motion {

enum class ActionKind : std::uint8_t { connect, guarded, slide };
const char* to_string(ActionKind kind);

struct Action {
  ActionKind kind = ActionKind::connect;
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  ///< commanded pose of the belief's mean
};

/// What an action runs in: the world, the moving body, the task's workspace and the noise.
struct ActionContext {
  const CollisionWorld* world = nullptr;
  const MovingBody* body = nullptr;
  Eigen::AlignedBox3d workspace;  ///< the body frame's origin stays inside it (W, mm)
  NoiseModel noise;
  double rho = 1.0;  ///< the held part's bounding radius, mm (SPEC 5.5)
  /// Slide: the tangential step after which the contact is re-acquired by pressing (mm); the
  /// end of a contact (an edge) is then located by bisection to slide_step / 64.
  double slide_step = 2.0;
};

enum class ActionStatus : std::uint8_t {
  ok,
  penetrates,         ///< a particle ends deeper than eps_c in the scene
  leaves_workspace,   ///< a particle ends outside the workspace
  no_contact,         ///< guarded: no contact before the workspace's end; slide: a particle not in contact
  new_contacts,       ///< connect, guarded: a particle arrives at more than one new contact pair
  no_motion,          ///< the command moves nothing (zero displacement, or guarded without a direction)
};
const char* to_string(ActionStatus status);

struct ActionResult {
  ActionStatus status = ActionStatus::ok;
  Belief belief;  ///< the particles where they ended (meaningful when ok)
  [[nodiscard]] bool ok() const { return status == ActionStatus::ok; }
};

/**
 * Executes `action` from `from` (SPEC 5.5):
 *  - connect: each particle moves toward its noisy target (position linear, orientation slerp)
 *    and stops at the first contact (CollisionWorld::first_contact, at t_stop);
 *  - guarded: as connect, then on along the commanded direction (translation) until contact;
 *    no_contact when none is met before the workspace's boundary;
 *  - slide: from a contact, orientation fixed, along the noisy displacement projected onto the
 *    contact (the normals of the particle's contact pairs removed), in steps of slide_step, each
 *    followed by a press along the mean contact normal's opposite by up to eps_c; ends at the
 *    projected target, when the press finds nothing (slid off an edge; the edge is then bisected
 *    and the slide ends at the last pose in contact), or when a new static feature is touched
 *    (the sweep along the step is blocked, or the press finds a new feature).
 * Compliance (this project's decision, issue 9; docs/architecture.md: compliant contact): a
 * connect or guarded particle blocked by surfaces inclined to its travel beyond the friction cone
 * (mu 0.5) yields to them (the rest of the translation projected onto the cone of the touching
 * surfaces it moves into, at most slide_step at a time, orientation kept) until it reaches its
 * target (connect), meets a surface inside the cone, or jams; a guarded move's "contact" is such
 * a stop, and a guarded particle that met a contact yields toward its far point along the command
 * (past its target), not toward its target first. Every particle that ends with a planar face within 5
 * degrees of lying flat on a planar static face is turned flat about its lowest corner (a
 * compliant wrist pressed onto a face), which is how contact localises orientation.
 * Rejected (status != ok) when a particle penetrates, leaves the workspace, or for connect and
 * guarded arrives at more than one contact it did not start with (arrivals: pairs met head-on,
 * the static normal within 60 degrees of opposing the travel, counted by distinct normal
 * directions, so two parallel faces met at once are one; a wall passed along within eps_c is no
 * arrival). The CERRT rule (particles
 * in different contact states) is the planner's, which may split instead (ConCERRT).
 */
ActionResult execute(const ActionContext& context, const Belief& from, const Action& action, std::uint64_t seed);

}  // namespace asmplan::motion
