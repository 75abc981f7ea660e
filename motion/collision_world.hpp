#pragma once
/// The collision world of SPEC 5.4: a moving body (tool links plus the held part, rigidly
/// attached in the body frame B) against a static scene (table, fixture, trays, the parts
/// present), on Embree (one RayScene per Shape) with the narrow phase in double.
///
/// Penetration. For a pose, M is the largest depth of a skeleton point (a feature edge or vertex,
/// shape.hpp) of one body inside the other, over every (link, static body) pair; touching bodies
/// (interiors disjoint) have M = 0. Every query probes the skeleton offset inward by a depth r
/// (probe p + r o, shape.hpp), which lies r behind every face at p, so a body touching another
/// never reaches it, and at most kMaxOffsetScale r from p, so a skeleton point deeper than that
/// always brings its probe inside.
///
/// Guarantees (eps_c = eps_c(); float: Embree only culls and proposes the first triangle, every
/// distance, t and normal is recomputed in double, RayScene's accuracy bound of about 1e-6 of the
/// scene's size is far below every probe depth used here):
///  - colliding(): true whenever M > eps_c; false whenever the bodies touch or are apart; either
///    answer for 0 < M <= eps_c. Probes at depth eps_c / 2: per skeleton edge one ray from probe
///    to probe and on to the other body's box, which crosses its surface (t <= 1) or first leaves
///    it (the edge is inside).
///  - first_contact() along a translation: exact in one batched query, the first t at which a
///    probe at depth eps_c / 4 meets the other body: rays from both bodies' probes along +-the
///    translation (vertex-face) and, in double, every crossing of a probe edge with a skeleton
///    edge of the other body in the plane normal to the translation (edge-edge). So no pose
///    before t has M > eps_c / 2 (a swept contact is never skipped), and at t the surfaces are
///    within eps_c / 2 (in contact). t_stop backs off eps_c / 8 along the translation: the pose
///    to stop at, in contact and, for a feature approached at angle a to its surface,
///    (eps_c / 8) sin a clear of the probes, so a later sweep sliding along that contact does not
///    report it again. @pre at the start no probe at depth eps_c / 4 is inside the other body
///    (true when the start touches, is free, or is a t_stop pose); otherwise the answer is
///    conservative (t may be 0 or early).
///  - first_contact() along a rigid motion T0 -> T1 (position linear, orientation by slerp):
///    conservative advancement on exact clearance: a step never moves any point of the body
///    farther than the clearance at its start, so the reported t is no later than the first
///    contact; it is the first step whose clearance is below eps_c / 4 (or t of the translation
///    sweep when the rotation is zero). t_stop is the previous step.
///  - contacts(): every pair of triangles within eps_c (exact distance), grouped by feature pair.
///  - clearance(): the exact distance between the surfaces (0 when they cross), capped.
///
/// Cost: no allocation per query once the calling thread's scratch buffers have grown and the
/// distance queries' triangle hierarchies are built (on first use, once per world and shape,
/// motion/triangle_index.hpp). All queries are const and safe from many threads; build worlds
/// per task (shapes are shared, a world is a list of shapes and poses).
#include <Eigen/Geometry>
#include <compare>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "motion/shape.hpp"

