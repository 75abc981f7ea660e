// CERRT and ConCERRT (SPEC 5.6) on one belief-tree code; cerrt.hpp and concerrt.hpp cite the
// papers. ConCERRT differs only in what it does with an action whose particles end in different
// contact states: CERRT rejects it, ConCERRT splits it into siblings and plans each.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "motion/planners/cerrt.hpp"
#include "motion/planners/concerrt.hpp"
#include "motion/planners/sampling.hpp"

namespace asmplan::motion {
namespace {

using Eigen::Isometry3d;
using Clock = std::chrono::steady_clock;

constexpr int kNearest = 10;             // candidates of the vertex choice (SPEC 5.6)
constexpr int kMaxFailures = 50;         // failed expansions before a vertex is retired (not the root)
constexpr int kMaxBranchings = 5;        // K: splits on a path
constexpr double kMinSiblingShare = 0.1; // siblings planned for (concerrt.hpp)

/// One tree of the policy: the main tree (0) or a contingency's, rooted at a sibling.
struct TreeState {
  int root = -1;
  bool solved = false;
  int end = -1;    ///< the vertex at the goal or that joined
  int joins = -1;  ///< the earlier path's vertex it joined (-1: the goal)
};

class BeliefPlanner final : public Planner {
 public:
  explicit BeliefPlanner(bool contingent) : contingent_(contingent) {}
  [[nodiscard]] std::string name() const override { return contingent_ ? "concerrt" : "cerrt"; }

  void setup(const PlanningProblem& problem) override {
    problem_ = problem;
    context_.world = problem_.world;
    context_.body = &problem_.body;
    context_.workspace = problem_.workspace;
    context_.noise = problem_.noise;
    context_.rho = problem_.rho;
    clear();
  }

  void clear() override {
    rng_.seed(problem_.seed);
    vertices_.clear();
    means_.clear();
    failures_.clear();
    trees_.clear();
    splits_ = 0;
    u_max_ = d_max_ = 1e-12;
    iterations_ = 0;
  }

  Policy solve(const Termination& termination) override {
    const auto begin = Clock::now();
    if (vertices_.empty()) {
      PolicyVertex root;
      root.belief = initial_belief(*problem_.world, problem_.body, problem_.start, problem_.particles, problem_.noise,
                                   rng_());
      add_vertex(std::move(root));
      trees_.push_back({0, false, -1, -1});
      check_goal(0, 0);
    }
    long it = 0;
    for (; !termination.done(it); ++it) {
      const int t = first_unsolved();
      if (t < 0) break;
      expand(t);
    }
    iterations_ += it;
    return policy(std::chrono::duration<double>(Clock::now() - begin).count());
  }

 private:
  int add_vertex(PolicyVertex v) {
    means_.push_back(mean_pose(v.belief));
    vertices_.push_back(std::move(v));
    failures_.push_back(0);
    return static_cast<int>(vertices_.size()) - 1;
  }

  /// A failed expansion of v. The main tree's root is never retired: CERRT's reference code
  /// (Sieverling et al., rl::plan::Cerrt::solve) counts failures of every vertex but the start, so a
  /// start whose first actions are all rejected (every insertion splitting by contact state, for
  /// CERRT) is still expanded until one is not.
  void count_failure(int v) {
    if (v != 0) ++failures_[static_cast<std::size_t>(v)];
  }

  [[nodiscard]] int first_unsolved() const {
    for (std::size_t t = 0; t < trees_.size(); ++t)
      if (!trees_[t].solved) return static_cast<int>(t);
    return -1;
  }

  [[nodiscard]] double uncertainty(int v) const { return position_spread(vertices_[static_cast<std::size_t>(v)].belief); }

