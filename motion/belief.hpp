#pragma once
/// Particle beliefs over the moving body's pose (SPEC 5.5, CERRT: Sieverling, Eppner, Wolff,
/// Brock, IROS 2017). A belief is N particles, each a pose T_WB of the moving body (tool plus held
/// part) with its contact state (SPEC 5.4). Statistics are taken in the tangent space at the
/// mean with rotations scaled by rho (the held part's bounding radius), so all six components are
/// lengths in mm: v = (p - p_mean, rho * log(R R_mean^T)).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "motion/collision_world.hpp"

namespace asmplan::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct Particle {
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  ContactState contact;
};

struct Belief {
  std::vector<Particle> particles;
  /// Whether every particle has a non-empty contact state (a contact belief, CERRT).
  [[nodiscard]] bool in_contact() const;
  /// Whether every particle has the same contact state.
  [[nodiscard]] bool single_contact_state() const;
};

/// The noise model of SPEC 5.5 (defaults there).
struct NoiseModel {
  double sigma_position = 0.5;                                 ///< sigma_0, mm per component
  double sigma_angle = 0.5 * 3.14159265358979323846 / 180.0;  ///< sigma_0, rad per component
  double sigma_motion = 0.02;  ///< sigma_m: per mm travelled (position) and per rho travelled (rad)
};

/// The pose distance of SPEC 5.6: |dp| + rho * angle(R_a^T R_b), mm.
double pose_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double rho);

/// The pose a fraction t of the way from a to b: position linear, orientation by slerp.
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t);

/// The tangent vector of T at `mean`: (p - p_mean, rho * log(R R_mean^T)), mm.
Vector6d tangent(const Eigen::Isometry3d& mean, const Eigen::Isometry3d& T, double rho);
/// The pose `mean` moved by a world-frame tangent vector (inverse of tangent()).
Eigen::Isometry3d retract(const Eigen::Isometry3d& mean, const Vector6d& v, double rho);

/// The mean pose: the positions' mean and the rotations' Karcher mean (a few Gauss-Newton steps
/// from the first particle's rotation; beliefs are tight, so it converges in one or two).
Eigen::Isometry3d mean_pose(const Belief& belief);
/// The 6x6 covariance of the tangent vectors at the mean, mm^2.
Matrix6d covariance(const Belief& belief, double rho);
/// CERRT's U: sqrt(trace of the position covariance), mm.
double position_spread(const Belief& belief);
/// d_mu of SPEC 5.7: the mean tangent-space distance of the particles to their mean, mm.
double mean_distance_to_mean(const Belief& belief, double rho);
/// The largest position and angle error of a particle from `goal` (goal tests, SPEC 5.6): the
/// position error of the body point `centre` (B frame), the angle of the relative rotation.
struct PoseError {
  double position = 0.0;  ///< mm
  double angle = 0.0;     ///< rad
};
PoseError max_error(const Belief& belief, const Eigen::Isometry3d& goal,
                    const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// A seeded generator for particle `index` of a draw named by `seed`: every particle has its own
/// stream, so results do not depend on the order or the threads the particles run on.
std::mt19937_64 particle_rng(std::uint64_t seed, std::size_t index);

/**
 * The initial belief of SPEC 5.5: `count` particles at `nominal` plus noise N(0, sigma_0) per
 * component (3 positions, 3 rotation-vector components), truncated at 2 sigma, redrawn when
 * the pose collides (at most 1000 draws per particle; then the nominal pose). Contact states
 * from `world`.
 */
Belief initial_belief(const CollisionWorld& world, const MovingBody& body, const Eigen::Isometry3d& nominal,
                      int count, const NoiseModel& noise, std::uint64_t seed);

/// The same pose for every particle (a noise-free belief: the RRT family's single particle).
Belief point_belief(const CollisionWorld& world, const MovingBody& body, const Eigen::Isometry3d& pose, int count);

/// One contact state's share of a belief (ConCERRT's split, Pall et al. IROS 2018).
struct Sibling {
  ContactState contact;
  double reachability = 0.0;  ///< the share of particles in this contact state
  Belief belief;              ///< those particles, resampled to the parent's size
};

/**
 * Splits a belief by contact state: one sibling per distinct state, ordered by reachability
 * (largest first, ties by the state), each resampled to the belief's size by drawing its
 * particles in turn (systematic: particle i of the sibling is member i mod m), so a sibling's
 * statistics are its members'. A belief in one state gives one sibling of reachability 1.
 */
std::vector<Sibling> split_by_contact(const Belief& belief);

}  // namespace asmplan::motion
