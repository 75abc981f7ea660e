#include "motion/grasps.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <unordered_map>

#include "geometry/ray_scene.hpp"
#include "relations/cylinders.hpp"

namespace asmplan::motion {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using geometry::Ray;
using geometry::RayHit;
using geometry::RayScene;

/// Dart-throwing trials per sample aimed at: enough that the spacing, not the trials, limits them.
constexpr int kTrialsPerSample = 30;
/// Crossings followed along one contact line at most (no CAD part is crossed more often).
constexpr int kMaxCrossings = 64;
/// Fraction of a fastener's length at each end compared to find its head.
constexpr double kHeadZone = 0.1;

/// Stable across platforms (std::hash is not), so the samples of a part depend on its name only.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

/// A contact sample: surface point p, outward normal n and the unit direction `reference`
/// perpendicular to n where the approach rotations about n start.
struct Sample {
  Vector3d p, n, reference;
};

/// The unit direction perpendicular to `n` of the part frame's axis most perpendicular to it
/// (the first of x, y, z on a tie): approach rotations start there, so the candidates' approaches
/// are the same for any tessellation, and they include the frame's axes (the vertical a part in
/// its tray is picked along) whenever n is perpendicular to one. A near tie between two axes
/// perpendicular to each other swaps a reference for one 90 degrees away, which a rotation count
/// divisible by 4 maps onto the same approaches.
Vector3d canonical_perpendicular(const Vector3d& n) {
  int best = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(n[axis]) < std::abs(n[best]) - 1e-9) best = axis;
  const Vector3d e = Vector3d::Unit(best);
  return (e - e.dot(n) * n).normalized();
}

/// The positions along a cylinder's axis (from axis_point) of cylinder_samples' rings: every
/// `spacing` from the middle while at least half a spacing inside the ends, and one ring `inset`
/// inside each end when that lies half a spacing or more from the middle: a part is often held as
/// near an end as the pads allow (a shaft whose rest a hub hides), a band no spacing can be relied
/// on to hit.
std::vector<double> ring_positions(const relations::CylinderSurface& cylinder, double spacing, double inset) {
  const double middle = 0.5 * (cylinder.axis_min + cylinder.axis_max), half = 0.5 * (cylinder.axis_max - cylinder.axis_min);
  const int inner = half > 0.5 * spacing ? static_cast<int>(std::floor((half - 0.5 * spacing) / spacing)) : 0;
  std::vector<double> out;
  if (half - inset >= 0.5 * spacing) out.push_back(middle - (half - inset));
  for (int i = -inner; i <= inner; ++i) out.push_back(middle + i * spacing);
  if (half - inset >= 0.5 * spacing) out.push_back(middle + (half - inset));
  return out;
}

/// Samples on the part's plain cylinders (relations::analyse_surface), placed on the cylinder
/// itself, not on its facets (issue 10: a rod exported as B-spline or extrusion is tessellated
/// with facets at other angles than the analytic one, and a grasp on a facet's normal tilts the
/// approach by up to half a facet angle): rings at ring_positions, each with meridians at angles
/// a multiple of 4 and at most `spacing` apart on the surface, from canonical_perpendicular(axis);
/// the normal is the exact radial direction, the point the mesh point on that ray (within 5 % of
/// the radius of the circle), kept when it lies on a triangle of the same cylinder (a partial arc
/// covers only some meridians). Threaded cylinders are left to the facet samples (their radius is
/// the pitch radius, not the surface).
std::vector<Sample> cylinder_samples(const relations::MeshSurface& surface, const RayScene& scene, double spacing,
                                     double inset, double offset) {
  std::vector<Sample> out;
  for (std::size_t c = 0; c < surface.cylinders.size(); ++c) {
    const relations::CylinderSurface& cylinder = surface.cylinders[c];
    if (cylinder.lead != 0.0 || !(cylinder.radius > 0.0)) continue;
    const Vector3d axis = cylinder.axis.normalized();
    const Vector3d e1 = canonical_perpendicular(axis), e2 = axis.cross(e1);
    const int meridians = 4 * static_cast<int>(std::ceil(2.0 * std::numbers::pi * cylinder.radius / (4.0 * spacing)));
    const double margin = 0.05 * cylinder.radius + offset;
    for (const double s : ring_positions(cylinder, spacing, inset))
      for (int m = 0; m < meridians; ++m) {
        const double phi = 2.0 * std::numbers::pi * m / meridians;
        const Vector3d radial = std::cos(phi) * e1 + std::sin(phi) * e2;
        const Vector3d n = cylinder.convex ? radial : Vector3d(-radial);
        const Vector3d on_circle = cylinder.axis_point + s * axis + cylinder.radius * radial;
        const Ray ray{on_circle + margin * n, -n, 0.0, 2.0 * margin};
        const RayHit hit = scene.closest_hit(ray);
        if (!hit.hit || surface.cylinder_of[static_cast<std::size_t>(hit.triangle)] != static_cast<int>(c)) continue;
        out.push_back({ray.origin + hit.t * ray.direction, n, axis});
      }
  }
  return out;
}

