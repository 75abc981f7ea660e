#pragma once
/// The broad phase of the collision world's distance queries (contacts, clearance, the rigid
/// sweep's conservative advancement; proximity.cpp): a bounding-volume hierarchy over one shape's
/// triangles in its own frame, with each triangle's corners, box and normal stored once, so a
/// query box is answered by box tests alone. It replaces a sphere query per cluster on the shape's
/// Embree scene that computed every candidate's exact point-triangle distance and then rebuilt its
/// corners and box (docs/performance.md: belief-planner actions). Not a public header.
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "motion/collision_world.hpp"
#include "motion/shape.hpp"

namespace asmplan::motion::detail {

/// A shape's triangle as the queries use it, in the shape's frame.
struct IndexedTriangle {
  std::array<Eigen::Vector3d, 3> corners;
  Eigen::AlignedBox3d box;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< Shape::normal: unit, zero when degenerate
  int triangle = -1;
};

class TriangleIndex {
 public:
  explicit TriangleIndex(const Shape& shape);

  /** Appends to `out` every triangle whose box is within `limit` of `box` (box distance), degenerate
   *  ones included: a superset of the triangles within `limit` of anything in `box`. */
  void near(const Eigen::AlignedBox3d& box, double limit, std::vector<const IndexedTriangle*>& out) const;

  /** min(best, the exact distance from segment [p0, p1] to the triangles), by closest_segment_triangle:
   *  depth first, the nearer child first, skipping nodes and triangles whose box is at least
   *  `best` from the segment's (they cannot lower it), so the value is that of the full minimum. */
  [[nodiscard]] double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double best) const;

 /// A leaf of the hierarchy: at most a few triangles, triangles()[begin, end), and their box.
  struct Leaf {
    Eigen::AlignedBox3d box;
    int begin = 0, end = 0;
  };
  [[nodiscard]] const std::vector<Leaf>& leaves() const { return leaves_; }
  [[nodiscard]] const std::vector<IndexedTriangle>& triangles() const { return triangles_; }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int begin = 0, end = 0;  ///< triangles_[begin, end) below this node
    int right = -1;          ///< second child (the first is the next node); -1 for a leaf
  };
  int build(int begin, int end);

  std::vector<IndexedTriangle> triangles_;
  std::vector<Node> nodes_;
  std::vector<Leaf> leaves_;
};

/// The indices of a world's static bodies (by body) and of the moving bodies' link shapes, each
/// built on its first distance query (worlds that only answer collision queries, as the grasp
/// checks' do, never build one); link shapes are kept alive here, so a shape's address names it
/// as long as the world lives. Thread-safe.
class WorldIndex {
 public:
  explicit WorldIndex(const std::vector<StaticBody>& bodies);
  [[nodiscard]] const TriangleIndex& body(std::size_t b) const;
  [[nodiscard]] const TriangleIndex& link(const ShapePtr& shape) const;

 private:
  std::vector<ShapePtr> body_shapes_;
  std::unique_ptr<std::once_flag[]> body_built_;
  mutable std::vector<std::unique_ptr<TriangleIndex>> bodies_;
  mutable std::mutex mutex_;
  mutable std::map<const Shape*, std::pair<ShapePtr, std::unique_ptr<TriangleIndex>>> links_;
};

}  // namespace asmplan::motion::detail
