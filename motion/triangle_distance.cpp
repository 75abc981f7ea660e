#include "motion/triangle_distance.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "geometry/closest_point.hpp"

namespace asmplan::motion {

using Eigen::Vector3d;

namespace {

double volume(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a);
}

}  // namespace

bool segment_crosses_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b,
                              const Vector3d& c) {
  const double vp = volume(a, b, c, p), vq = volume(a, b, c, q);
  if ((vp > 0.0 && vq > 0.0) || (vp < 0.0 && vq < 0.0) || (vp == 0.0 && vq == 0.0)) return false;
  const double u = volume(p, q, a, b), v = volume(p, q, b, c), w = volume(p, q, c, a);
  return (u >= 0.0 && v >= 0.0 && w >= 0.0) || (u <= 0.0 && v <= 0.0 && w <= 0.0);
}

ClosestPair closest_segment_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b,
                                     const Vector3d& c) {
  ClosestPair best;
  if (segment_crosses_triangle(p, q, a, b, c)) {
    const double vp = volume(a, b, c, p), vq = volume(a, b, c, q);
    const Vector3d x = p + (vp / (vp - vq)) * (q - p);
    return {x, x, 0.0};
  }
  best.distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const ClosestPair& candidate) {
    if (candidate.distance < best.distance) best = candidate;
  };
  for (const Vector3d* end : {&p, &q}) {
    const Vector3d on_triangle = geometry::closest_point_on_triangle(*end, a, b, c);
    consider({*end, on_triangle, (*end - on_triangle).norm()});
  }
  const std::array<const Vector3d*, 3> corners = {&a, &b, &c};
  for (std::size_t k = 0; k < 3; ++k) consider(geometry::closest_segment_segment(p, q, *corners[k], *corners[(k + 1) % 3]));
  return best;
}

namespace {

/// One triangle of a triangle pair and what its partner's edges and vertices are measured
/// against: computed once per pair rather than once per edge (closest_triangle_triangle).
struct PairSide {
  std::array<const Vector3d*, 3> v;
  Eigen::AlignedBox3d box;
  std::array<double, 3> volume_of_other;         ///< volume(v0, v1, v2, other vertex k)
  std::array<Vector3d, 3> closest_to_other;      ///< closest point on this triangle to other vertex k
  std::array<double, 3> distance_to_other;       ///< |other vertex k - closest_to_other[k]|
  std::array<bool, 3> other_vertex_near{};       ///< other vertex k can be within the cutoff
};

/// Rounding slack of the box bounds below, mm: far above the double error of coordinates of a
/// few metres, far below any tolerance (the cull must never drop a term within the cutoff).
constexpr double kBoundSlack = 1e-9;

double box_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (b.min() - a.max()).cwiseMax(a.min() - b.max()).cwiseMax(0.0).norm();
}

Eigen::AlignedBox3d box_of(const Vector3d& a, const Vector3d& b) {
  Eigen::AlignedBox3d box(a);
  box.extend(b);
  return box;
}

/// `side` (triangle v) against the three vertices of `other`: each term computed as
/// closest_segment_triangle computes it, skipped when the vertex is farther than cutoff from
/// v's box (then it is farther from v too).
void measure(PairSide& side, const std::array<const Vector3d*, 3>& other, double cutoff) {
  const Vector3d& a = *side.v[0];
  const Vector3d& b = *side.v[1];
  const Vector3d& c = *side.v[2];
  for (std::size_t k = 0; k < 3; ++k) {
    const Vector3d& x = *other[k];
    side.volume_of_other[k] = volume(a, b, c, x);
    side.other_vertex_near[k] = side.box.exteriorDistance(x) <= cutoff + kBoundSlack;
    if (!side.other_vertex_near[k]) continue;
    side.closest_to_other[k] = geometry::closest_point_on_triangle(x, a, b, c);
    side.distance_to_other[k] = (x - side.closest_to_other[k]).norm();
  }
}

/// closest_segment_triangle(p = e[k], q = e[k + 1], t) from the terms measure() stored in `t`
/// (identical result when it is at most cutoff; terms farther than cutoff by their boxes are
/// skipped, so the result is above cutoff otherwise).
ClosestPair edge_against(const std::array<const Vector3d*, 3>& e, std::size_t k, const PairSide& t, double cutoff) {
  const std::size_t k1 = (k + 1) % 3;
  const Vector3d& p = *e[k];
  const Vector3d& q = *e[k1];
  ClosestPair best;
  best.distance = std::numeric_limits<double>::infinity();
  const Eigen::AlignedBox3d edge_box = box_of(p, q);
  if (box_gap(edge_box, t.box) > cutoff + kBoundSlack) return best;
  const Vector3d& a = *t.v[0];
  const Vector3d& b = *t.v[1];
  const Vector3d& c = *t.v[2];
  // segment_crosses_triangle with the stored volumes of p and q.
  const double vp = t.volume_of_other[k], vq = t.volume_of_other[k1];
  if (!((vp > 0.0 && vq > 0.0) || (vp < 0.0 && vq < 0.0) || (vp == 0.0 && vq == 0.0))) {
    const double u = volume(p, q, a, b), v = volume(p, q, b, c), w = volume(p, q, c, a);
    if ((u >= 0.0 && v >= 0.0 && w >= 0.0) || (u <= 0.0 && v <= 0.0 && w <= 0.0)) {
      const Vector3d x = p + (vp / (vp - vq)) * (q - p);
      return {x, x, 0.0};
    }
  }
  const auto consider = [&](const ClosestPair& candidate) {
    if (candidate.distance < best.distance) best = candidate;
  };
  for (const std::size_t end : {k, k1})
    if (t.other_vertex_near[end]) consider({*e[end], t.closest_to_other[end], t.distance_to_other[end]});
  for (std::size_t j = 0; j < 3; ++j) {
    const Vector3d& s0 = *t.v[j];
    const Vector3d& s1 = *t.v[(j + 1) % 3];
    if (box_gap(edge_box, box_of(s0, s1)) > cutoff + kBoundSlack) continue;
    consider(geometry::closest_segment_segment(p, q, s0, s1));
  }
  return best;
}

}  // namespace

ClosestPair closest_triangle_triangle(const Vector3d& a0, const Vector3d& a1, const Vector3d& a2, const Vector3d& b0,
                                      const Vector3d& b1, const Vector3d& b2, double cutoff) {
  // The six closest_segment_triangle terms share their vertex terms (each vertex ends two edges)
  // and their signed volumes: each is computed once, in the same arithmetic, so the result is
  // the one of the six calls (tests/motion/triangle_distance_test.cpp checks it bit for bit).
  PairSide a{{&a0, &a1, &a2}, box_of(a0, a1), {}, {}, {}, {}};
  PairSide b{{&b0, &b1, &b2}, box_of(b0, b1), {}, {}, {}, {}};
  a.box.extend(a2);
  b.box.extend(b2);
  measure(b, a.v, cutoff);  // B against A's vertices: the terms of A's edges
  ClosestPair best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 3 && best.distance > 0.0; ++k) {
    const ClosestPair c = edge_against(a.v, k, b, cutoff);
    if (c.distance < best.distance) best = c;
  }
  if (!(best.distance > 0.0)) return best;
  measure(a, b.v, cutoff);
  for (std::size_t k = 0; k < 3 && best.distance > 0.0; ++k) {
    const ClosestPair c = edge_against(b.v, k, a, cutoff);
    if (c.distance < best.distance) best = {c.on_second, c.on_first, c.distance};
  }
  return best;
}

}  // namespace asmplan::motion
