// The collision world against FCL, and the grasps of the whole chainsaw (issue 8; docs/performance.md:
// motion). Same meshes, same poses, same run:
//  - collide/*: one collision verdict per pose, 1000 random poses of the gripper holding the
//    motor (P2) about its assembled pose in the product (tests/motion/fcl/held_part_scene.hpp);
//    ours CollisionWorld::colliding, FCL fcl::collide over every (link, body) pair (OBBRSS trees).
//  - sweep/*: time of first contact along a 150 mm translation from the first 200 free poses
//    among them; ours CollisionWorld::first_contact (one batched query), FCL by conservative
//    advancement on fcl::distance down to eps_c / 4, the depth our sweep stops at
//    (fcl_scene.hpp: FCL 0.7's continuousCollide misses these contacts).
//  - grasps/chainsaw: motion::product_grasps, every part, pick and 4 placements of the complete
//    product, candidates, collision and IK, on 2 threads (wall time).
//  - expansion/concerrt/*: ConCERRT's first kExpansions expansions (actions of 20 particles:
//    rigid and translation sweeps, clearance, contact states) on the chainsaw's assembly tasks in
//    the complete product's order (P2 into {P1}, P3 into {P1, P2}, P14 into {P1, P2, P3}), on 2
//    threads; a digest of the policy's particles is printed, so a faster collision world can be
//    shown to explore exactly the same beliefs (docs/performance.md: belief-planner actions).
// Checks (exit status 1 when one fails): ours >= 1x FCL's per-pose time for collide, >= 5x for
// sweep (CPU time of the benchmark thread), grasps < 2 s of CPU time per core on 2 threads.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "motion/planners/planner.hpp"
#include "motion/product_grasps.hpp"
#include "motion/tasks.hpp"
#include "tests/motion/fcl/fcl_scene.hpp"
#include "tests/motion/fcl/held_part_scene.hpp"

namespace {

using namespace asmplan::motion;
using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kMinCollideSpeedup = 1.0, kMinSweepSpeedup = 5.0, kMaxGraspSeconds = 2.0;
constexpr double kSweepLength = 150.0;
constexpr std::size_t kSweeps = 200;

struct Fixture {
  fcl_check::HeldPartScene scene{"P2"};
  CollisionWorld world{scene.bodies, scene.eps_c};
  fcl_check::FclScene fcl{scene.bodies, scene.body};
  std::vector<Isometry3d> poses = scene.random_poses(1000, 7);
  /// Free starts (clear by more than eps_c) and a translation each.
  std::vector<std::pair<Isometry3d, Vector3d>> sweeps;