/// Whether a triangle's samples come from cylinder_samples.
bool on_sampled_cylinder(const relations::MeshSurface& surface, std::size_t triangle) {
  const int c = surface.cylinder_of[triangle];
  return c >= 0 && surface.cylinders[static_cast<std::size_t>(c)].lead == 0.0;
}

/// Area-weighted surface points at least `spacing` apart on the triangles not on a sampled
/// cylinder: uniform points on triangles picked by area, kept when no kept point lies within
/// spacing (a hash grid of cell `spacing`); the facet's normal, the reference canonical.
std::vector<Sample> surface_samples(const geometry::Mesh& mesh, const relations::MeshSurface& surface, double spacing,
                                    int trials, std::mt19937_64& rng) {
  std::vector<double> cumulative;
  std::vector<Vector3d> normals;
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vector3d scaled = geometry::triangle_normal_scaled(mesh, t);
    const bool sampled = !on_sampled_cylinder(surface, t) && scaled.norm() > 0.0;
    total += sampled ? 0.5 * scaled.norm() : 0.0;
    cumulative.push_back(total);
    normals.push_back(sampled ? Vector3d(scaled.normalized()) : Vector3d::Zero());
  }
  std::vector<Sample> kept;
  if (!(total > 0.0)) return kept;
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  const auto cell_of = [&](const Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / spacing)), static_cast<int>(std::floor(p.y() / spacing)),
                           static_cast<int>(std::floor(p.z() / spacing)));
  };
  const auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x()) & 0x1fffffU) << 42U) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y()) & 0x1fffffU) << 21U) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z()) & 0x1fffffU));
  };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < trials; ++trial) {
    const double pick = unit(rng) * total;
    const auto t = static_cast<std::size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    if (t >= mesh.triangles.size() || normals[t].isZero()) continue;
    double a = unit(rng), b = unit(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Vector3d p = mesh.corner(t, 0) + a * (mesh.corner(t, 1) - mesh.corner(t, 0)) + b * (mesh.corner(t, 2) - mesh.corner(t, 0));
    const Eigen::Vector3i c = cell_of(p);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          const auto it = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (const int k : it->second)
            if ((kept[static_cast<std::size_t>(k)].p - p).norm() < spacing) free = false;
        }
    if (!free) continue;
    grid[key(c)].push_back(static_cast<int>(kept.size()));
    kept.push_back({p, normals[t], canonical_perpendicular(normals[t])});
  }
  return kept;
}

/// Heights of the part's surface above a pad plane, on a raster about the contact: the plane
/// through `contact` with normal `out` (towards the finger); raster point (a, b) is contact +
/// a u + b v. Height h > 0: the surface rises into the finger; no surface below: -inf.
struct PadRaster {
  std::vector<Eigen::Vector2d> at;
  std::vector<double> height;
};

PadRaster pad_raster(const RayScene& scene, const Vector3d& contact, const Vector3d& out, const Vector3d& u,
                     const Vector3d& v, double radius, double grid, double reach) {
  PadRaster raster;
  std::vector<Ray> rays;
  const int steps = static_cast<int>(std::floor(radius / grid));
  for (int i = -steps; i <= steps; ++i)
    for (int j = -steps; j <= steps; ++j) {
      const Eigen::Vector2d ab(i * grid, j * grid);
      if (ab.norm() > radius) continue;
      raster.at.push_back(ab);
      rays.push_back(Ray{contact + ab.x() * u + ab.y() * v + reach * out, -out, 0.0, 2.0 * reach});
    }
  std::vector<RayHit> hits(rays.size());
  scene.closest_hits(rays, hits);
  raster.height.resize(rays.size());
  for (std::size_t k = 0; k < rays.size(); ++k)
    raster.height[k] = hits[k].hit ? reach - hits[k].t : -std::numeric_limits<double>::infinity();
  return raster;
}

