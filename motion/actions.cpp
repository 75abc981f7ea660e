#include "motion/actions.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace asmplan::motion {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

const char* to_string(ActionKind kind) {
  switch (kind) {
    case ActionKind::connect: return "connect";
    case ActionKind::guarded: return "guarded";
    case ActionKind::slide: return "slide";
  }
  return "?";
}

const char* to_string(ActionStatus status) {
  switch (status) {
    case ActionStatus::ok: return "ok";
    case ActionStatus::penetrates: return "penetrates";
    case ActionStatus::leaves_workspace: return "leaves the workspace";
    case ActionStatus::no_contact: return "no contact";
    case ActionStatus::new_contacts: return "more than one new contact";
    case ActionStatus::no_motion: return "no motion";
  }
  return "?";
}

namespace {

/// The commanded displacement of the belief's mean, and its travel d = |dp| + rho angle.
struct Command {
  Vector3d dp = Vector3d::Zero();
  Matrix3d dR = Matrix3d::Identity();
  double angle = 0.0;   ///< of dR, rad
  double travel = 0.0;  ///< |dp| + rho angle, mm
};

Command command_of(const Belief& from, const Isometry3d& target, double rho) {
  const Isometry3d mean = mean_pose(from);
  Command c;
  c.dp = target.translation() - mean.translation();
  c.dR = target.linear() * mean.linear().transpose();
  c.angle = Eigen::AngleAxisd(c.dR).angle();
  c.travel = c.dp.norm() + rho * c.angle;
  return c;
}

/// One particle's noisy displacement (SPEC 5.5): one draw per component, scaled by the travel.
struct Displacement {
  Vector3d dp;
  Matrix3d dR;
};

Displacement noisy(const Command& c, const NoiseModel& noise, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, noise.sigma_motion);
  Vector3d dp_noise, dw_noise;
  for (int k = 0; k < 3; ++k) dp_noise[k] = n(rng) * c.dp.norm();
  for (int k = 0; k < 3; ++k) dw_noise[k] = n(rng) * c.angle;
  Matrix3d dR = c.dR;
  if (dw_noise.norm() > 0.0) dR = Eigen::AngleAxisd(dw_noise.norm(), dw_noise.normalized()).toRotationMatrix() * dR;
  return {c.dp + dp_noise, dR};
}

Isometry3d translated(const Isometry3d& T, const Vector3d& d) {
  Isometry3d out = T;
  out.translation() += d;
  return out;
}

/// Length along u (unit) from p to the boundary of `box` (0 when p is outside).
double distance_to_exit(const Eigen::AlignedBox3d& box, const Vector3d& p, const Vector3d& u) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (u[k] > 1e-12) t = std::min(t, (box.max()[k] - p[k]) / u[k]);
    if (u[k] < -1e-12) t = std::min(t, (box.min()[k] - p[k]) / u[k]);
  }
  return std::max(0.0, t);
}

/// How one particle's motion ended.
struct ParticleEnd {
  ActionStatus status = ActionStatus::ok;
  Isometry3d T = Isometry3d::Identity();
  bool yielded = false;  ///< a connect that went on along an inclined contact (compliance)
};

/// Moves along T0 -> T1 until the first contact; whether it stopped in contact.
bool move_until_contact(const ActionContext& c, const Isometry3d& T0, const Isometry3d& T1, Isometry3d& end) {
  const Sweep s = c.world->first_contact(*c.body, T0, T1);
  end = s.hit ? interpolate(T0, T1, s.t_stop) : T1;
  return s.hit;
}

/// The static normals of a pose's contacts, deduplicated within 1 degree, and their mean.
struct ContactNormals {
  std::vector<Vector3d> distinct;
  Vector3d mean = Vector3d::Zero();
};

ContactNormals contact_normals(const ActionContext& c, const Isometry3d& T) {
  thread_local std::vector<ContactPair> pairs;
  c.world->contacts(*c.body, T, pairs);
  ContactNormals n;
  for (const ContactPair& pair : pairs) {
    n.mean += pair.normal;
    const bool known = std::any_of(n.distinct.begin(), n.distinct.end(),
                                   [&](const Vector3d& m) { return m.dot(pair.normal) > std::cos(std::numbers::pi / 180.0); });
    if (!known) n.distinct.push_back(pair.normal);
  }
  if (n.mean.norm() > 1e-12) n.mean.normalize();
  return n;
}

