#include <cstdio>
#include <cstdlib>
#include "relations/removal.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>

#include "geometry/box_sweep.hpp"
#include "geometry/ray_scene.hpp"
#include "relations/contacts.hpp"

namespace asmplan::relations {

namespace {

using Eigen::Vector3d;
using geometry::Mesh;
using geometry::Ray;
using geometry::RayHit;
using geometry::RayScene;
using geometry::clip_to_box;
using geometry::clearing_length;
using geometry::sweep_misses_box;

// Directions closer than this are one (SPEC 3.3 "deduplicated within a small angle"): small enough
// that merging never moves a tight-fit direction noticeably (25 mm of travel drift 0.0025 mm).
constexpr double kSameDirectionAngle = 1e-4;
// Normals closer than this are one constraint when building free cones: near-parallel pairs give
// ill-conditioned cross products, and the cone's edges do not depend on repeats.
constexpr double kSameNormalAngle = 2.0 * std::numbers::pi / 180.0;
// Beyond this many distinct normals the cone edges are left to the sphere sample (cost is cubic).
constexpr std::size_t kMaxConeNormals = 256;
// Sectors of a cylinder's circumference that stand for its radial normals in free cones (22.5 deg).
constexpr std::size_t kRadialSectors = 16;
// Sliding directions tried in the plane of a contact whose normals are all parallel (every 15 deg).
constexpr int kSlidingRing = 24;
// A cone edge may violate a constraint by this much (n . d >= -slack): measured normals of
// perpendicular planes are perpendicular to about 1e-9, so tight edges survive.
constexpr double kConeSlack = 1e-3;
// Edge samples every diagonal / 40: edge-edge crossings of features wider than that are found.
constexpr double kEdgeSamplesPerDiagonal = 40.0;
// Edges whose two faces meet at less than this dihedral deviation from flat get no samples.
constexpr double kFlatEdgeAngle = 0.5 * std::numbers::pi / 180.0;
// A vertex offset goes tolerance/2 behind every face it lies on, i.e. tolerance/2 * s along the
// inward pseudonormal with s = 1 / min(cos); s is capped for knife edges (< 15 degrees).
constexpr double kMaxOffsetScale = 4.0;
// Samples per cluster of the sweep's culling tree.
constexpr std::size_t kClusterSize = 32;
// Rays per batch (occlusion pass, then closest hits for the rays that hit); a blocked direction
// stops after the first batch with an entering hit.
constexpr std::size_t kRayChunk = 256;
// A ray is followed through at most this many ignored hits (exits, thread flanks); modelled
// threads give two per pitch. A ray still going after that counts as blocked (conservative).
constexpr int kMaxHitsPerRay = 512;
// Thread zone of a screw_hole contact (SPEC 3.3 unscrewing): radial band around the contact
// radius that holds modelled threads (ISO metric depth is ~0.17 of the radius), the axial margin
// (one radius), and the directions it applies to: the axis itself (a candidate from the contact),
// not its neighbours, which would slip through the band's wall and count a tilted bolt as free.
constexpr double kThreadBandInner = 0.75;
constexpr double kThreadBandOuter = 1.25;
constexpr double kThreadAxisAngle = 1e-3;

double diagonal(const Eigen::AlignedBox3d& box) { return box.isEmpty() ? 0.0 : box.diagonal().norm(); }

/// A ray origin candidate: a surface point and the offset that takes it tolerance/2 behind every
/// face it lies on (origin = point + tolerance/2 * inward).
struct Sample {
  Vector3d point;
  Vector3d inward;
};

/// Vertex ids after merging coincident positions, so a corner shared by separately listed faces
/// (unwelded meshes) gets one offset that clears all of them.
std::vector<int> welded_ids(const Mesh& mesh, std::vector<Vector3d>& positions) {
  std::map<std::array<double, 3>, int> ids;
  std::vector<int> welded(mesh.vertices.size(), -1);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vector3d& p = mesh.vertices[v];
    const auto [it, inserted] = ids.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(positions.size()));
    if (inserted) positions.push_back(p);
    welded[v] = it->second;
  }
  return welded;
}