  /// SPEC 5.6: among the 10 nearest vertices of tree t (by d to q) not retired, the one
  /// minimising gamma U/U_max + (1 - gamma) D/D_max; -1 when none is left.
  int choose_vertex(int t, const Isometry3d& q) {
    std::vector<std::pair<double, int>> near;
    for (std::size_t v = 0; v < vertices_.size(); ++v)
      if (vertices_[v].tree == t && failures_[v] <= kMaxFailures && !vertices_[v].belief.particles.empty())
        near.emplace_back(pose_distance(means_[v], q, problem_.rho), static_cast<int>(v));
    if (near.empty()) return -1;
    const std::size_t k = std::min<std::size_t>(kNearest, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
    near.resize(k);
    for (const auto& [d, v] : near) {
      u_max_ = std::max(u_max_, uncertainty(v));
      d_max_ = std::max(d_max_, d);
    }
    int best = -1;
    double best_score = std::numeric_limits<double>::infinity();
    for (const auto& [d, v] : near) {
      const double score = problem_.gamma * uncertainty(v) / u_max_ + (1.0 - problem_.gamma) * d / d_max_;
      if (score < best_score) {
        best_score = score;
        best = v;
      }
    }
    return best;
  }

  /// From a contact belief slide with probability gamma, else connect; from a free belief
  /// guarded with probability gamma, else connect (SPEC 5.6).
  ActionKind choose_action(int v) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const bool contact = vertices_[static_cast<std::size_t>(v)].belief.in_contact();
    if (u(rng_) < problem_.gamma) return contact ? ActionKind::slide : ActionKind::guarded;
    return ActionKind::connect;
  }

  void expand(int t) {
    const Isometry3d q = detail::sample_pose(problem_, rng_);
    const int v = choose_vertex(t, q);
    if (v < 0) return;
    const Action action{choose_action(v), q};
    const int n = try_action(t, v, action);
    if (n < 0) return;
    if (check_goal(t, n)) return;
    if (try_goal(t, n)) return;
    if (t > 0) try_join(t, n);
  }

  /// Each iteration also tries a connect from the new belief to the goal (SPEC 5.6). When the goal
  /// is a contact state (assembly) and the connect did not reach it, a guarded move toward it
  /// follows: the contact that stops it is the goal's, whatever the particles' errors along the
  /// approach (a connect stops each particle at its own noisy target, short of the seat for some).
  /// This second try is this project's decision (issue 9, docs/architecture.md: compliant contact).
  bool try_goal(int t, int n) {
    const int g = try_action(t, n, {ActionKind::connect, problem_.goal});
    if (g >= 0 && check_goal(t, g)) return true;
    if (problem_.goal_contact.empty()) return false;
    const int h = try_action(t, n, {ActionKind::guarded, problem_.goal});
    return h >= 0 && check_goal(t, h);
  }

  /// Executes `action` from v; adds the result (or, ConCERRT, its siblings) to tree t. The main
  /// vertex added, or -1 when the action was rejected (counted as v's failure).
  int try_action(int t, int v, const Action& action) {
    const ActionResult r = execute(context_, vertices_[static_cast<std::size_t>(v)].belief, action, rng_());
    if (!r.ok()) {
      count_failure(v);
      return -1;
    }
    std::vector<Sibling> siblings = split_by_contact(r.belief);
    const int branchings = vertices_[static_cast<std::size_t>(v)].branchings;
    if (siblings.size() == 1) {
      PolicyVertex x;
      x.belief = r.belief;
      x.parent = v;
      x.action = action;
      x.tree = t;
      x.branchings = branchings;
      return add_vertex(std::move(x));
    }
    if (!contingent_ || branchings + 1 > kMaxBranchings) {
      count_failure(v);
      return -1;
    }
    const int split = splits_++;
    int main = -1;
    for (std::size_t s = 0; s < siblings.size(); ++s) {
      if (s > 0 && siblings[s].reachability < kMinSiblingShare) break;  // left unplanned (lost mass)
      PolicyVertex x;
      x.belief = std::move(siblings[s].belief);
      x.parent = v;
      x.action = action;
      x.tree = s == 0 ? t : -1;  // the others get a tree when this one's path is solved
      x.split = split;
      x.reachability = siblings[s].reachability;
      x.branchings = branchings + 1;
      const int id = add_vertex(std::move(x));
      if (s == 0) main = id;
    }
    return main;
  }

  /// Whether n is at the goal; then tree t is solved.
  bool check_goal(int t, int n) {
    if (!at_goal(problem_, vertices_[static_cast<std::size_t>(n)].belief)) return false;
    solve_tree(t, n, -1);
    return true;
  }

  /// The vertices of the solved trees' paths, the ones a contingency may join.
  [[nodiscard]] std::vector<int> solution_vertices() const {
    std::vector<int> out;
    for (const TreeState& s : trees_)
      if (s.solved)
        for (int v = s.end; v >= 0 && v != vertices_[static_cast<std::size_t>(s.root)].parent;
             v = vertices_[static_cast<std::size_t>(v)].parent)
          out.push_back(v);
    return out;
  }

