#include "motion/planners/planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/planners/cerrt.hpp"
#include "motion/planners/concerrt.hpp"
#include "motion/planners/rrt.hpp"
#include "motion/planners/rrt_connect.hpp"
#include "motion/planners/rrt_star.hpp"
#include "motion/planners/rrt_star_connect.hpp"
#include "motion/planners/sampling.hpp"

namespace asmplan::motion {

Termination Termination::seconds(double s) {
  Termination t;
  t.deadline = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
  return t;
}

Termination Termination::iterations(long n) {
  Termination t;
  t.max_iterations = n;
  return t;
}

bool Termination::done(long iteration) const {
  if (max_iterations >= 0 && iteration >= max_iterations) return true;
  return deadline != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= deadline;
}

std::vector<int> Policy::siblings(int v) const {
  std::vector<int> out;
  const PolicyVertex& x = vertices[static_cast<std::size_t>(v)];
  if (x.split < 0) return out;
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (static_cast<int>(i) != v && vertices[i].split == x.split) out.push_back(static_cast<int>(i));
  return out;
}

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = {"rrt", "rrtconnect", "rrtstar", "rrtstarconnect", "cerrt", "concerrt"};
  return names;
}

std::unique_ptr<Planner> make_planner(std::string_view name) {
  if (name == "rrt") return make_rrt();
  if (name == "rrtconnect") return make_rrt_connect();
  if (name == "rrtstar") return make_rrt_star();
  if (name == "rrtstarconnect") return make_rrt_star_connect();
  if (name == "cerrt") return make_cerrt();
  if (name == "concerrt") return make_concerrt();
  throw std::invalid_argument("unknown planner '" + std::string(name) + "'");
}

bool at_goal(const PlanningProblem& problem, const Belief& belief) {
  if (belief.particles.empty()) return false;
  const PoseError e = max_error(belief, problem.goal, problem.centre);
  if (e.position > problem.goal_position || e.angle > problem.goal_angle) return false;
  const auto& goal = problem.goal_contact.pairs;
  return std::all_of(belief.particles.begin(), belief.particles.end(), [&](const Particle& p) {
    return std::includes(p.contact.pairs.begin(), p.contact.pairs.end(), goal.begin(), goal.end());
  });
}

namespace detail {

Eigen::Isometry3d sample_pose(const PlanningProblem& problem, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng) < 0.1) return problem.goal;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d lo = problem.workspace.min(), hi = problem.workspace.max();
  for (int k = 0; k < 3; ++k) T.translation()[k] = lo[k] + (hi[k] - lo[k]) * u(rng);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d axis(n(rng), n(rng), n(rng));
  if (axis.norm() < 1e-12) axis = Eigen::Vector3d::UnitZ();
  const double angle = problem.sample_angle * std::cbrt(u(rng));
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * problem.goal.linear();
  return T;
}

}  // namespace detail
}  // namespace asmplan::motion
