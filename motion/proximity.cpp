// The collision world's distance queries: clearance, contacts and the rigid-motion sweep
// (conservative advancement on the distance of the sweep probes). collision_world.hpp.
#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "motion/collision_world.hpp"
#include "motion/triangle_distance.hpp"
#include "motion/world_detail.hpp"

namespace asmplan::motion {

namespace {

using detail::ContactCandidate;
using detail::PlacedLink;
using detail::Scratch;
using Eigen::AlignedBox3d;
using Eigen::Isometry3d;
using Eigen::Vector3d;

/// Triangle pairs whose normals are opposed within this angle are faces in contact (a part
/// resting on a face, a shaft in its hole: tessellation tilts facets by half their angle).
const double kFacingCos = std::cos(std::numbers::pi / 4.0);
/// Rigid sweeps stop when a sweep probe comes within this fraction of eps_c of the other body:
/// half the probe depth, so the stop pose keeps the probes clear by at least a quarter of it.
constexpr double kRigidStopFraction = 0.5 * detail::kSweepDepth;
/// Steps of conservative advancement before a rigid sweep gives up and reports contact where it
/// stands (conservative): a motion grazing a surface at the stop distance over its whole length.
constexpr int kMaxAdvancementSteps = 100000;

AlignedBox3d triangle_box(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  AlignedBox3d box(a);
  box.extend(b);
  box.extend(c);
  return box;
}

Isometry3d interpolate(const Isometry3d& T0, const Vector3d& dp, const Eigen::AngleAxisd& rotation, double s) {
  Isometry3d T = T0;
  T.linear() = T0.linear() * Eigen::AngleAxisd(s * rotation.angle(), rotation.axis()).toRotationMatrix();
  T.translation() = T0.translation() + s * dp;
  return T;
}

/// The body's links at T_WB with their world boxes and triangle indices, into s.links.
void place_indexed_links(const MovingBody& body, const Isometry3d& T_WB, const detail::WorldIndex& index, Scratch& s) {
  detail::place_links(body, T_WB, s.links);
  for (std::size_t l = 0; l < s.links.size(); ++l) s.links[l].index = &index.link(body.links[l].shape);
}

/// The smallest distance of the probes at depth r between the body at T_WB and the scene, capped.
double probes_clearance(const std::vector<PlacedLink>& links, const std::vector<StaticBody>& bodies,
                        const detail::WorldIndex& index, const std::vector<AlignedBox3d>& boxes, double r,
                        double cap) {
  double best = cap;
  const double reach = r * Shape::kMaxOffsetScale;
  for (const PlacedLink& link : links) {
    for (std::size_t b = 0; b < bodies.size() && best > 0.0; ++b) {
      if (detail::box_distance(detail::grown(link.box_W, reach), boxes[b]) >= best) continue;
      const Isometry3d T_SL = bodies[b].T_WS.inverse() * link.T_WL;
      best = detail::probe_distance(*link.shape, index.body(b), *bodies[b].shape, T_SL, r, best);
      best = detail::probe_distance(*bodies[b].shape, *link.index, *link.shape, T_SL.inverse(), r, best);
    }
  }
  return best;
}

/// Rounding slack of the plane and box bounds, mm: it absorbs the rounding of the stored normals
/// and of the exact distances, so a bound never exceeds the distance closest_triangle_triangle
/// computes.
constexpr double kBoundMargin = 1e-9;

/// The distance of triangle x from the plane through p with unit normal n when every corner lies
/// to one side of it, else 0: a lower bound of x's distance to any triangle in that plane (the
/// distance to the plane is linear over x).
double plane_gap(const std::array<Vector3d, 3>& x, const Vector3d& n, const Vector3d& p) {
  const double d0 = n.dot(x[0] - p), d1 = n.dot(x[1] - p), d2 = n.dot(x[2] - p);
  if (d0 > 0.0 && d1 > 0.0 && d2 > 0.0) return std::min({d0, d1, d2});
  if (d0 < 0.0 && d1 < 0.0 && d2 < 0.0) return -std::max({d0, d1, d2});
  return 0.0;
}

/// The triangles of `index` whose boxes are within `limit` of `box`, into s.near_triangles: once
/// per cluster of the other shape instead of once per triangle or probe edge of it (the inner
/// loops of the contact query and of the sweep probes). Exact: a triangle farther from the
/// cluster's box is farther from everything in it.
void near_triangles_in(const detail::TriangleIndex& index, const AlignedBox3d& box, double limit, Scratch& s) {
  s.near_triangles.clear();
  index.near(box, limit, s.near_triangles);
}

/// Every triangle pair of a link and a body that the box and plane bounds leave, in the body's
/// frame S, with its lower bound and facing, into s.pending (no exact distance yet).
void pending_pairs(const PlacedLink& link, int l, const StaticBody& body, const detail::TriangleIndex& index, int b,
                   double eps, Scratch& s) {
  const Shape& moving = *link.shape;
  const Shape& fixed = *body.shape;
  const Isometry3d T_SL = body.T_WS.inverse() * link.T_WL;
  const auto& triangles = link.index->triangles();
  s.pending.clear();
  // Per leaf of the link's hierarchy (a few triangles), the static triangles near its box.
  for (const detail::TriangleIndex::Leaf& leaf : link.index->leaves()) {
    const AlignedBox3d box = detail::transform_box(leaf.box, T_SL);
    if (detail::box_distance(box, fixed.bounds()) > eps) continue;
    near_triangles_in(index, box, eps, s);
    for (int i = leaf.begin; i < leaf.end && !s.near_triangles.empty(); ++i) {
      const detail::IndexedTriangle& m = triangles[static_cast<std::size_t>(i)];
      if (m.normal.isZero()) continue;
      const int t = m.triangle;
      const std::array<Vector3d, 3> a = {T_SL * m.corners[0], T_SL * m.corners[1], T_SL * m.corners[2]};
      const AlignedBox3d a_box = triangle_box(a[0], a[1], a[2]);
      const AlignedBox3d a_grown = detail::grown(a_box, eps);
      const Vector3d n_moving = T_SL.linear() * m.normal;
      for (const detail::IndexedTriangle* near : s.near_triangles) {
        const int q = near->triangle;
        const Vector3d& n_fixed = near->normal;
        if (n_fixed.isZero() || !a_grown.intersects(near->box)) continue;
        const auto& f = near->corners;
        const double gap = std::max(plane_gap(a, n_fixed, f[0]), plane_gap(f, n_moving, a[0]));
        if (gap > eps + kBoundMargin) continue;
        detail::PendingPair pending;
        pending.moving = {l, moving.surface(t)};
        pending.fixed = {b, fixed.surface(q)};
        pending.m = &m;
        pending.f = near;
        pending.facing = n_moving.dot(n_fixed);
        pending.bound = std::max(gap, detail::box_distance(a_box, near->box)) - kBoundMargin;
        s.pending.push_back(pending);
      }
    }
  }
}

/// The exact distance of a pending pair, as a contact candidate when within eps.
bool within(const detail::PendingPair& p, const Isometry3d& T_SL, const StaticBody& body, double eps,
            ContactCandidate& out) {
  const auto& f = p.f->corners;
  const auto& m = p.m->corners;  // mapped into S as pending_pairs mapped them
  const ClosestPair closest = closest_triangle_triangle(T_SL * m[0], T_SL * m[1], T_SL * m[2], f[0], f[1], f[2], eps);
  if (closest.distance > eps) return false;
  out.pair.moving = p.moving;
  out.pair.fixed = p.fixed;
  out.pair.point = body.T_WS * closest.on_second;
  out.pair.normal = body.T_WS.linear() * p.f->normal;
  out.pair.distance = closest.distance;
  out.facing = p.facing;
  out.moving_triangle = p.m->triangle;
  out.fixed_triangle = p.f->triangle;
  return true;
}

/// Tie-free order of candidates of one feature pair: closest first, then by triangles.
bool closer(const ContactCandidate& x, const ContactCandidate& y) {
  if (x.pair.distance != y.pair.distance) return x.pair.distance < y.pair.distance;
  return std::tie(x.fixed_triangle, x.moving_triangle) < std::tie(y.fixed_triangle, y.moving_triangle);
}

/** The candidates of s.pending that decide reduce_candidates' result, into s.candidates: per
 *  feature pair the closest facing pair within eps; when no facing pair is within eps, the most
 *  opposed pairs within eps. Exact distances are computed in increasing order of the pending
 *  pairs' lower bounds, and only while a bound can still beat or tie the best found, so the
 *  result is the one of computing every pair's distance (no other pair can change the rule's). */
void pair_candidates(const PlacedLink& link, const StaticBody& body, double eps, Scratch& s) {
  const Isometry3d T_SL = body.T_WS.inverse() * link.T_WL;
  const auto split = std::partition(s.pending.begin(), s.pending.end(),
                                    [](const detail::PendingPair& p) { return p.facing <= -kFacingCos; });
  std::sort(s.pending.begin(), split, [](const detail::PendingPair& x, const detail::PendingPair& y) {
    const auto kx = std::tie(x.moving, x.fixed), ky = std::tie(y.moving, y.fixed);
    return kx != ky ? kx < ky : x.bound < y.bound;
  });
  ContactCandidate candidate;
  for (auto group = s.pending.begin(); group != split;) {
    const auto end = std::find_if(group, split, [&](const detail::PendingPair& p) {
      return std::tie(p.moving, p.fixed) != std::tie(group->moving, group->fixed);
    });
    bool found = false;
    ContactCandidate best;
    for (auto p = group; p != end && !(found && p->bound > best.pair.distance); ++p) {
      if (!within(*p, T_SL, body, eps, candidate)) continue;
      if (!found || closer(candidate, best)) best = candidate;
      found = true;
    }
    if (found) s.candidates.push_back(best);
    group = end;
  }
  if (!s.candidates.empty()) return;
  // No facing pair within eps: the most opposed pairs within eps, of which reduce_candidates
  // takes the closest.
  std::sort(split, s.pending.end(),
            [](const detail::PendingPair& x, const detail::PendingPair& y) { return x.facing < y.facing; });
  for (auto p = split; p != s.pending.end(); ++p) {
    if (!s.candidates.empty() && p->facing > s.candidates.front().facing) break;
    if (within(*p, T_SL, body, eps, candidate)) s.candidates.push_back(candidate);
  }
}

/// The contact rule of contacts() on one (link, body) pair's candidates, appended to `out`.
void reduce_candidates(std::vector<ContactCandidate>& candidates, std::vector<ContactPair>& out) {
  if (candidates.empty()) return;
  const bool any_facing = std::any_of(candidates.begin(), candidates.end(),
                                      [](const ContactCandidate& c) { return c.facing <= -kFacingCos; });
  if (!any_facing) {
    const auto most_opposed = std::min_element(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) {
      return x.facing != y.facing ? x.facing < y.facing : closer(x, y);
    });
    out.push_back(most_opposed->pair);
    return;
  }
  std::erase_if(candidates, [](const ContactCandidate& c) { return c.facing > -kFacingCos; });
  std::sort(candidates.begin(), candidates.end(), [](const ContactCandidate& x, const ContactCandidate& y) {
    const auto kx = std::tie(x.pair.moving, x.pair.fixed), ky = std::tie(y.pair.moving, y.pair.fixed);
    return kx != ky ? kx < ky : closer(x, y);
  });
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (i == 0 || std::tie(candidates[i].pair.moving, candidates[i].pair.fixed) !=
                      std::tie(candidates[i - 1].pair.moving, candidates[i - 1].pair.fixed))
      out.push_back(candidates[i].pair);
}

}  // namespace