/// The static normals of a pose's touching contacts (the pairs within eps_c / 4 of the closest,
/// which a sweep stopped at), deduplicated within 1 degree.
std::vector<Vector3d> touching_normals(const ActionContext& c, const Isometry3d& T) {
  thread_local std::vector<ContactPair> pairs;
  c.world->contacts(*c.body, T, pairs);
  double closest = std::numeric_limits<double>::infinity();
  for (const ContactPair& pair : pairs) closest = std::min(closest, pair.distance);
  std::vector<Vector3d> out;
  for (const ContactPair& pair : pairs) {
    if (pair.distance > closest + 0.25 * c.world->eps_c()) continue;
    const bool known = std::any_of(out.begin(), out.end(),
                                   [&](const Vector3d& m) { return m.dot(pair.normal) > std::cos(std::numbers::pi / 180.0); });
    if (!known) out.push_back(pair.normal);
  }
  return out;
}

/// dp with every component along the contact normals removed (Gram-Schmidt on the normals).
Vector3d project_onto_contact(Vector3d dp, const std::vector<Vector3d>& normals) {
  std::vector<Vector3d> basis;
  for (Vector3d n : normals) {
    for (const Vector3d& b : basis) n -= n.dot(b) * b;
    if (n.norm() > 1e-6) basis.push_back(n.normalized());
  }
  for (const Vector3d& b : basis) dp -= dp.dot(b) * b;
  return dp;
}

/// The contact cone's active constraints for a motion r from a pose touching surfaces with
/// `normals`: greedily, the normal r (projected onto the planes taken so far) most moves into,
/// until the projection moves into none (at most three: then nothing is left of r). A part
/// sliding on a plate that meets a countersink's rim (both touching, the rim's normal inclined)
/// so keeps sliding along the plate where the mean of the two normals would wedge it.
std::vector<Vector3d> blocking_normals(const std::vector<Vector3d>& normals, const Vector3d& r) {
  std::vector<Vector3d> active;
  Vector3d d = r;
  while (active.size() < 3) {
    const Vector3d* worst = nullptr;
    double most = -1e-9 * r.norm();
    for (const Vector3d& n : normals) {
      if (n.dot(d) < most) {
        most = n.dot(d);
        worst = &n;
      }
    }
    if (worst == nullptr) break;
    active.push_back(*worst);
    d = project_onto_contact(r, active);
  }
  return active;
}

bool touches_new_feature(const ContactState& state, const ContactState& start) {
  for (const auto& pair : state.pairs) {
    const bool known = std::any_of(start.pairs.begin(), start.pairs.end(),
                                   [&](const auto& s) { return s.second == pair.second; });
    if (!known) return true;
  }
  return false;
}

/// Presses from T along -n by up to eps_c; the pressed pose when a contact is met.
bool press(const ActionContext& c, const Isometry3d& T, const Vector3d& n, Isometry3d& pressed) {
  const Vector3d d = -n * c.world->eps_c();
  const Sweep s = c.world->first_contact(*c.body, T, d);
  if (!s.hit) return false;
  pressed = translated(T, d * s.t_stop);
  return true;
}

/// Compliance (a decision of this project, issue 9; SPEC 5.5 leaves it open, docs/architecture.md:
/// compliant contact). The robot is impedance-controlled, as CERRT's and the report's are: a
/// connect or guarded move blocked by a surface inclined to it (a chamfer, a hole's rim, a
/// countersink) yields to the surface and goes on along it, the rest of the command projected onto
/// the cone of the touching surfaces it moves into (yield_along), as a compliant arm pressed down a
/// chamfer slides into the hole. A push inside the friction cone sticks (mu = 0.5 as in SPEC 5.2: the normal
/// within atan(0.5) = 26.6 degrees of opposing the travel), as does a jam (no progress). The
/// orientation is kept while yielding. A guarded move so ends at its first contact inside the
/// friction cone (SPEC 5.5's "until contact").
constexpr double kHeadOnAngle = 0.4636476090008061;  // atan(0.5)
constexpr int kYieldSegments = 40;  ///< direct and yielding sweeps per action and particle
constexpr double kNoProgress = 1e-4;  ///< mm: a sweep shorter than this is a jam

/// How a motion r commanded along u (unit) goes on from touching contacts with `normals`.
struct Yield {
  bool stuck = false;     ///< inside the friction cone of a contact, or wedged
  bool yielding = false;  ///< along the contacts (else the direct way)
  Vector3d direction = Vector3d::Zero();  ///< the motion to sweep (r when not yielding)
  Vector3d away = Vector3d::Zero();       ///< unit, off the surfaces yielded to
};

