#pragma once
/// The robot's tools as collision geometry (SPEC 5.1): a Robotiq 2F-140-class two-finger gripper
/// and an electric screwdriver, each with its TCP frame and the flange-to-TCP transform the arm's
/// inverse kinematics needs. Lengths in mm. Frames (docs/formats.md, asmplan.cell):
///  - gripper TCP G: origin midway between the finger pads' centres; z the approach direction
///    (from the palm towards the fingertips); y the closing axis (finger 0 at +y, finger 1 at -y,
///    each pad at y = +-opening / 2); x = y cross z. The pads are the fingers' inner faces over the
///    last pad_length of each finger, so the fingertips lie at z = pad_length / 2.
///  - screwdriver TCP D: origin at the bit's tip; z along the bit, out of the tool (the
///    fastener's axis from its head towards its tip when engaged).
///  - flange F of either tool: on its back face, axes parallel to the TCP's; T_FT = translation
///    along z by the tool's length.
#include <Eigen/Geometry>
#include <optional>

#include "motion/collision_world.hpp"

namespace asmplan::motion {

/// Gripper dimensions (defaults: a Robotiq 2F-140: 140 mm stroke, 27 mm wide pads).
struct GripperSpec {
  double stroke = 140.0;           ///< largest opening between the pads
  double finger_width = 27.0;      ///< along x
  double finger_thickness = 10.0;  ///< along y, outwards from the pad
  double finger_length = 100.0;    ///< along z, from the palm to the fingertip
  double pad_length = 40.0;        ///< along z, at the fingertip
  /// Palm box (x, y, z); y must hold both fingers at full stroke.
  Eigen::Vector3d palm = Eigen::Vector3d(80.0, 170.0, 90.0);
};

/// Screwdriver dimensions: a bit (cylinder) ahead of a body (cylinder), on one axis. On a nut the
/// bit is a deep socket (Screwdriver::body): a tube as long as the bit, so the bolt's end that
/// stands out of the nut runs up inside it.
struct ScrewdriverSpec {
  double bit_radius = 4.0;
  double bit_length = 80.0;
  double body_radius = 22.0;
  double body_length = 150.0;
};

class Gripper {
 public:
  /// Link order of body(): palm, finger at +y, finger at -y (then the held part, if any).
  static constexpr int kPalm = 0, kFingerPositive = 1, kFingerNegative = 2, kHeld = 3;

  /** @throws InputError naming the dimension when one is not positive and finite, the pads are
   *  longer than the fingers, or the palm is narrower than both fingers at full stroke. */
  explicit Gripper(const GripperSpec& spec = {});

  [[nodiscard]] const GripperSpec& spec() const { return spec_; }
  /// T_GF^-1: the TCP in the flange frame.
  [[nodiscard]] Eigen::Isometry3d T_flange_tcp() const;

  /** The gripper as a moving body in its TCP frame with the pads `opening` apart, optionally
   *  holding `part` placed by T_GP (part frame P in the TCP frame G).
   *  @pre 0 <= opening <= stroke (clamped). */
  [[nodiscard]] MovingBody body(double opening, const ShapePtr& part = nullptr,
                                const Eigen::Isometry3d& T_GP = Eigen::Isometry3d::Identity()) const;

 private:
  GripperSpec spec_;
  ShapePtr palm_, finger_;
};

class Screwdriver {
 public:
  /// Link order of body(): bit, body (then the held fastener, if any).
  static constexpr int kBit = 0, kBody = 1, kHeld = 2;

  /// @throws InputError naming the dimension when one is not positive and finite.
  explicit Screwdriver(const ScrewdriverSpec& spec = {});

  [[nodiscard]] const ScrewdriverSpec& spec() const { return spec_; }
  [[nodiscard]] Eigen::Isometry3d T_flange_tcp() const;
  /// The screwdriver as a moving body in its TCP frame, optionally holding a fastener (T_DP);
  /// `socket_radius` > 0: the bit is a socket of that bore (Grasp::socket_radius), its wall
  /// kSocketWall thick and at least the bit's radius outside.
  [[nodiscard]] MovingBody body(double socket_radius = 0.0, const ShapePtr& part = nullptr,
                                const Eigen::Isometry3d& T_DP = Eigen::Isometry3d::Identity()) const;
  static constexpr double kSocketWall = 1.5;  ///< mm: a thin-walled impact socket's

 private:
  ScrewdriverSpec spec_;
  ShapePtr bit_, body_;
};

}  // namespace asmplan::motion
