#include "motion/tools.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "geometry/errors.hpp"
#include "geometry/primitives.hpp"

namespace asmplan::motion {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

/// Facets of the tools' cylinders: fine enough that a facet's sagitta (r (1 - cos(pi / n)))
/// stays below 0.05 mm for the default 22 mm body.
constexpr int kToolSegments = 64;

void require_positive(double value, const std::string& name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(name + ": expected a positive length in mm, got " + std::to_string(value));
}

Isometry3d along_z(double z) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = Vector3d(0.0, 0.0, z);
  return T;
}

}  // namespace

Gripper::Gripper(const GripperSpec& spec) : spec_(spec) {
  require_positive(spec.stroke, "gripper.stroke");
  require_positive(spec.finger_width, "gripper.finger_width");
  require_positive(spec.finger_thickness, "gripper.finger_thickness");
  require_positive(spec.finger_length, "gripper.finger_length");
  require_positive(spec.pad_length, "gripper.pad_length");
  for (int i = 0; i < 3; ++i) require_positive(spec.palm[i], "gripper.palm[" + std::to_string(i) + "]");
  if (spec.pad_length > spec.finger_length)
    throw InputError("gripper.pad_length: longer than gripper.finger_length");
  if (spec.palm.y() < spec.stroke + 2.0 * spec.finger_thickness)
    throw InputError("gripper.palm[1]: narrower than the fingers at full stroke (stroke + 2 finger_thickness)");
  const double tip = 0.5 * spec.pad_length;
  const double root = tip - spec.finger_length;
  // Finger at +y in its own frame: pad face at y = 0, body outwards.
  finger_ = make_shape("finger", geometry::box({-0.5 * spec.finger_width, 0.0, root},
                                               {0.5 * spec.finger_width, spec.finger_thickness, tip}));
  palm_ = make_shape("palm", geometry::box({-0.5 * spec.palm.x(), -0.5 * spec.palm.y(), root - spec.palm.z()},
                                           {0.5 * spec.palm.x(), 0.5 * spec.palm.y(), root}));
}

Isometry3d Gripper::T_flange_tcp() const {
  return along_z(spec_.finger_length - 0.5 * spec_.pad_length + spec_.palm.z());
}

MovingBody Gripper::body(double opening, const ShapePtr& part, const Isometry3d& T_GP) const {
  const double half = 0.5 * std::clamp(opening, 0.0, spec_.stroke);
  Isometry3d positive = Isometry3d::Identity(), negative = Isometry3d::Identity();
  positive.translation() = Vector3d(0.0, half, 0.0);
  // The -y finger is the same box turned half a turn about z (it is symmetric in x).
  negative.translation() = Vector3d(0.0, -half, 0.0);
  negative.rotate(Eigen::AngleAxisd(std::numbers::pi, Vector3d::UnitZ()));
  MovingBody out;
  out.links = {{palm_, Isometry3d::Identity()}, {finger_, positive}, {finger_, negative}};
  if (part) out.links.push_back({part, T_GP});
  return out;
}

Screwdriver::Screwdriver(const ScrewdriverSpec& spec) : spec_(spec) {
  require_positive(spec.bit_radius, "screwdriver.bit_radius");
  require_positive(spec.bit_length, "screwdriver.bit_length");
  require_positive(spec.body_radius, "screwdriver.body_radius");
  require_positive(spec.body_length, "screwdriver.body_length");
  bit_ = make_shape("bit", geometry::cylinder(spec.bit_radius, -spec.bit_length, 0.0, kToolSegments));
  body_ = make_shape("screwdriver", geometry::cylinder(spec.body_radius, -spec.bit_length - spec.body_length,
                                                       -spec.bit_length, kToolSegments));
}

Isometry3d Screwdriver::T_flange_tcp() const { return along_z(spec_.bit_length + spec_.body_length); }

MovingBody Screwdriver::body(double socket_radius, const ShapePtr& part, const Isometry3d& T_DP) const {
  MovingBody out;
  const ShapePtr bit = socket_radius > 0.0 ? make_shape("socket", geometry::tube(socket_radius,
                                                                                std::max(spec_.bit_radius, socket_radius + kSocketWall),
                                                                                -spec_.bit_length, 0.0, kToolSegments))
                                           : bit_;
  out.links = {{bit, Isometry3d::Identity()}, {body_, Isometry3d::Identity()}};
  if (part) out.links.push_back({part, T_DP});
  return out;
}

}  // namespace asmplan::motion