/// The rest r of the motion projected onto the contact cone of the surfaces it moves into
/// (blocking_normals); stuck when one of them opposes u within the friction cone. When that
/// cone leaves nothing (a part wedged on a hole's rim, touching facets all along an arc of it
/// within the contact tolerance), the resultant of the touching normals decides, as a compliant
/// wrist pushed against a rim is pushed along the resultant: stuck inside the friction cone or
/// when they push from all around (their sum below half their count), else r projected onto
/// the resultant's plane, which moves the part toward the hole's axis.
Yield yield_along(const std::vector<Vector3d>& normals, const Vector3d& r, const Vector3d& u) {
  Yield y;
  y.direction = r;
  const std::vector<Vector3d> active = blocking_normals(normals, r);
  if (active.empty()) return y;
  y.yielding = true;
  for (const Vector3d& n : active) {
    if (-n.dot(u) > std::cos(kHeadOnAngle)) {
      y.stuck = true;
      return y;
    }
    y.away += n;
  }
  y.away.normalize();
  y.direction = project_onto_contact(r, active);
  if (y.direction.norm() >= kNoProgress) return y;
  Vector3d sum = Vector3d::Zero();
  for (const Vector3d& n : normals) sum += n;
  if (sum.norm() < 0.5 * static_cast<double>(normals.size()) || -sum.normalized().dot(u) > std::cos(kHeadOnAngle)) {
    y.stuck = true;
    return y;
  }
  y.away = sum.normalized();
  y.direction = r - r.dot(y.away) * y.away;
  y.stuck = y.direction.norm() < kNoProgress;
  return y;
}

/// Moves T's position toward `target` (orientation kept), yielding to contacts inclined to the
/// commanded direction u (unit; the friction test is on the command, not on what is left of it
/// after yielding: a peg sent down the bore is not stopped by its wall) by at most
/// slide_step at a time before trying the direct way again (so a part slid along a plate drops
/// into the countersink it passes); whether it was stopped (inside the friction cone, jammed, or
/// out of segments) rather than reaching the target. `yielded` is set when it went along a contact.
bool comply_toward(const ActionContext& c, Isometry3d& T, const Vector3d& target, const Vector3d& u, bool& yielded) {
  bool stepped_off = false;
  for (int segment = 0; segment < kYieldSegments; ++segment) {
    const Vector3d r = target - T.translation();
    if (r.norm() < 1e-9) return false;
    const std::vector<Vector3d> normals = touching_normals(c, T);
    const Yield y = yield_along(normals, r, u);
    if (y.stuck) return true;
    const bool yielding = y.yielding;
    Vector3d d = y.direction;
    if (yielding) {
      if (d.norm() > c.slide_step) d *= c.slide_step / d.norm();
      // Start eps_c / 8 off the surfaces it yields to (a stop backs off along the travel only, which
      // leaves a part that came in at an angle too close to slide along the new surface).
      const Isometry3d off = translated(T, y.away * (c.world->eps_c() / 8));
      if (!c.world->colliding(*c.body, off)) T = off;
    }
    const Sweep s = c.world->first_contact(*c.body, T, d);
    T = translated(T, d * s.t_stop);
    yielded = yielded || (yielding && d.norm() * s.t_stop > kNoProgress);
    if (!s.hit && !yielding) return false;
    if (s.hit && d.norm() * s.t_stop < kNoProgress) {
      // Jammed at once: a wall it only passes along lies within the sweep's probe depth (eps_c / 4;
      // a peg in a 0.1 mm bore off its axis by more than 0.024 mm). Step eps_c / 8 off the touching
      // surfaces once, as a compliant wrist centres a shaft in its bore, and try again.
      if (stepped_off || normals.empty()) return true;
      Vector3d sum = Vector3d::Zero();
      for (const Vector3d& n : normals) sum += n;
      if (sum.norm() < 1e-9) return true;
      const Isometry3d off = translated(T, sum.normalized() * (c.world->eps_c() / 8));
      if (c.world->colliding(*c.body, off)) return true;
      T = off;
      stepped_off = true;
      continue;
    }
    stepped_off = false;
  }
  return true;
}

/// Settling (the same decision): a planar face of the moving body resting on a planar static face
/// within kAlignAngle of flat is turned flat about its lowest corner, as a compliant wrist
/// pressed onto a face turns the part until it lies flat (the report's Fig. 10: the motor "tilted
/// until its face lies flat"). This is what localises orientation by contact; the pose is kept
/// when the turned one would collide.
constexpr double kAlignAngle = 5.0 * std::numbers::pi / 180.0;

