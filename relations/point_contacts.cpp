#include "relations/point_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace asmplan::relations {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Edges of a mesh whose bounding box meets `region`, each once (welded by vertex index), in
/// ascending order. Filtered before the sort: the region is the small common box of two parts, so a
/// 1M-triangle part sorts only its few edges there, not all 3M (issue 12, scale).
std::vector<std::pair<int, int>> unique_edges(const geometry::Mesh& mesh, const Eigen::AlignedBox3d& region) {
  std::vector<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (std::size_t c = 0; c < 3; ++c) {
      const auto [i, j] = std::minmax(t[c], t[(c + 1) % 3]);
      Eigen::AlignedBox3d box(mesh.vertices[static_cast<std::size_t>(i)]);
      box.extend(mesh.vertices[static_cast<std::size_t>(j)]);
      if (box.intersects(region)) edges.emplace_back(i, j);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// Touch points of `from` on `onto`: `from`'s vertices on a face of `onto` (not at its sharp edges,
/// where the normal is no surface's), and the ends of the pieces of `from`'s edges lying on its faces.
/// Every point on the reference part, every normal from the reference into the moving part.
void add_touches(const geometry::Mesh& from, const SolidQueries& onto, const Eigen::AlignedBox3d& region, double eps,
                 double cos_tol, bool from_is_reference, std::vector<TouchPoint>& out) {
  auto add = [&](const Vec3& on_from, const Vec3& on_onto, const Vec3& onto_normal) {
    if (from_is_reference)
      out.push_back({on_from, -onto_normal});
    else
      out.push_back({on_onto, onto_normal});
  };
  for (const Vec3& v : from.vertices) {
    if (!region.contains(v)) continue;
    const auto near = onto.nearest(v, eps);
    if (near && near->normal.dot(near->face_normal) >= cos_tol) add(v, near->point, near->normal);
  }
  std::vector<SolidQueries::SegmentPiece> pieces;
  for (const auto& [i, j] : unique_edges(from, region)) {
    const Vec3& a = from.vertices[static_cast<std::size_t>(i)];
    const Vec3& b = from.vertices[static_cast<std::size_t>(j)];
    if (a == b) continue;
    pieces.clear();
    onto.segment_on_faces(a, b, eps, pieces);
    for (const auto& piece : pieces) {
      // Along a sharp edge of `onto` (two boxes touching edge to edge) the piece lies on the face's
      // rim, where no surface normal is the contact's: left out like vertices there.
      const auto middle = onto.nearest(a + 0.5 * (piece.t0 + piece.t1) * (b - a), eps);
      if (!middle || middle->normal.dot(middle->face_normal) < cos_tol) continue;
      for (const double t : {piece.t0, piece.t1}) {
        const Vec3 p = a + t * (b - a);
        add(p, p, piece.normal);
      }
    }
  }
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Convex hull (Andrew's monotone chain), counter-clockwise; a point closer than `tolerance` to the
/// chord of its neighbours is dropped, so collinear points give their two ends and coincident ones one.
std::vector<std::size_t> hull_2d(const std::vector<Vec2>& p, double tolerance) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && (p[a].y() < p[b].y() || (p[a].y() == p[b].y() && a < b)));
  });
  auto keeps_turn = [&](const std::vector<std::size_t>& h, std::size_t next) {
    const Vec2 &o = p[h[h.size() - 2]], &a = p[h.back()], &b = p[next];
    const double chord = (b - o).norm();
    return chord > 0.0 && cross(o, a, b) > tolerance * chord;
  };
  std::vector<std::size_t> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t idx = 0; idx < order.size(); ++idx) {
      const std::size_t i = pass == 0 ? order[idx] : order[order.size() - 1 - idx];
      while (hull.size() >= start + 2 && !keeps_turn(hull, i)) hull.pop_back();
      if (hull.size() == start || (p[hull.back()] - p[i]).norm() > tolerance) hull.push_back(i);
    }
    hull.pop_back();  // the last point of each chain starts the other
  }
  if (hull.empty() && !p.empty()) hull.push_back(order.front());
  // Both chains of collinear points are the same two ends: keep each once.
  std::vector<std::size_t> unique;
  for (std::size_t i : hull)
    if (std::none_of(unique.begin(), unique.end(), [&](std::size_t u) { return (p[u] - p[i]).norm() <= tolerance; }))
      unique.push_back(i);
  return unique;
}

struct Group {
  Vec3 first_normal, normal_sum;
  double offset = 0.0;
  std::vector<Vec3> points;
};

}  // namespace

std::vector<TouchPoint> touch_points(const geometry::Mesh& reference_mesh, const SolidQueries& reference,
                                     const geometry::Mesh& moving_mesh, const SolidQueries& moving,
                                     const Eigen::AlignedBox3d& region, double eps, double parallel_angle_deg) {
  const double cos_tol = std::cos(parallel_angle_deg * std::numbers::pi / 180.0);
  std::vector<TouchPoint> out;
  add_touches(reference_mesh, moving, region, eps, cos_tol, true, out);
  add_touches(moving_mesh, reference, region, eps, cos_tol, false, out);
  return out;
}

std::vector<Patch> line_and_point_patches(const std::vector<TouchPoint>& points, double eps, double parallel_angle_deg) {
  const double cos_tol = std::cos(parallel_angle_deg * std::numbers::pi / 180.0);
  std::vector<Group> groups;
  for (const TouchPoint& t : points) {
    auto match = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return t.normal.dot(g.first_normal) >= cos_tol && std::abs(g.first_normal.dot(t.point) - g.offset) <= eps;
    });
    if (match == groups.end()) match = groups.insert(groups.end(), {t.normal, Vec3::Zero(), t.normal.dot(t.point), {}});
    match->normal_sum += t.normal;
    match->points.push_back(t.point);
  }
  std::vector<Patch> out;
  for (const Group& g : groups) {
    Patch patch;
    patch.kind = Patch::Kind::plane;
    patch.normal = g.normal_sum.normalized();
    const Vec3 helper = std::abs(patch.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 u = helper.cross(patch.normal).normalized(), v = patch.normal.cross(u);
    std::vector<Vec2> flat;
    Eigen::AlignedBox2d extent;
    for (const Vec3& p : g.points) {
      flat.emplace_back(p.dot(u), p.dot(v));
      extent.extend(flat.back());
    }
    const double tolerance = 1e-6 * std::max(extent.diagonal().norm(), eps);
    for (std::size_t i : hull_2d(flat, tolerance)) patch.points.push_back(g.points[i]);
    out.push_back(std::move(patch));
  }
  return out;
}

}  // namespace asmplan::relations
