#include "relations/contacts.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include "geometry/errors.hpp"
#include "relations/cylinders.hpp"
#include "relations/interference.hpp"
#include "relations/planar_overlap.hpp"
#include "relations/point_contacts.hpp"

namespace asmplan::relations {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using geometry::Mesh;

constexpr double kDegree = std::numbers::pi / 180.0;

struct PartData {
  MeshSurface surface;
  /// Built only for parts some pair queries (touch points, interference depth, coincidence), after
  /// the patch search: its mesh copy, pseudonormals and ray scene cost a 1M-triangle part seconds.
  std::unique_ptr<SolidQueries> solid;
  Vec3 centroid = Vec3::Zero();
};

Vec3 part_centroid(const geometry::Part& part) {
  if (part.mass.volume > 0.0) return part.mass.center_of_mass;
  return part.bbox.center();
}

std::pair<Vec3, Vec3> plane_basis(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = helper.cross(n).normalized();
  return {u, n.cross(u)};
}

// ---- convex clipping (Sutherland-Hodgman) with a linear height attribute ---------------------

struct ClipPoint {
  Eigen::Array2d p = Eigen::Array2d::Zero();
  double h = 0.0;  ///< height of the other surface above this point of the plane
};
/// A convex polygon of at most 3 + 5 vertices: a triangle clipped by two slab planes and three
/// edges (each clip adds at most one vertex); fixed storage keeps the hot loop free of allocation.
class ClipPolygon {
 public:
  void push_back(const ClipPoint& p) { points_[size_++] = p; }
  [[nodiscard]] std::size_t size() const { return size_; }
  const ClipPoint& operator[](std::size_t i) const { return points_[i]; }
  [[nodiscard]] const ClipPoint* begin() const { return points_.data(); }
  [[nodiscard]] const ClipPoint* end() const { return points_.data() + size_; }

 private:
  std::array<ClipPoint, 9> points_;
  std::size_t size_ = 0;
};

/// Keeps the part of `polygon` where side(point) >= 0 (side affine in the point).
template <class Side>
ClipPolygon clip(const ClipPolygon& polygon, Side side) {
  ClipPolygon out;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ClipPoint& a = polygon[i];
    const ClipPoint& b = polygon[(i + 1) % n];
    const double sa = side(a), sb = side(b);
    if (sa >= 0) out.push_back(a);
    if ((sa >= 0) != (sb >= 0)) {
      const double t = sa / (sa - sb);
      out.push_back({a.p + t * (b.p - a.p), a.h + t * (b.h - a.h)});
    }
  }
  return out;
}

ClipPolygon clip_to_slab(ClipPolygon polygon, double lo, double hi) {
  polygon = clip(polygon, [lo](const ClipPoint& q) { return q.h - lo; });
  return clip(polygon, [hi](const ClipPoint& q) { return hi - q.h; });
}

double signed_area(const ClipPolygon& polygon, Vec2* centroid = nullptr) {
  double twice = 0.0;
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i].p.matrix();
    const Vec2 b = polygon[(i + 1) % polygon.size()].p.matrix();
    const double cross = a.x() * b.y() - a.y() * b.x();
    twice += cross;
    c += cross * (a + b);
  }
  if (centroid && twice != 0.0) *centroid = c / (3.0 * twice);
  return 0.5 * twice;
}

// ---- triangle pairs ------------------------------------------------------------------------------

struct TriangleContact {
  int a = 0, b = 0;     ///< triangle of the reference, of the moving part
  Vec3 piece_centroid;  ///< centroid of their overlap, on the reference triangle's plane
};