/// The pad's contact area on a raster for one approach direction and depth, or -1 when the part
/// rises above the pad plane under the pad (the pad would not lie on the face).
double pad_area(const PadRaster& raster, const Eigen::Vector2d& x_uv, const Eigen::Vector2d& z_uv, double half_width,
                double half_length, double depth, const GraspOptions& options) {
  int touching = 0;
  for (std::size_t k = 0; k < raster.at.size(); ++k) {
    const double x = raster.at[k].dot(x_uv), z = raster.at[k].dot(z_uv);
    if (std::abs(x) > half_width || z < -half_length - depth || z > half_length - depth) continue;
    const double h = raster.height[k];
    if (h > options.pad_tolerance) return -1.0;
    if (h >= -options.pad_tolerance) ++touching;
  }
  return touching * options.pad_grid * options.pad_grid;
}

/// Parameters t along `ray` where it crosses the surface, with the normals there, in order.
void crossings(const RayScene& scene, Ray ray, double step, std::vector<RayHit>& out) {
  out.clear();
  for (int i = 0; i < kMaxCrossings; ++i) {
    const RayHit hit = scene.closest_hit(ray);
    if (!hit.hit) return;
    out.push_back(hit);
    ray.t_near = hit.t + step;
    if (ray.t_near > ray.t_far) return;
  }
}

Isometry3d frame(const Vector3d& x, const Vector3d& y, const Vector3d& z, const Vector3d& origin) {
  Isometry3d T = Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = origin;
  return T;
}

/// How far the part reaches beyond the plane through `from` normal to the unit `z` (the support
/// function of its vertices), mm.
double extent_along(const geometry::Mesh& mesh, const Vector3d& from, const Vector3d& z) {
  double out = -std::numeric_limits<double>::infinity();
  for (const Vector3d& v : mesh.vertices) out = std::max(out, (v - from).dot(z));
  return out;
}

/// The fingertip depth of an approach whose contact axis lies `reach` mm before the part's
/// farthest point along it (GraspOptions::tip_clearance): the pads' ends tip_clearance short of
/// that point; none when a listed depth (at most `deepest_listed`) already ends them there or
/// shorter, or when the pads would reach less than min_tip_overlap past the axis.
std::optional<double> tip_depth(double reach, double half_length, double deepest_listed, const GraspOptions& options) {
  const double past_axis = reach - options.tip_clearance;
  if (past_axis < options.min_tip_overlap) return std::nullopt;
  const double depth = half_length - past_axis;
  if (depth <= deepest_listed) return std::nullopt;
  return depth;
}

/// How far the fingers can go along the approach `z` from the contact axis through `middle` (axis
/// `n`, contacts `width` apart) before meeting a neighbouring part at the assembled pose: the
/// nearest hit of rays along z from the fingers' footprint (pad_grid raster over the finger width
/// and thickness beside each contact), mm; infinity when nothing is within `limit`.
double neighbour_reach(const RayScene& neighbours, const Vector3d& middle, const Vector3d& n, const Vector3d& x,
                       const Vector3d& z, double width, const GripperSpec& spec, double grid, double limit) {
  double nearest = std::numeric_limits<double>::infinity();
  const int across = static_cast<int>(std::ceil(0.5 * spec.finger_width / grid));
  const int out = static_cast<int>(std::ceil(spec.finger_thickness / grid));
  for (const double side : {1.0, -1.0})
    for (int i = -across; i <= across; ++i)
      for (int j = 0; j <= out; ++j) {
        const double a = std::clamp(i * grid, -0.5 * spec.finger_width, 0.5 * spec.finger_width);
        const double b = 0.5 * width + std::min(j * grid, spec.finger_thickness);
        const RayHit hit = neighbours.closest_hit(Ray{middle + a * x + side * b * n, z, 0.0, limit});
        if (hit.hit) nearest = std::min(nearest, hit.t);
      }
  return nearest;
}

double distance_to_line(const Vector3d& p, const Vector3d& on_line, const Vector3d& unit) {
  return (p - on_line).cross(unit).norm();
}