/// Offset direction for a point on faces with unit normals `normals` (see kMaxOffsetScale).
std::optional<Vector3d> inward_offset(const Vector3d& pseudonormal_sum, std::span<const Vector3d> normals) {
  const double length = pseudonormal_sum.norm();
  if (!(length > 0.0) || normals.empty()) return std::nullopt;
  const Vector3d m = pseudonormal_sum / length;
  double min_cos = 1.0;
  for (const Vector3d& n : normals) min_cos = std::min(min_cos, m.dot(n));
  return -m * (1.0 / std::max(min_cos, 1.0 / kMaxOffsetScale));
}

/// Sweep samples of a closed mesh: every vertex, plus points along edges longer than the spacing.
std::vector<Sample> surface_samples(const Mesh& mesh) {
  std::vector<Vector3d> positions;
  const std::vector<int> welded = welded_ids(mesh, positions);
  const double spacing = diagonal(geometry::bounding_box(mesh)) / kEdgeSamplesPerDiagonal;

  std::vector<Vector3d> vertex_sum(positions.size(), Vector3d::Zero());
  std::vector<std::vector<Vector3d>> vertex_normals(positions.size());
  std::map<std::pair<int, int>, std::vector<Vector3d>> long_edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<int, 3> w{};
    for (int c = 0; c < 3; ++c) w[c] = welded[static_cast<std::size_t>(mesh.triangles[t][c])];
    const Vector3d scaled = geometry::triangle_normal_scaled(mesh, t);
    const double twice_area = scaled.norm();
    double longest_squared = 0.0;
    for (int c = 0; c < 3; ++c)
      longest_squared = std::max(longest_squared, (positions[w[(c + 1) % 3]] - positions[w[c]]).squaredNorm());
    if (!(twice_area > 1e-12 * longest_squared)) continue;  // degenerate: no normal of its own
    const Vector3d n = scaled / twice_area;
    for (int c = 0; c < 3; ++c) {
      const Vector3d e1 = (positions[w[(c + 1) % 3]] - positions[w[c]]).normalized();
      const Vector3d e2 = (positions[w[(c + 2) % 3]] - positions[w[c]]).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      vertex_sum[w[c]] += angle * n;
      auto& list = vertex_normals[w[c]];
      if (std::none_of(list.begin(), list.end(), [&](const Vector3d& m) { return m.dot(n) > 1.0 - 1e-12; }))
        list.push_back(n);
      const int a = w[c], b = w[(c + 1) % 3];
      if ((positions[b] - positions[a]).norm() > spacing) long_edges[{std::min(a, b), std::max(a, b)}].push_back(n);
    }
  }

  std::vector<Sample> samples;
  samples.reserve(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (const auto inward = inward_offset(vertex_sum[v], vertex_normals[v])) samples.push_back({positions[v], *inward});
  for (const auto& [edge, normals] : long_edges) {
    // An edge inside a flat face (a triangulation diagonal) is no feature: another part's edge
    // crossing it crosses the face, which that edge's own samples find.
    if (normals.size() == 2 && normals[0].dot(normals[1]) >= std::cos(kFlatEdgeAngle)) continue;
    Vector3d sum = Vector3d::Zero();
    for (const Vector3d& n : normals) sum += n;
    const auto inward = inward_offset(sum, normals);
    if (!inward) continue;
    const Vector3d& a = positions[edge.first];
    const Vector3d& b = positions[edge.second];
    const auto pieces = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int j = 1; j < pieces; ++j) samples.push_back({a + (b - a) * (static_cast<double>(j) / pieces), *inward});
  }
  return samples;
}

/// A run of spatially close samples and the box of their surface points.
struct SampleCluster {
  std::size_t begin = 0, end = 0;
  Eigen::AlignedBox3d box;
};

