#include "motion/triangle_index.hpp"

#include <algorithm>

#include "motion/triangle_distance.hpp"
#include "motion/world_detail.hpp"

namespace asmplan::motion::detail {

namespace {

/// Triangles per leaf: few enough that a leaf's box tests cost little more than its node's.
constexpr int kLeafSize = 8;

/// Squared box distance (0 when they overlap).
double squared_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (b.min() - a.max()).cwiseMax(a.min() - b.max()).cwiseMax(0.0).squaredNorm();
}

}  // namespace

TriangleIndex::TriangleIndex(const Shape& shape) {
  const geometry::Mesh& mesh = shape.mesh();
  triangles_.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    IndexedTriangle x{{mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)}, {}, shape.normal(static_cast<int>(t)),
                      static_cast<int>(t)};
    x.box = Eigen::AlignedBox3d(x.corners[0]);
    x.box.extend(x.corners[1]);
    x.box.extend(x.corners[2]);
    triangles_.push_back(x);
  }
  nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()));
}

/// The node over triangles_[begin, end): split at the median centre along its boxes' longest side.
int TriangleIndex::build(int begin, int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Eigen::AlignedBox3d box, centres;
  for (int i = begin; i < end; ++i) {
    box.extend(triangles_[static_cast<std::size_t>(i)].box);
    centres.extend(triangles_[static_cast<std::size_t>(i)].box.center());
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  nodes_[static_cast<std::size_t>(index)].begin = begin;
  nodes_[static_cast<std::size_t>(index)].end = end;
  if (end - begin <= kLeafSize) {
    leaves_.push_back({box, begin, end});
    return index;
  }
  Eigen::Index axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(triangles_.begin() + begin, triangles_.begin() + middle, triangles_.begin() + end,
                   [axis](const IndexedTriangle& a, const IndexedTriangle& b) {
                     return a.box.center()[axis] < b.box.center()[axis];
                   });
  build(begin, middle);
  const int right = build(middle, end);
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

void TriangleIndex::near(const Eigen::AlignedBox3d& box, double limit, std::vector<const IndexedTriangle*>& out) const {
  if (nodes_.empty() || box.isEmpty()) return;
  // Loose by a relative 1e-12, so no triangle the box distance <= limit keeps is dropped by the
  // rounding of the squares (the callers only need a superset).
  const double limit2 = limit * limit * (1.0 + 1e-12);
  std::array<int, 64> stack{};
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (squared_gap(node.box, box) > limit2) continue;
    if (node.right < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const IndexedTriangle& t = triangles_[static_cast<std::size_t>(i)];
        if (squared_gap(t.box, box) <= limit2) out.push_back(&t);
      }
      continue;
    }
    const int self = static_cast<int>(&node - nodes_.data());
    stack[top++] = node.right;
    stack[top++] = self + 1;
  }
}

double TriangleIndex::segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double best) const {
  if (nodes_.empty()) return best;
  Eigen::AlignedBox3d segment(p0);
  segment.extend(p1);
  std::array<int, 64> stack{};
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0 && best > 0.0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (box_distance(segment, node.box) >= best) continue;
    if (node.right < 0) {
      for (int i = node.begin; i < node.end && best > 0.0; ++i) {
        const IndexedTriangle& t = triangles_[static_cast<std::size_t>(i)];
        if (box_distance(segment, t.box) >= best) continue;
        best = std::min(best, closest_segment_triangle(p0, p1, t.corners[0], t.corners[1], t.corners[2]).distance);
      }
      continue;
    }
    const int first = static_cast<int>(&node - nodes_.data()) + 1;
    const int second = node.right;
    // The nearer child is popped first: it is likelier to lower best and prune the other.
    const bool swap = box_distance(segment, nodes_[static_cast<std::size_t>(second)].box) <
                      box_distance(segment, nodes_[static_cast<std::size_t>(first)].box);
    stack[top++] = swap ? first : second;
    stack[top++] = swap ? second : first;
  }
  return std::max(best, 0.0);
}

WorldIndex::WorldIndex(const std::vector<StaticBody>& bodies)
    : body_built_(std::make_unique<std::once_flag[]>(bodies.size())), bodies_(bodies.size()) {
  for (const StaticBody& b : bodies) body_shapes_.push_back(b.shape);
}

const TriangleIndex& WorldIndex::body(std::size_t b) const {
  std::call_once(body_built_[b], [&] { bodies_[b] = std::make_unique<TriangleIndex>(*body_shapes_[b]); });
  return *bodies_[b];
}

const TriangleIndex& WorldIndex::link(const ShapePtr& shape) const {
  const std::lock_guard lock(mutex_);
  auto& entry = links_[shape.get()];
  if (!entry.second) entry = {shape, std::make_unique<TriangleIndex>(*shape)};
  return *entry.second;
}

}  // namespace asmplan::motion::detail
