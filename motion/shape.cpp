#include "motion/shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <utility>

#include "relations/cylinders.hpp"

namespace asmplan::motion {

namespace {

using Eigen::Vector3d;

/// Elements per cluster: one Embree batch is worth casting, one box test per cluster is cheap.
constexpr int kClusterSize = 32;

/// Reorders items[begin, end) (by the position key(item)) into kd-tree leaves of at most
/// kClusterSize, splitting at the median of the longest side, and appends one cluster per leaf
/// with the box bound(item) accumulates.
template <typename Item, typename Key, typename Bound>
void cluster(std::vector<Item>& items, int begin, int end, const Key& key, const Bound& bound,
             std::vector<Shape::Cluster>& out) {
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d keys;
  for (int i = begin; i < end; ++i) {
    bound(items[static_cast<std::size_t>(i)], box);
    keys.extend(key(items[static_cast<std::size_t>(i)]));
  }
  if (end - begin <= kClusterSize) {
    out.push_back({begin, end, box});
    return;
  }
  Eigen::Index axis = 0;
  keys.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + middle, items.begin() + end,
                   [&](const Item& a, const Item& b) { return key(a)[axis] < key(b)[axis]; });
  cluster(items, begin, middle, key, bound, out);
  cluster(items, middle, end, key, bound, out);
}

/// Inward offset direction of a vertex from the sum of its faces' angle-weighted normals and
/// the distinct unit normals of those faces (see Shape: |o| = 1 / min cos, capped).
Vector3d inward_offset(const Vector3d& pseudonormal_sum, std::span<const Vector3d> normals) {
  const double length = pseudonormal_sum.norm();
  if (!(length > 0.0) || normals.empty()) return Vector3d::Zero();
  const Vector3d m = pseudonormal_sum / length;
  double min_cos = 1.0;
  for (const Vector3d& n : normals) min_cos = std::min(min_cos, m.dot(n));
  return -m * (1.0 / std::max(min_cos, 1.0 / Shape::kMaxOffsetScale));
}

/// The feature triangle t belongs to: its cylinder, its cone, else its flat facet.
SurfaceId surface_id(const relations::MeshSurface& analysis, std::size_t t) {
  if (analysis.cylinder_of[t] >= 0) return {SurfaceId::Kind::cylinder, analysis.cylinder_of[t]};
  if (analysis.cone_of[t] >= 0) return {SurfaceId::Kind::cone, analysis.cone_of[t]};
  return {SurfaceId::Kind::facet, analysis.facet_of[t]};
}

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32U | static_cast<std::uint32_t>(b);
}

}  // namespace

struct Shape::Impl {
  std::string name;
  geometry::Mesh mesh;
  geometry::RayScene scene;
  Eigen::AlignedBox3d box;
  double radius = 0.0;
  std::vector<SurfaceId> surfaces;
  std::vector<Vector3d> normals;
  std::vector<SkeletonVertex> vertices;
  std::vector<SkeletonEdge> edges;
  std::vector<Cluster> vertex_clusters, edge_clusters, triangle_clusters;
  std::vector<int> triangle_order;

