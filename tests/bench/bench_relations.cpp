// asm-relations time per stage (load, contacts, classification + kinematics, removal) on the
// 14-part chainsaw and its 10x finer tessellation (docs/performance.md: relations). Target: the
// chainsaw from file to RelationSet in under 2 s on 2 cores. Wall-clock times (UseRealTime): the
// stages run on every core oneTBB is given (all by default; --threads-like limits via
// tbb::global_control in the Threads/ variants).
// The program exits 1 when a target is missed: the chainsaw from file to RelationSet (EndToEnd)
// within 2 s on 2 cores (issue 3) and the 16-part STEP product (StepFixture/2) within 5 s (issue
// 7), each checked as process CPU time against twice the wall-time target (both cores busy the
// whole time), so that other jobs sharing the machine cannot fail it while a slower analysis does.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>

#include "bench_run.hpp"
#include "geometry/load.hpp"
#include "geometry/primitives.hpp"
#include "geometry/step_reader.hpp"
#include "relations/analyze.hpp"
#include "relations/contacts.hpp"
#include "relations/removal.hpp"

namespace {

using namespace asmplan;

std::filesystem::path dataset(const std::string& name) {
  return std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / name / "assembly.json";
}

const geometry::Assembly& assembly(const std::string& name) {
  static std::map<std::string, geometry::Assembly> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, geometry::load_assembly(dataset(name))).first;
  return it->second;
}

std::size_t triangles(const geometry::Assembly& a) {
  std::size_t n = 0;
  for (const auto& p : a.parts) n += p.mesh.triangles.size();
  return n;
}

void Load(benchmark::State& state, const std::string& name) {
  for (auto _ : state) benchmark::DoNotOptimize(geometry::load_assembly(dataset(name)));
  state.counters["triangles"] = static_cast<double>(triangles(assembly(name)));
}

/// The whole analysis with its stages as counters (seconds per run, from analyze's progress).
void Analyze(benchmark::State& state, const std::string& name) {
  const geometry::Assembly& a = assembly(name);
  const auto threads = static_cast<std::size_t>(state.range(0));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::map<std::string, double> seconds;
  for (auto _ : state) {
    benchmark::DoNotOptimize(relations::analyze(a, {}, [&](std::string_view stage, std::string_view, double s) {
      seconds[std::string(stage)] += s;
    }));
  }
  for (const auto& [stage, total] : seconds)
    state.counters[stage + "_s"] = benchmark::Counter(total / static_cast<double>(state.iterations()));
  state.counters["threads"] = static_cast<double>(threads);
}

/// Removal alone, contacts computed once outside the loop.
void Removal(benchmark::State& state, const std::string& name) {
  const geometry::Assembly& a = assembly(name);
  const relations::RelationSet rs = relations::analyze(a, {});
  std::size_t directions = 0;
  for (const auto& r : rs.removal) directions += r.directions.size();
  for (auto _ : state) benchmark::DoNotOptimize(relations::removal_directions(a, rs.contacts));
  state.counters["directions"] = static_cast<double>(directions);
  state.counters["pair_directions"] = static_cast<double>(directions * (a.parts.size() - 1));
}

/// From file to RelationSet, what `asm-relations INPUT -o relations.json` does before writing.
void EndToEnd(benchmark::State& state, const std::string& name) {
  for (auto _ : state) benchmark::DoNotOptimize(relations::analyze(geometry::load_assembly(dataset(name)), {}));
}

/// The 16-part STEP product (datasets/step/README.md) from file to RelationSet on `threads` cores:
/// STEP read (parse + XCAF transfer) and tessellation (BRepMesh + exact surfaces) from the reader,
/// the whole load (with mesh checks and mass properties), then the analysis stages. Target < 5 s.
void StepFixture(benchmark::State& state) {
  const std::filesystem::path file = std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "step" / "fixture" / "fixture.step";
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  std::map<std::string, double> seconds;
  std::size_t triangles_read = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const geometry::Assembly a = geometry::load_assembly(file);
    seconds["load"] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    relations::analyze(a, {}, [&](std::string_view stage, std::string_view, double s) { seconds[std::string(stage)] += s; });
    triangles_read = triangles(a);
    state.PauseTiming();
    const geometry::StepAssembly step = geometry::read_step(file);
    seconds["step_read"] += step.seconds.read;
    seconds["step_tessellation"] += step.seconds.tessellation;
    state.ResumeTiming();
  }
  for (const auto& [stage, total] : seconds) state.counters[stage + "_s"] = benchmark::Counter(total / static_cast<double>(state.iterations()));
  state.counters["triangles"] = static_cast<double>(triangles_read);
  state.counters["threads"] = static_cast<double>(state.range(0));
}

