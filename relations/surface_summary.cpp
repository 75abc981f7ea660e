#include "relations/surface_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "relations/cylinders.hpp"

namespace asmplan::relations {

namespace {

using Eigen::Vector3d;

nlohmann::json vec(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::string triple(Vector3d v) {
  for (double& x : v)
    if (std::abs(x) < 5e-4) x = 0.0;  // no "-0.000"
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

/// The angle about the axis through `point` covered by `triangles` (the union of each triangle's
/// angular interval), degrees: 360 for a full ring, 180 for a half bore. A corner on the axis (a
/// cone's apex) is at angle 0 and widens its triangle's interval to the largest gap's complement,
/// which a fan of such triangles covers anyway.
double covered_arc_deg(const Vector3d& point, const Vector3d& axis, const std::vector<int>& triangles,
                       const geometry::Mesh& mesh) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  const Vector3d helper = std::abs(axis.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d u = helper.cross(axis).normalized(), v = axis.cross(u);
  std::vector<std::pair<double, double>> intervals;  // in [0, 2 pi), wrapped ones split
  for (int t : triangles) {
    std::array<double, 3> a{};
    for (int k = 0; k < 3; ++k) {
      const Vector3d d = mesh.corner(static_cast<std::size_t>(t), k) - point;
      a[static_cast<std::size_t>(k)] = std::fmod(std::atan2(d.dot(v), d.dot(u)) + kTurn, kTurn);
    }
    std::sort(a.begin(), a.end());
    // The triangle spans the circle minus its largest gap between corners.
    const std::array<double, 3> gaps = {a[1] - a[0], a[2] - a[1], a[0] + kTurn - a[2]};
    const auto widest = static_cast<std::size_t>(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
    const double start = a[(widest + 1) % 3], length = kTurn - gaps[widest];
    if (start + length <= kTurn) {
      intervals.emplace_back(start, start + length);
    } else {
      intervals.emplace_back(start, kTurn);
      intervals.emplace_back(0.0, start + length - kTurn);
    }
  }
  std::sort(intervals.begin(), intervals.end());
  double covered = 0.0, lo = 0.0, hi = -1.0;
  for (const auto& [from, to] : intervals) {
    if (from > hi) {
      if (hi > lo) covered += hi - lo;
      lo = from;
      hi = to;
    } else {
      hi = std::max(hi, to);
    }
  }
  if (hi > lo) covered += hi - lo;
  return covered * 180.0 / std::numbers::pi;
}

}  // namespace

SurfaceSummary summarise_surfaces(const geometry::Mesh& mesh, double parallel_angle_deg) {
  const MeshSurface surface = analyse_surface(mesh, parallel_angle_deg);
  SurfaceSummary out;
  for (const CylinderSurface& c : surface.cylinders)
    out.cylinders.push_back({c.axis_point, c.axis, c.radius, c.axis_max - c.axis_min,
                             covered_arc_deg(c.axis_point, c.axis, c.triangles, mesh), c.convex, c.lead,
                             static_cast<int>(c.triangles.size())});
  for (const ConeSurface& c : surface.cones)
    out.cones.push_back({c.apex, c.axis, c.half_angle * 180.0 / std::numbers::pi, c.axis_min, c.axis_max,
                         covered_arc_deg(c.apex, c.axis, c.triangles, mesh), c.convex,
                         static_cast<int>(c.triangles.size())});
  std::vector<PlaneSummary> facets;
  std::vector<std::size_t> first;  // first triangle per facet, for the tie order
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int f = surface.facet_of[t];
    if (f < 0 || surface.cylinder_of[t] >= 0 || surface.cone_of[t] >= 0) continue;
    const auto index = static_cast<std::size_t>(f);
    if (index >= facets.size()) {
      facets.resize(index + 1);
      first.resize(index + 1, t);
    }
    PlaneSummary& p = facets[index];
    const double area = surface.areas[t];
    if (p.triangles == 0) first[index] = t;
    p.normal += area * surface.normals[t];
    p.centroid += area * (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    p.area += area;
    ++p.triangles;
  }
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets[f].triangles == 0 || !(facets[f].area > 0.0)) continue;
    facets[f].normal.normalize();
    facets[f].centroid /= facets[f].area;
    order.push_back(f);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return facets[a].area > facets[b].area || (facets[a].area == facets[b].area && first[a] < first[b]);
  });
  for (std::size_t f : order) out.planes.push_back(facets[f]);
  return out;
}

nlohmann::json surfaces_json(const SurfaceSummary& surfaces) {
  nlohmann::json planes = nlohmann::json::array(), cylinders = nlohmann::json::array();
  for (const PlaneSummary& p : surfaces.planes)
    planes.push_back({{"normal", vec(p.normal)}, {"centroid", vec(p.centroid)}, {"area", p.area}, {"triangles", p.triangles}});
  for (const CylinderSummary& c : surfaces.cylinders)
    cylinders.push_back({{"axis_point", vec(c.axis_point)},
                         {"axis", vec(c.axis)},
                         {"radius", c.radius},
                         {"length", c.length},
                         {"arc_deg", c.arc_deg},
                         {"shaft", c.shaft},
                         {"thread_lead", c.thread_lead},
                         {"triangles", c.triangles}});
  nlohmann::json cones = nlohmann::json::array();
  for (const ConeSummary& c : surfaces.cones)
    cones.push_back({{"apex", vec(c.apex)},
                     {"axis", vec(c.axis)},
                     {"half_angle_deg", c.half_angle_deg},
                     {"axis_min", c.axis_min},
                     {"axis_max", c.axis_max},
                     {"arc_deg", c.arc_deg},
                     {"convex", c.convex},
                     {"triangles", c.triangles}});
  return {{"planes", planes}, {"cylinders", cylinders}, {"cones", cones}};
}

void print_surfaces(const SurfaceSummary& surfaces, std::ostream& out, std::size_t max_planes) {
  out << std::fixed;
  for (const CylinderSummary& c : surfaces.cylinders) {
    out << "  cylinder (" << (c.shaft ? "shaft" : "hole") << (c.thread_lead != 0.0 ? ", helical thread" : "") << ") r " << std::setprecision(3) << c.radius << " mm, length "
        << c.length << " mm, arc " << std::setprecision(1) << c.arc_deg << " deg, axis " << triple(c.axis) << " through "
        << triple(c.axis_point);
    if (c.thread_lead != 0.0) out << ", lead " << std::setprecision(3) << c.thread_lead << " mm";
    out << ", " << c.triangles << " triangles\n";
  }
  for (const ConeSummary& c : surfaces.cones)
    out << "  cone (" << (c.convex ? "convex" : "concave") << ") half-angle " << std::setprecision(2) << c.half_angle_deg
        << " deg, from " << std::setprecision(3) << c.axis_min << " to " << c.axis_max << " mm from apex "
        << triple(c.apex) << " along " << triple(c.axis) << ", arc " << std::setprecision(1) << c.arc_deg << " deg, "
        << c.triangles << " triangles\n";
  const std::size_t shown = std::min(max_planes, surfaces.planes.size());
  for (std::size_t i = 0; i < shown; ++i) {
    const PlaneSummary& p = surfaces.planes[i];
    out << "  plane " << std::setprecision(2) << p.area << " mm^2, normal " << triple(p.normal) << " at "
        << triple(p.centroid) << ", " << p.triangles << " triangles\n";
  }
  if (surfaces.planes.size() > shown) out << "  ... and " << surfaces.planes.size() - shown << " smaller planes\n";
  out << std::defaultfloat;
}

}  // namespace asmplan::relations