/// Overlap of triangle tb (moving) projected onto triangle ta (reference) where the gap is within
/// [-eps, eps]; nullopt when the normals are not opposed or the overlap has no area.
std::optional<TriangleContact> triangle_contact(const Mesh& ma, const Vec3& na, int ta, const Mesh& mb, const Vec3& nb,
                                                int tb, double eps, double cos_tol, double min_area) {
  if (na.dot(nb) > -cos_tol) return std::nullopt;
  const Vec3 a0 = ma.corner(static_cast<std::size_t>(ta), 0);
  const Vec3 u = (ma.corner(static_cast<std::size_t>(ta), 1) - a0).normalized();
  const Vec3 v = na.cross(u);
  auto to_2d = [&](const Vec3& p) { return Vec2((p - a0).dot(u), (p - a0).dot(v)); };
  ClipPolygon polygon;
  for (int c = 0; c < 3; ++c) {
    const Vec3 p = mb.corner(static_cast<std::size_t>(tb), c);
    polygon.push_back({to_2d(p), (p - a0).dot(na)});
  }
  polygon = clip_to_slab(std::move(polygon), -eps, eps);
  std::array<Vec2, 3> corners{};
  for (int c = 0; c < 3; ++c) corners[static_cast<std::size_t>(c)] = to_2d(ma.corner(static_cast<std::size_t>(ta), c));
  for (std::size_t e = 0; e < 3 && polygon.size() >= 3; ++e) {
    const Vec2 from = corners[e], edge = corners[(e + 1) % 3] - corners[e];
    polygon = clip(polygon, [&](const ClipPoint& q) {
      const Vec2 d = q.p.matrix() - from;
      return edge.x() * d.y() - edge.y() * d.x();
    });
  }
  if (polygon.size() < 3) return std::nullopt;
  Vec2 centroid = Vec2::Zero();
  if (std::abs(signed_area(polygon, &centroid)) <= min_area) return std::nullopt;
  return TriangleContact{ta, tb, a0 + centroid.x() * u + centroid.y() * v};
}

/// Boxes in (position, normal) space: two triangles can only be in contact when their boxes
/// overlap in position and their normals are opposed, which in the lifted coordinates (n for the
/// reference, -n for the moving part, each grown by sin(angle / 2)) is an overlap too; so the sweep
/// never reports the many near but non-opposed pairs (fans of caps, perpendicular walls).
/// Position: triangle_contact keeps the points of the moving triangle at heights within eps along
/// the reference normal n above the reference triangle, so only the reference box grows, by
/// eps |n_i| along axis i (the box of the triangle swept over [-eps, eps] n), plus a rounding margin.
/// Not eps along every axis: two finely tessellated surfaces nearly tangent over a wide area (two
/// spheres, issue 12) would pair every triangle with all within eps sideways, quadratic in the
/// triangle count, where the swept box pairs it with the few above it.
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 6, int>;

/// Boxes of the non-degenerate triangles of `mesh` that meet `region`, leaving out those of the
/// cylinders flagged in `explained` (their contact is a cylinder patch, not facets), each grown by
/// `slab` |n_i| + `margin` along axis i. `flip`: lift -n instead of n.
std::vector<Box> triangle_boxes(const Mesh& mesh, const MeshSurface& surface, const std::vector<char>& explained,
                                const Eigen::AlignedBox3d& region, double slab, double margin, double normal_grow,
                                bool flip) {
  std::vector<Box> boxes;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int cylinder = surface.cylinder_of[t];
    if (surface.normals[t].isZero() || (cylinder >= 0 && explained[static_cast<std::size_t>(cylinder)])) continue;
    Eigen::AlignedBox3d box(mesh.corner(t, 0));
    box.extend(mesh.corner(t, 1));
    box.extend(mesh.corner(t, 2));
    if (!box.intersects(region)) continue;
    const Vec3 n = flip ? Vec3(-surface.normals[t]) : surface.normals[t];
    double lo[6], hi[6];
    for (int i = 0; i < 3; ++i) {
      const double grow = slab * std::abs(n[i]) + margin;
      lo[i] = box.min()[i] - grow;
      hi[i] = box.max()[i] + grow;
      lo[i + 3] = n[i] - normal_grow;
      hi[i + 3] = n[i] + normal_grow;
    }
    boxes.emplace_back(lo, hi, static_cast<int>(t));
  }
  return boxes;
}

Eigen::AlignedBox3d grown(Eigen::AlignedBox3d box, double by) {
  box.min().array() -= by;
  box.max().array() += by;
  return box;
}

// ---- planar patches --------------------------------------------------------------------------

/// A planar patch with what the region test needs beyond Patch: its full polygon with holes.
struct PlanarShape {
  Vec3 origin, u, v, n;
  Polygon2 polygon;
  [[nodiscard]] Vec3 to_3d(const Vec2& p) const { return origin + p.x() * u + p.y() * v; }
};

struct PatchCandidate {
  Patch patch;
  std::optional<PlanarShape> shape;  ///< planar patches only
  std::size_t order = 0;             ///< sort key: first triangle contact inside it
};

