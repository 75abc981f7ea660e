#include "motion/belief.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace asmplan::motion {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Vector3d rotation_log(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Matrix3d rotation_exp(const Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-15) return Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

/// A standard normal draw truncated at +-2 (SPEC 5.5), by rejection.
double truncated_normal(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    const double x = n(rng);
    if (std::abs(x) <= 2.0) return x;
  }
}

}  // namespace

bool Belief::in_contact() const {
  return !particles.empty() &&
         std::all_of(particles.begin(), particles.end(), [](const Particle& p) { return !p.contact.empty(); });
}

bool Belief::single_contact_state() const {
  return std::all_of(particles.begin(), particles.end(),
                     [&](const Particle& p) { return p.contact == particles.front().contact; });
}

double pose_distance(const Isometry3d& a, const Isometry3d& b, double rho) {
  const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return (b.translation() - a.translation()).norm() + rho * angle;
}

Isometry3d interpolate(const Isometry3d& a, const Isometry3d& b, double t) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = (1.0 - t) * a.translation() + t * b.translation();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return T;
}

Vector6d tangent(const Isometry3d& mean, const Isometry3d& T, double rho) {
  Vector6d v;
  v.head<3>() = T.translation() - mean.translation();
  v.tail<3>() = rho * rotation_log(T.linear() * mean.linear().transpose());
  return v;
}

Isometry3d retract(const Isometry3d& mean, const Vector6d& v, double rho) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = mean.translation() + v.head<3>();
  T.linear() = rotation_exp(v.tail<3>() / rho) * mean.linear();
  return T;
}

Isometry3d mean_pose(const Belief& belief) {
  Isometry3d mean = Isometry3d::Identity();
  if (belief.particles.empty()) return mean;
  Vector3d p = Vector3d::Zero();
  for (const Particle& q : belief.particles) p += q.T_WB.translation();
  mean.translation() = p / static_cast<double>(belief.particles.size());
  Matrix3d R = belief.particles.front().T_WB.linear();
  for (int step = 0; step < 4; ++step) {
    Vector3d w = Vector3d::Zero();
    for (const Particle& q : belief.particles) w += rotation_log(q.T_WB.linear() * R.transpose());
    w /= static_cast<double>(belief.particles.size());
    R = rotation_exp(w) * R;
    if (w.norm() < 1e-12) break;
  }
  mean.linear() = R;
  return mean;
}

Matrix6d covariance(const Belief& belief, double rho) {
  Matrix6d c = Matrix6d::Zero();
  if (belief.particles.empty()) return c;
  const Isometry3d mean = mean_pose(belief);
  for (const Particle& q : belief.particles) {
    const Vector6d v = tangent(mean, q.T_WB, rho);
    c += v * v.transpose();
  }
  return c / static_cast<double>(belief.particles.size());
}

double position_spread(const Belief& belief) {
  if (belief.particles.empty()) return 0.0;
  Vector3d mean = Vector3d::Zero();
  for (const Particle& q : belief.particles) mean += q.T_WB.translation();
  mean /= static_cast<double>(belief.particles.size());
  double sum = 0.0;
  for (const Particle& q : belief.particles) sum += (q.T_WB.translation() - mean).squaredNorm();
  return std::sqrt(sum / static_cast<double>(belief.particles.size()));
}

double mean_distance_to_mean(const Belief& belief, double rho) {
  if (belief.particles.empty()) return 0.0;
  const Isometry3d mean = mean_pose(belief);
  double sum = 0.0;
  for (const Particle& q : belief.particles) sum += tangent(mean, q.T_WB, rho).norm();
  return sum / static_cast<double>(belief.particles.size());
}

PoseError max_error(const Belief& belief, const Isometry3d& goal, const Eigen::Vector3d& centre) {
  PoseError e;
  const Eigen::Vector3d at_goal = goal * centre;
  for (const Particle& q : belief.particles) {
    e.position = std::max(e.position, (q.T_WB * centre - at_goal).norm());
    e.angle = std::max(e.angle, Eigen::AngleAxisd(goal.linear().transpose() * q.T_WB.linear()).angle());
  }
  return e;
}

std::mt19937_64 particle_rng(std::uint64_t seed, std::size_t index) {
  // SplitMix64 of (seed, index): independent streams for nearby seeds and indices.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return std::mt19937_64(z ^ (z >> 31));
}

Belief initial_belief(const CollisionWorld& world, const MovingBody& body, const Isometry3d& nominal, int count,
                      const NoiseModel& noise, std::uint64_t seed) {
  Belief b;
  b.particles.resize(static_cast<std::size_t>(std::max(count, 0)));
  for (std::size_t i = 0; i < b.particles.size(); ++i) {
    std::mt19937_64 rng = particle_rng(seed, i);
    Isometry3d T = nominal;
    for (int attempt = 0; attempt < 1000; ++attempt) {
      Vector3d dp, dw;
      for (int k = 0; k < 3; ++k) dp[k] = noise.sigma_position * truncated_normal(rng);
      for (int k = 0; k < 3; ++k) dw[k] = noise.sigma_angle * truncated_normal(rng);
      Isometry3d candidate = Isometry3d::Identity();
      candidate.linear() = rotation_exp(dw) * nominal.linear();
      candidate.translation() = nominal.translation() + dp;
      if (!world.colliding(body, candidate)) {
        T = candidate;
        break;
      }
    }
    b.particles[i] = {T, world.contact_state(body, T)};
  }
  return b;
}

Belief point_belief(const CollisionWorld& world, const MovingBody& body, const Isometry3d& pose, int count) {
  Belief b;
  b.particles.assign(static_cast<std::size_t>(std::max(count, 1)), Particle{pose, world.contact_state(body, pose)});
  return b;
}

std::vector<Sibling> split_by_contact(const Belief& belief) {
  std::map<ContactState, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < belief.particles.size(); ++i) members[belief.particles[i].contact].push_back(i);
  std::vector<Sibling> out;
  const double n = static_cast<double>(belief.particles.size());
  for (const auto& [state, index] : members) {
    Sibling s;
    s.contact = state;
    s.reachability = static_cast<double>(index.size()) / n;
    s.belief.particles.reserve(belief.particles.size());
    for (std::size_t i = 0; i < belief.particles.size(); ++i) s.belief.particles.push_back(belief.particles[index[i % index.size()]]);
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const Sibling& a, const Sibling& b) { return a.reachability > b.reachability; });
  return out;
}

}  // namespace asmplan::motion