namespace asmplan::motion {

namespace detail {
class WorldIndex;
}

/// A body of the static scene: its shape placed by T_WS (shape frame S in world W).
struct StaticBody {
  ShapePtr shape;
  Eigen::Isometry3d T_WS = Eigen::Isometry3d::Identity();
};

/// A link of the moving body: its shape placed by T_BL in the body frame B.
struct Link {
  ShapePtr shape;
  Eigen::Isometry3d T_BL = Eigen::Isometry3d::Identity();
};

/// The moving body: tool links and the held part, rigid in B. Links never collide with each other.
struct MovingBody {
  std::vector<Link> links;
  /// Largest distance of any link vertex from B's origin: the lever arm of rotations, mm.
  [[nodiscard]] double radius() const;
};

/// A surface of a link (body = link index) or of a static body (body = index in the world).
struct Feature {
  int body = -1;
  SurfaceId surface;
  auto operator<=>(const Feature&) const = default;
};

/// A contact at a pose: a moving and a static feature within eps_c of each other.
struct ContactPair {
  Feature moving;
  Feature fixed;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< W, on the static feature, where they are closest
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< W, unit, the static surface's outward normal there
  double distance = 0.0;                             ///< between the two features' closest triangles, mm
};

/// The contact state of a pose: the sorted set of its (moving, static) feature pairs (SPEC 5.4).
struct ContactState {
  std::vector<std::pair<Feature, Feature>> pairs;  ///< sorted, unique
  auto operator<=>(const ContactState&) const = default;
  [[nodiscard]] bool empty() const { return pairs.empty(); }
  [[nodiscard]] std::size_t hash() const;
};

/// A (link, static body) pair that collides.
struct CollisionPair {
  int link = -1;
  int body = -1;
  auto operator<=>(const CollisionPair&) const = default;
};

/// The result of a sweep: t in [0, 1] of the motion (1 and hit = false when nothing is met).
struct Sweep {
  bool hit = false;
  double t = 1.0;
  double t_stop = 1.0;  ///< where to stop (see the header): <= t
  int link = -1;        ///< the pair that decided t
  int body = -1;
};

/// The distance between the moving body and the static scene at a pose.
struct Clearance {
  double distance = std::numeric_limits<double>::infinity();  ///< capped at the query's max_distance
  int link = -1;  ///< the closest pair; -1 when nothing is within max_distance
  int body = -1;
};

class CollisionWorld {
 public:
  /** @param bodies the static scene, W frame; shapes non-null.
   *  @param eps_c contact tolerance, mm (SPEC 5.4: defaults to the relations tolerance).
   *  @throws std::invalid_argument for a null shape or eps_c not positive and finite. */
  CollisionWorld(std::vector<StaticBody> bodies, double eps_c);

  [[nodiscard]] double eps_c() const { return eps_c_; }
  [[nodiscard]] const std::vector<StaticBody>& bodies() const { return bodies_; }

  /// Whether the body at T_WB penetrates the scene (see the header for the guarantee).
  [[nodiscard]] bool colliding(const MovingBody& body, const Eigen::Isometry3d& T_WB) const;
  /// Every colliding (link, body) pair at T_WB, sorted (the reasons of an infeasible grasp).
  [[nodiscard]] std::vector<CollisionPair> collisions(const MovingBody& body, const Eigen::Isometry3d& T_WB) const;

  /// First contact when the body moves from T_WB by `translation` (W, mm); t in multiples of it.
  [[nodiscard]] Sweep first_contact(const MovingBody& body, const Eigen::Isometry3d& T_WB,
                                    const Eigen::Vector3d& translation) const;
  /// First contact along the rigid motion T0 -> T1 (see the header).
  [[nodiscard]] Sweep first_contact(const MovingBody& body, const Eigen::Isometry3d& T0,
                                    const Eigen::Isometry3d& T1) const;

  /** The contacts at T_WB: one entry per (moving feature, static feature) pair within eps_c,
   *  sorted by the pair, written into `out` (cleared first; reuse it to avoid allocations).
   *  Triangle pairs count when their normals are opposed within 45 degrees (faces resting on
   *  each other, a shaft in its hole); a (link, body) pair that comes within eps_c with no such
   *  pair (an edge or corner on a face) contributes its most opposed triangle pair, so a box on
   *  a table touches it with its bottom face only. */
  void contacts(const MovingBody& body, const Eigen::Isometry3d& T_WB, std::vector<ContactPair>& out) const;
  /// The feature pairs of contacts().
  [[nodiscard]] ContactState contact_state(const MovingBody& body, const Eigen::Isometry3d& T_WB) const;

  /// The distance between the surfaces at T_WB, or max_distance when larger. @pre max_distance >= 0, finite.
  [[nodiscard]] Clearance clearance(const MovingBody& body, const Eigen::Isometry3d& T_WB, double max_distance) const;

 private:
  std::vector<StaticBody> bodies_;
  std::vector<Eigen::AlignedBox3d> boxes_W_;  ///< per body, its world box
  double eps_c_;
  /// The bodies' (and the moving links') triangle hierarchies (motion/triangle_index.hpp); shared
  /// by copies of the world.
  std::shared_ptr<const detail::WorldIndex> index_;
};

}  // namespace asmplan::motion

template <>
struct std::hash<asmplan::motion::ContactState> {
  std::size_t operator()(const asmplan::motion::ContactState& s) const noexcept { return s.hash(); }
};
