#pragma once
/// Rigid poses as the manifest writes them (docs/formats.md, asmplan.assembly).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace asmplan::geometry {

/// R = Rz(yaw) * Ry(pitch) * Rx(roll), angles in radians (fixed-axis X-Y-Z, the ROS/URDF `rpy`).
Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw);

/**
 * True when `m` is a rigid transform: last row (0 0 0 1), upper-left 3x3 orthonormal with
 * determinant +1, each within `tolerance` (element-wise on R^T R - I and on det - 1).
 */
bool is_rigid(const Eigen::Matrix4d& m, double tolerance = 1e-6);

}  // namespace asmplan::geometry
