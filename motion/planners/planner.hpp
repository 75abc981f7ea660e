#pragma once
/// The planners' common interface in the style of OMPL (setup, solve(termination), clear), the
/// problem they solve and the policy graph they return (SPEC 5.6).
///
/// One problem for every planner: the moving body (tool plus held part) in a collision world,
/// the task's workspace box, start and goal poses of the body frame, the goal contact state, the
/// noise model and the CERRT weight gamma. The RRT family plans one noise-free particle; CERRT
/// and ConCERRT plan beliefs of `particles` particles.
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "motion/actions.hpp"
#include "motion/belief.hpp"
#include "motion/collision_world.hpp"

namespace asmplan::motion {

struct PlanningProblem {
  const CollisionWorld* world = nullptr;
  MovingBody body;
  Eigen::AlignedBox3d workspace;  ///< where the body frame's origin may go (W, mm)
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();  ///< nominal start pose of the body
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  /// Pairs every goal particle's contact state must include (SPEC 5.6: assembly); empty: none.
  ContactState goal_contact;
  double rho = 1.0;  ///< the held part's bounding radius, mm (SPEC 5.5)
  /// The body point (B frame) whose position the goal test measures (SPEC 5.6's position error):
  /// the held part's centre when B is far from it (an assembly task's B is the product frame A,
  /// where a part's free turn about its own axis, a motor's in its bore, would read as a
  /// displacement of the lever arm from A's origin); B's origin by default.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  NoiseModel noise;
  int particles = 20;     ///< N (SPEC 5.5)
  double gamma = 0.95;    ///< CERRT's weight of uncertainty against distance (SPEC 5.6, 5.8)
  double goal_position = 1.0;                         ///< eps_goal, mm (SPEC 5.6)
  double goal_angle = std::numbers::pi / 180.0;       ///< eps_goal, rad
  double sample_angle = 30.0 * std::numbers::pi / 180.0;  ///< sampled orientations within this of the goal's
  std::uint64_t seed = 1;
};

/// When solve() stops: at the deadline, or after max_iterations expansions (deterministic).
struct Termination {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  long max_iterations = -1;  ///< -1: no limit
  static Termination seconds(double s);
  static Termination iterations(long n);
  [[nodiscard]] bool done(long iteration) const;
};

/// A belief of the policy graph and how it was reached.
struct PolicyVertex {
  Belief belief;
  int parent = -1;  ///< -1 for a tree's root
  Action action;    ///< the action from the parent's belief that led here
  int tree = 0;     ///< 0 the main tree, k > 0 the k-th contingency's tree
  /// This vertex and its siblings came from one action that split by contact state (ConCERRT):
  /// the split's id (-1 when the action did not split), and this sibling's reachability.
  int split = -1;
  double reachability = 1.0;
  int branchings = 0;  ///< splits on the path from the main root to here (K, SPEC 5.6)
};

/// A path through one tree of the policy: from its root to the goal or to a main-path belief.
struct PolicyBranch {
  int tree = 0;
  std::vector<int> path;  ///< vertex indices, root first
  bool reaches_goal = false;
  int joins = -1;            ///< the vertex of an earlier branch it ends at (when not the goal)
  double reachability = 1.0; ///< the product of the splits' shares down to its root
};

struct Policy {
  std::string planner;
  /// Whether the policy plans beliefs (CERRT, ConCERRT); the RRT family plans one noise-free
  /// particle, whose plans score US = 1 whatever they touch (SPEC 5.7).
  bool belief_space = false;
  bool solved = false;
  double planning_time = 0.0;  ///< seconds
  long iterations = 0;
  std::vector<PolicyVertex> vertices;  ///< every belief explored (all trees)
  std::vector<PolicyBranch> branches;  ///< branch 0 the main solution path; then contingencies
  /// The siblings of vertex v that the policy executes: the other vertices of v's split.
  [[nodiscard]] std::vector<int> siblings(int v) const;
};

class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Takes the problem (its world must outlive the planner) and builds the start state.
  virtual void setup(const PlanningProblem& problem) = 0;
  /// Plans until solved or `termination`; the policy found (solved or not, with what was explored).
  virtual Policy solve(const Termination& termination) = 0;
  /// Forgets everything explored (setup's problem stays).
  virtual void clear() = 0;
};

/// The planners by name: rrt, rrtconnect, rrtstar, rrtstarconnect, cerrt, concerrt.
/// @throws std::invalid_argument for another name.
std::unique_ptr<Planner> make_planner(std::string_view name);
/// The names make_planner accepts, in that order.
const std::vector<std::string>& planner_names();

/// Whether a belief satisfies the goal of SPEC 5.6: every particle within eps_goal of the goal
/// pose and, when the problem has one, in a state including the goal contact state.
bool at_goal(const PlanningProblem& problem, const Belief& belief);

}  // namespace asmplan::motion