/// The moving facet `f` of link `link` at T: its outward normal and its vertex nearest the plane
/// through `point` with normal `n` (W).
struct FacetAtPose {
  Vector3d normal = Vector3d::Zero();
  Vector3d lowest = Vector3d::Zero();
};

FacetAtPose facet_at(const ActionContext& c, const Isometry3d& T, const Feature& f, const Vector3d& point,
                     const Vector3d& n) {
  const Link& link = c.body->links[static_cast<std::size_t>(f.body)];
  const Shape& shape = *link.shape;
  const Isometry3d T_WL = T * link.T_BL;
  FacetAtPose out;
  double lowest = std::numeric_limits<double>::infinity();
  const auto& triangles = shape.mesh().triangles;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (shape.surface(static_cast<int>(t)) != f.surface || shape.normal(static_cast<int>(t)).isZero()) continue;
    out.normal = T_WL.linear() * shape.normal(static_cast<int>(t));
    for (int k = 0; k < 3; ++k) {
      const Vector3d v = T_WL * shape.mesh().vertices[static_cast<std::size_t>(triangles[t][static_cast<std::size_t>(k)])];
      const double h = n.dot(v - point);
      if (h < lowest) {
        lowest = h;
        out.lowest = v;
      }
    }
  }
  return out;
}

Isometry3d settle(const ActionContext& c, const Isometry3d& T) {
  thread_local std::vector<ContactPair> pairs;
  c.world->contacts(*c.body, T, pairs);
  Isometry3d out = T;
  std::vector<Vector3d> flat;  // static normals already lain on
  for (const ContactPair& pair : pairs) {
    if (pair.moving.surface.kind != SurfaceId::Kind::facet || pair.fixed.surface.kind != SurfaceId::Kind::facet) continue;
    if (std::any_of(flat.begin(), flat.end(), [&](const Vector3d& m) { return m.dot(pair.normal) > std::cos(kAlignAngle); }))
      continue;
    const FacetAtPose facet = facet_at(c, out, pair.moving, pair.point, pair.normal);
    const double angle = std::acos(std::clamp(-facet.normal.dot(pair.normal), -1.0, 1.0));
    if (!(angle <= kAlignAngle)) continue;
    flat.push_back(pair.normal);
    if (angle < 1e-12) continue;
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(facet.normal, -pair.normal);
    out = Eigen::Translation3d(facet.lowest) * turn * Eigen::Translation3d(-facet.lowest) * out;
  }
  return c.world->colliding(*c.body, out) ? T : out;
}

ParticleEnd connect_particle(const ActionContext& c, const Particle& p, const Displacement& d, bool guarded) {
  ParticleEnd out;
  Isometry3d T1 = p.T_WB;
  T1.translation() += d.dp;
  T1.linear() = d.dR * p.T_WB.linear();
  const bool hit = move_until_contact(c, p.T_WB, T1, out.T);
  const Vector3d u = d.dp.norm() < 1e-9 ? Vector3d::Zero() : Vector3d(d.dp.normalized());
  if (!guarded) {
    if (hit) comply_toward(c, out.T, T1.translation(), u, out.yielded);
    return out;
  }
  // Guarded: on along the commanded direction past the target until a contact stops it. A
  // particle that met a contact on the way yields toward that far point, not toward its target
  // first: a peg that reached its target's depth in a bore would otherwise stop there, its rest of
  // the command (its own lateral offset) pressed into the bore's wall.
  if (d.dp.norm() < 1e-9) {
    out.status = ActionStatus::no_motion;
    return out;
  }
  const Vector3d from = hit ? T1.translation() : out.T.translation();
  const Vector3d far = from + u * distance_to_exit(c.workspace, from, u);
  if (!comply_toward(c, out.T, far, u, out.yielded)) out.status = ActionStatus::no_contact;
  return out;
}

