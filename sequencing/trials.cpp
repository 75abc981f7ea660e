#include "sequencing/trials.hpp"

#include <algorithm>
#include <stdexcept>

#include "geometry/errors.hpp"
#include "parallel/bytes.hpp"
#include "sequencing/optimiser.hpp"
#include "sequencing/random_keys.hpp"

namespace asmplan::sequencing {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Follows one trial's populations: its best solution and, when asked, its available
/// non-dominated orders (SPEC 4.3).
class TrialTracker {
 public:
  explicit TrialTracker(ParetoArchive* archive) : archive_(archive) {}

  void observe(const Order& order, const Evaluation& e) {
    if (!has_best_ || better_solution(e, best_.e)) {
      best_ = {order, e};
      has_best_ = true;
    }
    if (archive_ != nullptr && e.violation <= 0.0) archive_->offer(order, e);
  }
  [[nodiscard]] TrialBest best() const { return best_; }

 private:
  ParetoArchive* archive_;
  TrialBest best_;
  bool has_best_ = false;
};

TrialBest run_permutation_trial(const AssemblyProblem& problem, const TrialOptions& options, std::vector<Order> initial,
                                Rng& rng, TrialTracker& tracker) {
  const PermutationVariation variation(options.rates);
  EvolutionOptions evolution;
  evolution.population = options.population;
  evolution.generations = options.generations;
  evolution.crossover_rate = options.rates.crossover;
  for (const Order& order : initial) tracker.observe(order, problem.evaluate(order));
  const GenerationCallback<Order> callback = [&](std::size_t, const std::vector<Individual<Order>>& population) {
    for (const auto& individual : population) tracker.observe(individual.x, individual.e);
  };
  if (options.algorithm == Algorithm::nsga3) nsga3(problem, variation, std::move(initial), evolution, rng, callback);
  else nsga2(problem, variation, std::move(initial), evolution, rng, callback);
  return tracker.best();
}

TrialBest run_mopso_trial(const AssemblyProblem& problem, const TrialOptions& options, const std::vector<Order>& initial,
                          Rng& rng, TrialTracker& tracker) {
  const RandomKeyProblem keyed(problem);
  std::vector<std::vector<double>> swarm;
  swarm.reserve(initial.size());
  for (const Order& order : initial) {
    tracker.observe(order, problem.evaluate(order));
    swarm.push_back(encode_keys(order, problem.base(), rng));
  }
  MopsoOptions mopso_options;
  mopso_options.swarm = options.population;
  mopso_options.generations = options.generations;
  const GenerationCallback<std::vector<double>> callback =
      [&](std::size_t, const std::vector<Individual<std::vector<double>>>& population) {
        for (const auto& particle : population) tracker.observe(keyed.decode(particle.x), particle.e);
      };
  mopso(keyed, std::move(swarm), 0.0, 1.0, mopso_options, rng, callback);
  return tracker.best();
}

std::size_t effective_population(const TrialOptions& options) {
  EvolutionOptions evolution;
  evolution.population = options.population;
  switch (options.algorithm) {
    case Algorithm::nsga3: return nsga3_population_size(evolution);
    case Algorithm::nsga2: return nsga2_population_size(evolution);
    case Algorithm::mopso: return options.population;
  }
  return options.population;
}

}  // namespace

const char* to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::nsga3: return "nsga3";
    case Algorithm::nsga2: return "nsga2";
    case Algorithm::mopso: return "mopso";
  }
  return "?";
}

std::uint64_t trial_seed(std::uint64_t seed, std::size_t trial) {
  return splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(trial));
}

bool ParetoArchive::offer(const Order& order, const Evaluation& e) {
  for (const auto& m : members_)
    if (pareto_dominates(m.e.f, e.f) || (m.e.f == e.f && m.x == order)) return false;
  std::erase_if(members_, [&](const Individual<Order>& m) { return pareto_dominates(e.f, m.e.f); });
  members_.push_back({order, e});
  return true;
}

std::vector<Individual<Order>> ParetoArchive::sorted() const {
  auto out = members_;
  std::sort(out.begin(), out.end(), [](const Individual<Order>& a, const Individual<Order>& b) {
    return a.e.f != b.e.f ? a.e.f < b.e.f : a.x < b.x;
  });
  return out;
}

