#pragma once
/// Grasps (SPEC 5.2): two-finger antipodal candidates and screwdriver poses of a part, their
/// quality, and their feasibility in a context (the part in its tray; at its assembled pose in a
/// subassembly held by the fixture) with the reason when infeasible.
///
/// Frames: A the part's mesh frame (the product's assembled frame), G the tool's TCP frame
/// (motion/tools.hpp); a grasp is T_AG, so in a context where the part is at T_WA the tool is at
/// T_WG = T_WA T_AG.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "motion/collision_world.hpp"
#include "motion/ik.hpp"
#include "motion/tools.hpp"

namespace asmplan::motion {

enum class Tool { gripper, screwdriver };
const char* to_string(Tool tool);
/// The tool of a part's task label (SPEC 2, 5.2): screws, bolts and nuts take the screwdriver.
Tool tool_for(geometry::TaskLabel label);

struct GraspOptions {
  double min_spacing = 5.0;  ///< mm between surface samples at least (SPEC 5.2)
  /// Samples aimed at per part: the spacing grows past min_spacing to sqrt(area / target) on
  /// large parts, so every part gets about as many contact axes.
  int target_samples = 192;
  /// mm: the contact rings nearest a cylinder's ends lie this far inside them (grasps held as near
  /// an end as the pads allow, motion/grasps.cpp ring_positions): off the rim's edge, and the
  /// contact axis stays on the cylinder under SPEC 5.5's 1 mm (2 sigma) initial position error.
  double cylinder_end_inset = 1.0;
  double friction = 0.5;  ///< mu (SPEC 5.2): the far normal within atan(mu) of the contact axis
  int rotations = 16;     ///< of the approach direction about the contact axis (SPEC 5.2)
  /// Where along the pads the contact axis lies: 0 at the pads' centre (the TCP), > 0 that many mm
  /// towards the fingertips (a fingertip grasp of a part low in a tray). One candidate each.
  std::vector<double> depths = {0.0, 12.0};
  /// Fingertip grasps of thin parts (a plate, a washer, a rod lying in its tray): whatever a part
  /// rests on lies beyond its farthest point along the approach (tray floor, table, fixture, a part
  /// below), so when every depth above puts the pads' ends past that point less this clearance,
  /// one more candidate ends them exactly this short of it (the TCP depth chosen per candidate).
  /// 1 mm: SPEC 5.5's initial belief is 0.5 mm per axis truncated at 2 sigma, so no particle of a
  /// picking plan reaches lower than the surface the part rests on.
  double tip_clearance = 1.0;
  /// mm: the smallest overlap accepted for a fingertip grasp: the pads reach at least this far
  /// past the contact axis, so that the axis stays under the pads under the same 1 mm (2 sigma)
  /// position error and the squeeze acts through the antipodal contacts, not on a pad's edge. With
  /// tip_clearance it makes 2 mm the lowest contact axis over a resting surface, so a plate lying
  /// flat is taken when thicker than 2 mm (its pads touch at least 27 mm x (thickness - 1 mm)).
  double min_tip_overlap = 1.0;
  double pad_tolerance = 0.5;  ///< mm: pad points within this of the part's surface touch it
  double pad_grid = 2.0;       ///< mm: raster of the pad contact area
  double min_pad_area = 20.0;  ///< mm^2 each pad must touch ("the pads lie on the faces")
  double min_width = 1.0;      ///< mm: narrower contact pairs are edges, not grasps
  /// mm per side: fingers open to min(stroke, width + 2 this); at most the finger thickness, so
  /// that the open and the closed fingers together cover their closing sweep.
  double open_clearance = 10.0;
  int screwdriver_rotations = 8;  ///< about the fastener axis (same collision, other arm poses)
  std::uint64_t seed = 1;  ///< the sampling RNG is seeded from this and the part's name
};

/// One way to take a part: the tool's TCP in the part frame and the grasp's quality.
struct Grasp {
  Tool tool = Tool::gripper;
  Eigen::Isometry3d T_AG = Eigen::Isometry3d::Identity();
  double width = 0.0;  ///< gripper: distance between the two contacts, mm; screwdriver: 0
  /// Gripper: the contacts of the +y and -y pads (A). Screwdriver: the bit's contact, twice.
  Eigen::Vector3d contact_positive = Eigen::Vector3d::Zero(), contact_negative = Eigen::Vector3d::Zero();
  double com_distance = 0.0;  ///< centre of mass to the contact axis (quality: smaller is better), mm
  double pad_area = 0.0;      ///< the smaller pad's contact area (quality: larger is better), mm^2
  /// Screwdriver on a nut: the bore of the socket it drives the nut with (motion/tools.hpp), mm; 0: a solid bit.
  double socket_radius = 0.0;
};

/**
 * Antipodal candidates of the gripper on `part` (SPEC 5.2, Wan/Harada style). Surface samples
 * the same for any tessellation of the same surface (issue 10): on each plain cylinder of
 * relations::analyse_surface, rings every `spacing` along its axis (and cylinder_end_inset inside
 * each end) times meridians at most `spacing` apart, their number a multiple of 4, from the part
 * frame's axis most perpendicular to the cylinder's, with the exact radial normal; elsewhere
 * area-weighted points at least `spacing` apart (dart throwing, seeded) with their facet's
 * normal; spacing = max(min_spacing, sqrt(area / target_samples)). For each sample p with outward
 * normal n and no material of the part beyond it along n, the line along -n through the
 * part to its last exit q (the fingers close from outside on both); a candidate when q's normal
 * is within the friction cone of -n, min_width <= |pq| <= stroke, and then for each of
 * `rotations` approach directions z perpendicular to n (from the cylinder's axis, else from the
 * part frame's axis most perpendicular to n: the frame's axes are among them whenever
 * perpendicular to n) and each depth (`depths`, then the
 * fingertip depth when every listed one leaves the pads' ends less than tip_clearance short of
 * the part's farthest point along z and the pads still reach min_tip_overlap past pq; with
 * `neighbours`, the other parts at the assembled pose in the same frame, one more fingertip depth
 * the same way against the nearest neighbour face the fingers' footprint meets along z, when that
 * is nearer than the part's own far end: a key standing 5 mm out of its block, realcad/tilted_key) the pads lie on the faces:
 * nothing of the part rises more than pad_tolerance above either pad's plane under the pad, and
 * each pad touches at least min_pad_area (raster of pad_grid). T_AG: y = n (the +y pad on p), z
 * the approach, origin on pq's midpoint moved back by the depth along z. Sorted by com_distance,
 * then larger pad_area first, then the pose (each in steps of 0.01 mm or 0.001, so that equal
 * grasps of two tessellations rank alike). Deterministic.
 */
std::vector<Grasp> gripper_candidates(const geometry::Part& part, const Gripper& gripper, const GraspOptions& options = {},
                                      const std::vector<const geometry::Mesh*>& neighbours = {});

/**
 * Screwdriver poses of a screw, bolt or nut (SPEC 5.2: along its axis, from the head side): the
 * axis of its longest convex cylinder (screws, bolts: the shank) or of its longest hole (nuts),
 * from relations::analyse_surface, else its longest principal axis; the head is the end whose
 * outermost 10 % of the length reaches farther from the axis. TCP on the axis at the head's end
 * face, z along the axis into the part, screwdriver_rotations turns about it. A nut has no head:
 * its poses are those of both end faces (the one facing +z in A first), each with a socket of 1.3
 * times its hole's radius (socket_radius). Empty when the part spans no length along any axis.
 */
std::vector<Grasp> screwdriver_poses(const geometry::Part& part, const GraspOptions& options = {});

/// The meshes of every part of `assembly` other than `part` (empty ones left out), at their
/// assembled poses: the `neighbours` of a part's candidates in the complete product (SPEC 5.8).
std::vector<const geometry::Mesh*> other_parts(const geometry::Assembly& assembly, std::size_t part);

/// A part's candidates with the tool its label asks for; `neighbours` as for gripper_candidates.
std::vector<Grasp> grasp_candidates(const geometry::Part& part, const Gripper& gripper, const GraspOptions& options = {},
                                    const std::vector<const geometry::Mesh*>& neighbours = {});

/// Whether the arm reaches the tool at T_WG (SPEC 5.9): inverse kinematics (motion/reach.hpp),
/// supplied by the caller; its residual is reported with an unreachable grasp.
using ReachCheck = std::function<IkResult(const Eigen::Isometry3d& T_WG, Tool tool)>;

/// A place where a part may be grasped: the scene there, the grasped part among its bodies.
struct GraspContext {
  std::string name;
  const CollisionWorld* scene = nullptr;  ///< everything there, the grasped part included
  int part = -1;                          ///< the grasped part's body in `scene`
  /// mm: where the tool arrives from, this far back from the grasp along its approach axis z_G,
  /// checked too when > 0 (the part's tray: the picking task starts there, SPEC 5.8,
  /// ToolTaskOptions::approach); 0: the grasp pose only.
  double approach = 0.0;
  /// The grasped part's pose T_WA. @pre scene and part set.
  [[nodiscard]] const Eigen::Isometry3d& T_WA() const { return scene->bodies()[static_cast<std::size_t>(part)].T_WS; }
};

/// Why a grasp is or is not feasible in one context.
struct Feasibility {
  std::vector<std::string> obstacles;  ///< scene bodies the open tool penetrates, sorted
  bool hits_part = false;              ///< the open tool penetrates the grasped part itself
  /// Bodies the open tool penetrates at the context's approach start, sorted (checked only when
  /// the grasp pose is collision-free).
  std::vector<std::string> approach_obstacles;
  bool unreachable = false;            ///< the arm does not reach it (checked only when collision-free)
  /// The arm's check, when one ran (collision-free and a ReachCheck given): IK's best residual.
  std::optional<IkResult> reach;
  [[nodiscard]] bool feasible() const {
    return obstacles.empty() && !hits_part && approach_obstacles.empty() && !unreachable;
  }
  /// "" when feasible, else e.g. "hits P3, table", "hits the part", "its approach start hits
  /// tray_P2", "unreachable (IK residual
  /// 12.4 mm, 3.1 deg)", "out of reach (41.0 mm beyond the arm's reach)".
  [[nodiscard]] std::string reason() const;

 private:
  [[nodiscard]] std::string unreachable_reason() const;
};

/**
 * SPEC 5.2 feasibility: the tool at T_WA T_AG collides with no body of the scene, the grasped
 * part included (the gripper both open to min(stroke, width + 2 open_clearance) and closed to
 * the width, where its pads touch the part), the open tool collides with nothing at the
 * context's approach start either (when context.approach > 0), and `reach` (when given, checked
 * last) accepts the pose. The obstacles named are those of the open gripper, or of the closed one
 * when the open one is free.
 * Collision in the sense of collision_world.hpp (touching is fine).
 */
Feasibility check_grasp(const Grasp& grasp, const GraspContext& context, const Gripper& gripper,
                        const Screwdriver& screwdriver, const GraspOptions& options = {},
                        const ReachCheck& reach = nullptr);

}  // namespace asmplan::motion
