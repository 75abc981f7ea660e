#include "relations/planar_overlap.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <iterator>
#include <utility>

namespace asmplan::relations {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;  // DESIGN: Epeck only for 2-D Booleans
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

/// Exact convex hulls (counter-clockwise, simple) of the inputs with positive area.
std::vector<Polygon> convex_polygons(const std::vector<std::vector<Eigen::Vector2d>>& polygons) {
  std::vector<Polygon> out;
  out.reserve(polygons.size());
  std::vector<Point> points, hull;
  for (const auto& polygon : polygons) {
    points.clear();
    hull.clear();
    for (const auto& p : polygon) points.emplace_back(p.x(), p.y());
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    if (hull.size() < 3) continue;  // collinear or coincident corners: no area
    out.emplace_back(hull.begin(), hull.end());
  }
  return out;
}

std::vector<Eigen::Vector2d> to_eigen(const Polygon& polygon) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(polygon.size());
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    out.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  return out;
}

/// The region as a polygon set: from its loops, applied largest first (outer boundaries joined,
/// holes subtracted, so nested islands come out right), or from its pieces when a loop is not
/// simple (a T-junction or pinch in the triangulation).
PolygonSet region_set(const Region2& region) {
  PolygonSet set;
  std::vector<Polygon> loops;
  for (const auto& loop : region.loops) {
    Polygon polygon;
    for (const auto& p : loop) polygon.push_back(Point(p.x(), p.y()));
    if (polygon.size() < 3 || !polygon.is_simple()) {
      loops.clear();
      break;
    }
    loops.push_back(std::move(polygon));
  }
  if (!loops.empty()) {
    std::vector<std::pair<Kernel::FT, std::size_t>> order;
    for (std::size_t i = 0; i < loops.size(); ++i) order.emplace_back(CGAL::abs(loops[i].area()), i);
    std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (const auto& [area, i] : order) {
      Polygon& loop = loops[i];
      if (loop.orientation() == CGAL::COUNTERCLOCKWISE) {
        set.join(loop);
      } else {
        loop.reverse_orientation();
        set.difference(loop);
      }
    }
    return set;
  }
  const std::vector<Polygon> pieces = convex_polygons(region.pieces);
  if (!pieces.empty()) set.join(pieces.begin(), pieces.end());
  return set;
}

}  // namespace

std::vector<Polygon2> overlap(const Region2& a, const Region2& b) {
  PolygonSet set_a = region_set(a);
  const PolygonSet set_b = region_set(b);
  if (set_a.is_empty() || set_b.is_empty()) return {};
  set_a.intersection(set_b);

  std::vector<PolygonWithHoles> components;
  set_a.polygons_with_holes(std::back_inserter(components));
  std::vector<Polygon2> out;
  out.reserve(components.size());
  for (const auto& component : components) {
    if (component.is_unbounded()) continue;  // cannot happen for bounded inputs; keeps to_eigen safe
    Polygon2 polygon;
    Kernel::FT area = component.outer_boundary().area();
    polygon.outer = to_eigen(component.outer_boundary());
    for (auto hole = component.holes_begin(); hole != component.holes_end(); ++hole) {
      area += hole->area();  // holes are clockwise: negative area
      polygon.holes.push_back(to_eigen(*hole));
    }
    polygon.area = CGAL::to_double(area);
    if (polygon.area > 0.0) out.push_back(std::move(polygon));
  }
  return out;
}

}  // namespace asmplan::relations