std::size_t TrialsResult::available_trials() const {
  return static_cast<std::size_t>(std::count_if(best.begin(), best.end(), [](const TrialBest& b) { return b.available(); }));
}

double TrialsResult::available_rate() const {
  return best.empty() ? 0.0 : static_cast<double>(available_trials()) / static_cast<double>(best.size());
}

const TrialBest& TrialsResult::overall_best() const {
  if (best.empty()) throw std::logic_error("TrialsResult without trials");
  const TrialBest* winner = &best.front();
  for (const auto& b : best)
    if (better_solution(b.e, winner->e)) winner = &b;
  return *winner;
}

TrialBest run_trial(const AssemblyProblem& problem, const relations::PartGraph& graph, const TrialOptions& options,
                    std::size_t trial, ParetoArchive* archive) {
  Rng rng(trial_seed(options.seed, trial));
  TrialTracker tracker(archive);
  std::vector<Order> initial = initial_population(graph, problem.base(), options.init, effective_population(options), rng);
  if (options.algorithm == Algorithm::mopso) return run_mopso_trial(problem, options, initial, rng, tracker);
  return run_permutation_trial(problem, options, std::move(initial), rng, tracker);
}

std::string encode_trial(const TrialBest& best, const ParetoArchive& archive) {
  parallel::ByteWriter out;
  auto individual = [&](const Order& order, const Evaluation& e) {
    out.ints(order);
    out.f64s(e.f);
    out.f64(e.violation);
  };
  individual(best.order, best.e);
  out.u64(archive.members().size());
  for (const auto& m : archive.members()) individual(m.x, m.e);
  return std::move(out).bytes();
}

TrialBest decode_trial(const std::string& bytes, ParetoArchive& archive) {
  parallel::ByteReader in(bytes);
  auto individual = [&]() {
    Individual<Order> x;
    x.x = in.ints<int>();
    x.e.f = in.f64s();
    x.e.violation = in.f64();
    return x;
  };
  const Individual<Order> best = individual();
  for (std::uint64_t n = in.u64(); n > 0; --n) {
    const Individual<Order> m = individual();
    archive.offer(m.x, m.e);
  }
  if (!in.done()) throw std::runtime_error("trial record longer than its contents");
  return {best.x, best.e};
}

TrialsResult run_trials(const AssemblyProblem& problem, const relations::PartGraph& graph, const TrialOptions& options,
                        const parallel::Records& records) {
  if (options.trials == 0) throw InputError("--trials must be at least 1");
  if (options.population < 4) throw InputError("--population must be at least 4, got " + std::to_string(options.population));
  TrialsResult result;
  result.population = effective_population(options);

  // Progress over the trials done so far (known ones first), every 5 %.
  std::size_t done = 0, available = 0;
  const std::size_t step = std::max<std::size_t>(1, (options.trials + 19) / 20);
  auto count = [&](const std::string& record) {
    ParetoArchive ignored;
    ++done;
    if (decode_trial(record, ignored).available()) ++available;
  };
  for (const auto& known : records.known)
    if (known) count(*known);
  parallel::Records tracked{records.known, [&](std::size_t t, const std::string& record) {
                              if (records.on_result) records.on_result(t, record);
                              count(record);
                              if (options.progress && (done % step == 0 || done == options.trials))
                                options.progress(done, available);
                            }};
  parallel::Jobs jobs;
  jobs.count = options.trials;
  jobs.threads = options.threads;
  jobs.run = [&](std::size_t t) {
    ParetoArchive archive;
    const TrialBest best = run_trial(problem, graph, options, t, &archive);
    return encode_trial(best, archive);
  };
  const std::vector<std::string> trials = parallel::distribute(jobs, tracked);

  // Merged in trial order: the front is the same whoever ran each trial.
  result.best.reserve(trials.size());
  ParetoArchive merged;
  for (const std::string& record : trials) {
    ParetoArchive archive;
    result.best.push_back(decode_trial(record, archive));
    for (const auto& m : archive.members()) merged.offer(m.x, m.e);
  }
  result.pareto = merged.sorted();
  return result;
}

}  // namespace asmplan::sequencing