  Impl(std::string n, geometry::Mesh m) : name(std::move(n)), mesh(std::move(m)), scene(mesh) {
    box = geometry::bounding_box(mesh);
    for (const Vector3d& v : mesh.vertices) radius = std::max(radius, v.norm());
    const relations::MeshSurface analysis = relations::analyse_surface(mesh);
    normals = analysis.normals;
    surfaces.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) surfaces[t] = surface_id(analysis, t);
    build_skeleton(analysis.welded);
    build_clusters();
  }

  void build_skeleton(const std::vector<int>& welded) {
    const std::size_t n = mesh.triangles.size();
    std::vector<Vector3d> pseudonormal(mesh.vertices.size(), Vector3d::Zero());
    std::vector<std::vector<Vector3d>> vertex_normals(mesh.vertices.size());
    struct EdgeUse {
      std::uint64_t key;
      int triangle;
    };
    std::vector<EdgeUse> uses;
    uses.reserve(3 * n);
    for (std::size_t t = 0; t < n; ++t) {
      if (normals[t].isZero()) continue;
      for (int c = 0; c < 3; ++c) {
        const auto w = static_cast<std::size_t>(welded[static_cast<std::size_t>(mesh.triangles[t][static_cast<std::size_t>(c)])]);
        const auto w1 = welded[static_cast<std::size_t>(mesh.triangles[t][static_cast<std::size_t>((c + 1) % 3)])];
        const Vector3d p = mesh.corner(t, c);
        const Vector3d u = mesh.corner(t, (c + 1) % 3) - p, v = mesh.corner(t, (c + 2) % 3) - p;
        pseudonormal[w] += std::atan2(u.cross(v).norm(), u.dot(v)) * normals[t];
        auto& list = vertex_normals[w];
        if (std::none_of(list.begin(), list.end(), [&](const Vector3d& m) { return m.dot(normals[t]) > 1.0 - 1e-12; }))
          list.push_back(normals[t]);
        uses.push_back({edge_key(static_cast<int>(w), w1), static_cast<int>(t)});
      }
    }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
      return a.key != b.key ? a.key < b.key : a.triangle < b.triangle;
    });
    std::vector<int> skeleton_index(mesh.vertices.size(), -1);
    const auto vertex_of = [&](int w) {
      auto& index = skeleton_index[static_cast<std::size_t>(w)];
      if (index < 0) {
        index = static_cast<int>(vertices.size());
        vertices.push_back({mesh.vertices[static_cast<std::size_t>(w)],
                            inward_offset(pseudonormal[static_cast<std::size_t>(w)], vertex_normals[static_cast<std::size_t>(w)])});
      }
      return index;
    };
    const double flat_cos = std::cos(kFlatEdgeAngle);
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i;
      while (j < uses.size() && uses[j].key == uses[i].key) ++j;
      const bool flat = j - i == 2 && normals[static_cast<std::size_t>(uses[i].triangle)].dot(
                                          normals[static_cast<std::size_t>(uses[i + 1].triangle)]) >= flat_cos;
      if (!flat) {
        const auto a = static_cast<int>(uses[i].key >> 32U), b = static_cast<int>(uses[i].key & 0xffffffffU);
        edges.push_back({vertex_of(a), vertex_of(b)});
      }
      i = j;
    }
  }

  void build_clusters() {
    // Reordering the vertices renumbers the edges' ends.
    std::vector<int> order(vertices.size());
    std::iota(order.begin(), order.end(), 0);
    cluster(
        order, 0, static_cast<int>(order.size()), [&](int v) { return vertices[static_cast<std::size_t>(v)].p; },
        [&](int v, Eigen::AlignedBox3d& b) { b.extend(vertices[static_cast<std::size_t>(v)].p); }, vertex_clusters);
    std::vector<int> renumbered(vertices.size());
    std::vector<SkeletonVertex> reordered;
    reordered.reserve(vertices.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      renumbered[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
      reordered.push_back(vertices[static_cast<std::size_t>(order[i])]);
    }
    vertices = std::move(reordered);
    for (SkeletonEdge& e : edges) e = {renumbered[static_cast<std::size_t>(e.a)], renumbered[static_cast<std::size_t>(e.b)]};

    const auto midpoint = [&](const SkeletonEdge& e) -> Vector3d {
      return 0.5 * (vertices[static_cast<std::size_t>(e.a)].p + vertices[static_cast<std::size_t>(e.b)].p);
    };
    cluster(
        edges, 0, static_cast<int>(edges.size()), midpoint,
        [&](const SkeletonEdge& e, Eigen::AlignedBox3d& b) {
          b.extend(vertices[static_cast<std::size_t>(e.a)].p);
          b.extend(vertices[static_cast<std::size_t>(e.b)].p);
        },
        edge_clusters);

    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (!normals[t].isZero()) triangle_order.push_back(static_cast<int>(t));
    cluster(
        triangle_order, 0, static_cast<int>(triangle_order.size()),
        [&](int t) -> Vector3d {
          const auto s = static_cast<std::size_t>(t);
          return (mesh.corner(s, 0) + mesh.corner(s, 1) + mesh.corner(s, 2)) / 3.0;
        },
        [&](int t, Eigen::AlignedBox3d& b) {
          for (int c = 0; c < 3; ++c) b.extend(mesh.corner(static_cast<std::size_t>(t), c));
        },
        triangle_clusters);
  }
};

Shape::Shape(std::string name, geometry::Mesh mesh) : impl_(std::make_unique<Impl>(std::move(name), std::move(mesh))) {}
Shape::~Shape() = default;

const std::string& Shape::name() const { return impl_->name; }
const geometry::Mesh& Shape::mesh() const { return impl_->mesh; }
const geometry::RayScene& Shape::scene() const { return impl_->scene; }
const Eigen::AlignedBox3d& Shape::bounds() const { return impl_->box; }
double Shape::radius_about_origin() const { return impl_->radius; }
SurfaceId Shape::surface(int triangle) const { return impl_->surfaces[static_cast<std::size_t>(triangle)]; }
const Eigen::Vector3d& Shape::normal(int triangle) const { return impl_->normals[static_cast<std::size_t>(triangle)]; }
const std::vector<Shape::SkeletonVertex>& Shape::skeleton_vertices() const { return impl_->vertices; }
const std::vector<Shape::SkeletonEdge>& Shape::skeleton_edges() const { return impl_->edges; }
const std::vector<Shape::Cluster>& Shape::vertex_clusters() const { return impl_->vertex_clusters; }
const std::vector<Shape::Cluster>& Shape::edge_clusters() const { return impl_->edge_clusters; }
const std::vector<Shape::Cluster>& Shape::triangle_clusters() const { return impl_->triangle_clusters; }
const std::vector<int>& Shape::triangle_order() const { return impl_->triangle_order; }

ShapePtr make_shape(std::string name, geometry::Mesh mesh) {
  return std::make_shared<const Shape>(std::move(name), std::move(mesh));
}

}  // namespace asmplan::motion