/// The candidates' order (SPEC 5.2's quality): com_distance, then the larger pad_area, then the
/// pose, each in steps far below the sample spacing and above a tessellation's numeric noise
/// (0.01 mm, 0.001 of a unit axis): the order, and with it the grasp a class keeps, does not
/// follow the order in which the samples were generated (the cylinders' order in the surface
/// analysis, the sign of their axes), so equal grasps rank the same on any tessellation.
std::array<long long, 11> quality_key(const Grasp& g) {
  const auto step = [](double value, double unit) { return std::llround(value / unit); };
  const Vector3d& origin = g.T_AG.translation();
  const auto z = g.T_AG.linear().col(2), y = g.T_AG.linear().col(1);
  return {step(g.com_distance, 0.01), -step(g.pad_area, 0.01), step(origin.x(), 0.01), step(origin.y(), 0.01),
          step(origin.z(), 0.01),     step(z.x(), 1e-3),       step(z.y(), 1e-3),       step(z.z(), 1e-3),
          step(y.x(), 1e-3),          step(y.y(), 1e-3),       step(y.z(), 1e-3)};
}

}  // namespace

const char* to_string(Tool tool) { return tool == Tool::gripper ? "gripper" : "screwdriver"; }

Tool tool_for(geometry::TaskLabel label) { return geometry::is_threaded(label) ? Tool::screwdriver : Tool::gripper; }

std::vector<Grasp> gripper_candidates(const geometry::Part& part, const Gripper& gripper, const GraspOptions& options,
                                      const std::vector<const geometry::Mesh*>& neighbours) {
  std::vector<Grasp> out;
  const geometry::Mesh& mesh = part.mesh;
  if (mesh.empty()) return out;
  std::optional<RayScene> around;
  if (!neighbours.empty()) around.emplace(neighbours);
  const double diagonal = part.bbox.diagonal().norm();
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) area += 0.5 * geometry::triangle_normal_scaled(mesh, t).norm();
  const double spacing = std::max(options.min_spacing, std::sqrt(area / std::max(1, options.target_samples)));
  const RayScene scene(mesh);
  const double offset = 1e-4 * diagonal + 16.0 * scene.accuracy(part.bbox.center());
  const relations::MeshSurface surface = relations::analyse_surface(mesh);
  std::mt19937_64 rng(options.seed ^ fnv1a(part.name));
  std::vector<Sample> samples = cylinder_samples(surface, scene, spacing, options.cylinder_end_inset, offset);
  for (Sample& s : surface_samples(mesh, surface, spacing, kTrialsPerSample * options.target_samples, rng))
    samples.push_back(std::move(s));
  const double stroke = gripper.spec().stroke;
  const double cone = 1.0 / std::sqrt(1.0 + options.friction * options.friction);  // cos(atan(mu))
  const double half_width = 0.5 * gripper.spec().finger_width, half_length = 0.5 * gripper.spec().pad_length;
  double deepest = 0.0, deepest_listed = -std::numeric_limits<double>::infinity();
  for (const double d : options.depths) deepest = std::max(deepest, std::abs(d)), deepest_listed = std::max(deepest_listed, d);
  const Vector3d& com = part.mass.center_of_mass;
  std::vector<RayHit> line;
  std::vector<Vector3d> approaches(static_cast<std::size_t>(std::max(0, options.rotations)));
  std::vector<std::vector<double>> depths(approaches.size());
  for (const Sample& s : samples) {
    // Nothing of the part beyond p along n: the +y finger reaches p first.
    if (scene.any_hit(Ray{s.p + offset * s.n, s.n, 0.0, 2.0 * diagonal})) continue;
    crossings(scene, Ray{s.p + offset * s.n, -s.n, 0.0, 2.0 * diagonal + stroke}, offset, line);
    if (line.size() < 2 || line.front().t > 2.0 * offset) continue;  // p itself must be the first crossing
    const RayHit& exit = line.back();
    const double width = exit.t - offset;
    if (width < options.min_width || width > stroke) continue;
    if (exit.normal.dot(-s.n) < cone) continue;  // outside the friction cone
    const Vector3d q = s.p - width * s.n;
    const Vector3d& u = s.reference;
    const Vector3d v = s.n.cross(u);
    const Vector3d middle = 0.5 * (s.p + q);
    // Per approach the listed depths and the fingertip one; the rasters reach the deepest pad.
    double reach_of_pads = deepest;
    for (std::size_t k = 0; k < approaches.size(); ++k) {
      const double theta = 2.0 * std::numbers::pi * static_cast<double>(k) / options.rotations;
      approaches[k] = std::cos(theta) * u + std::sin(theta) * v;
      depths[k] = options.depths;
      const double own_reach = extent_along(mesh, middle, approaches[k]);
      // The fingertips stop short of the part's own far end (a tray floor beyond it) and, at the
      // assembled pose, short of a neighbour's face nearer than that (a key standing out of its block).
      std::array<double, 2> reach{own_reach, own_reach};
      if (around)
        reach[1] = std::min(own_reach, neighbour_reach(*around, middle, s.n, s.n.cross(approaches[k]), approaches[k], width,
                                                       gripper.spec(), options.pad_grid, own_reach));
      for (std::size_t r = 0; r < reach.size(); ++r) {
        if (r > 0 && reach[r] == reach[0]) continue;
        const std::optional<double> tip = tip_depth(reach[r], half_length, deepest_listed, options);
        if (!tip) continue;
        depths[k].push_back(*tip);
        reach_of_pads = std::max(reach_of_pads, *tip);
      }
    }
    const double raster_radius = std::hypot(half_width, half_length + reach_of_pads) + options.pad_grid;
    const PadRaster positive = pad_raster(scene, s.p, s.n, u, v, raster_radius, options.pad_grid, diagonal);
    const PadRaster negative = pad_raster(scene, q, -s.n, u, v, raster_radius, options.pad_grid, diagonal);
    for (std::size_t k = 0; k < approaches.size(); ++k) {
      const Vector3d& z = approaches[k];
      const Vector3d x = s.n.cross(z);
      const Eigen::Vector2d x_uv(x.dot(u), x.dot(v)), z_uv(z.dot(u), z.dot(v));
      for (const double depth : depths[k]) {
        const double a = pad_area(positive, x_uv, z_uv, half_width, half_length, depth, options);
        const double b = pad_area(negative, x_uv, z_uv, half_width, half_length, depth, options);
        if (a < options.min_pad_area || b < options.min_pad_area) continue;
        Grasp g;
        g.tool = Tool::gripper;
        g.T_AG = frame(x, s.n, z, middle - depth * z);
        g.width = width;
        g.contact_positive = s.p;
        g.contact_negative = q;
        g.com_distance = distance_to_line(com, s.p, s.n);
        g.pad_area = std::min(a, b);
        out.push_back(g);
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Grasp& a, const Grasp& b) { return quality_key(a) < quality_key(b); });
  return out;
}

