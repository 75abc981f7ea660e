#pragma once
/// The trial runner of SPEC 4.3: T^i independent trials of T^g generations, each from its own
/// initial population (CCGI or random) and its own seeded RNG, in parallel over oneTBB with results
/// independent of the thread count. Tracks each trial's best solution over the whole run and the
/// non-dominated available orders it met, and merges them into one Pareto front.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "parallel/jobs.hpp"
#include "relations/part_graph.hpp"
#include "sequencing/ccgi.hpp"
#include "sequencing/optimiser.hpp"
#include "sequencing/permutation_operators.hpp"
#include "sequencing/problem.hpp"

namespace asmplan::sequencing {

enum class Algorithm { nsga3, nsga2, mopso };
const char* to_string(Algorithm algorithm);

struct TrialOptions {
  std::size_t trials = 1000;
  std::size_t generations = 500;
  std::size_t population = 92;  ///< NSGA-III rounds up to a multiple of 4, NSGA-II to even; MOPSO swarm
  Algorithm algorithm = Algorithm::nsga3;
  Init init = Init::ccgi;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  ///< 0: oneTBB's default
  PermutationRates rates;   ///< NSGA-III / NSGA-II operators
  /// Called (serialised) whenever another 5 % of the trials is done: trials done, how many of those
  /// found an available order.
  std::function<void(std::size_t done, std::size_t available)> progress;
};

/// The seed of trial t: splitmix64 of (seed, t), so every trial has its own stream whatever thread
/// runs it.
std::uint64_t trial_seed(std::uint64_t seed, std::size_t trial);

/// A trial's best solution over all its generations (better_solution order).
struct TrialBest {
  Order order;
  Evaluation e;
  [[nodiscard]] bool available() const { return e.violation <= 0.0; }
};

/// Non-dominated available orders, distinct orders, with their evaluations.
class ParetoArchive {
 public:
  /// Adds an available order unless some member dominates it or it is already there; drops the
  /// members it dominates. Returns true when it was added.
  bool offer(const Order& order, const Evaluation& e);
  /// Members sorted by objectives, then by order.
  [[nodiscard]] std::vector<Individual<Order>> sorted() const;
  [[nodiscard]] std::size_t size() const { return members_.size(); }
  [[nodiscard]] const std::vector<Individual<Order>>& members() const { return members_; }

 private:
  std::vector<Individual<Order>> members_;
};

struct TrialsResult {
  std::vector<TrialBest> best;            ///< per trial, in trial order
  std::vector<Individual<Order>> pareto;  ///< over all trials, sorted (ParetoArchive::sorted)
  std::size_t population = 0;             ///< the population size the algorithm used
  [[nodiscard]] std::size_t available_trials() const;
  [[nodiscard]] double available_rate() const;
  /// The best of the trials' bests (ties: the earliest trial).
  [[nodiscard]] const TrialBest& overall_best() const;
};

/// One trial (index `trial` of options.seed). Exposed for tests and benchmarks.
TrialBest run_trial(const AssemblyProblem& problem, const relations::PartGraph& graph, const TrialOptions& options,
                    std::size_t trial, ParetoArchive* archive = nullptr);

/// A trial's outcome as bytes (its best and its archive), the unit parallel::distribute moves
/// between ranks and a checkpoint stores (issue 13); decode_trial(encode_trial(x)) == x bit for bit.
std::string encode_trial(const TrialBest& best, const ParetoArchive& archive);
TrialBest decode_trial(const std::string& bytes, ParetoArchive& archive);

/// All trials, over the ranks of an MPI run and each rank's threads (parallel/jobs.hpp): results
/// merged in trial order, so the same on any rank and thread count. `records`: trials already
/// done (a checkpoint) and a hook for each newly finished one. Throws InputError for impossible
/// options (no trials, population < 4). Collective under MPI: every rank calls it.
TrialsResult run_trials(const AssemblyProblem& problem, const relations::PartGraph& graph, const TrialOptions& options,
                        const parallel::Records& records = {});

}  // namespace asmplan::sequencing