  Fixture() {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    for (const Isometry3d& T : poses) {
      if (sweeps.size() == kSweeps) break;
      if (world.clearance(scene.body, T, scene.eps_c).distance < scene.eps_c) continue;
      const Vector3d d = Vector3d(n(rng), n(rng), n(rng)).normalized() * kSweepLength;
      sweeps.emplace_back(T, d);
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/// Times `colliding(T)` over the fixture's poses; counts the colliding ones (collide/*).
template <typename Colliding>
void count_collisions(benchmark::State& state, const Fixture& f, Colliding colliding) {
  int hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const Isometry3d& T : f.poses) hits += colliding(T) ? 1 : 0;
  }
  state.counters["poses"] = static_cast<double>(f.poses.size());
  state.counters["colliding"] = hits;
}

/// Times `first_contact(T, d)` (the fraction of d travelled at first contact, 1 when free) over
/// the fixture's sweeps; counts the hits and averages the fraction (sweep/*).
template <typename FirstContact>
void count_sweeps(benchmark::State& state, const Fixture& f, FirstContact first_contact) {
  int hits = 0;
  double t_sum = 0.0;
  for (auto _ : state) {
    hits = 0;
    t_sum = 0.0;
    for (const auto& [T, d] : f.sweeps) {
      const Sweep s = first_contact(T, d);
      hits += s.hit ? 1 : 0;
      t_sum += s.t;
    }
  }
  state.counters["sweeps"] = static_cast<double>(f.sweeps.size());
  state.counters["hits"] = hits;
  state.counters["mean_t"] = t_sum / static_cast<double>(f.sweeps.size());
}

void CollideOurs(benchmark::State& state) {
  const Fixture& f = fixture();
  count_collisions(state, f, [&f](const Isometry3d& T) { return f.world.colliding(f.scene.body, T); });
}

void CollideFcl(benchmark::State& state) {
  const Fixture& f = fixture();
  count_collisions(state, f, [&f](const Isometry3d& T) { return f.fcl.colliding(T); });
}

void SweepOurs(benchmark::State& state) {
  const Fixture& f = fixture();
  count_sweeps(state, f, [&f](const Isometry3d& T, const Vector3d& d) { return f.world.first_contact(f.scene.body, T, d); });
}

void SweepFcl(benchmark::State& state) {
  const Fixture& f = fixture();
  count_sweeps(state, f, [&f](const Isometry3d& T, const Vector3d& d) {
    Sweep s;
    s.t = f.fcl.first_contact(T, d, 0.25 * f.scene.eps_c);
    s.hit = s.t < 1.0;
    return s;
  });
}

/// CPU time of the whole process (every thread), seconds.
double process_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void GraspsChainsaw(benchmark::State& state) {
  const asmplan::geometry::Assembly& a = fcl_check::chainsaw();
  const Cell cell = default_cell(a);
  std::vector<std::size_t> parts(a.parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) parts[i] = i;
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  double candidates = 0.0, feasible = 0.0;
  const double cpu_start = process_seconds();
  for (auto _ : state) {
    const ProductGrasps g = product_grasps(a, cell, parts);
    candidates = feasible = 0.0;
    for (const PartGrasps& p : g.parts) {
      candidates += static_cast<double>(p.candidates.size());
      for (std::size_t c = 0; c < g.contexts.size(); ++c) feasible += p.feasible_count(c);
    }
  }
  state.counters["candidates"] = candidates;
  state.counters["feasible"] = feasible;
  // CPU seconds of all threads per run, halved: the wall time on 2 idle cores when both stay busy
  // (the machine these run on is shared, so wall time alone says more about the load than the code).
  state.counters["cpu_s_per_core"] = (process_seconds() - cpu_start) / static_cast<double>(state.iterations()) / 2.0;
}

constexpr long kExpansions = 4;

/// The part's index in the chainsaw (by name).
int part_named(const asmplan::geometry::Assembly& a, const std::string& name) {
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument("bench_motion: the chainsaw has no part " + name);
}

/// FNV-1a over the policy's particle poses (rounded to 1e-9 mm) and contact states: equal for
/// two runs that explored the same beliefs.
std::uint64_t policy_digest(const Policy& policy) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::int64_t v) {
    for (int byte = 0; byte < 8; ++byte) {
      h ^= static_cast<std::uint64_t>(v >> (8 * byte)) & 0xffU;
      h *= 1099511628211ULL;
    }
  };
  for (const PolicyVertex& v : policy.vertices) {
    for (const Particle& p : v.belief.particles) {
      for (int k = 0; k < 12; ++k) mix(std::llround(1e9 * p.T_WB.matrix().data()[k]));
      for (const auto& [m, f] : p.contact.pairs) {
        for (const Feature* x : {&m, &f}) {
          mix(x->body);
          mix(static_cast<std::int64_t>(x->surface.kind));
          mix(x->surface.index);
        }
      }
    }
  }
  return h;
}

std::map<std::string, std::uint64_t>& expansion_digests() {
  static std::map<std::string, std::uint64_t> digests;
  return digests;
}