std::vector<Grasp> screwdriver_poses(const geometry::Part& part, const GraspOptions& options) {
  std::vector<Grasp> out;
  const geometry::Mesh& mesh = part.mesh;
  if (mesh.empty()) return out;
  // The fastener's axis: its longest shank (convex cylinder) or, for a nut, its longest hole.
  const relations::MeshSurface surface = relations::analyse_surface(mesh);
  const bool nut = part.label == geometry::TaskLabel::nut;
  const relations::CylinderSurface* best = nullptr;
  for (const relations::CylinderSurface& c : surface.cylinders) {
    if (c.convex == nut) continue;
    if (best == nullptr || c.axis_max - c.axis_min > best->axis_max - best->axis_min) best = &c;
  }
  Vector3d axis, on_axis;
  if (best != nullptr) {
    axis = best->axis.normalized();
    on_axis = best->axis_point;
  } else {  // no cylinder: the principal axis of the smallest moment (the long one)
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(part.mass.inertia);
    axis = eigen.eigenvectors().col(0).normalized();
    on_axis = part.mass.center_of_mass;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vector3d& v : mesh.vertices) {
    const double s = (v - on_axis).dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  if (!(hi - lo > 0.0)) return out;
  double reach_lo = 0.0, reach_hi = 0.0;
  for (const Vector3d& v : mesh.vertices) {
    const double s = (v - on_axis).dot(axis);
    const double r = distance_to_line(v, on_axis, axis);
    if (s <= lo + kHeadZone * (hi - lo)) reach_lo = std::max(reach_lo, r);
    if (s >= hi - kHeadZone * (hi - lo)) reach_hi = std::max(reach_hi, r);
  }
  // A bolt or screw is driven from its head. A nut has two faces to drive from, and which one is
  // free depends on the product (the one not clamping the part): both, the +z face of A first.
  std::vector<bool> faces_at_hi{nut ? axis.z() >= 0.0 : reach_hi >= reach_lo};
  if (nut) faces_at_hi.push_back(!faces_at_hi.front());
  // The socket clears the bolt's major diameter: a cosmetic thread overlaps the nut's bore by up
  // to 20 % of its radius (SPEC 3), so the bolt's radius is at most 1.25 bore radii.
  const double socket_radius = nut && best != nullptr ? 1.3 * best->radius : 0.0;
  for (const bool head_at_hi : faces_at_hi) {
    const Vector3d head = head_at_hi ? axis : Vector3d(-axis);  // from the tip towards the head
    const Vector3d tcp = on_axis + (head_at_hi ? hi : lo) * axis;
    const Vector3d z = -head;
    const Vector3d u = z.unitOrthogonal(), v = z.cross(u);
    for (int k = 0; k < options.screwdriver_rotations; ++k) {
      const double theta = 2.0 * std::numbers::pi * k / options.screwdriver_rotations;
      const Vector3d x = std::cos(theta) * u + std::sin(theta) * v;
      Grasp g;
      g.tool = Tool::screwdriver;
      g.T_AG = frame(x, z.cross(x), z, tcp);
      g.contact_positive = g.contact_negative = tcp;
      g.com_distance = distance_to_line(part.mass.center_of_mass, on_axis, axis);
      g.socket_radius = socket_radius;
      out.push_back(g);
    }
  }
  return out;
}

std::vector<const geometry::Mesh*> other_parts(const geometry::Assembly& assembly, std::size_t part) {
  std::vector<const geometry::Mesh*> out;
  for (std::size_t j = 0; j < assembly.parts.size(); ++j)
    if (j != part && !assembly.parts[j].mesh.empty()) out.push_back(&assembly.parts[j].mesh);
  return out;
}

std::vector<Grasp> grasp_candidates(const geometry::Part& part, const Gripper& gripper, const GraspOptions& options,
                                    const std::vector<const geometry::Mesh*>& neighbours) {
  return tool_for(part.label) == Tool::screwdriver ? screwdriver_poses(part, options)
                                                   : gripper_candidates(part, gripper, options, neighbours);
}

std::string Feasibility::unreachable_reason() const {
  if (!reach) return "unreachable";
  char text[96];
  if (reach->status == IkStatus::out_of_reach)
    std::snprintf(text, sizeof text, "out of reach (%.1f mm beyond the arm's reach)", reach->position_error_mm);
  else
    std::snprintf(text, sizeof text, "unreachable (IK residual %.2f mm, %.2f deg)", reach->position_error_mm,
                  reach->rotation_error_deg);
  return text;
}

std::string Feasibility::reason() const {
  std::string out;
  const auto add = [&out](const std::string& text) { out += (out.empty() ? "" : "; ") + text; };
  const auto joined = [](const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
    return list;
  };
  if (!obstacles.empty()) add("hits " + joined(obstacles));
  if (hits_part) add("hits the part");
  if (!approach_obstacles.empty()) add("its approach start hits " + joined(approach_obstacles));
  if (unreachable) add(unreachable_reason());
  return out;
}

Feasibility check_grasp(const Grasp& grasp, const GraspContext& context, const Gripper& gripper,
                        const Screwdriver& screwdriver, const GraspOptions& options, const ReachCheck& reach) {
  Feasibility result;
  const Isometry3d T_WG = context.T_WA() * grasp.T_AG;
  // Names the bodies `tool` at `T` penetrates into `names` (sorted, each once); the grasped part
  // sets hits_part when `part_is_obstacle` is false.
  const auto check = [&](const MovingBody& tool, const Isometry3d& T, std::vector<std::string>& names, bool part_is_obstacle) {
    for (const CollisionPair& hit : context.scene->collisions(tool, T)) {
      if (hit.body == context.part && !part_is_obstacle) {
        result.hits_part = true;
        continue;
      }
      const std::string& name = context.scene->bodies()[static_cast<std::size_t>(hit.body)].shape->name();
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
  };
  const bool gripper_tool = grasp.tool == Tool::gripper;
  const MovingBody open =
      gripper_tool ? gripper.body(std::min(gripper.spec().stroke, grasp.width + 2.0 * options.open_clearance))
                   : screwdriver.body(grasp.socket_radius);
  const auto free = [&result] { return result.obstacles.empty() && !result.hits_part; };
  // Open and closed on the part: with the clearance within a finger's thickness the two
  // positions of each finger cover its closing sweep. The closed check only runs when the open
  // gripper is free (most candidates fail open already; the verdict is the same).
  check(open, T_WG, result.obstacles, false);
  if (gripper_tool && free()) check(gripper.body(grasp.width), T_WG, result.obstacles, false);
  if (free() && context.approach > 0.0) {
    Isometry3d start = T_WG;
    start.translation() -= context.approach * T_WG.linear().col(2);
    check(open, start, result.approach_obstacles, true);
  }
  if (free() && result.approach_obstacles.empty() && reach) {
    result.reach = reach(T_WG, grasp.tool);
    result.unreachable = !result.reach->reachable();
  }
  return result;
}

}  // namespace asmplan::motion
