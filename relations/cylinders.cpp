#include "relations/cylinders.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <numbers>
#include <tuple>

#include "relations/mesh_topology.hpp"
#include "relations/threads.hpp"

namespace asmplan::relations {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Edges flatter than this join one facet (a subdivided cylinder facet stays one facet).
constexpr double kFlatAngle = 0.05 * kDegree;
/// Coarsest tessellation step still read as a cylinder: a 12-gon (30 degrees); hexagons and
/// octagons (hex heads, octagonal bars) stay planes.
constexpr double kMaxFacetAngle = 31.0 * kDegree;
/// A cylinder facet's normal is perpendicular to the axis up to this angle. Tessellations put
/// every facet through a generator line, so only export noise (~1e-5 rad) tilts it; the zones of a
/// UV sphere (tilted by half a band, 2.8 degrees at 32 bands) and cones do not pass.
constexpr double kMaxTilt = 0.5 * kDegree;
/// Facet extreme vertices lie on the circle within this fraction of the radius.
constexpr double kOnCircle = 0.01;
/// A cylinder facet is a strip parallel to the axis: seen along the axis, all its vertices lie on
/// its chord within this fraction of the radius. Cones (drafted holes), and the zones of UV spheres
/// up to 64 x 128 facets, fail it.
constexpr double kOnChord = 1e-3;
/// A twisted facet's off-chord vertex lies at least this fraction of the chord inside its ends.
constexpr double kInsideChord = 0.01;
/// Largest facet chord of a cylinder relative to the median one.
constexpr double kMaxStepRatio = 2.5;
/// Fraction of the band between a cylinder's lowest and highest vertex its facets must fill.
constexpr double kBandFill = 0.8;
/// SPEC 3 cosmetic threads: a hole at the minor or tap-drill diameter on a shaft at the major one
/// overlaps it radially by up to the thread depth, about 0.6 x pitch: 10-20 % of the radius for
/// ISO coarse threads (M3: 20.4 % at the minor diameter); a quarter bounds it with room for
/// tap-drill and undersized models.
constexpr double kThreadDepth = 0.25;
/// Two helical surfaces engage when their leads agree within this fraction.
constexpr double kLeadTolerance = 0.05;
/// Sample spacing of cylinder contact patches.
constexpr double kSampleStep = 5.0 * kDegree;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Orthonormal e1, e2 with e1 x e2 = d (d unit).
std::pair<Vec3, Vec3> perpendicular_basis(const Vec3& d) {
  const Vec3 helper = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = helper.cross(d).normalized();
  return {e1, d.cross(e1)};
}

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
  }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

/// A maximal edge-connected set of triangles with (almost) the same normal.
struct Facet {
  Vec3 normal = Vec3::Zero();
  double area = 0.0;
  std::vector<int> triangles;
  std::vector<int> vertices;  ///< mesh vertex indices, one per welded position
};

struct Facets {
  std::vector<Facet> facets;
  std::vector<std::vector<int>> curved_neighbours;  ///< per facet: facets meeting it at 0.05..31 deg
  std::vector<std::vector<int>> curved_joint_of;    ///< per facet: index into curved_joints of each neighbour's joint
  std::vector<std::pair<int, int>> curved_joints;   ///< (a, b), a < b, in order of discovery
};

/// Pairs of triangles sharing an edge (by welded vertex ids), in ascending order.
std::vector<std::pair<int, int>> edge_neighbours(const geometry::Mesh& mesh, const std::vector<int>& id,
                                                 const std::vector<Vec3>& normals) {
  struct Edge {
    std::uint64_t key;
    int triangle;
  };
  std::vector<Edge> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (normals[t].isZero()) continue;
    for (int c = 0; c < 3; ++c) {
      auto a = static_cast<std::uint64_t>(id[static_cast<std::size_t>(mesh.triangles[t][static_cast<std::size_t>(c)])]);
      auto b = static_cast<std::uint64_t>(id[static_cast<std::size_t>(mesh.triangles[t][static_cast<std::size_t>((c + 1) % 3)])]);
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      edges.push_back({a << 32U | b, static_cast<int>(t)});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.key != y.key ? x.key < y.key : x.triangle < y.triangle; });
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = a + 1; b < j; ++b)
        if (edges[a].triangle != edges[b].triangle) pairs.emplace_back(edges[a].triangle, edges[b].triangle);
    i = j;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

Facets build_facets(const geometry::Mesh& mesh, const std::vector<int>& id, const std::vector<Vec3>& normals,
                    const std::vector<double>& areas) {
  const auto neighbours = edge_neighbours(mesh, id, normals);
  DisjointSets sets(mesh.triangles.size());
  for (const auto& [a, b] : neighbours)
    if (angle_between(normals[static_cast<std::size_t>(a)], normals[static_cast<std::size_t>(b)]) < kFlatAngle)
      sets.unite(a, b);

  Facets out;
  std::vector<int> facet_of(mesh.triangles.size(), -1);
  std::vector<int> facet_of_root(mesh.triangles.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (normals[t].isZero()) continue;
    const auto root = static_cast<std::size_t>(sets.find(static_cast<int>(t)));
    if (facet_of_root[root] < 0) {
      facet_of_root[root] = static_cast<int>(out.facets.size());
      out.facets.emplace_back();
    }
    const int f = facet_of_root[root];
    facet_of[t] = f;
    Facet& facet = out.facets[static_cast<std::size_t>(f)];
    facet.triangles.push_back(static_cast<int>(t));
    facet.normal += areas[t] * normals[t];
    facet.area += areas[t];
  }
  for (Facet& facet : out.facets) {
    facet.normal.normalize();
    // One vertex per welded position, the first in triangle order: sorted, so a large flat face
    // costs n log n, not n^2.
    std::vector<std::pair<int, int>> corners;  // (welded id, order of appearance)
    for (int t : facet.triangles)
      for (int v : mesh.triangles[static_cast<std::size_t>(t)])
        corners.emplace_back(id[static_cast<std::size_t>(v)], static_cast<int>(corners.size()));
    std::sort(corners.begin(), corners.end());
    std::vector<int> first;  // order of appearance of each distinct welded id's first corner
    for (std::size_t c = 0; c < corners.size(); ++c)
      if (c == 0 || corners[c].first != corners[c - 1].first) first.push_back(corners[c].second);
    std::sort(first.begin(), first.end());
    for (int order : first) {
      const auto t = static_cast<std::size_t>(facet.triangles[static_cast<std::size_t>(order / 3)]);
      facet.vertices.push_back(mesh.triangles[t][static_cast<std::size_t>(order % 3)]);
    }
  }
  out.curved_neighbours.resize(out.facets.size());
  out.curved_joint_of.resize(out.facets.size());
  for (const auto& [a, b] : neighbours) {
    const int fa = facet_of[static_cast<std::size_t>(a)], fb = facet_of[static_cast<std::size_t>(b)];
    if (fa == fb) continue;
    const double angle = angle_between(out.facets[static_cast<std::size_t>(fa)].normal,
                                       out.facets[static_cast<std::size_t>(fb)].normal);
    if (angle < kFlatAngle || angle > kMaxFacetAngle) continue;
    auto& list = out.curved_neighbours[static_cast<std::size_t>(fa)];
    if (std::find(list.begin(), list.end(), fb) != list.end()) continue;
    list.push_back(fb);
    out.curved_neighbours[static_cast<std::size_t>(fb)].push_back(fa);
    const auto joint = static_cast<int>(out.curved_joints.size());
    out.curved_joint_of[static_cast<std::size_t>(fa)].push_back(joint);
    out.curved_joint_of[static_cast<std::size_t>(fb)].push_back(joint);
    out.curved_joints.emplace_back(std::min(fa, fb), std::max(fa, fb));
  }
  return out;
}