/// Reorders samples[begin, end) into clusters of at most kClusterSize by median splits along the
/// longest box side (a kd-tree's leaves), so a sweep can skip whole clusters whose swept box misses
/// the other part's box instead of clipping every ray.
void cluster_samples(std::vector<Sample>& samples, std::size_t begin, std::size_t end,
                     std::vector<SampleCluster>& clusters) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = begin; i < end; ++i) box.extend(samples[i].point);
  if (end - begin <= kClusterSize) {
    clusters.push_back({begin, end, box});
    return;
  }
  Eigen::Index axis = 0;
  box.sizes().maxCoeff(&axis);
  const std::size_t middle = begin + (end - begin) / 2;
  std::nth_element(samples.begin() + static_cast<std::ptrdiff_t>(begin), samples.begin() + static_cast<std::ptrdiff_t>(middle),
                   samples.begin() + static_cast<std::ptrdiff_t>(end),
                   [axis](const Sample& a, const Sample& b) { return a.point[axis] < b.point[axis]; });
  cluster_samples(samples, begin, middle, clusters);
  cluster_samples(samples, middle, end, clusters);
}

/// What a sweep needs of one part: its ray scene, clustered samples and box.
struct PartGeometry {
  RayScene scene;
  std::vector<Sample> samples;
  std::vector<SampleCluster> clusters;
  Eigen::AlignedBox3d box;

  explicit PartGeometry(const Mesh& mesh)
      : scene(mesh), samples(surface_samples(mesh)), box(geometry::bounding_box(mesh)) {
    if (!samples.empty()) cluster_samples(samples, 0, samples.size(), clusters);
    spread_cluster_order();
  }

 private:
  /// Visits the kd leaves in bit-reversed order (0, n/2, n/4, 3n/4, ...), so each chunk of rays
  /// samples the whole part: most directions are blocked somewhere, and an early chunk finds it.
  void spread_cluster_order() {
    unsigned bits = 0;
    while ((std::size_t{1} << bits) < clusters.size()) ++bits;
    std::vector<std::pair<std::size_t, std::size_t>> keyed;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      std::size_t reversed = 0;
      for (unsigned b = 0; b < bits; ++b) reversed |= ((c >> b) & 1U) << (bits - 1 - b);
      keyed.emplace_back(reversed, c);
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<SampleCluster> spread;
    for (const auto& [key, c] : keyed) spread.push_back(clusters[c]);
    clusters = std::move(spread);
  }
};

/// Cylinder band of a screw_hole contact in which hits along its axis are thread flanks.
struct ThreadZone {
  Vector3d point, axis;
  double radius_min = 0.0, radius_max = 0.0, axial_min = 0.0, axial_max = 0.0;

  [[nodiscard]] bool applies_to(const Vector3d& direction) const {
    return std::abs(axis.dot(direction)) >= std::cos(kThreadAxisAngle);
  }
  /// Distance along `direction` (which applies_to) from p, inside the zone, to where the ray leaves
  /// its axial range.
  [[nodiscard]] double exit_distance(const Vector3d& p, const Vector3d& direction) const {
    const double rate = axis.dot(direction), along = (p - point).dot(axis);
    return std::max(0.0, ((rate > 0.0 ? axial_max : axial_min) - along) / rate);
  }
  [[nodiscard]] bool contains(const Vector3d& p) const {
    const Vector3d r = p - point;
    const double along = r.dot(axis);
    const double radial = (r - along * axis).norm();
    return along >= axial_min && along <= axial_max && radial >= radius_min && radial <= radius_max;
  }
};

std::vector<ThreadZone> thread_zones(const std::vector<Contact>& contacts, int a, int b) {
  std::vector<ThreadZone> zones;
  for (const Contact& c : contacts) {
    if (c.category != Category::screw_hole) continue;
    if (!((c.reference == a && c.moving == b) || (c.reference == b && c.moving == a))) continue;
    for (const Patch& p : c.patches) {
      if (p.kind != Patch::Kind::cylinder || !(p.axis.norm() > 0.0)) continue;
      // A recognised thread spans both parts' threads: the nut passes the rest of the bolt's.
      const double lo = p.thread ? std::min(p.axis_min, p.thread_min) : p.axis_min;
      const double hi = p.thread ? std::max(p.axis_max, p.thread_max) : p.axis_max;
      zones.push_back({p.axis_point, p.axis.normalized(), kThreadBandInner * p.radius, kThreadBandOuter * p.radius,
                       lo - p.radius, hi + p.radius});
    }
  }
  return zones;
}