double detail::probe_distance(const Shape& from, const TriangleIndex& into_index, const Shape& into,
                              const Isometry3d& T_IF, double r, double cap) {
  double best = cap;
  const double reach = r * Shape::kMaxOffsetScale;
  const auto& vertices = from.skeleton_vertices();
  const auto& edges = from.skeleton_edges();
  for (const Shape::Cluster& c : from.edge_clusters()) {
    const AlignedBox3d box = transform_box(grown(c.box, reach), T_IF);
    if (box_distance(box, into.bounds()) >= best) continue;
    for (int e = c.begin; e < c.end; ++e) {
      const Shape::SkeletonEdge& edge = edges[static_cast<std::size_t>(e)];
      best = into_index.segment_distance(probe(vertices[static_cast<std::size_t>(edge.a)], r, T_IF),
                                         probe(vertices[static_cast<std::size_t>(edge.b)], r, T_IF), best);
      if (best <= 0.0) return 0.0;
    }
  }
  return best;
}

Clearance CollisionWorld::clearance(const MovingBody& body, const Isometry3d& T_WB, double max_distance) const {
  if (!(max_distance >= 0.0) || !std::isfinite(max_distance))
    throw std::invalid_argument("clearance: max_distance must be finite and >= 0");
  Scratch& s = detail::scratch();
  place_indexed_links(body, T_WB, *index_, s);
  Clearance result;
  result.distance = max_distance;
  for (std::size_t l = 0; l < s.links.size(); ++l) {
    const PlacedLink& link = s.links[l];
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (detail::box_distance(link.box_W, boxes_W_[b]) > result.distance) continue;
      const Isometry3d T_SL = bodies_[b].T_WS.inverse() * link.T_WL;
      double d = detail::probe_distance(*link.shape, index_->body(b), *bodies_[b].shape, T_SL, 0.0, result.distance);
      d = detail::probe_distance(*bodies_[b].shape, *link.index, *link.shape, T_SL.inverse(), 0.0, d);
      if (d < result.distance) {
        result.distance = d;
        result.link = static_cast<int>(l);
        result.body = static_cast<int>(b);
      }
    }
  }
  return result;
}