ParticleEnd slide_particle(const ActionContext& c, const Particle& p, const Displacement& d) {
  ParticleEnd out;
  out.T = p.T_WB;
  if (p.contact.empty()) {
    out.status = ActionStatus::no_contact;
    return out;
  }
  const ContactNormals normals = contact_normals(c, p.T_WB);
  const Vector3d tangential = project_onto_contact(d.dp, normals.distinct);
  const double length = tangential.norm();
  if (length < 1e-9 || normals.mean.norm() < 0.5) {
    out.status = length < 1e-9 ? ActionStatus::no_motion : ActionStatus::no_contact;
    return out;
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(length / c.slide_step)));
  const Vector3d step = tangential / steps;
  Isometry3d T = p.T_WB;
  for (int i = 0; i < steps; ++i) {
    const Sweep s = c.world->first_contact(*c.body, T, step);
    if (s.hit) {  // a new contact ahead blocks the slide
      out.T = translated(T, step * s.t_stop);
      return out;
    }
    Isometry3d pressed;
    if (!press(c, translated(T, step), normals.mean, pressed)) {
      // Slid off an edge between T (in contact) and T + step: bisect for the last contact.
      double lo = 0.0, hi = 1.0;
      Isometry3d last = T;
      for (int k = 0; k < 6; ++k) {
        const double mid = 0.5 * (lo + hi);
        Isometry3d at;
        if (press(c, translated(T, step * mid), normals.mean, at)) {
          lo = mid;
          last = at;
        } else {
          hi = mid;
        }
      }
      out.T = last;
      return out;
    }
    T = pressed;
    if (touches_new_feature(c.world->contact_state(*c.body, T), p.contact)) break;
  }
  out.T = T;
  return out;
}

/// The contacts a particle arrives at: pairs at its end pose, not in its start state, met head-on
/// (the static normal within 60 degrees of opposing the particle's travel), counted by distinct
/// static normal directions (within kSameNormal): faces with one normal met at once are one
/// contact plane, as a part seated on two parallel faces (the chainsaw's P3 on P1's top face and
/// on the motor's flange, P14's foot on the step floor and its arm on the motor) lands on one plane
/// whatever the faces' feature ids; SPEC 3.2 counts a pair's normal directions the same way. Walls
/// it merely passed along within eps_c (a pin going down a hole beside its wall) are not arrivals.
std::size_t arrivals(const ActionContext& c, const Particle& start, const Isometry3d& end) {
  constexpr double kSameNormal = 5.0 * std::numbers::pi / 180.0;
  thread_local std::vector<ContactPair> pairs;
  c.world->contacts(*c.body, end, pairs);
  const Vector3d travel = end.translation() - start.T_WB.translation();
  const Vector3d u = travel.norm() > 1e-9 ? Vector3d(travel.normalized()) : Vector3d::Zero();
  thread_local std::vector<Vector3d> directions;  // per particle per action: no allocation once grown
  directions.clear();
  for (const ContactPair& pair : pairs) {
    const std::pair<Feature, Feature> key{pair.moving, pair.fixed};
    if (std::binary_search(start.contact.pairs.begin(), start.contact.pairs.end(), key)) continue;
    if (pair.normal.dot(u) >= -0.5) continue;
    const bool known = std::any_of(directions.begin(), directions.end(),
                                   [&](const Vector3d& d) { return d.dot(pair.normal) > std::cos(kSameNormal); });
    if (!known) directions.push_back(pair.normal);
  }
  return directions.size();
}

}  // namespace

ActionResult execute(const ActionContext& context, const Belief& from, const Action& action, std::uint64_t seed) {
  ActionResult result;
  const Command command = command_of(from, action.target, context.rho);
  if (command.travel < 1e-9) {
    result.status = ActionStatus::no_motion;
    return result;
  }
  const std::size_t n = from.particles.size();
  std::vector<ParticleEnd> ends(n);
  std::vector<Particle> particles(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    std::mt19937_64 rng = particle_rng(seed, i);
    const Particle& p = from.particles[i];
    const Displacement d = noisy(command, context.noise, rng);
    ParticleEnd& e = ends[i];
    e = action.kind == ActionKind::slide ? slide_particle(context, p, d)
                                         : connect_particle(context, p, d, action.kind == ActionKind::guarded);
    if (e.status != ActionStatus::ok) return;
    e.T = settle(context, e.T);
    if (!context.workspace.contains(e.T.translation())) {
      e.status = ActionStatus::leaves_workspace;
      return;
    }
    if (context.world->colliding(*context.body, e.T)) {
      e.status = ActionStatus::penetrates;
      return;
    }
    particles[i] = {e.T, context.world->contact_state(*context.body, e.T)};
    // A particle that yielded followed the surfaces it met on purpose: the rule is for stops.
    if (action.kind != ActionKind::slide && !e.yielded && arrivals(context, p, e.T) > 1)
      e.status = ActionStatus::new_contacts;
  });
  for (const ParticleEnd& e : ends) {
    if (e.status != ActionStatus::ok) {
      result.status = e.status;
      return result;
    }
  }
  result.belief.particles = std::move(particles);
  return result;
}

}  // namespace asmplan::motion