bool inside_loop(const std::vector<Vec2>& loop, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 &a = loop[i], &b = loop[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool inside_polygon(const Polygon2& polygon, const Vec2& p) {
  if (!inside_loop(polygon.outer, p)) return false;
  return std::none_of(polygon.holes.begin(), polygon.holes.end(),
                      [&](const std::vector<Vec2>& hole) { return inside_loop(hole, p); });
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

template <class F>
void for_each_loop(const Polygon2& polygon, F f) {
  f(polygon.outer);
  for (const auto& hole : polygon.holes) f(hole);
}

double distance_to_planar(const PlanarShape& shape, const Vec3& p) {
  const Vec3 q = p - shape.origin;
  const double h = q.dot(shape.n);
  const Vec2 in_plane(q.dot(shape.u), q.dot(shape.v));
  if (inside_polygon(shape.polygon, in_plane)) return std::abs(h);
  double d = std::numeric_limits<double>::infinity();
  for_each_loop(shape.polygon, [&](const std::vector<Vec2>& loop) {
    for (std::size_t i = 0; i < loop.size(); ++i)
      d = std::min(d, distance_to_segment(in_plane, loop[i], loop[(i + 1) % loop.size()]));
  });
  return std::hypot(h, d);
}

/// Points standing for a patch's extent in the region test: polygon vertices and edge midpoints,
/// or the cylinder's samples (both rims).
std::vector<Vec3> outline_points(const PatchCandidate& c) {
  if (!c.shape) return c.patch.points;
  std::vector<Vec3> out;
  for_each_loop(c.shape->polygon, [&](const std::vector<Vec2>& loop) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      out.push_back(c.shape->to_3d(loop[i]));
      out.push_back(c.shape->to_3d(0.5 * (loop[i] + loop[(i + 1) % loop.size()])));
    }
  });
  return out;
}

double distance_to_patch(const PatchCandidate& c, const Vec3& p) {
  return c.shape ? distance_to_planar(*c.shape, p) : distance_to_cylinder_band(c.patch, p);
}

/// Drops vertices within `tolerance` of the chord of their neighbours (collinear runs from the
/// triangulation) and repeated vertices.
std::vector<Vec2> simplified(const std::vector<Vec2>& loop, double tolerance) {
  std::vector<Vec2> out = loop;
  bool changed = true;
  while (changed && out.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size() && out.size() > 3; ++i) {
      const Vec2& prev = out[(i + out.size() - 1) % out.size()];
      const Vec2& next = out[(i + 1) % out.size()];
      if (distance_to_segment(out[i], prev, next) <= tolerance) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  return out;
}

/// The oriented boundary loops (as welded vertex ids) of a set of triangles of one mesh: directed
/// edges not cancelled by their reverse, chained. nullopt when the set is not a clean triangulation
/// there (a vertex starting two boundary edges, an edge used twice the same way, an open chain);
/// the caller then unites the triangles themselves. `reverse` flips every triangle (the moving
/// part's faces wind clockwise about the reference normal).
std::optional<std::vector<std::vector<int>>> boundary_loops(const Mesh& mesh, const std::vector<int>& welded,
                                                           const std::vector<int>& triangles, bool reverse) {
  std::vector<std::pair<int, int>> edges;
  for (int t : triangles) {
    std::array<int, 3> v{};
    for (std::size_t c = 0; c < 3; ++c)
      v[c] = welded[static_cast<std::size_t>(mesh.triangles[static_cast<std::size_t>(t)][c])];
    if (reverse) std::swap(v[1], v[2]);
    for (std::size_t c = 0; c < 3; ++c)
      if (v[c] != v[(c + 1) % 3]) edges.emplace_back(v[c], v[(c + 1) % 3]);
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return std::nullopt;
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [a, b] : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::pair{b, a})) boundary.emplace_back(a, b);
  // boundary is sorted by start vertex; a vertex may start only one boundary edge.
  for (std::size_t i = 1; i < boundary.size(); ++i)
    if (boundary[i].first == boundary[i - 1].first) return std::nullopt;
  auto next = [&](int from) -> const std::pair<int, int>* {
    auto it = std::lower_bound(boundary.begin(), boundary.end(), std::pair{from, std::numeric_limits<int>::min()});
    return it != boundary.end() && it->first == from ? &*it : nullptr;
  };
  std::vector<char> used(boundary.size(), 0);
  std::vector<std::vector<int>> loops;
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (used[start]) continue;
    std::vector<int> loop;
    const std::pair<int, int>* edge = &boundary[start];
    while (true) {
      const auto index = static_cast<std::size_t>(edge - boundary.data());
      if (used[index]) break;
      used[index] = 1;
      loop.push_back(edge->first);
      edge = next(edge->second);
      if (!edge) return std::nullopt;
    }
    if (edge != &boundary[start] || loop.size() < 3) return std::nullopt;
    loops.push_back(std::move(loop));
  }
  return loops;
}

