// The RRT family of SPEC 5.6 on one tree code: RRT, RRT-Connect, RRT*, RRT*-Connect over the
// moving body's pose, one noise-free particle (headers rrt*.hpp cite the papers).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "motion/planners/rrt.hpp"
#include "motion/planners/rrt_connect.hpp"
#include "motion/planners/rrt_star.hpp"
#include "motion/planners/rrt_star_connect.hpp"
#include "motion/planners/sampling.hpp"

namespace asmplan::motion {
namespace {

using Eigen::Isometry3d;
using Clock = std::chrono::steady_clock;

struct Node {
  Isometry3d T;
  int parent = -1;
  double cost = 0.0;
};

struct Tree {
  std::vector<Node> nodes;
  [[nodiscard]] std::vector<int> path_to(int n) const {
    std::vector<int> path;
    for (int i = n; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) path.push_back(i);
    std::reverse(path.begin(), path.end());
    return path;
  }
};

struct Variant {
  const char* name;
  bool bidirectional;
  bool optimal;
};

class GeometricPlanner final : public Planner {
 public:
  explicit GeometricPlanner(Variant v) : variant_(v) {}
  [[nodiscard]] std::string name() const override { return variant_.name; }

  void setup(const PlanningProblem& problem) override {
    problem_ = problem;
    const double diagonal = problem.workspace.sizes().norm();
    range_ = 0.2 * diagonal;  // OMPL's default range: a fifth of the space's extent
    resolution_ = std::max(problem.world->eps_c(), 0.005 * diagonal);
    clear();
  }

  void clear() override {
    rng_.seed(problem_.seed);
    trees_[0].nodes = {Node{problem_.start, -1, 0.0}};
    trees_[1].nodes = {Node{problem_.goal, -1, 0.0}};
    best_cost_ = std::numeric_limits<double>::infinity();
    best_ = {-1, -1};
    iterations_ = 0;
  }

  Policy solve(const Termination& termination) override {
    const auto begin = Clock::now();
    long it = 0;
    if (!valid_pose(problem_.start) || !valid_pose(problem_.goal)) it = -1;  // nothing to plan
    if (it == 0 && iterations_ == 0) try_straight();
    const auto done = [&] { return !variant_.optimal && best_.first >= 0; };  // the first path ends a non-optimal planner
    for (; it >= 0 && !done() && !termination.done(it); ++it) {
      if (variant_.bidirectional)
        iterate_bidirectional(static_cast<int>(it % 2));
      else
        iterate_single();
      if (done()) break;
    }
    iterations_ += std::max(it, 0L);
    return policy(std::chrono::duration<double>(Clock::now() - begin).count());
  }

 private:
  [[nodiscard]] double distance(const Isometry3d& a, const Isometry3d& b) const {
    return pose_distance(a, b, problem_.rho);
  }

  [[nodiscard]] bool valid_pose(const Isometry3d& T) const { return !problem_.world->colliding(problem_.body, T); }

  /// A node: free of penetration and of contact (SPEC 5.6: contact allowed, never a node).
  [[nodiscard]] bool valid_node(const Isometry3d& T) const {
    return valid_pose(T) && problem_.world->clearance(problem_.body, T, problem_.world->eps_c()).distance >= problem_.world->eps_c();
  }