/// ConCERRT's first kExpansions expansions of `part` into `with` (assembly task, seed 1).
void ExpansionConcerrt(benchmark::State& state, const std::string& part, const std::vector<std::string>& with) {
  const asmplan::geometry::Assembly& a = fcl_check::chainsaw();
  std::vector<bool> present(a.parts.size(), false);
  for (const std::string& name : with) present[static_cast<std::size_t>(part_named(a, name))] = true;
  TaskWorld world;
  const PlanningProblem problem = assembly_task(a, part_named(a, part), present, {}, world);
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  Policy policy;
  const double cpu_start = process_seconds();
  for (auto _ : state) {
    auto planner = make_planner("concerrt");
    planner->setup(problem);
    policy = planner->solve(Termination::iterations(kExpansions));
  }
  state.counters["beliefs"] = static_cast<double>(policy.vertices.size());
  state.counters["cpu_s_per_expansion"] =
      (process_seconds() - cpu_start) / static_cast<double>(state.iterations() * kExpansions);
  expansion_digests()["expansion/concerrt/" + part] = policy_digest(policy);
}

BENCHMARK_CAPTURE(ExpansionConcerrt, P2, std::string("P2"), std::vector<std::string>{"P1"})
    ->Name("expansion/concerrt/P2")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(ExpansionConcerrt, P3, std::string("P3"), std::vector<std::string>{"P1", "P2"})
    ->Name("expansion/concerrt/P3")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(ExpansionConcerrt, P14, std::string("P14"), std::vector<std::string>{"P1", "P2", "P3"})
    ->Name("expansion/concerrt/P14")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK(CollideOurs)->Name("collide/ours")->Unit(benchmark::kMillisecond);
BENCHMARK(CollideFcl)->Name("collide/fcl")->Unit(benchmark::kMillisecond);
BENCHMARK(SweepOurs)->Name("sweep/ours")->Unit(benchmark::kMillisecond);
BENCHMARK(SweepFcl)->Name("sweep/fcl")->Unit(benchmark::kMillisecond);
BENCHMARK(GraspsChainsaw)->Name("grasps/chainsaw")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// The console output plus each benchmark's CPU and wall time per iteration, in seconds.
class TimingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& run : reports) {
      if (run.run_type != Run::RT_Iteration) continue;
      if (run.error_occurred) failures.push_back(run.benchmark_name() + ": " + run.error_message);
      const double per = run.iterations > 0 ? 1.0 / static_cast<double>(run.iterations) : 0.0;
      cpu[run.benchmark_name()] = run.cpu_accumulated_time * per;
      wall[run.benchmark_name()] = run.real_accumulated_time * per;
      if (run.counters.contains("cpu_s_per_core")) per_core[run.benchmark_name()] = run.counters.at("cpu_s_per_core").value;
    }
    benchmark::ConsoleReporter::ReportRuns(reports);
  }

  /// FCL's time / ours >= `minimum`, when both ran.
  void expect_speedup(const std::string& query, double minimum) {
    const auto ours = cpu.find(query + "/ours"), theirs = cpu.find(query + "/fcl");
    if (ours == cpu.end() || theirs == cpu.end()) return;
    const double ratio = theirs->second / ours->second;
    std::printf("%s: FCL / ours = %.1fx (check >= %.0fx)\n", query.c_str(), ratio, minimum);
    if (ratio < minimum) failures.push_back(query + ": ours is only " + std::to_string(ratio) + "x FCL");
  }

  std::map<std::string, double> cpu, wall, per_core;
  std::vector<std::string> failures;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  TimingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  reporter.expect_speedup("collide", kMinCollideSpeedup);
  reporter.expect_speedup("sweep", kMinSweepSpeedup);
  const std::string grasps = "grasps/chainsaw/iterations:3/real_time";
  if (const auto g = reporter.per_core.find(grasps); g != reporter.per_core.end()) {
    std::printf("grasps/chainsaw: %.2f s CPU per core on 2 threads, %.2f s wall (check: CPU per core < %.0f s)\n", g->second,
                reporter.wall[grasps], kMaxGraspSeconds);
    if (g->second >= kMaxGraspSeconds) reporter.failures.push_back("grasps/chainsaw took " + std::to_string(g->second) + " s per core");
  }
  for (const auto& [name, digest] : expansion_digests())
    std::printf("%s: policy digest %016llx\n", name.c_str(), static_cast<unsigned long long>(digest));
  for (const auto& failure : reporter.failures) std::fprintf(stderr, "bench_motion: check failed: %s\n", failure.c_str());
  return reporter.failures.empty() ? 0 : 1;
}