struct PlaneCluster {
  Vec3 normal, origin;
  double offset = 0.0;
  std::vector<std::size_t> members;  ///< indices into the sorted triangle contacts
};

/// The contact of one pair in two steps: patches(), which needs the parts' surfaces only, and
/// contact(), which falls back to line and point contacts (the parts' SolidQueries, built in
/// between for the pairs that need them) when there are no patches.
class PairAnalysis {
 public:
  PairAnalysis(const geometry::Assembly& assembly, const std::vector<PartData>& data, int i, int k, double eps,
               double parallel_angle_deg)
      : ma_(assembly.parts[static_cast<std::size_t>(i)].mesh),
        mb_(assembly.parts[static_cast<std::size_t>(k)].mesh),
        sa_(data[static_cast<std::size_t>(i)].surface),
        sb_(data[static_cast<std::size_t>(k)].surface),
        da_(data[static_cast<std::size_t>(i)]),
        db_(data[static_cast<std::size_t>(k)]),
        moving_centroid_(data[static_cast<std::size_t>(k)].centroid),
        eps_(eps),
        angle_deg_(parallel_angle_deg),
        cos_tol_(std::cos(parallel_angle_deg * kDegree)),
        bbox_a_(assembly.parts[static_cast<std::size_t>(i)].bbox),
        bbox_b_(assembly.parts[static_cast<std::size_t>(k)].bbox) {
    contact_.reference = i;
    contact_.moving = k;
    contact_.tolerance = eps;
  }

  /// Cylinder and planar patches; false when there are none (contact() then needs both parts'
  /// SolidQueries).
  bool patches() {
    explained_a_.assign(sa_.cylinders.size(), 0);
    explained_b_.assign(sb_.cylinders.size(), 0);
    candidates_ = cylinder_patches();
    std::vector<PatchCandidate> planes = planar_patches();
    std::stable_sort(planes.begin(), planes.end(),
                     [](const PatchCandidate& x, const PatchCandidate& y) { return x.order < y.order; });
    candidates_.insert(candidates_.end(), std::make_move_iterator(planes.begin()), std::make_move_iterator(planes.end()));
    return !candidates_.empty();
  }

  std::optional<PairContact> contact() {
    std::vector<PatchCandidate> candidates = std::move(candidates_);
    if (candidates.empty()) candidates = line_and_point_candidates();
    if (candidates.empty()) return std::nullopt;
    contact_.region = regions(candidates);
    for (auto& c : candidates) contact_.patches.push_back(std::move(c.patch));
    return contact_;
  }

 private:
  std::vector<PatchCandidate> cylinder_patches() {
    std::vector<PatchCandidate> out;
    for (std::size_t a = 0; a < sa_.cylinders.size(); ++a)
      for (std::size_t b = 0; b < sb_.cylinders.size(); ++b) {
        auto patch = cylinder_contact(sa_.cylinders[a], ma_, sb_.cylinders[b], mb_, eps_, angle_deg_);
        if (!patch) continue;
        explained_a_[a] = explained_b_[b] = 1;
        // Axis towards the moving part's centroid: +z of the contact frame is then the way out.
        if ((moving_centroid_ - patch->axis_point).dot(patch->axis) < 0) {
          patch->axis = -patch->axis;
          std::swap(patch->axis_min, patch->axis_max);
          patch->axis_min = -patch->axis_min;
          patch->axis_max = -patch->axis_max;
          std::swap(patch->thread_min, patch->thread_max);
          patch->thread_min = -patch->thread_min;
          patch->thread_max = -patch->thread_max;
        }
        out.push_back({std::move(*patch), std::nullopt, 0});
      }
    return out;
  }