void CollisionWorld::contacts(const MovingBody& body, const Isometry3d& T_WB, std::vector<ContactPair>& out) const {
  out.clear();
  Scratch& s = detail::scratch();
  place_indexed_links(body, T_WB, *index_, s);
  for (std::size_t l = 0; l < s.links.size(); ++l) {
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (detail::box_distance(s.links[l].box_W, boxes_W_[b]) > eps_c_) continue;
      s.candidates.clear();
      pending_pairs(s.links[l], static_cast<int>(l), bodies_[b], index_->body(b), static_cast<int>(b), eps_c_, s);
      pair_candidates(s.links[l], bodies_[b], eps_c_, s);
      reduce_candidates(s.candidates, out);
    }
  }
  std::sort(out.begin(), out.end(), [](const ContactPair& x, const ContactPair& y) {
    return std::tie(x.moving, x.fixed) < std::tie(y.moving, y.fixed);
  });
}

ContactState CollisionWorld::contact_state(const MovingBody& body, const Isometry3d& T_WB) const {
  thread_local std::vector<ContactPair> pairs;
  contacts(body, T_WB, pairs);
  ContactState state;
  state.pairs.reserve(pairs.size());
  for (const ContactPair& p : pairs) state.pairs.emplace_back(p.moving, p.fixed);
  return state;
}

