#include "motion/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "geometry/box_sweep.hpp"
#include "motion/world_detail.hpp"

namespace asmplan::motion {

namespace detail {

Eigen::AlignedBox3d transform_box(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& T_GF) {
  if (box.isEmpty()) return box;
  const Eigen::Vector3d centre = T_GF * box.center();
  const Eigen::Vector3d half = T_GF.linear().cwiseAbs() * (0.5 * box.sizes());
  return {centre - half, centre + half};
}

Eigen::AlignedBox3d grown(const Eigen::AlignedBox3d& box, double margin) {
  if (box.isEmpty()) return box;
  return {box.min().array() - margin, box.max().array() + margin};
}

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

void place_links(const MovingBody& body, const Eigen::Isometry3d& T_WB, std::vector<PlacedLink>& out) {
  out.clear();
  for (const Link& link : body.links) {
    PlacedLink placed;
    placed.shape = link.shape.get();
    placed.T_WL = T_WB * link.T_BL;
    placed.box_W = transform_box(link.shape->bounds(), placed.T_WL);
    out.push_back(placed);
  }
}

}  // namespace detail

namespace {

using detail::PlacedLink;
using detail::Scratch;
using Eigen::AlignedBox3d;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using geometry::Ray;
using geometry::RayHit;

/// Rays per Embree batch; a colliding pair stops after the first batch that finds it.
constexpr std::size_t kBatch = 128;

// ---------------------------------------------------------------------------------------------
// Collision at a pose.

/// Casts the collected probe-edge rays: true when one crosses the surface within its edge
/// (t <= 1) or first leaves the body after it (the edge's end is inside).
bool edge_rays_meet(const Shape& into, Scratch& s) {
  if (s.rays.empty()) return false;
  s.hits.resize(s.rays.size());
  into.scene().closest_hits(s.rays, s.hits);
  bool met = false;
  for (std::size_t i = 0; i < s.rays.size() && !met; ++i) {
    const RayHit& h = s.hits[i];
    met = h.hit && (h.t <= 1.0 || h.normal.dot(s.rays[i].direction) > 0.0);
  }
  s.rays.clear();
  return met;
}

/// Whether a probe edge (depth r) of `from` meets the interior of `into`; T_IF maps from's frame
/// into into's. Each edge's ray runs from its first probe through the second to the box's exit.
bool probes_inside(const Shape& from, const Shape& into, const Isometry3d& T_IF, double r, Scratch& s) {
  // Grown, so that no ray ends on the surface (the box of a box is its surface).
  const AlignedBox3d box = detail::grown(into.bounds(), r);
  const double reach = r * Shape::kMaxOffsetScale;
  const auto& vertices = from.skeleton_vertices();
  const auto& edges = from.skeleton_edges();
  s.rays.clear();
  for (const Shape::Cluster& c : from.edge_clusters()) {
    if (!detail::transform_box(detail::grown(c.box, reach), T_IF).intersects(box)) continue;
    for (int e = c.begin; e < c.end; ++e) {
      const Shape::SkeletonEdge& edge = edges[static_cast<std::size_t>(e)];
      const Vector3d p0 = detail::probe(vertices[static_cast<std::size_t>(edge.a)], r, T_IF);
      const Vector3d direction = detail::probe(vertices[static_cast<std::size_t>(edge.b)], r, T_IF) - p0;
      if (!(direction.squaredNorm() > 0.0)) continue;
      const auto range = geometry::clip_to_box(p0, direction, box, 0.0, std::numeric_limits<double>::infinity());
      if (!range || range->first > 1.0) continue;
      s.rays.push_back(Ray{p0, direction, range->first, range->second});
      if (s.rays.size() == kBatch && edge_rays_meet(into, s)) return true;
    }
  }
  return edge_rays_meet(into, s);
}


// ---------------------------------------------------------------------------------------------
// Translation sweep.

/// Casts the collected probe-vertex rays along the motion: an entering first hit is a contact at
/// its t; a leaving one means the probe started inside (t = its start, conservative).
void cast_vertex_rays(const Shape& into, Scratch& s, double& best) {
  if (s.rays.empty()) return;
  s.hits.resize(s.rays.size());
  into.scene().closest_hits(s.rays, s.hits);
  for (std::size_t i = 0; i < s.rays.size(); ++i) {
    const RayHit& h = s.hits[i];
    if (!h.hit) continue;
    best = std::min(best, h.normal.dot(s.rays[i].direction) < 0.0 ? h.t : s.rays[i].t_near);
  }
  s.rays.clear();
}

/// Vertex-face part of a sweep: probes (depth r) of `from` moving by v_I (into's frame) against
/// into's surface, for t below `best`.
void vertex_sweep(const Shape& from, const Shape& into, const Isometry3d& T_IF, const Vector3d& v_I, double r,
                  Scratch& s, double& best) {
  const AlignedBox3d box = detail::grown(into.bounds(), r);
  const double length = v_I.norm();
  const Vector3d unit = v_I / length;
  const double reach = r * Shape::kMaxOffsetScale;
  const auto& vertices = from.skeleton_vertices();
  s.rays.clear();
  for (const Shape::Cluster& c : from.vertex_clusters()) {
    const AlignedBox3d moved = detail::transform_box(detail::grown(c.box, reach), T_IF);
    if (geometry::sweep_misses_box(box, moved, unit, best * length)) continue;
    for (int v = c.begin; v < c.end; ++v) {
      const Vector3d origin = detail::probe(vertices[static_cast<std::size_t>(v)], r, T_IF);
      const auto range = geometry::clip_to_box(origin, v_I, box, 0.0, best);
      if (!range) continue;
      s.rays.push_back(Ray{origin, v_I, range->first, range->second});
      if (s.rays.size() == kBatch) cast_vertex_rays(into, s, best);
    }
  }
  cast_vertex_rays(into, s, best);
}

/// The skeleton edges of `shape` (probes at depth r; r = 0: the edges themselves) mapped by T
/// whose clusters can meet `region` (grown by the probe reach), appended to `out`.
void collect_edges(const Shape& shape, const Isometry3d& T, double r, const AlignedBox3d& region,
                   std::vector<Segment>& out) {
  const auto& vertices = shape.skeleton_vertices();
  const auto& edges = shape.skeleton_edges();
  const double reach = r * Shape::kMaxOffsetScale;
  for (const Shape::Cluster& c : shape.edge_clusters()) {
    if (!detail::transform_box(detail::grown(c.box, reach), T).intersects(region)) continue;
    for (int e = c.begin; e < c.end; ++e) {
      const Shape::SkeletonEdge& edge = edges[static_cast<std::size_t>(e)];
      out.push_back({detail::probe(vertices[static_cast<std::size_t>(edge.a)], r, T),
                     detail::probe(vertices[static_cast<std::size_t>(edge.b)], r, T)});
    }
  }
}

/// The box swept by `box` along [0, t] * v.
AlignedBox3d swept(const AlignedBox3d& box, const Vector3d& v, double t) {
  AlignedBox3d out = box;
  out.extend(box.min() + t * v);
  out.extend(box.max() + t * v);
  return out;
}

/// First contact of a link moving by v_W against one static body, for t below `best` (lowered).
void pair_sweep(const PlacedLink& link, const StaticBody& body, const Vector3d& v_W, double r, Scratch& s,
                double& best) {
  const Isometry3d T_SW = body.T_WS.inverse();
  const Isometry3d T_SL = T_SW * link.T_WL;
  const Isometry3d T_LS = T_SL.inverse();
  const Vector3d v_S = T_SW.linear() * v_W;
  const Vector3d v_L = link.T_WL.linear().transpose() * v_W;
  const Shape& moving = *link.shape;
  const Shape& fixed = *body.shape;
  vertex_sweep(moving, fixed, T_SL, v_S, r, s, best);
  vertex_sweep(fixed, moving, T_LS, -v_L, r, s, best);
  if (best <= 0.0) return;
  // Edge-edge, in the static frame: probe edges of either body against the other's skeleton.
  const double reach = r * Shape::kMaxOffsetScale;
  const AlignedBox3d moving_swept = swept(detail::transform_box(detail::grown(moving.bounds(), reach), T_SL), v_S, best);
  const AlignedBox3d fixed_region = detail::grown(fixed.bounds(), reach);
  for (const double r_moving : {r, 0.0}) {
    const double r_fixed = r - r_moving;
    s.moving.clear();
    s.fixed.clear();
    // Moving edges that can reach the static box during the sweep: their swept box meets it.
    collect_edges(moving, T_SL, r_moving, swept(fixed_region, -v_S, best), s.moving);
    collect_edges(fixed, Isometry3d::Identity(), r_fixed, moving_swept, s.fixed);
    best = std::min(best, s.edges.first_contact(s.moving, s.fixed, v_S, best));
  }
}

}  // namespace

bool detail::probes_meet(const PlacedLink& link, const StaticBody& body, double r, Scratch& s) {
  const Isometry3d T_SL = body.T_WS.inverse() * link.T_WL;
  return probes_inside(*link.shape, *body.shape, T_SL, r, s) ||
         probes_inside(*body.shape, *link.shape, T_SL.inverse(), r, s);
}

double MovingBody::radius() const {
  double r = 0.0;
  for (const Link& link : links)
    for (const Vector3d& v : link.shape->mesh().vertices) r = std::max(r, (link.T_BL * v).norm());
  return r;
}

std::size_t ContactState::hash() const {
  std::size_t h = 0x9e3779b97f4a7c15ULL;
  const auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6U) + (h >> 2U); };
  for (const auto& [m, f] : pairs) {
    for (const Feature* x : {&m, &f}) {
      mix(static_cast<std::size_t>(x->body));
      mix(static_cast<std::size_t>(x->surface.kind));
      mix(static_cast<std::size_t>(x->surface.index));
    }
  }
  return h;
}