  std::vector<TriangleContact> triangle_contacts() const {
    const double min_area = 1e-6 * eps_ * eps_;
    // |n_a + n_b| = 2 sin(theta / 2) for normals theta from opposed: per coordinate at most that.
    const double normal_grow = std::sin(0.5 * std::acos(cos_tol_));
    const double margin = 1e-3 * eps_;
    std::vector<Box> boxes_a, boxes_b;
    tbb::parallel_invoke(
        [&] { boxes_a = triangle_boxes(ma_, sa_, explained_a_, grown(bbox_b_, eps_), eps_, margin, normal_grow, false); },
        [&] { boxes_b = triangle_boxes(mb_, sb_, explained_b_, grown(bbox_a_, eps_), 0.0, margin, normal_grow, true); });
    std::vector<std::pair<int, int>> candidates;
    CGAL::box_intersection_d(boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(),
                             [&](const Box& a, const Box& b) { candidates.emplace_back(a.info(), b.info()); });
    // box_intersection_d reports in no fixed order; the pairs are distinct, so any sort gives one order.
    tbb::parallel_sort(candidates.begin(), candidates.end());
    // Clipped in fixed chunks on every core, concatenated in chunk order: the order of the serial
    // loop whatever the thread count (1.4M pairs for two 1M-triangle spheres, issue 12).
    constexpr std::size_t kChunk = 4096;
    std::vector<std::vector<TriangleContact>> found((candidates.size() + kChunk - 1) / kChunk);
    tbb::parallel_for(std::size_t{0}, found.size(), [&](std::size_t chunk) {
      const std::size_t end = std::min(candidates.size(), (chunk + 1) * kChunk);
      for (std::size_t i = chunk * kChunk; i < end; ++i) {
        const auto [ta, tb] = candidates[i];
        auto c = triangle_contact(ma_, sa_.normals[static_cast<std::size_t>(ta)], ta, mb_,
                                  sb_.normals[static_cast<std::size_t>(tb)], tb, eps_, cos_tol_, min_area);
        if (c) found[chunk].push_back(*c);
      }
    });
    std::vector<TriangleContact> out;
    for (const auto& piece : found) out.insert(out.end(), piece.begin(), piece.end());
    return out;
  }

  std::vector<PlaneCluster> plane_clusters(const std::vector<TriangleContact>& contacts) const {
    std::vector<PlaneCluster> clusters;
    for (std::size_t m = 0; m < contacts.size(); ++m) {
      const auto ta = static_cast<std::size_t>(contacts[m].a);
      const Vec3& n = sa_.normals[ta];
      const Vec3 centre = (ma_.corner(ta, 0) + ma_.corner(ta, 1) + ma_.corner(ta, 2)) / 3.0;
      auto match = std::find_if(clusters.begin(), clusters.end(), [&](const PlaneCluster& c) {
        return n.dot(c.normal) >= cos_tol_ && std::abs(c.normal.dot(centre) - c.offset) <= eps_;
      });
      if (match == clusters.end()) {
        clusters.push_back({n, ma_.corner(ta, 0), n.dot(centre), {}});
        match = clusters.end() - 1;
      }
      match->members.push_back(m);
    }
    return clusters;
  }

  std::vector<PatchCandidate> planar_patches() const {
    const std::vector<TriangleContact> contacts = triangle_contacts();
    std::vector<PatchCandidate> out;
    for (const PlaneCluster& cluster : plane_clusters(contacts)) {
      PlanarShape shape;
      shape.origin = cluster.origin;
      shape.n = cluster.normal;
      std::tie(shape.u, shape.v) = plane_basis(cluster.normal);
      auto to_2d = [&](const Vec3& p) { return Vec2((p - shape.origin).dot(shape.u), (p - shape.origin).dot(shape.v)); };

      std::vector<int> tris_a, tris_b;
      for (std::size_t m : cluster.members) {
        tris_a.push_back(contacts[m].a);
        tris_b.push_back(contacts[m].b);
      }
      for (auto* list : {&tris_a, &tris_b}) {
        std::sort(list->begin(), list->end());
        list->erase(std::unique(list->begin(), list->end()), list->end());
      }
      Region2 region_a, region_b;
      auto& polys_a = region_a.pieces;
      auto& polys_b = region_b.pieces;
      double lo = 0.0, hi = 0.0;  // offsets of the reference triangles from the cluster plane
      for (int t : tris_a) {
        std::vector<Vec2> poly;
        for (int c = 0; c < 3; ++c) {
          const Vec3 p = ma_.corner(static_cast<std::size_t>(t), c);
          poly.push_back(to_2d(p));
          lo = std::min(lo, (p - shape.origin).dot(shape.n));
          hi = std::max(hi, (p - shape.origin).dot(shape.n));
        }
        polys_a.push_back(std::move(poly));
      }
      bool clipped = false;
      for (int t : tris_b) {
        ClipPolygon poly;
        for (int c = 0; c < 3; ++c) {
          const Vec3 p = mb_.corner(static_cast<std::size_t>(t), c);
          const double h = (p - shape.origin).dot(shape.n);
          poly.push_back({to_2d(p), h});
          clipped = clipped || h < lo - eps_ || h > hi + eps_;
        }
        poly = clip_to_slab(std::move(poly), lo - eps_, hi + eps_);  // tilted faces: the part within eps
        std::vector<Vec2> flat;
        for (const auto& q : poly) flat.push_back(q.p.matrix());
        if (flat.size() >= 3) polys_b.push_back(std::move(flat));
      }
      auto add_loops = [&](Region2& region, const Mesh& mesh, const std::vector<int>& welded,
                           const std::vector<int>& tris, bool reverse) {
        if (const auto loops = boundary_loops(mesh, welded, tris, reverse))
          for (const auto& loop : *loops) {
            region.loops.emplace_back();
            for (int v : loop) region.loops.back().push_back(to_2d(mesh.vertices[static_cast<std::size_t>(v)]));
          }
      };
      add_loops(region_a, ma_, sa_.welded, tris_a, false);
      if (!clipped) add_loops(region_b, mb_, sb_.welded, tris_b, true);
      for (Polygon2& component : overlap(region_a, region_b)) {
        if (component.area <= 1e-6 * eps_ * eps_) continue;
        PatchCandidate candidate;
        candidate.order = contacts.size();
        for (std::size_t m : cluster.members)
          if (inside_polygon(component, to_2d(contacts[m].piece_centroid))) {
            candidate.order = m;
            break;
          }
        const double tolerance = 1e-9 * std::sqrt(component.area);
        component.outer = simplified(component.outer, tolerance);
        for (auto& hole : component.holes) hole = simplified(hole, tolerance);
        candidate.patch.kind = Patch::Kind::plane;
        candidate.patch.normal = shape.n;
        candidate.patch.area = component.area;
        shape.polygon = std::move(component);
        for (const Vec2& p : shape.polygon.outer) candidate.patch.points.push_back(shape.to_3d(p));
        candidate.shape = shape;
        out.push_back(std::move(candidate));
      }
    }
    return out;
  }