  /// Connects n toward the nearest belief of a solved path; joins it when every particle ends
  /// in that belief's contact state and within eps_goal plus its spread of its mean.
  void try_join(int t, int n) {
    const std::vector<int> targets = solution_vertices();
    int best = -1;
    double d_best = std::numeric_limits<double>::infinity();
    for (int j : targets) {
      const double d = pose_distance(means_[static_cast<std::size_t>(n)], means_[static_cast<std::size_t>(j)], problem_.rho);
      if (d < d_best) {
        d_best = d;
        best = j;
      }
    }
    if (best < 0) return;
    const int m = try_action(t, n, {ActionKind::connect, means_[static_cast<std::size_t>(best)]});
    if (m < 0) return;
    const Belief& target = vertices_[static_cast<std::size_t>(best)].belief;
    const Belief& got = vertices_[static_cast<std::size_t>(m)].belief;
    const PoseError spread = max_error(target, means_[static_cast<std::size_t>(best)], problem_.centre);
    const PoseError e = max_error(got, means_[static_cast<std::size_t>(best)], problem_.centre);
    const bool same_state = std::all_of(got.particles.begin(), got.particles.end(),
                                        [&](const Particle& p) { return p.contact == target.particles.front().contact; });
    if (same_state && e.position <= problem_.goal_position + spread.position &&
        e.angle <= problem_.goal_angle + spread.angle)
      solve_tree(t, m, best);
  }

  /// Marks tree t solved at `end`; every sibling of a split on its path gets a contingency tree.
  void solve_tree(int t, int end, int joins) {
    trees_[static_cast<std::size_t>(t)] = {trees_[static_cast<std::size_t>(t)].root, true, end, joins};
    for (int v = end; v >= 0 && vertices_[static_cast<std::size_t>(v)].tree == t; v = vertices_[static_cast<std::size_t>(v)].parent) {
      const int split = vertices_[static_cast<std::size_t>(v)].split;
      if (split < 0) continue;
      for (std::size_t s = 0; s < vertices_.size(); ++s) {
        if (vertices_[s].split != split || vertices_[s].tree >= 0) continue;
        vertices_[s].tree = static_cast<int>(trees_.size());
        trees_.push_back({static_cast<int>(s), false, -1, -1});
        check_goal(vertices_[s].tree, static_cast<int>(s));
      }
    }
  }

  Policy policy(double seconds) const {
    Policy p;
    p.planner = name();
    p.belief_space = true;
    p.planning_time = seconds;
    p.iterations = iterations_;
    p.vertices = vertices_;
    p.solved = first_unsolved() < 0;
    for (std::size_t t = 0; t < trees_.size(); ++t) {
      const TreeState& s = trees_[t];
      if (!s.solved) continue;
      PolicyBranch b;
      b.tree = static_cast<int>(t);
      for (int v = s.end; v >= 0; v = vertices_[static_cast<std::size_t>(v)].parent) {
        b.path.push_back(v);
        if (v == s.root) break;
      }
      std::reverse(b.path.begin(), b.path.end());
      b.reaches_goal = s.joins < 0;
      b.joins = s.joins;
      b.reachability = mass(s.end);
      p.branches.push_back(std::move(b));
    }
    return p;
  }

  /// The probability of reaching v: the product of the split shares on its path.
  [[nodiscard]] double mass(int v) const {
    double m = 1.0;
    for (; v >= 0; v = vertices_[static_cast<std::size_t>(v)].parent) m *= vertices_[static_cast<std::size_t>(v)].reachability;
    return m;
  }

  bool contingent_;
  PlanningProblem problem_;
  ActionContext context_;
  std::mt19937_64 rng_;
  std::vector<PolicyVertex> vertices_;
  std::vector<Isometry3d> means_;
  std::vector<int> failures_;
  std::vector<TreeState> trees_;
  int splits_ = 0;
  double u_max_ = 1e-12, d_max_ = 1e-12;
  long iterations_ = 0;
};

}  // namespace

std::unique_ptr<Planner> make_cerrt() { return std::make_unique<BeliefPlanner>(false); }
std::unique_ptr<Planner> make_concerrt() { return std::make_unique<BeliefPlanner>(true); }

}  // namespace asmplan::motion