/// Algebraic (Kasa) least-squares circle, in centred and scaled coordinates for conditioning;
/// nullopt for fewer than three points or (nearly) collinear ones.
std::optional<std::pair<Vec2, double>> fit_circle(const std::vector<Vec2>& points) {
  if (points.size() < 3) return std::nullopt;
  Vec2 mean = Vec2::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double scale = 0.0;
  for (const auto& p : points) scale += (p - mean).squaredNorm();
  scale = std::sqrt(scale / static_cast<double>(points.size()));
  if (!(scale > 0.0)) return std::nullopt;
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Vec2 q = (p - mean) / scale;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    normal_matrix += row * row.transpose();
    rhs -= row * q.squaredNorm();
  }
  const Eigen::ColPivHouseholderQR<Eigen::Matrix3d> qr(normal_matrix);
  if (qr.rank() < 3) return std::nullopt;
  const Eigen::Vector3d x = qr.solve(rhs);
  const Vec2 centre(-x[0] / 2.0, -x[1] / 2.0);
  const double r2 = centre.squaredNorm() - x[2];
  if (!(r2 > 0.0) || !std::isfinite(r2)) return std::nullopt;
  const double r = std::sqrt(r2);
  if (r > 1e4) return std::nullopt;  // radius 10^4 times the point spread: no curvature to speak of
  return std::pair{mean + scale * centre, scale * r};
}

// ---- angular intervals on [0, 2 pi] -------------------------------------------------------------

using Intervals = std::vector<std::pair<double, double>>;  ///< sorted, disjoint, within [0, 2 pi]

Intervals merged_intervals(Intervals pieces) {
  std::sort(pieces.begin(), pieces.end());
  Intervals out;
  for (const auto& piece : pieces) {
    if (!out.empty() && piece.first <= out.back().second + 1e-9)
      out.back().second = std::max(out.back().second, piece.second);
    else
      out.push_back(piece);
  }
  return out;
}

Intervals intersected(const Intervals& a, const Intervals& b) {
  Intervals out;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double lo = std::max(a[i].first, b[j].first), hi = std::min(a[i].second, b[j].second);
    if (hi > lo) out.emplace_back(lo, hi);
    (a[i].second < b[j].second) ? ++i : ++j;
  }
  return out;
}

double measure(const Intervals& intervals) {
  double total = 0.0;
  for (const auto& [lo, hi] : intervals) total += hi - lo;
  return total;
}

/// Distance of p from the line through the chord ends lo, hi (seen along the axis).
double off_chord_distance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const Vec2 t = (hi - lo).normalized();
  const Vec2 q = p - lo;
  return std::abs(t.x() * q.y() - t.y() * q.x());
}

/// Angle of a plane vector in [0, 2 pi).
double angle_of(const Vec2& p) {
  const double a = std::atan2(p.y(), p.x());
  return a < 0 ? a + kTwoPi : a;
}

/// Appends the shorter arc between angles a and b (both in [0, 2 pi)), split at 0 if it crosses it.
void add_arc(Intervals& arcs, double a, double b) {
  if (a > b) std::swap(a, b);
  if (b - a <= std::numbers::pi) {
    arcs.emplace_back(a, b);
  } else {
    arcs.emplace_back(b, kTwoPi);
    arcs.emplace_back(0.0, a);
  }
}

/// Per-facet visit marks of the growths: each growth stamps its visits with its own number, so it
/// costs its own facets, not the part's facet count (a finely tessellated sphere has a failed seed
/// at every joint, issue 12, scale).
class VisitStamps {
 public:
  explicit VisitStamps(std::size_t facets) : mark_(facets, 0) {}
  /// Starts the next growth.
  void next() { ++stamp_; }
  /// Whether facet f was visited in this growth already; marks it visited.
  bool visited(int f) {
    unsigned& mark = mark_[static_cast<std::size_t>(f)];
    const bool seen = mark == stamp_;
    mark = stamp_;
    return seen;
  }

 private:
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
};

/// A cylinder hypothesis: axis through `origin` along `d`, circle in the (e1, e2) plane.
struct Model {
  Vec3 origin, d, e1, e2;
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  int side = 1;  ///< +1 convex (shaft), -1 concave (hole)

  void set_axis(const Vec3& axis) {
    d = axis.normalized();
    std::tie(e1, e2) = perpendicular_basis(d);
  }
  [[nodiscard]] Vec2 project(const Vec3& p) const { return {(p - origin).dot(e1), (p - origin).dot(e2)}; }
};

/// Seeds and growth of the cylinder search within a set of facets (the facets near another part in
/// the contact search, or all); see grown_from for what happens at its border.
class CylinderFinder {
 public:
  /// `taken`: per facet, whether another surface (a cone) has it already.
  CylinderFinder(const geometry::Mesh& mesh, const Facets& facets, double parallel_angle, std::vector<char> in_scope,
                 std::vector<bool> taken)
      : mesh_(mesh), facets_(facets), sin_tilt_(std::sin(std::min(parallel_angle, kMaxTilt))), cos_tol_(std::cos(parallel_angle)),
        in_scope_(std::move(in_scope)), assigned_(std::move(taken)), failed_(facets.facets.size(), false),
        visits_(facets.facets.size()) {}

  std::vector<CylinderSurface> run() {
    std::vector<CylinderSurface> out;
    for (std::size_t j = 0; j < facets_.curved_joints.size(); ++j) {
      const auto [a, b] = facets_.curved_joints[j];
      if (!in_scope(a, b) || !seedable(a, b)) continue;
      auto found = attempt(a, b, true);
      if (undecided_) found = judged_whole(a, b, j);
      if (!found) continue;
      for (int f : found->first) assigned_[static_cast<std::size_t>(f)] = true;
      out.push_back(surface(found->first, found->second));
    }
    return joined_coaxial_arcs(std::move(out));
  }

 private:
  using Found = std::optional<std::pair<std::vector<int>, Model>>;

  [[nodiscard]] bool in_scope(int a, int b) const {
    return in_scope_[static_cast<std::size_t>(a)] && in_scope_[static_cast<std::size_t>(b)];
  }

  [[nodiscard]] bool seedable(int a, int b) const {
    if (assigned_[static_cast<std::size_t>(a)] || assigned_[static_cast<std::size_t>(b)]) return false;
    // Both facets already in a region that made no cylinder: seeding there again would regrow
    // about the same region (quadratic on a finely tessellated sphere or thread, issue 12).
    return !(failed_[static_cast<std::size_t>(a)] && failed_[static_cast<std::size_t>(b)]);
  }

  /// The cylinder seeded at the curved joint (a, b), or nullopt. `scoped`: grown within the scope,
  /// and undecided_ tells when that cannot judge it (see grown_from).
  [[nodiscard]] Found attempt(int a, int b, bool scoped) {
    undecided_ = false;
    auto found = grown_from(a, b, facet(a).normal.cross(facet(b).normal), scoped);
    if (found || undecided_) return found;
    // Twisted side triangles tilt both ways, so two of them need not meet along the axis: then the
    // axis of their neighbourhood's normals.
    return grown_from(a, b, neighbourhood_axis(a, b), scoped);
  }