  /// Line and point contacts (relations/point_contacts.hpp), for a pair without area or cylinder
  /// patches: beside those, the touch points of real exports' rounded rims and fillets (vertices and
  /// edges just within eps of the other part) would add slivers of no area in every direction.
  std::vector<PatchCandidate> line_and_point_candidates() const {
    const Eigen::AlignedBox3d region = grown(bbox_a_, eps_).intersection(grown(bbox_b_, eps_));
    const std::vector<TouchPoint> points = touch_points(ma_, *da_.solid, mb_, *db_.solid, region, eps_, angle_deg_);
    std::vector<PatchCandidate> out;
    for (Patch& patch : line_and_point_patches(points, eps_, angle_deg_)) {
      PlanarShape shape;
      shape.origin = patch.points.front();
      shape.n = patch.normal;
      std::tie(shape.u, shape.v) = plane_basis(patch.normal);
      for (const Vec3& p : patch.points)
        shape.polygon.outer.emplace_back((p - shape.origin).dot(shape.u), (p - shape.origin).dot(shape.v));
      out.push_back({std::move(patch), std::move(shape), 0});
    }
    return out;
  }

  /// Connected components of "closer than eps", numbered by first patch.
  std::vector<int> regions(const std::vector<PatchCandidate>& patches) const {
    const std::size_t n = patches.size();
    std::vector<std::vector<Vec3>> outlines(n);
    for (std::size_t p = 0; p < n; ++p) outlines[p] = outline_points(patches[p]);
    std::vector<int> label(n);
    for (std::size_t p = 0; p < n; ++p) label[p] = static_cast<int>(p);
    auto near = [&](std::size_t p, std::size_t q) {
      auto close = [&](std::size_t from, std::size_t to) {
        return std::any_of(outlines[from].begin(), outlines[from].end(),
                           [&](const Vec3& x) { return distance_to_patch(patches[to], x) <= eps_; });
      };
      return close(p, q) || close(q, p);
    };
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = p + 1; q < n; ++q)
        if (label[p] != label[q] && near(p, q)) {
          const int from = std::max(label[p], label[q]), to = std::min(label[p], label[q]);
          for (int& l : label)
            if (l == from) l = to;
        }
    std::vector<int> region(n), index_of(n, -1);
    int next = 0;
    for (std::size_t p = 0; p < n; ++p) {
      auto& idx = index_of[static_cast<std::size_t>(label[p])];
      if (idx < 0) idx = next++;
      region[p] = idx;
    }
    return region;
  }

  const Mesh &ma_, &mb_;
  const MeshSurface &sa_, &sb_;
  const PartData &da_, &db_;
  Vec3 moving_centroid_;
  double eps_, angle_deg_, cos_tol_;
  Eigen::AlignedBox3d bbox_a_, bbox_b_;
  std::vector<char> explained_a_, explained_b_;  ///< per cylinder: it makes a cylinder patch here
  std::vector<PatchCandidate> candidates_;       ///< from patches()
  PairContact contact_;
};

