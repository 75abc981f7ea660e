#pragma once
/// Serial arms for reachability (SPEC 5.9): joint chains, forward kinematics, the geometric
/// Jacobian, the default 7-DoF arm (Franka Panda modified DH), and the arm placed in the cell.
///
/// Units: lengths in mm, angles in rad (SPEC 5). Frames: B = the arm's base, L_i = the link
/// frame after joint i, F = the flange, T = the tool centre point (TCP), W = the world (cell).
/// A pose T_XY maps coordinates in Y to coordinates in X (Drake naming).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "geometry/errors.hpp"

namespace asmplan::motion {

/// A bad arm description (DH table, URDF file or chain): one line naming the file and the joint.
class ArmError : public InputError {
 public:
  using InputError::InputError;
};

enum class JointType { revolute, prismatic };

/**
 * One actuated joint. The link frame after it, in the previous link frame P (the base for the
 * first joint), is T_P_L(q) = T_P_J * motion(q), where motion(q) rotates by q about `axis_J`
 * (revolute, q in rad) or translates by q along it (prismatic, q in mm). The axis passes through
 * the origin of J, so it is the same line in J and in L.
 */
struct ArmJoint {
  std::string name;
  JointType type = JointType::revolute;
  Eigen::Isometry3d T_P_J = Eigen::Isometry3d::Identity();  ///< joint frame at q = 0, mm
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();        ///< unit vector in J
  double lower = 0.0;                                       ///< rad or mm
  double upper = 0.0;                                       ///< rad or mm, >= lower
};

/// Tool pose and geometric Jacobian at one configuration (both in the base frame B).
struct ToolKinematics {
  Eigen::Isometry3d T_B_T = Eigen::Isometry3d::Identity();
  /// 6 x dof: rows 0-2 the TCP's linear velocity (mm per rad, or mm per mm for a prismatic
  /// joint), rows 3-5 the angular velocity (rad per rad; 0 for a prismatic joint), per unit rate.
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_B;
};

/**
 * A chain of revolute and prismatic joints from the base B to the flange F. Immutable; any
 * number of threads may query it.
 */
class SerialChain {
 public:
  /**
   * @param joints base to tip, at least one.
   * @param T_N_F  flange in the last link frame, mm.
   * @throws ArmError when a joint has a zero axis, lower > upper, or a non-finite value.
   */
  SerialChain(std::vector<ArmJoint> joints, const Eigen::Isometry3d& T_N_F);

  [[nodiscard]] int dof() const { return static_cast<int>(joints_.size()); }
  [[nodiscard]] const std::vector<ArmJoint>& joints() const { return joints_; }
  [[nodiscard]] const Eigen::Isometry3d& T_N_F() const { return T_N_F_; }
  [[nodiscard]] Eigen::VectorXd lower() const;
  [[nodiscard]] Eigen::VectorXd upper() const;
  /// True when every q_i lies in [lower_i, upper_i].
  [[nodiscard]] bool within_limits(const Eigen::VectorXd& q) const;
  /// A configuration drawn uniformly from the box of joint limits, joint 1 first.
  [[nodiscard]] Eigen::VectorXd random_configuration(std::mt19937_64& rng) const;

  /// T_B_L1 .. T_B_Ln, then T_B_F (dof + 1 poses). @pre q.size() == dof().
  [[nodiscard]] std::vector<Eigen::Isometry3d> link_poses(const Eigen::VectorXd& q) const;
  /// T_B_F. @pre q.size() == dof().
  [[nodiscard]] Eigen::Isometry3d flange_pose(const Eigen::VectorXd& q) const;
  /**
   * Pose of the TCP (T_F_T after the flange) and its geometric Jacobian: column i is
   * (a_i x (p_T - p_i), a_i) for a revolute joint with axis a_i through p_i, (a_i, 0) for a
   * prismatic one (Siciliano et al., Robotics, eq. 3.30), all in B. @pre q.size() == dof().
   */
  [[nodiscard]] ToolKinematics tool_kinematics(const Eigen::VectorXd& q,
                                               const Eigen::Isometry3d& T_F_T) const;
  /**
   * An upper bound on |p_B_T - p_B_J1| over all configurations, p_B_J1 the origin of the first
   * joint frame (fixed in B): the sum of the lengths of every later offset, prismatic stroke,
   * flange and tool offset. A target farther than this from p_B_J1 is out of reach.
   */
  [[nodiscard]] double reach_bound(const Eigen::Isometry3d& T_F_T) const;

 private:
  std::vector<ArmJoint> joints_;
  Eigen::Isometry3d T_N_F_;
};

/**
 * One row of a modified (Craig) Denavit-Hartenberg table: the link frame i in frame i-1 is
 * T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i) (J. J. Craig,
 * Introduction to Robotics, 3rd ed., eq. 3.6), with q added to theta (revolute) or to d
 * (prismatic). Each row holds the parameters of one transform, so `a` and `alpha` are those of the
 * previous link (a_{i-1}, alpha_{i-1}), as in the Panda's published table.
 */
struct DhRow {
  double a = 0.0;      ///< mm
  double alpha = 0.0;  ///< rad
  double d = 0.0;      ///< mm (offset of a prismatic joint)
  double theta = 0.0;  ///< rad (offset of a revolute joint)
  JointType type = JointType::revolute;
  double lower = 0.0;  ///< rad or mm
  double upper = 0.0;  ///< rad or mm
};

/// The chain of a modified DH table; the flange is TransZ(flange_d) after the last frame.
SerialChain dh_chain(const std::vector<DhRow>& rows, double flange_d);

/**
 * The default arm (SPEC 5.9): 7 revolute joints with the Franka Panda's modified DH parameters
 * (a = 0, 0, 0, 82.5, -82.5, 0, 88 mm; d = 333, 0, 316, 0, 384, 0, 0 mm; alpha = 0, -pi/2, pi/2,
 * pi/2, -pi/2, pi/2, pi/2), flange d = 107 mm, and its joint limits. At q = 0 the flange is at
 * (88, 0, 926) mm facing down (R_B_F = diag(1, -1, -1)).
 */
SerialChain panda_chain();

/// The arm as it stands in the cell: its chain, its base in the world and the tool it carries.
struct Arm {
  SerialChain chain = panda_chain();
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();  ///< arm base in the world, mm
  Eigen::Isometry3d T_F_T = Eigen::Isometry3d::Identity();  ///< TCP in the flange frame, mm

  /// T_W_T at q. @pre q.size() == chain.dof().
  [[nodiscard]] Eigen::Isometry3d tool_pose(const Eigen::VectorXd& q) const;
};

/**
 * What a cell's `arm` entry names (filled by the cell manifest reader): the default Panda, a
 * modified DH table, or a URDF chain, plus the base pose and the tool offset.
 */
struct ArmDescription {
  enum class Model { panda, dh, urdf };
  Model model = Model::panda;
  std::vector<DhRow> dh;                 ///< Model::dh: the table, base to tip
  double flange_d = 0.0;                 ///< Model::dh: mm after the last frame
  std::filesystem::path urdf;            ///< Model::urdf: the file (lengths in metres, URDF)
  std::string urdf_xml;                  ///< Model::urdf: its text, read with the cell (read_urdf)
  std::string base_link;                 ///< Model::urdf: the chain's first link (frame B)
  std::string tip_link;                  ///< Model::urdf: the chain's last link (frame F)
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_F_T = Eigen::Isometry3d::Identity();
};

/// The arm a description names. @throws ArmError for a bad table or URDF.
Arm make_arm(const ArmDescription& description);

}  // namespace asmplan::motion