  /// A candidate at joint `j` = (a, b) that reaches beyond the scope, judged as the search over the
  /// whole part judges it: grown over all facets, and when that makes a cylinder, seeded at its first
  /// joint in discovery order (the whole-part search meets it there, outside the scope), so its
  /// axis, radius and extent are those analyse_surface gives it bit for bit.
  [[nodiscard]] Found judged_whole(int a, int b, std::size_t j) {
    Found whole = attempt(a, b, false);
    if (!whole) return whole;
    const std::vector<int>& members = whole->first;  // ascending
    std::vector<int> earlier;
    for (int f : members)
      for (std::size_t k = 0; k < facets_.curved_neighbours[static_cast<std::size_t>(f)].size(); ++k) {
        const int g = facets_.curved_neighbours[static_cast<std::size_t>(f)][k];
        const int joint = facets_.curved_joint_of[static_cast<std::size_t>(f)][k];
        if (f < g && static_cast<std::size_t>(joint) < j && std::binary_search(members.begin(), members.end(), g))
          earlier.push_back(joint);
      }
    std::sort(earlier.begin(), earlier.end());
    for (int joint : earlier) {
      const auto [c, d] = facets_.curved_joints[static_cast<std::size_t>(joint)];
      if (in_scope(c, d) || !seedable(c, d)) continue;  // in the scope: tried before, in order
      if (Found first = attempt(c, d, false)) return first;
    }
    return whole;
  }

  /// The cylinder grown from the curved joint (a, b) with a first axis estimate, and its members, or
  /// nullopt when the facets there make no cylinder. `scoped`: growth stays within the scope; when it
  /// met a fitting facet beyond it and the candidate makes a cylinder or has too few facets in the
  /// scope to judge (refit impossible, fewer than 3), nullopt with undecided_ set, for judged_whole:
  /// a shaft partly inside the other part's box is found whole. A candidate failing a shape test
  /// (steps, band fill, double curvature) within the scope is not judged again: a sphere's meridian
  /// strip (issue 12) fails near the other part as it does whole, and regrowing every one would
  /// cost the whole sphere again.
  [[nodiscard]] Found grown_from(int a, int b, const Vec3& axis, bool scoped) {
    auto model = seed_model(a, b, axis);
    if (!model) return std::nullopt;
    truncated_ = false;
    std::vector<int> grown = grow({a, b}, *model, scoped);
    const bool refitted = refit(grown, *model);
    if (!refitted) return undecided(scoped);
    grown = grow({a, b}, *model, scoped);
    const bool judged = grown.size() >= 3 && refit(grown, *model);
    if (!judged && scoped && truncated_) return undecided(scoped);
    if (!judged || !uniform_steps(grown, *model) || !fills_band(grown, *model) || doubly_curved(grown, *model)) {
      for (int f : grown) failed_[static_cast<std::size_t>(f)] = true;
      return std::nullopt;
    }
    if (scoped && truncated_) return undecided(scoped);
    return std::pair{std::move(grown), *model};
  }

  /// nullopt; undecided_ when the scoped growth just made was truncated.
  Found undecided(bool scoped) {
    undecided_ = scoped && truncated_;
    return std::nullopt;
  }

  /// Smallest eigenvector of sum n n^T over a, b and the facets within two curved joints of them.
  [[nodiscard]] Vec3 neighbourhood_axis(int a, int b) const {
    std::vector<int> near = {a, b};
    for (int ring = 0; ring < 2; ++ring) {
      const std::size_t size = near.size();
      for (std::size_t i = 0; i < size; ++i)
        for (int g : facets_.curved_neighbours[static_cast<std::size_t>(near[i])])
          if (std::find(near.begin(), near.end(), g) == near.end()) near.push_back(g);
    }
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (int f : near) scatter += facet(f).normal * facet(f).normal.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    return eigen.info() == Eigen::Success ? Vec3(eigen.eigenvectors().col(0)) : Vec3::Zero();
  }

  /// SPEC 3.2: "coaxial arcs of one radius are one surface" (a split clamp bore, a bore cut by a
  /// slot): surfaces of one side whose axes are parallel within the tilt bound, whose axis lines are
  /// within 1 % of the radius of each other, with radii within 1 % and overlapping axial extents are
  /// joined (axis and radius of the one with more triangles, extent over both).
  [[nodiscard]] std::vector<CylinderSurface> joined_coaxial_arcs(std::vector<CylinderSurface> found) const {
    std::vector<CylinderSurface> out;
    for (CylinderSurface& s : found) {
      auto same = std::find_if(out.begin(), out.end(), [&](const CylinderSurface& o) { return coaxial_arcs(o, s); });
      if (same == out.end()) {
        out.push_back(std::move(s));
        continue;
      }
      if (s.triangles.size() > same->triangles.size()) std::swap(*same, s);
      const double c0 = (s.axis_point - same->axis_point).dot(same->axis);
      const double extent = std::abs(s.axis.dot(same->axis)) * 0.5 * (s.axis_max - s.axis_min);
      const double lo = std::min(same->axis_min, c0 - extent), hi = std::max(same->axis_max, c0 + extent);
      same->axis_point += same->axis * (0.5 * (lo + hi));
      same->axis_min = lo - 0.5 * (lo + hi);
      same->axis_max = hi - 0.5 * (lo + hi);
      same->triangles.insert(same->triangles.end(), s.triangles.begin(), s.triangles.end());
      std::sort(same->triangles.begin(), same->triangles.end());
    }
    return out;
  }

  [[nodiscard]] bool coaxial_arcs(const CylinderSurface& a, const CylinderSurface& b) const {
    if (a.convex != b.convex || std::abs(a.axis.dot(b.axis)) < std::sqrt(1.0 - sin_tilt_ * sin_tilt_)) return false;
    const double r = std::max(a.radius, b.radius);
    if (std::abs(a.radius - b.radius) > kOnCircle * r) return false;
    const Vec3 offset = b.axis_point - a.axis_point;
    const double along = offset.dot(a.axis);
    if ((offset - along * a.axis).norm() > kOnCircle * r) return false;
    const double half_b = 0.5 * (b.axis_max - b.axis_min);
    return along - half_b < a.axis_max && along + half_b > a.axis_min;
  }

 private:
  [[nodiscard]] const Facet& facet(int f) const { return facets_.facets[static_cast<std::size_t>(f)]; }
  [[nodiscard]] const Vec3& vertex(int v) const { return mesh_.vertices[static_cast<std::size_t>(v)]; }

  /// The facet's two extreme vertices along its width (the chord ends on the circle), projected.
  [[nodiscard]] std::optional<std::pair<Vec2, Vec2>> chord(const Facet& f, const Model& m) const {
    Vec2 n(f.normal.dot(m.e1), f.normal.dot(m.e2));
    if (n.norm() < 0.5) return std::nullopt;
    n.normalize();
    const Vec2 tangent(-n.y(), n.x());
    Vec2 lo = m.project(vertex(f.vertices.front())), hi = lo;
    for (int v : f.vertices) {
      const Vec2 p = m.project(vertex(v));
      if (p.dot(tangent) < lo.dot(tangent)) lo = p;
      if (p.dot(tangent) > hi.dot(tangent)) hi = p;
    }
    return std::pair{lo, hi};
  }

