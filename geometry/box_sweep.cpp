#include "geometry/box_sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace asmplan::geometry {

bool sweep_misses_box(const Eigen::AlignedBox3d& fixed, const Eigen::AlignedBox3d& moving,
                      const Eigen::Vector3d& direction, double length) {
  using Eigen::Vector3d;
  const std::array<Vector3d, 6> axes = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                                        Vector3d::UnitX().cross(direction), Vector3d::UnitY().cross(direction),
                                        Vector3d::UnitZ().cross(direction)};
  for (const Vector3d& u : axes) {
    if (u.squaredNorm() < 1e-24) continue;
    const Vector3d abs_u = u.cwiseAbs();
    const double fixed_mid = fixed.center().dot(u), fixed_half = (fixed.sizes() / 2).dot(abs_u);
    const double moving_mid = moving.center().dot(u), moving_half = (moving.sizes() / 2).dot(abs_u);
    const double shift = length * direction.dot(u);
    const double moving_lo = moving_mid - moving_half + std::min(0.0, shift);
    const double moving_hi = moving_mid + moving_half + std::max(0.0, shift);
    if (moving_lo > fixed_mid + fixed_half || moving_hi < fixed_mid - fixed_half) return true;
  }
  return false;
}

double clearing_length(const Eigen::AlignedBox3d& fixed, const Eigen::AlignedBox3d& moving, const Eigen::Vector3d& direction) {
  double furthest = -std::numeric_limits<double>::infinity();
  double nearest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto corner = static_cast<Eigen::AlignedBox3d::CornerType>(c);
    furthest = std::max(furthest, direction.dot(fixed.corner(corner)));
    nearest = std::min(nearest, direction.dot(moving.corner(corner)));
  }
  return furthest - nearest;
}

std::optional<std::pair<double, double>> clip_to_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                                     const Eigen::AlignedBox3d& box, double lo, double hi) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(direction[a]) < 1e-300) {
      if (origin[a] < box.min()[a] || origin[a] > box.max()[a]) return std::nullopt;
      continue;
    }
    double t0 = (box.min()[a] - origin[a]) / direction[a];
    double t1 = (box.max()[a] - origin[a]) / direction[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return std::nullopt;
  }
  return std::make_pair(lo, hi);
}

}  // namespace asmplan::geometry