// ---- interference ---------------------------------------------------------------------------

/// Where a point of b may lie deeper than eps inside a, or nothing: a's bounding box shrunk by eps,
/// within b's.
Eigen::AlignedBox3d deeper_than_eps(const geometry::Part& a, const geometry::Part& b, double eps) {
  return grown(a.bbox, -eps).intersection(b.bbox);
}

/// Largest depth of either part inside the other (0 when nothing is deeper than eps).
double interference_depth(const geometry::Part& a, const PartData& da, const geometry::Part& b, const PartData& db,
                          double eps) {
  const Eigen::AlignedBox3d in_a = deeper_than_eps(a, b, eps);
  const Eigen::AlignedBox3d in_b = deeper_than_eps(b, a, eps);
  double depth = 0.0;
  if (!in_a.isEmpty()) depth = da.solid->deepest(b.mesh, in_a, eps);
  if (!in_b.isEmpty()) depth = std::max(depth, db.solid->deepest(a.mesh, in_b, eps));
  return depth;
}

/// Issue 12: a duplicated body (two parts coinciding or nearly so) has its surface on, not inside,
/// the other, so the depth probes see nothing. Share of one part's surface lying on the other facing
/// the same way (SolidQueries::coincident_share) from which the pair counts as coincident.
constexpr double kCoincidentShare = 0.5;

/// Whether the boxes overlap by at least half the smaller box (else no duplicate can, and the test
/// is not free).
bool may_coincide(const geometry::Part& a, const geometry::Part& b) {
  const Eigen::AlignedBox3d common = a.bbox.intersection(b.bbox);
  return !common.isEmpty() && common.volume() >= kCoincidentShare * std::min(a.bbox.volume(), b.bbox.volume());
}

/// The larger coincident share of the two parts, or 0 when they cannot coincide (may_coincide).
double coincident_share(const geometry::Part& a, const PartData& da, const geometry::Part& b, const PartData& db,
                        double eps, double cos_tol) {
  if (!may_coincide(a, b)) return 0.0;
  return std::max(da.solid->coincident_share(b.mesh, eps, cos_tol), db.solid->coincident_share(a.mesh, eps, cos_tol));
}

std::string format_mm(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

struct PairOutcome {
  std::optional<PairContact> contact;
  std::optional<RelationFinding> finding;
};

}  // namespace

Eigen::AlignedBox3d assembly_bounds(const geometry::Assembly& assembly) {
  Eigen::AlignedBox3d bounds;
  for (const geometry::Part& part : assembly.parts) bounds.extend(part.bbox);
  return bounds;
}

double default_tolerance(const Eigen::AlignedBox3d& bounds) {
  return bounds.isEmpty() ? 0.0 : kDefaultToleranceFraction * bounds.diagonal().norm();
}

double default_tolerance(const geometry::Assembly& assembly) { return default_tolerance(assembly_bounds(assembly)); }