  /// Whether facet f lies on the model's cylinder (see analyse_surface). A vertex lies on the
  /// facet's chord (seen along the axis), or, where rims have different vertex counts (a twisted
  /// side triangle, SPEC 3.2 real tessellations), on the circle strictly between the chord ends; such
  /// a vertex tilts the facet by up to atan(distance from the chord / axial extent), which the tilt
  /// bound admits. A sphere zone's or cone's upper vertices sit at the angles of its chord ends.
  [[nodiscard]] bool fits(int f, const Model& m) const {
    const Facet& fa = facet(f);
    const auto ends = chord(fa, m);
    if (!ends) return false;
    const double r = m.radius, tol = kOnCircle * r;
    const auto& [lo, hi] = *ends;
    if (std::abs((lo - m.centre).norm() - r) > tol || std::abs((hi - m.centre).norm() - r) > tol) return false;
    const double half_chord = 0.5 * (hi - lo).norm();
    if (half_chord > r * std::sin(0.5 * kMaxFacetAngle) + tol) return false;
    const double sagitta = r - std::sqrt(std::max(0.0, r * r - half_chord * half_chord));
    const Vec2 n = Vec2(fa.normal.dot(m.e1), fa.normal.dot(m.e2)).normalized();
    const Vec2 tangent = (hi - lo).normalized();
    double off_chord = 0.0, t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    for (int v : fa.vertices) {
      const Vec2 p = m.project(vertex(v));
      const double rho = (p - m.centre).norm();
      if (rho > r + tol || rho < r - sagitta - tol) return false;
      const double off = off_chord_distance(p, lo, hi);
      if (off > kOnChord * r) {
        const double along = (p - lo).dot(tangent);
        const bool inside = along > kInsideChord * 2.0 * half_chord && along < (1.0 - kInsideChord) * 2.0 * half_chord;
        if (std::abs(rho - r) > kOnChord * r || !inside) return false;
      }
      off_chord = std::max(off_chord, off);
      const double t = (vertex(v) - m.origin).dot(m.d);
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
    const double twist = off_chord > kOnChord * r && t_max > t_min ? off_chord / (t_max - t_min) : 0.0;
    if (std::abs(fa.normal.dot(m.d)) > sin_tilt_ + twist) return false;
    const Vec2 radial = 0.5 * (lo + hi) - m.centre;
    if (radial.norm() <= 0.0) return false;
    const double along = n.dot(radial.normalized());
    return std::abs(along) >= cos_tol_ && (along > 0 ? 1 : -1) == m.side;
  }

  [[nodiscard]] std::optional<Model> seed_model(int a, int b, const Vec3& axis) const {
    if (axis.norm() <= 0.0) return std::nullopt;
    Model m;
    m.origin = vertex(facet(a).vertices.front());
    m.set_axis(axis);
    std::vector<Vec2> points;
    for (int f : {a, b}) {
      const auto ends = chord(facet(f), m);
      if (!ends) return std::nullopt;
      points.push_back(ends->first);
      points.push_back(ends->second);
    }
    const auto circle = fit_circle(points);
    if (!circle) return std::nullopt;
    std::tie(m.centre, m.radius) = *circle;
    const Vec2 n(facet(a).normal.dot(m.e1), facet(a).normal.dot(m.e2));
    m.side = n.dot(0.5 * (points[0] + points[1]) - m.centre) > 0 ? 1 : -1;
    if (!fits(a, m) || !fits(b, m)) return std::nullopt;
    return m;
  }

  /// Breadth-first growth over curved joints from the seeds, keeping facets that fit the model
  /// (`scoped`: only facets in the scope; a fitting facet beyond it sets truncated_).
  [[nodiscard]] std::vector<int> grow(const std::vector<int>& seeds, const Model& m, bool scoped) {
    std::vector<int> members;
    visits_.next();
    auto visited = [&](int f) { return visits_.visited(f); };
    std::deque<int> queue;
    for (int s : seeds) {
      if (!fits(s, m)) continue;
      visited(s);
      queue.push_back(s);
    }
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      members.push_back(f);
      for (int g : facets_.curved_neighbours[static_cast<std::size_t>(f)]) {
        if (assigned_[static_cast<std::size_t>(g)] || visited(g) || !fits(g, m)) continue;
        if (scoped && !in_scope_[static_cast<std::size_t>(g)])
          truncated_ = true;
        else
          queue.push_back(g);
      }
    }
    std::sort(members.begin(), members.end());
    return members;
  }

  /// Axis from the normals (smallest eigenvector of sum a n n^T, when well separated), circle from
  /// the chord ends of all members.
  bool refit(const std::vector<int>& members, Model& m) const {
    if (members.size() < 2) return false;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (int f : members) scatter += facet(f).area * facet(f).normal * facet(f).normal.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    if (eigen.info() == Eigen::Success && eigen.eigenvalues()[0] <= 0.01 * eigen.eigenvalues()[1]) {
      Vec3 axis = eigen.eigenvectors().col(0);
      if (axis.dot(m.d) < 0) axis = -axis;
      if (axis.dot(m.d) >= cos_tol_) m.set_axis(axis);
    }
    std::vector<Vec2> points;
    for (int f : members) {
      const auto ends = chord(facet(f), m);
      if (!ends) return false;
      points.push_back(ends->first);
      points.push_back(ends->second);
    }
    const auto circle = fit_circle(points);
    if (!circle) return false;
    std::tie(m.centre, m.radius) = *circle;
    polish_twisted(members, m);
    return true;
  }

  /// Side triangles between rims of different vertex counts lean both ways unevenly, so their
  /// normals do not average to the axis (3e-4 rad off for 24 / 25 rims, which moves a 60 mm
  /// shaft's rims by 0.02 mm, twice the on-chord tolerance). When a member has a vertex off its
  /// chord, axis and circle are refined by Gauss-Newton on the distances of the rim vertices (chord
  /// ends and off-chord vertices, all on the circle) to the cylinder.
  void polish_twisted(const std::vector<int>& members, Model& m) const {
    std::vector<Vec3> rim;
    bool twisted = false;
    for (int f : members) {
      const auto ends = chord(facet(f), m);
      if (!ends) return;
      for (int v : facet(f).vertices) {
        const Vec2 p = m.project(vertex(v));
        const bool end = p == ends->first || p == ends->second;
        const bool off = off_chord_distance(p, ends->first, ends->second) > kOnChord * m.radius &&
                         std::abs((p - m.centre).norm() - m.radius) <= kOnCircle * m.radius;
        twisted = twisted || off;
        if (end || off) rim.push_back(vertex(v));
      }
    }
    if (!twisted || rim.size() < 6) return;
    // Parameters: axis tilt (a, b) along e1, e2; axis offset (u, w) along e1, e2; radius.
    const Vec3 o = m.origin + m.centre.x() * m.e1 + m.centre.y() * m.e2;
    const Vec3 d0 = m.d, e1 = m.e1, e2 = m.e2;
    auto residuals = [&](const Eigen::Matrix<double, 5, 1>& x) {
      const Vec3 d = (d0 + x[0] * e1 + x[1] * e2).normalized();
      const Vec3 c = o + x[2] * e1 + x[3] * e2;
      Eigen::VectorXd out(static_cast<Eigen::Index>(rim.size()));
      for (std::size_t i = 0; i < rim.size(); ++i) {
        const Vec3 q = rim[i] - c;
        out[static_cast<Eigen::Index>(i)] = (q - q.dot(d) * d).norm() - x[4];
      }
      return out;
    };
    Eigen::Matrix<double, 5, 1> x;
    x << 0.0, 0.0, 0.0, 0.0, m.radius;
    for (int iteration = 0; iteration < 8; ++iteration) {
      const Eigen::VectorXd r0 = residuals(x);
      Eigen::MatrixXd jacobian(r0.size(), 5);
      for (int k = 0; k < 5; ++k) {
        Eigen::Matrix<double, 5, 1> step = x;
        const double h = k < 2 ? 1e-7 : 1e-7 * m.radius;
        step[k] += h;
        jacobian.col(k) = (residuals(step) - r0) / h;
      }
      const Eigen::Matrix<double, 5, 1> delta = (jacobian.transpose() * jacobian).ldlt().solve(-jacobian.transpose() * r0);
      if (!delta.allFinite()) return;
      x += delta;
      if (delta.norm() < 1e-12 * m.radius) break;
    }
    if (!(x[4] > 0.0) || !x.allFinite()) return;
    const Vec3 centre = o + x[2] * e1 + x[3] * e2;
    m.set_axis((d0 + x[0] * e1 + x[1] * e2).normalized());
    m.centre = m.project(centre);
    m.radius = x[4];
  }