/// Rays from one part's samples against the other part's scene, cast chunk by chunk; reports
/// blocked as soon as one ray enters the target outside every thread zone, deeper than
/// `max_depth` beyond the plane of the face it enters through.
///
/// The depth rule is what keeps a ray that runs along a face of the target from counting: the ray
/// of a sample that lies in the plane of one of the target's faces (a box sliding out of a slot,
/// its edge samples level with the slot's side wall) grazes that face, a case RayScene leaves
/// undecided (geometry/ray_scene.hpp); with float32 vertices (STL) the face is off the motion by
/// ~1e-7 and may be reported hit, entering, anywhere in its plane. A face at angle a to the
/// motion lets a ray that crosses it go only sin(a) * (rest of its travel) deep past its plane;
/// that the sweep tolerates (SPEC 3.3, penetration up to eps), like every other sub-eps overlap.
class SideCaster {
 public:
  SideCaster(const RayScene& target, const Vector3d& direction, double max_depth,
             std::span<const ThreadZone* const> zones)
      : target_(target), direction_(direction), max_depth_(max_depth), zones_(zones) {
    rays_.reserve(kRayChunk);
  }

  /// Queues one ray; true when the direction is now known to be blocked.
  bool add(const Ray& ray) {
    rays_.push_back(ray);
    return rays_.size() >= kRayChunk && flush();
  }

  /// Casts the queued rays, following them past ignored hits; true when one enters.
  bool flush() {
    keep_hitting_rays();
    for (int round = 0; !rays_.empty(); ++round) {
      if (round == kMaxHitsPerRay) return true;
      hits_.resize(rays_.size());
      target_.closest_hits(rays_, hits_);
      next_.clear();
      for (std::size_t r = 0; r < rays_.size(); ++r) {
        const RayHit& hit = hits_[r];
        if (!hit.hit) continue;
        const Vector3d p = rays_[r].origin + hit.t * direction_;
        const double skip = thread_zone_exit(p);
        if (enters_deeply(hit, rays_[r].t_far) && skip < 0.0) return true;
        // In a thread zone every hit is a flank: the ray resumes where it leaves the zone, so the
        // crest and root strips it runs along (hundreds of grazing hits on a fine modelled thread,
        // Factory M16) do not exhaust kMaxHitsPerRay. The double refinement of hit.t may fall before
        // the ray's t_near (even below 0): keep the sequence monotone, as SolidQueries' crossings do.
        Ray onward = rays_[r];
        onward.t_near = std::max(hit.t, rays_[r].t_near) + std::max(4.0 * target_.accuracy(p), skip);
        if (onward.t_near <= onward.t_far) next_.push_back(onward);
      }
      std::swap(rays_, next_);
    }
    return false;
  }

 private:
  /// Most rays of a sweep miss; occlusion queries (about twice as fast as closest hits,
  /// docs/performance.md: rays) drop them before the hits that remain are classified.
  void keep_hitting_rays() {
    occluded_.resize(rays_.size());
    target_.any_hits(rays_, occluded_);
    std::size_t kept = 0;
    for (std::size_t r = 0; r < rays_.size(); ++r)
      if (occluded_[r] != 0) rays_[kept++] = rays_[r];
    rays_.resize(kept);
  }

  /// The ray crosses the hit face inwards and, over the rest of its travel, gets farther than
  /// max_depth_ past the face's plane (the depth grows by -n . d per unit of travel).
  [[nodiscard]] bool enters_deeply(const RayHit& hit, double t_far) const {
    const double depth_rate = -hit.normal.dot(direction_);
    return depth_rate > 0.0 && depth_rate * (t_far - hit.t) > max_depth_;
  }

  /// The farthest exit distance (ThreadZone::exit_distance) over the zones containing p, or -1
  /// when none does.
  [[nodiscard]] double thread_zone_exit(const Vector3d& p) const {
    double exit = -1.0;
    for (const ThreadZone* z : zones_)
      if (z->contains(p)) exit = std::max(exit, z->exit_distance(p, direction_));
    return exit;
  }

