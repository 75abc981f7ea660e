// asm-sequence benchmarks (issue 4, docs/performance.md: sequencing):
//  - time per trial (population 92, 500 generations, objectives d,e) of our NSGA-III, NSGA-II and
//    MOPSO and of pagmo2's nsga2 on the same problem through random keys, same initial orders;
//    ours must be at least 2x faster than pagmo's;
//  - the full run, 1000 trials x 500 generations on 2 threads, which must take under 60 s;
//  - the table "available rate x algorithm x init" over 1000 trials per cell.
// Product: tests/data/chainsaw_like_relations.json (14 parts), or --relations FILE. --quick runs
// only the per-trial timings.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>
#include <string>
#include <vector>

#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "sequencing/random_keys.hpp"
#include "sequencing/trials.hpp"

namespace {

using namespace asmplan;
using namespace asmplan::sequencing;

constexpr std::size_t kPopulation = 92, kGenerations = 500, kFullTrials = 1000, kThreads = 2;

struct Product {
  relations::RelationSet relations;
  std::unique_ptr<AssemblyProblem> problem;
  relations::PartGraph graph;
};

std::string g_relations = ASMPLAN_SOURCE_DIR "/tests/data/chainsaw_like_relations.json";

const Product& product() {
  static const Product p = [] {
    Product out;
    out.relations = relations::read_relations(g_relations);
    out.problem = std::make_unique<AssemblyProblem>(out.relations, ProblemOptions{});
    out.graph = relations::build_part_graph(out.relations);
    return out;
  }();
  return p;
}

/// The sequencing problem as a pagmo user-defined problem over random keys in [0, 1]^(N-1);
/// unconstrained, as pagmo's nsga2 requires: unavailable orders have every objective 1 anyway.
struct PagmoSequencing {
  const AssemblyProblem* problem = nullptr;
  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& keys) const {
    return problem->evaluate(decode_keys(keys, problem->parts(), problem->base())).f;
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const auto d = static_cast<std::size_t>(problem->parts() - 1);
    return {pagmo::vector_double(d, 0.0), pagmo::vector_double(d, 1.0)};
  }
  [[nodiscard]] pagmo::vector_double::size_type get_nobj() const { return problem->objectives(); }
};

/// One pagmo nsga2 trial (library defaults cr 0.95, eta_c 10, m 0.01, eta_m 50) from the same CCGI
/// orders our trial t starts from; its best is taken from the final population.
TrialBest pagmo_trial(std::size_t trial) {
  const Product& p = product();
  Rng rng(trial_seed(1, trial));
  const auto initial = initial_population(p.graph, p.problem->base(), Init::ccgi, kPopulation, rng);
  pagmo::problem problem{PagmoSequencing{p.problem.get()}};
  pagmo::population population{problem, 0u, static_cast<unsigned>(trial)};
  for (const Order& order : initial) population.push_back(encode_keys(order, p.problem->base(), rng));
  const pagmo::algorithm algorithm{pagmo::nsga2(static_cast<unsigned>(kGenerations), 0.95, 10., 0.01, 50.,
                                                static_cast<unsigned>(trial))};
  population = algorithm.evolve(population);
  TrialBest best;
  bool first = true;
  for (const auto& keys : population.get_x()) {
    const Order order = decode_keys(keys, p.problem->parts(), p.problem->base());
    const Evaluation e = p.problem->evaluate(order);
    if (first || better_solution(e, best.e)) best = {order, e};
    first = false;
  }
  return best;
}

std::map<std::string, double> g_seconds_per_trial;

void record(benchmark::State& state, const std::string& name, std::size_t trials, std::size_t available) {
  state.counters["available_rate"] = static_cast<double>(available) / static_cast<double>(std::max<std::size_t>(trials, 1));
  state.SetLabel(name);
}

void BM_OurTrial(benchmark::State& state, Algorithm algorithm) {
  const Product& p = product();
  TrialOptions options;
  options.algorithm = algorithm;
  options.population = kPopulation;
  options.generations = kGenerations;
  std::size_t trial = 0, available = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const TrialBest best = run_trial(*p.problem, p.graph, options, trial++);
    available += best.available() ? 1 : 0;
    benchmark::DoNotOptimize(best.e.f.data());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  g_seconds_per_trial[std::string("ours ") + to_string(algorithm)] = seconds / static_cast<double>(trial);
  record(state, to_string(algorithm), trial, available);
}