  /// A tessellated cylinder face has (nearly) equal angular steps; a flat face continued by the
  /// fine facets of a rounded edge can pass for a wide arc of huge radius, with one step many
  /// times the others.
  [[nodiscard]] bool uniform_steps(const std::vector<int>& members, const Model& m) const {
    std::vector<double> steps;
    for (int f : members) {
      const auto ends = chord(facet(f), m);
      if (!ends) return false;
      steps.push_back((ends->second - ends->first).norm());
    }
    std::sort(steps.begin(), steps.end());
    return steps.back() <= kMaxStepRatio * steps[steps.size() / 2];
  }

  /// A cylinder's facets span (nearly) the same axial range, so together they fill the band
  /// between the lowest and highest vertex over the arc they cover. A meridian of a sphere passes
  /// every other test (seen along the tangent of a parallel it is a circle of facets parallel to
  /// that line) but its facets narrow towards the poles and fill about 2 / pi of its band. The arc
  /// is the union of the facets' angular spans, so side triangles between rims of different vertex
  /// counts, each spanning the band once, fill it once.
  [[nodiscard]] bool fills_band(const std::vector<int>& members, const Model& m) const {
    double area = 0.0;
    double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    Intervals spans;
    for (int f : members) {
      const auto ends = chord(facet(f), m);
      if (!ends) return false;
      area += facet(f).area;
      add_arc(spans, angle_of(ends->first - m.centre), angle_of(ends->second - m.centre));
      for (int v : facet(f).vertices) {
        const double t = (vertex(v) - m.origin).dot(m.d);
        t_min = std::min(t_min, t);
        t_max = std::max(t_max, t);
      }
    }
    return area >= kBandFill * measure(merged_intervals(std::move(spans))) * m.radius * (t_max - t_min);
  }

  [[nodiscard]] Vec3 centre_of(int f) const {
    Vec3 c = Vec3::Zero();
    for (int v : facet(f).vertices) c += vertex(v);
    return c / static_cast<double>(facet(f).vertices.size());
  }

  /// A strip of a sphere or torus between two meridians is a circle of facets parallel to one
  /// direction too, but it keeps curving across its rims: the facets beyond both rims tilt away
  /// from the axis like the circle itself (meridional radius above r / 4). Such a candidate, shorter
  /// than its radius, is not a cylinder; a pin with domed ends is longer.
  [[nodiscard]] bool doubly_curved(const std::vector<int>& members, const Model& m) const {
    double both = 0.0, total = 0.0, t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    for (int f : members) {
      total += facet(f).area;
      const Vec3 c = centre_of(f);
      bool above = false, below = false;
      for (int g : facets_.curved_neighbours[static_cast<std::size_t>(f)]) {
        if (std::binary_search(members.begin(), members.end(), g)) continue;
        const double tilt = std::asin(std::min(1.0, std::abs(facet(g).normal.dot(m.d))));
        if (tilt <= kMaxTilt) continue;
        const double axial = (centre_of(g) - c).dot(m.d);
        if (std::abs(axial) / tilt <= 0.25 * m.radius) continue;
        (axial > 0 ? above : below) = true;
      }
      if (above && below) both += facet(f).area;
      for (int v : facet(f).vertices) {
        const double t = (vertex(v) - m.origin).dot(m.d);
        t_min = std::min(t_min, t);
        t_max = std::max(t_max, t);
      }
    }
    return both > 0.5 * total && t_max - t_min < m.radius;
  }

  [[nodiscard]] CylinderSurface surface(const std::vector<int>& members, const Model& m) const {
    CylinderSurface s;
    s.axis = m.d;
    s.radius = m.radius;
    s.convex = m.side > 0;
    double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    for (int f : members) {
      s.triangles.insert(s.triangles.end(), facet(f).triangles.begin(), facet(f).triangles.end());
      for (int v : facet(f).vertices) {
        const double t = (vertex(v) - m.origin).dot(m.d);
        t_min = std::min(t_min, t);
        t_max = std::max(t_max, t);
      }
    }
    std::sort(s.triangles.begin(), s.triangles.end());
    const double t_mid = 0.5 * (t_min + t_max);
    s.axis_point = m.origin + m.centre.x() * m.e1 + m.centre.y() * m.e2 + t_mid * m.d;
    s.axis_min = t_min - t_mid;
    s.axis_max = t_max - t_mid;
    return s;
  }

  const geometry::Mesh& mesh_;
  const Facets& facets_;
  double sin_tilt_, cos_tol_;
  std::vector<char> in_scope_;  ///< per facet: seeds and scoped growth only here
  bool truncated_ = false;      ///< a scoped growth of the current candidate met a fitting facet beyond the scope
  bool undecided_ = false;      ///< the last scoped attempt needs judging over the whole part
  std::vector<bool> assigned_;
  std::vector<bool> failed_;  ///< per facet: member of a grown region that made no cylinder
  VisitStamps visits_;
};

// ---- cones -------------------------------------------------------------------------------------

/// Half-angles read as cones (analyse_surface): below, a drafted bore is a cylinder's tilt noise;
/// above, a plane's.
constexpr double kMinHalfAngle = 1.0 * kDegree;
constexpr double kMaxHalfAngle = 89.0 * kDegree;
/// Facet planes that (nearly) share a line, as a cylinder's do, fix no apex: the smallest
/// eigenvalue of sum n n^T below this fraction of the largest. Three adjacent facets of a 96-gon
/// cone at 80 degrees give about 1e-5.
constexpr double kApexRank = 1e-8;

/// Facets a cone needs. Any three planes meet at a point, so three facets fit some cone: a flat
/// cone's cap, meeting its side at a few degrees, with two side facets fits one whose apex lies in
/// the cap's plane; a fourth facet is the first test.
constexpr std::size_t kMinConeFacets = 4;

/// A cone hypothesis: apex, unit axis d (towards the surface) with a basis (e1, e2) across it.
struct ConeModel {
  Vec3 apex = Vec3::Zero(), d = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  double half_angle = 0.0;
  int side = 1;  ///< +1 convex (solid inside), -1 concave

  void set_axis(const Vec3& axis) {
    d = axis.normalized();
    std::tie(e1, e2) = perpendicular_basis(d);
  }
  [[nodiscard]] double axial(const Vec3& p) const { return (p - apex).dot(d); }
  [[nodiscard]] Vec2 across(const Vec3& p) const { return {(p - apex).dot(e1), (p - apex).dot(e2)}; }
};

/// Seeds and growth of the cone search over the whole part (see analyse_surface).
class ConeFinder {
 public:
  /// `in_scope`: per facet, whether a seed may use it (all, or the facets near another part).
  ConeFinder(const geometry::Mesh& mesh, const Facets& facets, const std::vector<char>& in_scope)
      : mesh_(mesh), facets_(facets), in_scope_(in_scope), assigned_(facets.facets.size(), false),
        failed_(facets.facets.size(), false), visits_(facets.facets.size()) {}

  std::vector<ConeSurface> run() {
    std::vector<ConeSurface> out;
    for (const auto& [a, b] : facets_.curved_joints) {
      if (!(in_scope_[static_cast<std::size_t>(a)] || in_scope_[static_cast<std::size_t>(b)]) || !seedable(a, b)) continue;
      const auto found = attempt(a, b);
      if (!found) continue;
      for (int f : found->first) assigned_[static_cast<std::size_t>(f)] = true;
      out.push_back(surface(found->first, found->second));
    }
    return out;
  }