  const RayScene& target_;
  Vector3d direction_;
  double max_depth_;
  std::span<const ThreadZone* const> zones_;
  std::vector<Ray> rays_, next_;
  std::vector<RayHit> hits_;
  std::vector<std::uint8_t> occluded_;
};

/// Rays from `from`'s samples along `direction` for [0, length], clipped to `target_box`, against
/// `target`; true when one enters.
bool side_blocked(const PartGeometry& from, const PartGeometry& target, const Eigen::AlignedBox3d& target_box,
                  const Vector3d& direction, double length, double tolerance,
                  std::span<const ThreadZone* const> zones) {
  // The ray origins lie tolerance / 2 behind the moving surface, so a ray going at most
  // tolerance / 2 past a face's plane means an overlap of at most the tolerance.
  SideCaster caster(target.scene, direction, 0.5 * tolerance, zones);
  // Ray origins lie within the largest offset, kMaxOffsetScale * tolerance / 2, of their points.
  const double offset = 0.5 * kMaxOffsetScale * tolerance;
  for (const SampleCluster& cluster : from.clusters) {
    const Eigen::AlignedBox3d reach(cluster.box.min().array() - offset, cluster.box.max().array() + offset);
    if (sweep_misses_box(target_box, reach, direction, length)) continue;
    for (std::size_t i = cluster.begin; i < cluster.end; ++i) {
      const Sample& s = from.samples[i];
      const Vector3d origin = s.point + 0.5 * tolerance * s.inward;
      const auto range = clip_to_box(origin, direction, target_box, 0.0, length);
      if (!range) continue;
      const double near = std::max(range->first, 4.0 * target.scene.accuracy(origin));
      if (near > range->second) continue;
      if (caster.add(Ray{origin, direction, near, range->second})) return true;
    }
  }
  return caster.flush();
}

/// SPEC 3.3 for one direction: can `moving` translate along unit `direction` away from
/// `reference` over a distance that clears both boxes?
bool sweep_free(const PartGeometry& reference, const PartGeometry& moving, const Vector3d& direction, double tolerance,
                const std::vector<ThreadZone>& zones) {
  const Eigen::AlignedBox3d reference_box(reference.box.min().array() - tolerance,
                                          reference.box.max().array() + tolerance);
  const Eigen::AlignedBox3d moving_box(moving.box.min().array() - tolerance, moving.box.max().array() + tolerance);
  const double length = clearing_length(reference_box, moving_box, direction);
  if (length <= 0.0 || sweep_misses_box(reference_box, moving_box, direction, length)) return true;

  std::vector<const ThreadZone*> active;
  for (const ThreadZone& z : zones)
    if (z.applies_to(direction)) active.push_back(&z);
  // The moving part's samples travel along d into the reference; the reference's travel along -d
  // relative to the moving part (the same relative motion).
  if (side_blocked(moving, reference, reference_box, direction, length, tolerance, active)) return false;
  return !side_blocked(reference, moving, moving_box, -direction, length, tolerance, active);
}

/// Unit directions with near-duplicates (within kSameDirectionAngle) merged, first one kept.
class DirectionSet {
 public:
  /// Index of `d` (normalised), adding it when new.
  std::size_t insert(const Vector3d& d) {
    const Vector3d u = d.normalized();
    if (const auto found = find(u)) return *found;
    directions_.push_back(u);
    return directions_.size() - 1;
  }
  [[nodiscard]] std::optional<std::size_t> find(const Vector3d& u) const {
    const double min_cos = std::cos(kSameDirectionAngle);
    for (std::size_t i = 0; i < directions_.size(); ++i)
      if (directions_[i].dot(u) >= min_cos) return i;
    return std::nullopt;
  }
  [[nodiscard]] const std::vector<Vector3d>& directions() const { return directions_; }

 private:
  std::vector<Vector3d> directions_;
};