  /// Checks poses every `resolution` of pose distance along a -> b (a assumed valid).
  [[nodiscard]] bool valid_motion(const Isometry3d& a, const Isometry3d& b) const {
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / resolution_)));
    for (int k = 1; k <= n; ++k)
      if (!valid_pose(interpolate(a, b, double(k) / n))) return false;
    return true;
  }

  [[nodiscard]] int nearest(const Tree& tree, const Isometry3d& q) const {
    int best = 0;
    double d_best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      const double d = distance(tree.nodes[i].T, q);
      if (d < d_best) {
        d_best = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  /// The k-nearest of RRT* (k = e (1 + 1/dim) log n, dim 6), nearest first.
  [[nodiscard]] std::vector<int> near(const Tree& tree, const Isometry3d& q) const {
    const double n = static_cast<double>(tree.nodes.size());
    const auto k = static_cast<std::size_t>(std::ceil(std::numbers::e * (1.0 + 1.0 / 6.0) * std::log(n + 1.0)));
    std::vector<std::pair<double, int>> all;
    all.reserve(tree.nodes.size());
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) all.emplace_back(distance(tree.nodes[i].T, q), static_cast<int>(i));
    const std::size_t m = std::min(k, all.size());
    std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(m), all.end());
    std::vector<int> out;
    for (std::size_t i = 0; i < m; ++i) out.push_back(all[i].second);
    return out;
  }

  [[nodiscard]] Isometry3d steer(const Isometry3d& from, const Isometry3d& to) const {
    const double d = distance(from, to);
    return d <= range_ ? to : interpolate(from, to, range_ / d);
  }

  [[nodiscard]] bool is_goal_of(int tree, const Isometry3d& T) const {
    return distance(T, tree == 0 ? problem_.goal : problem_.start) < 1e-9;
  }

  /// One extension of tree `t` toward q: the new node's index, or -1.
  int extend(int t, const Isometry3d& q) {
    Tree& tree = trees_[static_cast<std::size_t>(t)];
    const int n = nearest(tree, q);
    // A sample at the other root (the goal bias) is aimed at directly, past the range: nodes may
    // not touch (SPEC 5.6), so a part that ends in a tight bore or on a face enters it in one edge.
    const bool endpoint = is_goal_of(t, q);
    const Isometry3d q_new = endpoint ? q : steer(tree.nodes[static_cast<std::size_t>(n)].T, q);
    // The motion first: its checks are cheap penetration tests, the node's is an exact clearance.
    if (!valid_motion(tree.nodes[static_cast<std::size_t>(n)].T, q_new)) return -1;
    if (!endpoint && !valid_node(q_new)) return -1;
    Node node{q_new, n, tree.nodes[static_cast<std::size_t>(n)].cost + distance(tree.nodes[static_cast<std::size_t>(n)].T, q_new)};
    if (variant_.optimal) choose_parent(tree, node);
    tree.nodes.push_back(node);
    const int id = static_cast<int>(tree.nodes.size()) - 1;
    if (variant_.optimal) rewire(tree, id);
    return id;
  }

  void choose_parent(const Tree& tree, Node& node) const {
    for (int m : near(tree, node.T)) {
      const Node& candidate = tree.nodes[static_cast<std::size_t>(m)];
      const double cost = candidate.cost + distance(candidate.T, node.T);
      if (cost < node.cost && valid_motion(candidate.T, node.T)) {
        node.parent = m;
        node.cost = cost;
      }
    }
  }

  void rewire(Tree& tree, int id) {
    const Node node = tree.nodes[static_cast<std::size_t>(id)];
    for (int m : near(tree, node.T)) {
      if (m == node.parent || m == id) continue;
      Node& other = tree.nodes[static_cast<std::size_t>(m)];
      const double cost = node.cost + distance(node.T, other.T);
      if (cost < other.cost && valid_motion(node.T, other.T)) {
        const double gain = other.cost - cost;
        other.parent = id;
        propagate(tree, m, gain);
      }
    }
  }

  /// Lowers the cost of m and its descendants by `gain` (m's parent changed).
  static void propagate(Tree& tree, int m, double gain) {
    std::vector<int> stack = {m};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      tree.nodes[static_cast<std::size_t>(v)].cost -= gain;
      for (std::size_t i = 0; i < tree.nodes.size(); ++i)
        if (tree.nodes[i].parent == v) stack.push_back(static_cast<int>(i));
    }
  }

  void record(int a, int b, double cost) {
    if (cost < best_cost_) {
      best_cost_ = cost;
      best_ = {a, b};
    }
  }

  /// The straight motion from start to goal, once before any sample. Why: the goal bias aims at
  /// the other root from the nearest node, which is the start itself only while the tree is
  /// empty; a goal at the end of a tight straight fit (a bolt through two parts, the assembly
  /// task's pre-insertion pose on its axis, motion/tasks.hpp) is reachable only along that line,
  /// so without this a seed whose first samples miss it never finds the line again.
  void try_straight() {
    const int id = extend(0, problem_.goal);
    if (id < 0) return;
    const Node& n = trees_[0].nodes[static_cast<std::size_t>(id)];
    if (variant_.bidirectional) record_pair(0, id, 0, n.cost);
    else record(id, -1, n.cost);
  }

  void iterate_single() {
    const Isometry3d q = detail::sample_pose(problem_, rng_);
    const int id = extend(0, q);
    if (id < 0) return;
    const Node& n = trees_[0].nodes[static_cast<std::size_t>(id)];
    if (is_goal_of(0, n.T)) record(id, -1, n.cost);
  }

  /// Extends tree `a` toward a sample, then tree b toward the new node: greedily (RRT-Connect),
  /// or by one RRT* connection attempt to each near node of b, keeping the cheapest (RRT*-Connect).
  void iterate_bidirectional(int a) {
    const int b = 1 - a;
    const Isometry3d q = detail::sample_pose(problem_, rng_);
    const int id = extend(a, q);
    if (id < 0) return;
    const Node n = trees_[static_cast<std::size_t>(a)].nodes[static_cast<std::size_t>(id)];
    if (is_goal_of(a, n.T)) {  // reached the other tree's root directly (the goal bias)
      record_pair(a, id, 0, n.cost);
      return;
    }
    if (variant_.optimal) {
      const Tree& other = trees_[static_cast<std::size_t>(b)];
      for (int m : near(other, n.T)) {
        const Node& o = other.nodes[static_cast<std::size_t>(m)];
        const double cost = n.cost + distance(n.T, o.T) + o.cost;
        if (cost < best_cost_ && valid_motion(n.T, o.T)) record_pair(a, id, m, cost);
      }
      return;
    }
    for (;;) {
      const int m = extend(b, n.T);
      if (m < 0) return;
      if (distance(trees_[static_cast<std::size_t>(b)].nodes[static_cast<std::size_t>(m)].T, n.T) < 1e-9) {
        record_pair(a, id, trees_[static_cast<std::size_t>(b)].nodes[static_cast<std::size_t>(m)].parent, 0.0);
        return;
      }
    }
  }

  /// A connection between node `ia` of tree a and node `ib` of tree b (start tree first).
  void record_pair(int a, int ia, int ib, double cost) { a == 0 ? record(ia, ib, cost) : record(ib, ia, cost); }

  Policy policy(double seconds) const {
    Policy p;
    p.planner = variant_.name;
    p.planning_time = seconds;
    p.iterations = iterations_;
    // Every explored node as a one-particle belief; the start tree first, then the goal tree.
    // Nodes are free of contact by construction; only the roots (start, goal) may touch.
    const auto belief_of = [&](const Isometry3d& T, bool root) {
      Belief b;
      b.particles.push_back({T, root ? problem_.world->contact_state(problem_.body, T) : ContactState{}});
      return b;
    };
    const std::size_t offset = trees_[0].nodes.size();
    for (int t = 0; t < (variant_.bidirectional ? 2 : 1); ++t) {
      for (const Node& n : trees_[static_cast<std::size_t>(t)].nodes) {
        PolicyVertex v;
        v.belief = belief_of(n.T, n.parent < 0);
        v.parent = n.parent < 0 ? -1 : n.parent + static_cast<int>(t == 0 ? 0 : offset);
        v.action = {ActionKind::connect, n.T};
        v.tree = 0;
        p.vertices.push_back(std::move(v));
      }
    }
    if (best_.first < 0) return p;
    p.solved = true;
    PolicyBranch branch;
    branch.path = trees_[0].path_to(best_.first);
    if (best_.second >= 0) {
      // The goal tree's path from the connection back to its root (the goal), re-parented so the
      // policy reads start -> goal; its vertices keep their tree-order parents in `vertices`.
      std::vector<int> rest = trees_[1].path_to(best_.second);
      std::reverse(rest.begin(), rest.end());
      for (int r : rest) branch.path.push_back(r + static_cast<int>(offset));
    }
    branch.reaches_goal = true;
    p.branches.push_back(std::move(branch));
    return p;
  }

  Variant variant_;
  PlanningProblem problem_;
  double range_ = 1.0, resolution_ = 1.0;
  std::mt19937_64 rng_;
  Tree trees_[2];
  double best_cost_ = std::numeric_limits<double>::infinity();
  std::pair<int, int> best_{-1, -1};
  long iterations_ = 0;
};

}  // namespace

std::unique_ptr<Planner> make_rrt() { return std::make_unique<GeometricPlanner>(Variant{"rrt", false, false}); }
std::unique_ptr<Planner> make_rrt_connect() { return std::make_unique<GeometricPlanner>(Variant{"rrtconnect", true, false}); }
std::unique_ptr<Planner> make_rrt_star() { return std::make_unique<GeometricPlanner>(Variant{"rrtstar", false, true}); }
std::unique_ptr<Planner> make_rrt_star_connect() {
  return std::make_unique<GeometricPlanner>(Variant{"rrtstarconnect", true, true});
}

}  // namespace asmplan::motion