Sweep CollisionWorld::first_contact(const MovingBody& body, const Isometry3d& T0, const Isometry3d& T1) const {
  if (!T0.matrix().allFinite() || !T1.matrix().allFinite()) throw std::invalid_argument("first_contact: pose is not finite");
  const Eigen::AngleAxisd rotation(T0.linear().transpose() * T1.linear());
  const Vector3d dp = T1.translation() - T0.translation();
  if (!(rotation.angle() > 1e-12)) return first_contact(body, T0, dp);

  Sweep result;
  Scratch& s = detail::scratch();
  const double r = detail::kSweepDepth * eps_c_;
  const double stop = kRigidStopFraction * eps_c_;
  // A step ds moves no point of the body farther than speed * ds (translation plus the arc of
  // the farthest point about B's origin).
  const double speed = dp.norm() + body.radius() * rotation.angle();
  detail::place_links(body, T0, s.links);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    for (std::size_t l = 0; l < s.links.size(); ++l) {
      if (!detail::grown(s.links[l].box_W, r * Shape::kMaxOffsetScale).intersects(boxes_W_[b])) continue;
      if (detail::probes_meet(s.links[l], bodies_[b], r, s)) {  // started too deep: contact at once
        result = {true, 0.0, 0.0, static_cast<int>(l), static_cast<int>(b)};
        return result;
      }
    }
  }
  double t = 0.0;
  for (int step = 0; step < kMaxAdvancementSteps; ++step) {
    place_indexed_links(body, interpolate(T0, dp, rotation, t), *index_, s);
    const double cap = speed * (1.0 - t) + stop;
    const double d = probes_clearance(s.links, bodies_, *index_, boxes_W_, r, cap);
    if (d >= cap) return result;  // the rest of the motion cannot close the gap
    if (d < stop) {
      result.hit = true;
      result.t = result.t_stop = t;
      const Clearance closest = clearance(body, interpolate(T0, dp, rotation, t), std::numeric_limits<double>::max());
      result.link = closest.link;
      result.body = closest.body;
      return result;
    }
    t += (d - 0.5 * stop) / speed;
    if (t >= 1.0) return result;
  }
  result.hit = true;
  result.t = result.t_stop = t;
  return result;
}

}  // namespace asmplan::motion