/// Normals with near-parallel ones (kSameNormalAngle) merged, for the cone computation.
std::vector<Vector3d> distinct_normals(const std::vector<Vector3d>& normals) {
  std::vector<Vector3d> kept;
  const double min_cos = std::cos(kSameNormalAngle);
  for (const Vector3d& n : normals)
    if (std::none_of(kept.begin(), kept.end(), [&](const Vector3d& m) { return m.dot(n) >= min_cos; }))
      kept.push_back(n);
  return kept;
}

/// The constraint normals of a patch (reference into moving): its plane normal, or for a cylinder
/// the radial directions it covers (inward when the moving part is the shaft), one per occupied
/// sector of kRadialSectors around the axis, at the sector's centre. Sectors are fixed by the axis
/// alone, so parallel cylinders give the same normals and their cones merge instead of
/// multiplying the cubic cone computation; the tight direction of a cylinder, its axis, is a
/// candidate of its own.
void append_patch_normals(const Patch& patch, std::vector<Vector3d>& normals) {
  if (patch.kind == Patch::Kind::plane) {
    if (patch.normal.norm() > 0.0) normals.push_back(patch.normal.normalized());
    return;
  }
  if (!(patch.axis.norm() > 0.0)) return;
  Vector3d axis = patch.axis.normalized();
  if (axis.z() < 0.0 || (axis.z() == 0.0 && (axis.y() < 0.0 || (axis.y() == 0.0 && axis.x() < 0.0)))) axis = -axis;
  const Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  const double sector = 2.0 * std::numbers::pi / static_cast<double>(kRadialSectors);
  std::array<bool, kRadialSectors> occupied{};
  for (const Vector3d& p : patch.points) {
    const Vector3d r = p - patch.axis_point;
    const Vector3d radial = r - r.dot(axis) * axis;
    if (!(radial.norm() > 1e-9 * std::max(1.0, patch.radius))) continue;
    const double angle = std::atan2(radial.dot(v), radial.dot(u)) + std::numbers::pi;  // [0, 2 pi]
    occupied[static_cast<std::size_t>(std::min(static_cast<double>(kRadialSectors - 1), std::floor(angle / sector)))] = true;
  }
  for (std::size_t j = 0; j < occupied.size(); ++j) {
    if (!occupied[j]) continue;
    const double centre = (static_cast<double>(j) + 0.5) * sector - std::numbers::pi;
    const Vector3d radial = std::cos(centre) * u + std::sin(centre) * v;
    normals.push_back(patch.moving_is_shaft ? Vector3d(-radial) : radial);
  }
}

/// The longest polygon edge of the planar patches, for orienting a ring of sliding directions
/// along the contact's own geometry; zero when there is none.
Vector3d longest_patch_edge(const std::vector<const Patch*>& patches) {
  Vector3d longest = Vector3d::Zero();
  for (const Patch* p : patches) {
    if (p->kind != Patch::Kind::plane) continue;
    for (std::size_t v = 0; v < p->points.size(); ++v) {
      const Vector3d e = p->points[(v + 1) % p->points.size()] - p->points[v];
      if (e.norm() > longest.norm()) longest = e;
    }
  }
  return longest;
}

/// Edges of the free cone of `normals`, and when the normals are all (anti)parallel to one
/// direction n — a plane or a part clamped between parallel faces, whose cone contains the whole
/// plane perpendicular to n and so has no extreme rays — a ring of sliding directions in that
/// plane, starting along the longest patch edge.
void append_cone_edges(const std::vector<Vector3d>& normals, const std::vector<const Patch*>& patches,
                       DirectionSet& out) {
  const std::vector<Vector3d> distinct = distinct_normals(normals);
  if (distinct.empty() || distinct.size() > kMaxConeNormals) return;
  for (const Vector3d& e : free_cone_edges(distinct)) out.insert(e);
  const Vector3d& n = distinct.front();
  const double max_sin = std::sin(kSameNormalAngle);
  if (!std::all_of(distinct.begin(), distinct.end(), [&](const Vector3d& m) { return n.cross(m).norm() <= max_sin; }))
    return;
  Vector3d u = longest_patch_edge(patches);
  u -= u.dot(n) * n;
  if (!(u.norm() > 1e-9)) u = n.unitOrthogonal();
  u.normalize();
  const Vector3d v = n.cross(u);
  for (int j = 0; j < kSlidingRing; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / kSlidingRing;
    out.insert(std::cos(angle) * u + std::sin(angle) * v);
  }
}

}  // namespace