void BM_PagmoNsga2Trial(benchmark::State& state) {
  std::size_t trial = 0, available = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const TrialBest best = pagmo_trial(trial++);
    available += best.available() ? 1 : 0;
    benchmark::DoNotOptimize(best.e.f.data());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  g_seconds_per_trial["pagmo nsga2"] = seconds / static_cast<double>(trial);
  record(state, "pagmo nsga2", trial, available);
}

struct Cell {
  double seconds = 0.0, rate = 0.0;
};
std::map<std::pair<std::string, std::string>, Cell> g_table;

/// 1000 trials x 500 generations on 2 threads: the full run of SPEC 4.3 (and one table cell).
void BM_FullRun(benchmark::State& state, Algorithm algorithm, Init init) {
  const Product& p = product();
  TrialOptions options;
  options.trials = kFullTrials;
  options.generations = kGenerations;
  options.population = kPopulation;
  options.algorithm = algorithm;
  options.init = init;
  options.threads = kThreads;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const TrialsResult result = run_trials(*p.problem, p.graph, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    g_table[{to_string(algorithm), to_string(init)}] = {seconds, result.available_rate()};
    state.counters["available_rate"] = result.available_rate();
    state.counters["pareto_size"] = static_cast<double>(result.pareto.size());
  }
}

/// The summary the issue asks for, after all benchmarks; false when a target is missed.
bool print_summary(bool full) {
  bool ok = true;
  std::printf("\nsequencing on %s (%d parts), population %zu, %zu generations\n", g_relations.c_str(), product().problem->parts(),
              kPopulation, kGenerations);
  for (const auto& [name, seconds] : g_seconds_per_trial) std::printf("  %-14s %8.1f ms per trial\n", name.c_str(), 1e3 * seconds);
  if (g_seconds_per_trial.contains("ours nsga3") && g_seconds_per_trial.contains("pagmo nsga2")) {
    const double ratio = g_seconds_per_trial["pagmo nsga2"] / g_seconds_per_trial["ours nsga3"];
    std::printf("  pagmo nsga2 / ours nsga3 time per trial: %.2fx (target >= 2x): %s\n", ratio, ratio >= 2.0 ? "ok" : "MISSED");
    ok = ok && ratio >= 2.0;
  }
  if (full) {
    const auto it = g_table.find({"nsga3", "ccgi"});
    if (it != g_table.end()) {
      std::printf("  full run nsga3+ccgi, %zu trials on %zu threads: %.1f s (target < 60 s): %s\n", kFullTrials, kThreads,
                  it->second.seconds, it->second.seconds < 60.0 ? "ok" : "MISSED");
      ok = ok && it->second.seconds < 60.0;
    }
    std::printf("\n  available rate over %zu trials | init ccgi | init random | seconds (ccgi / random)\n", kFullTrials);
    for (const char* algorithm : {"nsga3", "nsga2", "mopso"}) {
      const Cell c = g_table[{algorithm, "ccgi"}], r = g_table[{algorithm, "random"}];
      std::printf("  %-29s | %8.1f %% | %10.1f %% | %.1f / %.1f\n", algorithm, 100 * c.rate, 100 * r.rate, c.seconds, r.seconds);
    }
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  bool full = true;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) full = false;
    else if (std::strcmp(argv[i], "--relations") == 0 && i + 1 < argc) g_relations = argv[++i];
    else rest.push_back(argv[i]);
  }
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 1;

  benchmark::RegisterBenchmark("trial/ours_nsga3", BM_OurTrial, Algorithm::nsga3)->Unit(benchmark::kMillisecond)->MinTime(3);
  benchmark::RegisterBenchmark("trial/ours_nsga2", BM_OurTrial, Algorithm::nsga2)->Unit(benchmark::kMillisecond)->MinTime(3);
  benchmark::RegisterBenchmark("trial/ours_mopso", BM_OurTrial, Algorithm::mopso)->Unit(benchmark::kMillisecond)->MinTime(3);
  benchmark::RegisterBenchmark("trial/pagmo_nsga2", BM_PagmoNsga2Trial)->Unit(benchmark::kMillisecond)->MinTime(3);
  if (full)
    for (Algorithm algorithm : {Algorithm::nsga3, Algorithm::nsga2, Algorithm::mopso})
      for (Init init : {Init::ccgi, Init::random})
        benchmark::RegisterBenchmark((std::string("full_1000x500/") + to_string(algorithm) + "_" + to_string(init)).c_str(),
                                     BM_FullRun, algorithm, init)
            ->Unit(benchmark::kSecond)
            ->Iterations(1)
            ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return print_summary(full) ? 0 : 1;
}