  /// Per facet: whether a cone took it.
  [[nodiscard]] const std::vector<bool>& assigned() const { return assigned_; }

 private:
  using Found = std::optional<std::pair<std::vector<int>, ConeModel>>;

  [[nodiscard]] const Facet& facet(int f) const { return facets_.facets[static_cast<std::size_t>(f)]; }
  [[nodiscard]] const Vec3& vertex(int v) const { return mesh_.vertices[static_cast<std::size_t>(v)]; }
  [[nodiscard]] Vec3 centre_of(int f) const {
    Vec3 c = Vec3::Zero();
    for (int v : facet(f).vertices) c += vertex(v);
    return c / static_cast<double>(facet(f).vertices.size());
  }

  [[nodiscard]] bool seedable(int a, int b) const {
    if (assigned_[static_cast<std::size_t>(a)] || assigned_[static_cast<std::size_t>(b)]) return false;
    return !(failed_[static_cast<std::size_t>(a)] && failed_[static_cast<std::size_t>(b)]);
  }

  /// The cone through the joint (a, b) and a third facet curved-joined to b or a, or nullopt.
  [[nodiscard]] Found attempt(int a, int b) {
    std::vector<int> thirds;
    for (int f : {b, a})
      for (int c : facets_.curved_neighbours[static_cast<std::size_t>(f)])
        if (c != a && c != b && !assigned_[static_cast<std::size_t>(c)] &&
            std::find(thirds.begin(), thirds.end(), c) == thirds.end())
          thirds.push_back(c);
    for (int c : thirds) {
      const std::vector<int> seeds = {a, b, c};
      auto model = fitted(seeds);
      if (!model || !std::all_of(seeds.begin(), seeds.end(), [&](int f) { return fits(f, *model); })) continue;
      std::vector<int> grown = grow(seeds, *model);
      bool ok = true;
      for (int pass = 0; pass < 2 && ok; ++pass) {  // refit on the grown facets, grow again
        model = fitted(grown);
        ok = model.has_value();
        if (ok) grown = grow(seeds, *model);
      }
      if (ok && grown.size() >= kMinConeFacets) return std::pair{std::move(grown), *model};
      for (int f : grown) failed_[static_cast<std::size_t>(f)] = true;
    }
    return std::nullopt;
  }

  /// Apex, axis, half-angle and side fitted to `members`' facets (see analyse_surface), or nullopt
  /// when their planes fix no apex, their normals lie in no plane or the half-angle is out of range.
  [[nodiscard]] std::optional<ConeModel> fitted(const std::vector<int>& members) const {
    Eigen::Matrix3d planes = Eigen::Matrix3d::Zero();
    Vec3 rhs = Vec3::Zero(), mean_normal = Vec3::Zero();
    for (int f : members) {
      const Eigen::Matrix3d nn = facet(f).normal * facet(f).normal.transpose();
      planes += nn;
      rhs += nn * centre_of(f);
      mean_normal += facet(f).normal;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> apex_eigen(planes);
    if (apex_eigen.info() != Eigen::Success || !(apex_eigen.eigenvalues()[0] > kApexRank * apex_eigen.eigenvalues()[2]))
      return std::nullopt;
    ConeModel m;
    m.apex = apex_eigen.eigenvectors() * apex_eigen.eigenvalues().cwiseInverse().asDiagonal() *
             apex_eigen.eigenvectors().transpose() * rhs;
    mean_normal /= static_cast<double>(members.size());
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (int f : members) spread += (facet(f).normal - mean_normal) * (facet(f).normal - mean_normal).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axis_eigen(spread);
    if (axis_eigen.info() != Eigen::Success || !(axis_eigen.eigenvalues()[0] <= 1e-3 * axis_eigen.eigenvalues()[1]))
      return std::nullopt;
    m.set_axis(axis_eigen.eigenvectors().col(0));
    double towards = 0.0, facing = 0.0, angle = 0.0;
    for (int f : members) towards += m.axial(centre_of(f));
    if (towards < 0.0) m.set_axis(-m.d);
    for (int f : members) {
      double rim = 0.0;  // the facet's largest atan(rho / t): its vertices on the cone
      for (int v : facet(f).vertices) {
        const double t = m.axial(vertex(v)), rho = m.across(vertex(v)).norm();
        if (rho > 0.0) rim = std::max(rim, std::atan2(rho, t));
      }
      angle += rim;
      const Vec3 c = centre_of(f);
      facing += facet(f).normal.dot(c - m.apex - m.axial(c) * m.d);
    }
    m.half_angle = angle / static_cast<double>(members.size());
    m.side = facing > 0.0 ? 1 : -1;
    if (!(m.half_angle >= kMinHalfAngle && m.half_angle <= kMaxHalfAngle)) return std::nullopt;
    return m;
  }

  /// Whether facet f lies on the model's cone (see analyse_surface).
  [[nodiscard]] bool fits(int f, const ConeModel& m) const {
    const Facet& fa = facet(f);
    const double tan_half = std::tan(m.half_angle);
    double t_max = 0.0;
    for (int v : fa.vertices) t_max = std::max(t_max, m.axial(vertex(v)));
    const double tol = kOnCircle * t_max * tan_half;
    if (!(tol > 0.0) || std::abs(fa.normal.dot(m.apex - vertex(fa.vertices.front()))) > tol) return false;
    std::vector<double>& angles = angles_;
    angles.clear();
    for (int v : fa.vertices) {
      const double t = m.axial(vertex(v));
      const Vec2 q = m.across(vertex(v));
      const double rho = q.norm(), cone = t * tan_half;
      if (t < -tol || rho > cone + tol || rho < cone * std::cos(0.5 * kMaxFacetAngle) - tol) return false;
      if (rho > tol) angles.push_back(angle_of(q));
    }
    if (angles.size() < 2) return false;
    std::sort(angles.begin(), angles.end());
    double largest_gap = angles.front() + kTwoPi - angles.back();
    for (std::size_t i = 1; i < angles.size(); ++i) largest_gap = std::max(largest_gap, angles[i] - angles[i - 1]);
    const double span = kTwoPi - largest_gap;
    if (span > kMaxFacetAngle) return false;
    // The facet is the tangent plane of the cone inscribed through its chord, whose half-angle is
    // atan(tan(half) cos(span / 2)): its normal leans that far from the radial plane (towards the
    // apex for a convex cone), within the cylinders' tilt bound. A cap meeting a flat cone at a few
    // degrees fits the planes of a seed, not this.
    const double leaning = std::asin(std::clamp(-m.side * fa.normal.dot(m.d), -1.0, 1.0));
    if (std::abs(leaning - std::atan(tan_half * std::cos(0.5 * span))) > kMaxTilt) return false;
    const Vec3 c = centre_of(f);
    const Vec3 radial = c - m.apex - m.axial(c) * m.d;
    return (fa.normal.dot(radial) > 0.0 ? 1 : -1) == m.side;
  }

  /// Breadth-first growth over curved joints from the seeds that fit, keeping facets that fit.
  [[nodiscard]] std::vector<int> grow(const std::vector<int>& seeds, const ConeModel& m) {
    std::vector<int> members;
    visits_.next();
    auto visited = [&](int f) { return visits_.visited(f); };
    std::deque<int> queue;
    for (int s : seeds)
      if (!visited(s) && fits(s, m)) queue.push_back(s);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      members.push_back(f);
      for (int g : facets_.curved_neighbours[static_cast<std::size_t>(f)])
        if (!assigned_[static_cast<std::size_t>(g)] && !visited(g) && fits(g, m)) queue.push_back(g);
    }
    std::sort(members.begin(), members.end());
    return members;
  }