CollisionWorld::CollisionWorld(std::vector<StaticBody> bodies, double eps_c) : bodies_(std::move(bodies)), eps_c_(eps_c) {
  if (!(eps_c > 0.0) || !std::isfinite(eps_c)) throw std::invalid_argument("CollisionWorld: eps_c must be positive and finite");
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].shape == nullptr) throw std::invalid_argument("CollisionWorld: body " + std::to_string(i) + " has no shape");
    boxes_W_.push_back(detail::transform_box(bodies_[i].shape->bounds(), bodies_[i].T_WS));
  }
  index_ = std::make_shared<const detail::WorldIndex>(bodies_);
}

bool CollisionWorld::colliding(const MovingBody& body, const Isometry3d& T_WB) const {
  Scratch& s = detail::scratch();
  detail::place_links(body, T_WB, s.links);
  const double r = detail::kCollisionDepth * eps_c_;
  for (const PlacedLink& link : s.links) {
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (!detail::grown(link.box_W, r * Shape::kMaxOffsetScale).intersects(boxes_W_[b])) continue;
      if (detail::probes_meet(link, bodies_[b], r, s)) return true;
    }
  }
  return false;
}

std::vector<CollisionPair> CollisionWorld::collisions(const MovingBody& body, const Isometry3d& T_WB) const {
  Scratch& s = detail::scratch();
  detail::place_links(body, T_WB, s.links);
  const double r = detail::kCollisionDepth * eps_c_;
  std::vector<CollisionPair> out;
  for (std::size_t l = 0; l < s.links.size(); ++l) {
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (!detail::grown(s.links[l].box_W, r * Shape::kMaxOffsetScale).intersects(boxes_W_[b])) continue;
      if (detail::probes_meet(s.links[l], bodies_[b], r, s)) out.push_back({static_cast<int>(l), static_cast<int>(b)});
    }
  }
  return out;
}

