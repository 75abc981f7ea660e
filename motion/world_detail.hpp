#pragma once
/// Internals shared by the collision world's translation units (collision_world.cpp: collision
/// and translation sweeps; proximity.cpp: distances, contacts, rigid sweeps). Not a public header.
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <vector>

#include "geometry/ray_scene.hpp"
#include "motion/collision_world.hpp"
#include "motion/edge_sweep.hpp"
#include "motion/shape.hpp"
#include "motion/triangle_index.hpp"

namespace asmplan::motion::detail {

/// Probe depths as fractions of eps_c (collision_world.hpp): collision probes, sweep probes.
constexpr double kCollisionDepth = 0.5;
constexpr double kSweepDepth = 0.25;

/// The axis-aligned box, in frame G, that holds `box` given in frame F.
Eigen::AlignedBox3d transform_box(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& T_GF);
/// `box` grown by `margin` on every side.
Eigen::AlignedBox3d grown(const Eigen::AlignedBox3d& box, double margin);
/// Distance between two boxes (0 when they overlap); inline: the inner loops of the distance
/// queries test one per triangle pair.
inline double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  if (a.isEmpty() || b.isEmpty()) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d gap = (b.min() - a.max()).cwiseMax(a.min() - b.max()).cwiseMax(0.0);
  return gap.norm();
}

/// A skeleton vertex's probe at depth r, mapped by T.
inline Eigen::Vector3d probe(const Shape::SkeletonVertex& v, double r, const Eigen::Isometry3d& T) {
  return T * (v.p + r * v.offset);
}

/// A link placed in the world for one query.
struct PlacedLink {
  const Shape* shape = nullptr;
  Eigen::Isometry3d T_WL = Eigen::Isometry3d::Identity();
  Eigen::AlignedBox3d box_W;
  const TriangleIndex* index = nullptr;  ///< set by the distance queries (proximity.cpp)
};

/// A triangle pair within eps_c, before the contact rule picks the pairs to report.
struct ContactCandidate {
  ContactPair pair;
  double facing = 0.0;  ///< dot product of the two triangles' normals (-1: opposed)
  int moving_triangle = -1, fixed_triangle = -1;
};

/// A triangle pair of the contact query left by the box and plane bounds, in the static body's
/// frame S, before its exact distance (proximity.cpp).
struct PendingPair {
  Feature moving, fixed;
  const IndexedTriangle* m = nullptr;  ///< the moving triangle (its link's frame)
  const IndexedTriangle* f = nullptr;  ///< the static triangle
  double facing = 0.0;  ///< dot product of the two normals
  double bound = 0.0;   ///< a lower bound of the exact distance, mm
};

/// Per-thread buffers of the queries, so that queries allocate nothing once they have grown.
struct Scratch {
  std::vector<PlacedLink> links;
  std::vector<geometry::Ray> rays;
  std::vector<geometry::RayHit> hits;
  std::vector<Segment> moving, fixed;
  EdgeSweep edges;
  std::vector<const IndexedTriangle*> near_triangles;
  std::vector<PendingPair> pending;
  std::vector<ContactCandidate> candidates;
};
Scratch& scratch();

/// The body's links at T_WB, with their world boxes, into `out`.
void place_links(const MovingBody& body, const Eigen::Isometry3d& T_WB, std::vector<PlacedLink>& out);

/// Whether a probe edge at depth r of either shape meets the other's interior (collision_world.hpp).
bool probes_meet(const PlacedLink& link, const StaticBody& body, double r, Scratch& s);

/** The distance, below `cap` (else cap), from the probe edges at depth r of `from` to the
 *  surface of `into` (its triangles in `into_index`); T_IF maps from's frame into into's. Exact
 *  (segment-triangle in double). */
double probe_distance(const Shape& from, const TriangleIndex& into_index, const Shape& into,
                      const Eigen::Isometry3d& T_IF, double r, double cap);

}  // namespace asmplan::motion::detail