ContactResult find_contacts(const geometry::Assembly& assembly, const ContactOptions& options) {
  if (options.tolerance && !(*options.tolerance > 0.0))
    throw InputError("contact tolerance must be positive, got " + format_mm(*options.tolerance) + " mm");
  if (!(options.parallel_angle_deg > 0.0 && options.parallel_angle_deg < 90.0))
    throw InputError("parallel angle must be in (0, 90) degrees, got " + format_mm(options.parallel_angle_deg));
  const auto& parts = assembly.parts;
  const int n = static_cast<int>(parts.size());

  const double eps = options.tolerance ? *options.tolerance : default_tolerance(assembly);
  std::vector<std::pair<int, int>> pairs;
  // Per part: its partners' boxes grown by eps, where every triangle the pair analysis looks at lies
  // (triangle_boxes' region), so the cylinder search runs there only (analyse_surface_near).
  std::vector<std::vector<Eigen::AlignedBox3d>> near(parts.size());
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k) {
      const auto &a = parts[static_cast<std::size_t>(i)], &b = parts[static_cast<std::size_t>(k)];
      if (!grown(a.bbox, eps).intersects(b.bbox)) continue;
      pairs.emplace_back(i, k);
      near[static_cast<std::size_t>(i)].push_back(grown(b.bbox, eps));
      near[static_cast<std::size_t>(k)].push_back(grown(a.bbox, eps));
    }

  std::vector<PartData> data(parts.size());
  tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t p) {
    if (near[p].empty()) return;
    data[p].surface = analyse_surface_near(parts[p].mesh, near[p], options.parallel_angle_deg);
    data[p].centroid = part_centroid(parts[p]);
  });

  std::vector<std::unique_ptr<PairAnalysis>> analyses(pairs.size());
  std::vector<char> has_patches(pairs.size(), 0);
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t q) {
    const auto [i, k] = pairs[q];
    analyses[q] = std::make_unique<PairAnalysis>(assembly, data, i, k, eps, options.parallel_angle_deg);
    has_patches[q] = analyses[q]->patches() ? 1 : 0;
  });
  // The parts whose SolidQueries some pair queries below: touch points (a pair without patches),
  // depth probes (interference_depth's boxes), the coincidence test (may_coincide).
  std::vector<char> queried(parts.size(), 0);
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const auto i = static_cast<std::size_t>(pairs[q].first), k = static_cast<std::size_t>(pairs[q].second);
    const bool both = !has_patches[q] || may_coincide(parts[i], parts[k]);
    if (both || !deeper_than_eps(parts[i], parts[k], eps).isEmpty()) queried[i] = 1;
    if (both || !deeper_than_eps(parts[k], parts[i], eps).isEmpty()) queried[k] = 1;
  }
  tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t p) {
    if (queried[p]) data[p].solid = std::make_unique<SolidQueries>(parts[p].mesh);
  });

  std::vector<PairOutcome> outcomes(pairs.size());
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t q) {
    const auto [i, k] = pairs[q];
    outcomes[q].contact = analyses[q]->contact();
    analyses[q].reset();
    const auto &a = parts[static_cast<std::size_t>(i)], &b = parts[static_cast<std::size_t>(k)];
    const PartData &da = data[static_cast<std::size_t>(i)], &db = data[static_cast<std::size_t>(k)];
    const double depth = interference_depth(a, da, b, db, eps);
    const double share =
        depth > eps ? 0.0 : coincident_share(a, da, b, db, eps, std::cos(options.parallel_angle_deg * kDegree));
    if (share >= kCoincidentShare) {
      // Depth: of either centre of mass inside the other part (a duplicated body overlaps its twin
      // whole), at least eps (coincident volumes overlap deeper than any gap the tolerance accepts).
      const double centre_depth = std::max(da.solid->depth(db.centroid, 0.0), db.solid->depth(da.centroid, 0.0));
      outcomes[q].contact = outcomes[q].contact.value_or(PairContact{i, k, eps, {}, {}, 0.0});
      outcomes[q].contact->interference_depth = std::max(centre_depth, eps);
      outcomes[q].finding = RelationFinding{
          "interference", "parts '" + a.name + "' and '" + b.name + "' coincide: " + format_mm(100.0 * share) +
                              " % of the surface of one lies on the other, facing the same way (a duplicated body?)"};
    } else if (depth > eps && outcomes[q].contact && thread_explains(outcomes[q].contact->patches, depth, eps)) {
      outcomes[q].finding = RelationFinding{
          "thread", "parts '" + a.name + "' and '" + b.name + "' overlap by " + format_mm(depth) +
                        " mm at a thread (SPEC 3): a threaded engagement, screw_hole, not interference"};
    } else if (depth > eps) {
      // SPEC 3: an interfering pair stays in the contact graph, with or without touching faces.
      if (!outcomes[q].contact) outcomes[q].contact = PairContact{i, k, eps, {}, {}, 0.0};
      outcomes[q].contact->interference_depth = depth;
      outcomes[q].finding = RelationFinding{
          "interference", "parts '" + a.name + "' and '" + b.name + "' interpenetrate by " + format_mm(depth) +
                              " mm (tolerance " + format_mm(eps) + " mm)"};
    }
  });

  ContactResult result;
  for (auto& outcome : outcomes) {
    if (outcome.contact) result.pairs.push_back(std::move(*outcome.contact));
    if (outcome.finding) result.findings.push_back(std::move(*outcome.finding));
  }
  return result;
}

PairContact reversed(const PairContact& contact) {
  PairContact out = contact;
  std::swap(out.reference, out.moving);
  for (Patch& patch : out.patches) {
    if (patch.kind == Patch::Kind::plane) {
      patch.normal = -patch.normal;
      std::reverse(patch.points.begin(), patch.points.end());
    } else {
      patch.axis = -patch.axis;
      const double lo = patch.axis_min;
      patch.axis_min = -patch.axis_max;
      patch.axis_max = -lo;
      const double thread_lo = patch.thread_min;
      patch.thread_min = -patch.thread_max;
      patch.thread_max = -thread_lo;
      patch.moving_is_shaft = !patch.moving_is_shaft;
    }
  }
  return out;
}

}  // namespace asmplan::relations