  [[nodiscard]] ConeSurface surface(const std::vector<int>& members, const ConeModel& m) const {
    ConeSurface s;
    s.apex = m.apex;
    s.axis = m.d;
    s.half_angle = m.half_angle;
    s.convex = m.side > 0;
    s.axis_min = std::numeric_limits<double>::infinity();
    s.axis_max = -s.axis_min;
    for (int f : members) {
      s.triangles.insert(s.triangles.end(), facet(f).triangles.begin(), facet(f).triangles.end());
      for (int v : facet(f).vertices) {
        s.axis_min = std::min(s.axis_min, std::max(0.0, m.axial(vertex(v))));
        s.axis_max = std::max(s.axis_max, m.axial(vertex(v)));
      }
    }
    std::sort(s.triangles.begin(), s.triangles.end());
    return s;
  }

  const geometry::Mesh& mesh_;
  const Facets& facets_;
  const std::vector<char>& in_scope_;
  std::vector<bool> assigned_;
  std::vector<bool> failed_;          ///< per facet: member of a grown region that made no cone
  mutable std::vector<double> angles_;  ///< fits()' scratch: one allocation per search, not per test
  VisitStamps visits_;
};

/// A frame about an axis for angles and axial coordinates.
struct AxisFrame {
  Vec3 point, d, e1, e2;
  [[nodiscard]] double axial(const Vec3& p) const { return (p - point).dot(d); }
  /// Angle in [0, 2 pi), or nullopt on the axis.
  [[nodiscard]] std::optional<double> angle(const Vec3& p) const {
    const Vec3 q = p - point;
    const double x = q.dot(e1), y = q.dot(e2);
    if (x == 0.0 && y == 0.0) return std::nullopt;
    const double a = std::atan2(y, x);
    return a < 0 ? a + kTwoPi : a;
  }
};

/// Union of the angular spans of the surface's triangles that overlap [lo, hi] axially.
Intervals angular_cover(const CylinderSurface& s, const geometry::Mesh& mesh, const AxisFrame& frame, double lo,
                        double hi) {
  Intervals pieces;
  const double slack = 1e-9 * (hi - lo);
  for (int t : s.triangles) {
    std::array<double, 3> angles{};
    double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = mesh.corner(static_cast<std::size_t>(t), c);
      const auto a = frame.angle(p);
      if (!a) ok = false;
      angles[static_cast<std::size_t>(c)] = a.value_or(0.0);
      t_lo = std::min(t_lo, frame.axial(p));
      t_hi = std::max(t_hi, frame.axial(p));
    }
    if (!ok || t_hi <= lo + slack || t_lo >= hi - slack) continue;
    std::sort(angles.begin(), angles.end());
    // The triangle covers the circle except its largest angular gap.
    const std::array<double, 3> gaps = {angles[1] - angles[0], angles[2] - angles[1], angles[0] + kTwoPi - angles[2]};
    const auto largest = static_cast<std::size_t>(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
    const double begin = angles[(largest + 1) % 3], span = kTwoPi - gaps[largest];
    if (span > std::numbers::pi) continue;  // not a facet of this surface
    if (begin + span <= kTwoPi) {
      pieces.emplace_back(begin, begin + span);
    } else {
      pieces.emplace_back(begin, kTwoPi);
      pieces.emplace_back(0.0, begin + span - kTwoPi);
    }
  }
  return merged_intervals(std::move(pieces));
}

std::vector<double> sample_angles(const Intervals& cover, bool full) {
  std::vector<double> angles;
  if (full) {
    const int n = static_cast<int>(std::ceil(kTwoPi / kSampleStep));
    for (int i = 0; i < n; ++i) angles.push_back(kTwoPi * i / n);
    return angles;
  }
  Intervals arcs = cover;
  if (arcs.size() > 1 && arcs.front().first <= 1e-9 && arcs.back().second >= kTwoPi - 1e-9) {
    arcs.front().first = arcs.back().first - kTwoPi;  // one arc across angle 0, sampled symmetrically
    arcs.pop_back();
  }
  for (const auto& [lo, hi] : arcs) {
    const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / kSampleStep)));
    for (int i = 0; i <= n; ++i) angles.push_back(lo + (hi - lo) * i / n);
  }
  return angles;
}

/// Drops the triangles of `surfaces` marked in `taken`, and the surfaces left with less than half
/// of theirs.
template <class Surface>
void cede_triangles(std::vector<Surface>& surfaces, const std::vector<char>& taken) {
  std::vector<Surface> kept;
  for (Surface& s : surfaces) {
    const std::size_t before = s.triangles.size();
    std::erase_if(s.triangles, [&](int t) { return taken[static_cast<std::size_t>(t)] != 0; });
    if (2 * s.triangles.size() >= before) kept.push_back(std::move(s));
  }
  surfaces = std::move(kept);
}

/// The plain cylinders and the helical threads (relations/threads.hpp) of a part. Thread candidates
/// are the triangles of small facets (at most 2 % of the part's area: large flat faces, a nut's
/// hex sides, are no thread); a thread takes its triangles, so a crest or root strip read as a
/// thin cylinder (or a flank read as a short cone, from `cones`) goes to the thread, and a cylinder
/// or cone left with less than half its triangles is dropped.
std::vector<CylinderSurface> with_threads(std::vector<CylinderSurface> cylinders, std::vector<ConeSurface>& cones,
                                          const geometry::Mesh& mesh, const MeshSurface& surface, const Facets& facets) {
  double total = 0.0;
  for (double a : surface.areas) total += a;
  std::vector<char> candidate(mesh.triangles.size(), 0);
  for (const Facet& f : facets.facets)
    if (f.area <= 0.02 * total)
      for (int t : f.triangles) candidate[static_cast<std::size_t>(t)] = 1;
  std::vector<CylinderSurface> threads = helical_surfaces(mesh, surface.normals, surface.areas, candidate);
  if (threads.empty()) return cylinders;
  std::vector<char> in_thread(mesh.triangles.size(), 0);
  for (const CylinderSurface& s : threads)
    for (int t : s.triangles) in_thread[static_cast<std::size_t>(t)] = 1;
  cede_triangles(cylinders, in_thread);
  cede_triangles(cones, in_thread);
  cylinders.insert(cylinders.end(), std::make_move_iterator(threads.begin()), std::make_move_iterator(threads.end()));
  return cylinders;
}

/// Per facet: whether one of its triangles' bounding boxes meets one of `near` (all when nullptr).
std::vector<char> facets_near(const geometry::Mesh& mesh, const Facets& facets,
                              const std::vector<Eigen::AlignedBox3d>* near) {
  std::vector<char> out(facets.facets.size(), near ? 0 : 1);
  if (!near) return out;
  for (std::size_t f = 0; f < facets.facets.size(); ++f)
    for (int t : facets.facets[f].triangles) {
      Eigen::AlignedBox3d box(mesh.corner(static_cast<std::size_t>(t), 0));
      box.extend(mesh.corner(static_cast<std::size_t>(t), 1));
      box.extend(mesh.corner(static_cast<std::size_t>(t), 2));
      if (std::any_of(near->begin(), near->end(), [&](const Eigen::AlignedBox3d& b) { return b.intersects(box); })) {
        out[f] = 1;
        break;
      }
    }
  return out;
}