std::vector<Vector3d> sphere_directions(std::size_t count) {
  const std::size_t half = (count + 1) / 2;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Vector3d> out;
  out.reserve(2 * half);
  for (std::size_t j = 0; j < half; ++j) {
    const double z = 1.0 - (static_cast<double>(j) + 0.5) / static_cast<double>(half);
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden_angle * static_cast<double>(j);
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  for (std::size_t j = 0; j < half; ++j) out.push_back(-out[j]);
  return out;
}

std::vector<Vector3d> free_cone_edges(const std::vector<Vector3d>& normals) {
  std::vector<Vector3d> edges;
  const double min_sin = std::sin(1e-3);
  for (std::size_t a = 0; a < normals.size(); ++a) {
    for (std::size_t b = a + 1; b < normals.size(); ++b) {
      const Vector3d cross = normals[a].cross(normals[b]);
      if (cross.norm() <= min_sin * normals[a].norm() * normals[b].norm()) continue;
      for (const Vector3d& e : {Vector3d(cross.normalized()), Vector3d(-cross.normalized())}) {
        const bool satisfies_all = std::all_of(normals.begin(), normals.end(),
                                               [&](const Vector3d& n) { return n.normalized().dot(e) >= -kConeSlack; });
        if (satisfies_all) edges.push_back(e);
      }
    }
  }
  return edges;
}

std::vector<Vector3d> contact_directions(const std::vector<Contact>& contacts, int moving) {
  DirectionSet out;
  std::vector<Vector3d> all_normals;
  std::vector<const Patch*> all_patches;
  std::vector<std::pair<std::vector<Vector3d>, std::vector<const Patch*>>> per_contact;
  for (const Contact& c : contacts) {
    if (c.moving != moving) continue;
    std::vector<Vector3d> normals;
    std::vector<const Patch*> patches;
    for (const Patch& p : c.patches) {
      if (p.kind == Patch::Kind::plane && p.normal.norm() > 0.0) out.insert(p.normal);
      if (p.kind == Patch::Kind::cylinder && p.axis.norm() > 0.0) {
        out.insert(p.axis);
        out.insert(-p.axis);
      }
      append_patch_normals(p, normals);
      patches.push_back(&p);
    }
    all_normals.insert(all_normals.end(), normals.begin(), normals.end());
    all_patches.insert(all_patches.end(), patches.begin(), patches.end());
    per_contact.emplace_back(std::move(normals), std::move(patches));
  }
  for (const auto& [normals, patches] : per_contact) append_cone_edges(normals, patches, out);
  append_cone_edges(all_normals, all_patches, out);
  return out.directions();
}

std::vector<Removal> removal_directions(const geometry::Assembly& assembly, const std::vector<Contact>& contacts,
                                        const RemovalOptions& options) {
  if (options.tolerance && !(*options.tolerance > 0.0))
    throw std::invalid_argument("removal_directions: tolerance must be positive");
  const std::size_t n = assembly.parts.size();
  const double tolerance = options.tolerance ? *options.tolerance : default_tolerance(assembly);

  // Global direction table G, closed under negation, and each part's D_k as indices into it.
  DirectionSet table;
  std::vector<Vector3d> common = {Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                                  -Vector3d::UnitY(), Vector3d::UnitZ(),  -Vector3d::UnitZ()};
  for (const Vector3d& d : sphere_directions(options.sphere_directions)) common.push_back(d);
  std::vector<std::vector<std::size_t>> part_directions(n);
  for (std::size_t k = 0; k < n; ++k) {
    DirectionSet own;
    for (const Vector3d& d : contact_directions(contacts, static_cast<int>(k))) own.insert(d);
    for (const Vector3d& d : common) own.insert(d);
    for (const Vector3d& d : own.directions()) part_directions[k].push_back(table.insert(d));
  }
  for (std::size_t g = 0, size = table.directions().size(); g < size; ++g) table.insert(-table.directions()[g]);
  const std::vector<Vector3d>& directions = table.directions();
  std::vector<std::size_t> opposite(directions.size());
  for (std::size_t g = 0; g < directions.size(); ++g) opposite[g] = *table.find(-directions[g]);

  std::vector<std::unique_ptr<PartGeometry>> geometry(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    geometry[k] = std::make_unique<PartGeometry>(assembly.parts[k].mesh);
  });

  // Jobs: for the unordered pair (a < b), part b moving along g for every g in D_b and in -D_a
  // (a moving along d w.r.t. b is b moving along -d w.r.t. a: the same relative motion).
  struct Job {
    std::size_t a, b, g;
  };
  std::vector<Job> jobs;
  std::map<std::array<std::size_t, 3>, std::size_t> job_index;
  auto add_job = [&](std::size_t a, std::size_t b, std::size_t g) {
    if (job_index.try_emplace({a, b, g}, jobs.size()).second) jobs.push_back({a, b, g});
  };
  std::vector<std::vector<ThreadZone>> zones(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      for (const std::size_t g : part_directions[b]) add_job(a, b, g);
      for (const std::size_t g : part_directions[a]) add_job(a, b, opposite[g]);
      zones[a * n + b] = thread_zones(contacts, static_cast<int>(a), static_cast<int>(b));
    }
  }
  std::vector<std::uint8_t> job_free(jobs.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, jobs.size()), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      const Job& job = jobs[j];
      job_free[j] = sweep_free(*geometry[job.a], *geometry[job.b], directions[job.g], tolerance,
                               zones[job.a * n + job.b])
                        ? 1
                        : 0;
    }
  });

  std::vector<Removal> removal(n);
  for (std::size_t k = 0; k < n; ++k) {
    Removal& r = removal[k];
    r.part = static_cast<int>(k);
    const std::vector<std::size_t>& own = part_directions[k];
    for (const std::size_t g : own) r.directions.push_back(directions[g]);
    const std::size_t words = (own.size() + 63) / 64;
    r.free_mask.assign(n, std::vector<std::uint64_t>(words, 0));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < own.size(); ++j) {
        bool free = true;
        if (i < k) free = job_free[job_index.at({i, k, own[j]})] != 0;
        if (i > k) free = job_free[job_index.at({k, i, opposite[own[j]]})] != 0;
        if (free) r.free_mask[i][j / 64] |= std::uint64_t{1} << (j % 64);
      }
    }
  }
  return removal;
}