Sweep CollisionWorld::first_contact(const MovingBody& body, const Isometry3d& T_WB, const Vector3d& translation) const {
  if (!translation.allFinite()) throw std::invalid_argument("first_contact: translation is not finite");
  Sweep result;
  const double length = translation.norm();
  if (!(length > 0.0)) return result;
  Scratch& s = detail::scratch();
  detail::place_links(body, T_WB, s.links);
  const double r = detail::kSweepDepth * eps_c_;
  const Vector3d unit = translation / length;
  for (std::size_t l = 0; l < s.links.size(); ++l) {
    const PlacedLink link = s.links[l];
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (geometry::sweep_misses_box(boxes_W_[b], detail::grown(link.box_W, r * Shape::kMaxOffsetScale), unit,
                                     result.t * length))
        continue;
      double best = result.t;
      pair_sweep(link, bodies_[b], translation, r, s, best);
      if (best < result.t) {
        result.hit = true;
        result.t = best;
        result.link = static_cast<int>(l);
        result.body = static_cast<int>(b);
      }
    }
  }
  // Back off eps_c / 8 along the motion (see the header): half the sweep probes' depth.
  result.t_stop = result.hit ? std::max(0.0, result.t - 0.5 * r / length) : 1.0;
  return result;
}

}  // namespace asmplan::motion