MeshSurface analysed(const geometry::Mesh& mesh, double parallel_angle_deg,
                     const std::vector<Eigen::AlignedBox3d>* near) {
  MeshSurface out;
  const std::size_t n = mesh.triangles.size();
  out.normals.assign(n, Vec3::Zero());
  out.areas.assign(n, 0.0);
  out.cylinder_of.assign(n, -1);
  const double diagonal = geometry::bounding_box(mesh).diagonal().norm();
  const double min_area = 1e-12 * diagonal * diagonal;
  for (std::size_t t = 0; t < n; ++t) {
    const Vec3 scaled = geometry::triangle_normal_scaled(mesh, t);
    out.areas[t] = 0.5 * scaled.norm();
    if (out.areas[t] > min_area) out.normals[t] = scaled.normalized();
  }
  out.welded = welded_ids(mesh);
  const Facets facets = build_facets(mesh, out.welded, out.normals, out.areas);
  out.facet_of.assign(n, -1);
  for (std::size_t f = 0; f < facets.facets.size(); ++f)
    for (int t : facets.facets[f].triangles) out.facet_of[static_cast<std::size_t>(t)] = static_cast<int>(f);
  std::vector<char> scope = facets_near(mesh, facets, near);
  ConeFinder cones(mesh, facets, scope);
  out.cones = cones.run();
  CylinderFinder finder(mesh, facets, parallel_angle_deg * kDegree, std::move(scope), cones.assigned());
  out.cylinders = with_threads(finder.run(), out.cones, mesh, out, facets);
  for (std::size_t c = 0; c < out.cylinders.size(); ++c)
    for (int t : out.cylinders[c].triangles) out.cylinder_of[static_cast<std::size_t>(t)] = static_cast<int>(c);
  out.cone_of.assign(n, -1);
  for (std::size_t c = 0; c < out.cones.size(); ++c)
    for (int t : out.cones[c].triangles) out.cone_of[static_cast<std::size_t>(t)] = static_cast<int>(c);
  return out;
}

}  // namespace

MeshSurface analyse_surface(const geometry::Mesh& mesh, double parallel_angle_deg) {
  return analysed(mesh, parallel_angle_deg, nullptr);
}

MeshSurface analyse_surface_near(const geometry::Mesh& mesh, const std::vector<Eigen::AlignedBox3d>& near,
                                 double parallel_angle_deg) {
  return analysed(mesh, parallel_angle_deg, &near);
}

std::optional<Patch> cylinder_contact(const CylinderSurface& reference, const geometry::Mesh& reference_mesh,
                                      const CylinderSurface& moving, const geometry::Mesh& moving_mesh, double eps,
                                      double parallel_angle_deg) {
  if (reference.convex == moving.convex) return std::nullopt;
  const bool moving_is_shaft = moving.convex;
  const CylinderSurface& hole = moving_is_shaft ? reference : moving;
  const CylinderSurface& shaft = moving_is_shaft ? moving : reference;
  const geometry::Mesh& hole_mesh = moving_is_shaft ? reference_mesh : moving_mesh;
  const geometry::Mesh& shaft_mesh = moving_is_shaft ? moving_mesh : reference_mesh;

  const double cos_axes = hole.axis.dot(shaft.axis);
  if (std::abs(cos_axes) < std::cos(parallel_angle_deg * kDegree)) return std::nullopt;
  const auto thread = threaded_engagement(hole, shaft, eps);
  if (!thread) return std::nullopt;
  const double axis_tolerance = *thread && (hole.lead != 0.0 || shaft.lead != 0.0)
                                    ? std::max(eps, 0.25 * std::max(hole.depth, shaft.depth))
                                    : eps;

  AxisFrame frame{hole.axis_point, hole.axis, Vec3::Zero(), Vec3::Zero()};
  std::tie(frame.e1, frame.e2) = perpendicular_basis(hole.axis);
  const double shaft_centre = frame.axial(shaft.axis_point);
  const double s0 = shaft_centre + (cos_axes > 0 ? shaft.axis_min : -shaft.axis_max);
  const double s1 = shaft_centre + (cos_axes > 0 ? shaft.axis_max : -shaft.axis_min);
  const double lo = std::max(hole.axis_min, s0), hi = std::min(hole.axis_max, s1);
  if (!(hi > lo)) return std::nullopt;

  // The shaft's axis must stay within eps of the hole's over the common length.
  for (double t : {lo, hi}) {
    const Vec3 on_shaft_axis = shaft.axis_point + shaft.axis * ((t - shaft_centre) / cos_axes);
    const Vec3 offset = on_shaft_axis - frame.point;
    if ((offset - offset.dot(frame.d) * frame.d).norm() > axis_tolerance) return std::nullopt;
  }

  const Intervals cover = intersected(angular_cover(hole, hole_mesh, frame, lo, hi),
                                      angular_cover(shaft, shaft_mesh, frame, lo, hi));
  double extent = measure(cover);
  if (!(extent > 1e-9)) return std::nullopt;
  const bool full = extent >= kTwoPi - 1e-7;
  if (full) extent = kTwoPi;

  Patch patch;
  patch.kind = Patch::Kind::cylinder;
  patch.axis = frame.d;
  patch.axis_point = frame.point + frame.d * (0.5 * (lo + hi));
  patch.axis_min = -0.5 * (hi - lo);
  patch.axis_max = 0.5 * (hi - lo);
  patch.radius = 0.5 * (hole.radius + shaft.radius);
  patch.moving_is_shaft = moving_is_shaft;
  patch.angular_extent = extent;
  patch.thread = *thread;
  if (patch.thread) {
    patch.thread_min = std::min(hole.axis_min, s0) - 0.5 * (lo + hi);
    patch.thread_max = std::max(hole.axis_max, s1) - 0.5 * (lo + hi);
  }
  patch.area = extent * patch.radius * (hi - lo);
  for (double t : {patch.axis_min, patch.axis_max})
    for (double a : sample_angles(cover, full))
      patch.points.push_back(patch.axis_point + t * frame.d +
                             patch.radius * (std::cos(a) * frame.e1 + std::sin(a) * frame.e2));
  return patch;
}

std::optional<bool> threaded_engagement(const CylinderSurface& hole, const CylinderSurface& shaft, double eps) {
  const double gap = hole.radius - shaft.radius;  // negative: the shaft overlaps the hole's part
  if (hole.lead != 0.0 || shaft.lead != 0.0) {
    // Modelled threads: both helical with the same lead and hand, or one helical and the other a
    // plain cylinder within its thread (a cosmetic nut on a modelled bolt); pitch radii agree
    // within half a thread depth.
    if (hole.lead != 0.0 && shaft.lead != 0.0 &&
        (hole.lead * shaft.lead < 0.0 || std::abs(hole.lead - shaft.lead) > kLeadTolerance * std::abs(shaft.lead)))
      return std::nullopt;
    if (std::abs(gap) > 0.5 * std::max(hole.depth, shaft.depth) + eps) return std::nullopt;
    return true;
  }
  if (std::abs(gap) <= eps) return false;
  if (-gap > eps && -gap <= kThreadDepth * shaft.radius) return true;  // cosmetic thread (SPEC 3)
  return std::nullopt;
}

bool thread_explains(const std::vector<Patch>& patches, double depth, double eps) {
  return std::any_of(patches.begin(), patches.end(), [&](const Patch& p) {
    return p.kind == Patch::Kind::cylinder && p.thread && depth <= kThreadDepth * p.radius + eps;
  });
}

double distance_to_cylinder_band(const Patch& cylinder, const Eigen::Vector3d& p) {
  const Vec3 q = p - cylinder.axis_point;
  const double t = q.dot(cylinder.axis);
  const double rho = (q - t * cylinder.axis).norm();
  const double outside = std::max({0.0, cylinder.axis_min - t, t - cylinder.axis_max});
  return std::hypot(rho - cylinder.radius, outside);
}

}  // namespace asmplan::relations