/// CPU seconds used so far by the calling thread.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Issue 12 scale: two UV spheres (r 50 mm, about `triangles` each) touching at one point, the
/// contact stage (surface analysis, contact search, interference) alone. Near-linear growth is
/// the target: 1M triangles in < 10 s on 2 cores (docs/performance.md: contact stage scale),
/// checked (the exit status) as process CPU time within twice that, like the targets above.
/// Check (fails the run): the pair is found in contact or, being a point contact, not; either
/// way no interference (the spheres do not overlap).
void SpheresInContact(benchmark::State& state) {
  const auto side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(state.range(0)) / 2.0)));
  geometry::Assembly a;
  for (const double z : {0.0, 100.0}) {
    geometry::Part p;
    p.name = z == 0.0 ? "lower" : "upper";
    p.mesh = geometry::sphere(Eigen::Vector3d(0, 0, z), 50.0, side, side);
    p.bbox = geometry::bounding_box(p.mesh);
    p.mass.volume = 4.0 / 3.0 * 3.141592653589793 * 50.0 * 50.0 * 50.0;
    p.mass.center_of_mass = Eigen::Vector3d(0, 0, z);
    a.parts.push_back(std::move(p));
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  double main_thread_cpu = 0.0;
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    const relations::ContactResult result = relations::find_contacts(a);
    main_thread_cpu += thread_cpu_seconds() - start;
    for (const auto& f : result.findings)
      if (f.kind == "interference") {
        std::fprintf(stderr, "bench_relations: check failed: SpheresInContact: %s\n", f.message.c_str());
        std::exit(1);
      }
  }
  state.counters["triangles_per_part"] = static_cast<double>(a.parts[0].mesh.triangles.size());
  // The calling thread's share: one sphere's surface analysis and the pair, the critical path when
  // the other sphere's analysis runs on the second core.
  state.counters["main_thread_cpu_s"] = main_thread_cpu / static_cast<double>(state.iterations());
}

/// The console output, plus each benchmark's CPU seconds per iteration for the checks.
class CheckingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration && !run.error_occurred && run.iterations > 0)
        cpu_seconds_[run.benchmark_name()] = run.cpu_accumulated_time / static_cast<double>(run.iterations);
    benchmark::ConsoleReporter::ReportRuns(runs);
  }

  /// True unless benchmark `name` ran and used more than `cpu_budget` CPU seconds per iteration.
  [[nodiscard]] bool within(const std::string& name, double cpu_budget, const char* target) const {
    const auto it = cpu_seconds_.find(name);
    if (it == cpu_seconds_.end()) return true;
    std::printf("%s: %.2f CPU s per run (check <= %.1f: %s)\n", name.c_str(), it->second, cpu_budget, target);
    if (it->second <= cpu_budget) return true;
    std::fprintf(stderr, "bench_relations: check failed: %s used %.2f CPU s, over %.1f (%s)\n", name.c_str(), it->second,
                 cpu_budget, target);
    return false;
  }

 private:
  std::map<std::string, double> cpu_seconds_;
};

}  // namespace

BENCHMARK(SpheresInContact)
    ->Arg(20000)
    ->Arg(80000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1);
// The rest of the growth curve only on request (minutes, too long for the quick mode of ctest):
// ASMPLAN_BENCH_LARGE=1 bench_relations --benchmark_filter=Spheres
[[maybe_unused]] const auto* const kLargeSpheres =
    std::getenv("ASMPLAN_BENCH_LARGE")
        ? benchmark::RegisterBenchmark("SpheresInContact", SpheresInContact)
              ->Arg(320000)
              ->Arg(1000000)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime()
              ->MeasureProcessCPUTime()
              ->Iterations(1)
        : nullptr;

BENCHMARK(StepFixture)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(Load, chainsaw, std::string("chainsaw"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Load, chainsaw_fine, std::string("chainsaw_fine"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Analyze, chainsaw, std::string("chainsaw"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Analyze, chainsaw_fine, std::string("chainsaw_fine"))
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK_CAPTURE(Removal, chainsaw, std::string("chainsaw"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Removal, chainsaw_fine, std::string("chainsaw_fine"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(EndToEnd, chainsaw, std::string("chainsaw"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

int main(int argc, char** argv) {
  CheckingReporter reporter;
  if (!asmplan::bench::run_benchmarks(argc, argv, &reporter)) return 1;
  const bool chainsaw = reporter.within("EndToEnd/chainsaw/process_time/real_time", 2 * 2.0, "chainsaw < 2 s on 2 cores");
  const bool step = reporter.within("StepFixture/2/process_time/real_time", 2 * 5.0, "STEP product < 5 s on 2 cores");
  const bool spheres = reporter.within("SpheresInContact/1000000/iterations:1/process_time/real_time", 2 * 10.0,
                                       "1M-triangle contact < 10 s on 2 cores");
  return chainsaw && step && spheres ? 0 : 1;
}