IntMatrix free_matrix(const std::vector<Removal>& removal) {
  const auto n = static_cast<Eigen::Index>(removal.size());
  IntMatrix free = IntMatrix::Ones(n, n);
  for (const Removal& r : removal) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i == r.part) continue;
      const auto& mask = r.free_mask[static_cast<std::size_t>(i)];
      free(i, r.part) = std::any_of(mask.begin(), mask.end(), [](std::uint64_t w) { return w != 0; }) ? 1 : 0;
    }
  }
  return free;
}

std::optional<std::size_t> find_direction(const Removal& removal, const Vector3d& direction, double max_angle) {
  const Vector3d u = direction.normalized();
  std::optional<std::size_t> best;
  double best_cos = std::cos(max_angle);
  for (std::size_t j = 0; j < removal.directions.size(); ++j) {
    const double c = removal.directions[j].dot(u);
    if (c >= best_cos) {
      best = j;
      best_cos = c;
    }
  }
  return best;
}

bool translation_free(const Mesh& reference, const Mesh& moving, const Vector3d& direction, double tolerance) {
  if (!(tolerance > 0.0)) throw std::invalid_argument("translation_free: tolerance must be positive");
  if (!(direction.norm() > 0.0)) throw std::invalid_argument("translation_free: direction must be non-zero");
  const PartGeometry a(reference), b(moving);
  return sweep_free(a, b, direction.normalized(), tolerance, {});
}

}  // namespace asmplan::relations
