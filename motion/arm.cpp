#include "motion/arm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "motion/urdf_arm.hpp"

namespace asmplan::motion {
namespace {

constexpr double kPi = std::numbers::pi;

bool is_finite(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

Eigen::Isometry3d joint_motion(const ArmJoint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::revolute) {
    motion.linear() = Eigen::AngleAxisd(q, joint.axis_J).toRotationMatrix();
  } else {
    motion.translation() = q * joint.axis_J;
  }
  return motion;
}

void check_joint(ArmJoint& joint, std::size_t index) {
  const std::string where = "arm joint " + std::to_string(index + 1) + " '" + joint.name + "'";
  if (!is_finite(joint.T_P_J) || !joint.axis_J.allFinite() || !std::isfinite(joint.lower) ||
      !std::isfinite(joint.upper)) {
    throw ArmError(where + ": non-finite origin, axis or limit");
  }
  const double norm = joint.axis_J.norm();
  if (norm < 1e-9) throw ArmError(where + ": zero axis");
  joint.axis_J /= norm;
  if (joint.lower > joint.upper) {
    throw ArmError(where + ": lower limit " + std::to_string(joint.lower) + " above upper limit " +
                   std::to_string(joint.upper));
  }
}

Eigen::Isometry3d rot_x(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}
Eigen::Isometry3d rot_z(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}
Eigen::Isometry3d trans(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace

SerialChain::SerialChain(std::vector<ArmJoint> joints, const Eigen::Isometry3d& T_N_F)
    : joints_(std::move(joints)), T_N_F_(T_N_F) {
  if (joints_.empty()) throw ArmError("arm: the chain has no movable joint");
  for (std::size_t i = 0; i < joints_.size(); ++i) check_joint(joints_[i], i);
  if (!is_finite(T_N_F_)) throw ArmError("arm: non-finite flange offset");
}

Eigen::VectorXd SerialChain::lower() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = joints_[static_cast<std::size_t>(i)].lower;
  return q;
}

Eigen::VectorXd SerialChain::upper() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = joints_[static_cast<std::size_t>(i)].upper;
  return q;
}

bool SerialChain::within_limits(const Eigen::VectorXd& q) const {
  if (q.size() != dof()) return false;
  return (q.array() >= lower().array()).all() && (q.array() <= upper().array()).all();
}

Eigen::VectorXd SerialChain::random_configuration(std::mt19937_64& rng) const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) {
    const ArmJoint& joint = joints_[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
  }
  return q;
}

std::vector<Eigen::Isometry3d> SerialChain::link_poses(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(joints_.size() + 1);
  Eigen::Isometry3d T_B_L = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    T_B_L = T_B_L * joints_[i].T_P_J * joint_motion(joints_[i], q[static_cast<Eigen::Index>(i)]);
    poses.push_back(T_B_L);
  }
  poses.push_back(T_B_L * T_N_F_);
  return poses;
}

Eigen::Isometry3d SerialChain::flange_pose(const Eigen::VectorXd& q) const {
  return link_poses(q).back();
}

ToolKinematics SerialChain::tool_kinematics(const Eigen::VectorXd& q,
                                            const Eigen::Isometry3d& T_F_T) const {
  const std::vector<Eigen::Isometry3d> poses = link_poses(q);
  ToolKinematics result;
  result.T_B_T = poses.back() * T_F_T;
  result.J_B.resize(6, dof());
  const Eigen::Vector3d p_B_T = result.T_B_T.translation();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Eigen::Vector3d a_B = poses[i].linear() * joints_[i].axis_J;
    const auto column = static_cast<Eigen::Index>(i);
    if (joints_[i].type == JointType::revolute) {
      result.J_B.block<3, 1>(0, column) = a_B.cross(p_B_T - poses[i].translation());
      result.J_B.block<3, 1>(3, column) = a_B;
    } else {
      result.J_B.block<3, 1>(0, column) = a_B;
      result.J_B.block<3, 1>(3, column).setZero();
    }
  }
  return result;
}

double SerialChain::reach_bound(const Eigen::Isometry3d& T_F_T) const {
  double bound = T_N_F_.translation().norm() + T_F_T.translation().norm();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (i > 0) bound += joints_[i].T_P_J.translation().norm();
    if (joints_[i].type == JointType::prismatic) {
      bound += std::max(std::abs(joints_[i].lower), std::abs(joints_[i].upper));
    }
  }
  return bound;
}

SerialChain dh_chain(const std::vector<DhRow>& rows, double flange_d) {
  std::vector<ArmJoint> joints;
  joints.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& row = rows[i];
    // RotZ(theta) and TransZ(d) commute, so the joint's own offset and its motion both sit after
    // the fixed part RotX(alpha) TransX(a).
    ArmJoint joint;
    joint.name = "joint" + std::to_string(i + 1);
    joint.type = row.type;
    joint.T_P_J = rot_x(row.alpha) * trans(row.a, 0.0, 0.0) * rot_z(row.theta) * trans(0.0, 0.0, row.d);
    joint.axis_J = Eigen::Vector3d::UnitZ();
    joint.lower = row.lower;
    joint.upper = row.upper;
    joints.push_back(std::move(joint));
  }
  return SerialChain(std::move(joints), trans(0.0, 0.0, flange_d));
}

SerialChain panda_chain() {
  // SPEC 5.9; Franka Emika, "Robot and interface specifications" (DH table and joint limits).
  const std::vector<DhRow> rows = {
      {0.0, 0.0, 333.0, 0.0, JointType::revolute, -2.8973, 2.8973},
      {0.0, -kPi / 2, 0.0, 0.0, JointType::revolute, -1.7628, 1.7628},
      {0.0, kPi / 2, 316.0, 0.0, JointType::revolute, -2.8973, 2.8973},
      {82.5, kPi / 2, 0.0, 0.0, JointType::revolute, -3.0718, -0.0698},
      {-82.5, -kPi / 2, 384.0, 0.0, JointType::revolute, -2.8973, 2.8973},
      {0.0, kPi / 2, 0.0, 0.0, JointType::revolute, -0.0175, 3.7525},
      {88.0, kPi / 2, 0.0, 0.0, JointType::revolute, -2.8973, 2.8973},
  };
  return dh_chain(rows, 107.0);
}

Eigen::Isometry3d Arm::tool_pose(const Eigen::VectorXd& q) const {
  return T_W_B * chain.flange_pose(q) * T_F_T;
}

namespace {
SerialChain chain_of(const ArmDescription& description) {
  switch (description.model) {
    case ArmDescription::Model::dh:
      return dh_chain(description.dh, description.flange_d);
    case ArmDescription::Model::urdf:
      return urdf_chain_from_xml(description.urdf_xml, description.urdf, description.base_link, description.tip_link);
    case ArmDescription::Model::panda:
      break;
  }
  return panda_chain();
}
}  // namespace

Arm make_arm(const ArmDescription& description) {
  return Arm{chain_of(description), description.T_W_B, description.T_F_T};
}

}  // namespace asmplan::motion
