// asm-plan over MPI ranks (issue 13, docs/performance.md: Beyond one machine): a generated
// 40-part product (a base plate carrying a grid of 39 blocks, one OBJ file per part) planned by
// `mpirun -np 1` and `-np 2`, one thread per rank, on the same machine, each rank in its own
// session (see plan()). The tool reports the
// seconds it spent in distributed jobs (grasps, motion plans, trials); the rest of a run
// (start-up, reading, relations, merging, writing) is the serial part. Besides wall time it
// reports the CPU seconds of all ranks (the children's rusage) and the load average before each
// run, so a figure measured on a loaded machine can be told from the code's. Checks, failing the
// exit status: the two runs write the same bytes, and the parallel efficiency of the
// distributable part, D1 / (2 D2), is at least 85 %.
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/bench/bench_run.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kBlocks = 39;        ///< + the base: 40 parts
constexpr double kEfficiencyGate = 0.85;

/// An axis-aligned box as an OBJ object (outward triangles).
std::string box_obj(const std::string& name, double x0, double y0, double z0, double x1, double y1, double z1) {
  std::ostringstream out;
  out << "o " << name << "\n";
  for (int k = 0; k < 8; ++k) {
    const bool x = k == 1 || k == 2 || k == 5 || k == 6, y = k == 2 || k == 3 || k == 6 || k == 7, z = k >= 4;
    out << "v " << (x ? x1 : x0) << " " << (y ? y1 : y0) << " " << (z ? z1 : z0) << "\n";
  }
  out << "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  return out.str();
}

/// The 40-part product: a 400 x 250 x 10 mm base and 8 x 5 - 1 blocks of 30 x 30 x 40 mm on a
/// 50 mm pitch standing on it; each block touches the base only, so its context is the base.
fs::path write_product(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "base.obj") << box_obj("base", 0, 0, 0, 400, 250, 10);
  for (int k = 0; k < kBlocks; ++k) {
    const double x = 10 + 50.0 * (k / 5), y = 10 + 50.0 * (k % 5);
    char name[16];
    std::snprintf(name, sizeof name, "block%02d", k);
    std::ofstream(dir / (std::string(name) + ".obj")) << box_obj(name, x, y, 10, x + 30, y + 30, 50);
  }
  return dir;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  double wall = 0.0, distributed = 0.0;
  double cpu = 0.0;   ///< user + system seconds of every process of the run
  double load = 0.0;  ///< the machine's 1-minute load average when the run started
  bool ok = false;
};

/// User + system seconds of the waited-for children so far (mpirun, its ranks, their setsid).
double children_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double load_average() {
  double load = 0.0;
  std::ifstream("/proc/loadavg") >> load;
  return load;
}
Run runs[3];  // by rank count
fs::path root;

Run plan(int ranks) {
  const fs::path out = root / ("out" + std::to_string(ranks));
  fs::create_directories(out);
  // Each rank in its own session (setsid): Linux's autogroup scheduler gives every session one
  // equal share of a busy machine, so two ranks of one session would share one rank's share. Not
  // bound to a core (--bind-to none): on a machine others load, a pinned rank cannot move off a
  // busy core.
  const std::string command = std::string(ASMPLAN_MPIEXEC) + " --oversubscribe --bind-to none --allow-run-as-root -np " +
                              std::to_string(ranks) +
                              " setsid -w " + ASMPLAN_BINARY_DIR + "/apps/asm-plan " + (root / "product").string() + " -o " + out.string() +
                              " --threads 1 --max-context 2 --placements 1 --iterations 150 --trials 40 --generations 60 > " +
                              (out / "stdout").string() + " 2> " + (out / "stderr").string();
  Run r;
  r.load = load_average();
  const double cpu_before = children_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  r.ok = std::system(command.c_str()) == 0;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpu = children_cpu_seconds() - cpu_before;
  // "asm-plan: N ranks: X s in distributed jobs (...), Y s in all"
  const std::string err = slurp(out / "stderr");
  const std::size_t at = err.rfind(" ranks: ");
  if (at == std::string::npos || std::sscanf(err.c_str() + at, " ranks: %lf", &r.distributed) != 1) r.ok = false;
  return r;
}

void BM_Plan40(benchmark::State& state) {
  const int ranks = static_cast<int>(state.range(0));
  for (auto _ : state) {
    runs[ranks] = plan(ranks);
    state.SetIterationTime(runs[ranks].wall);
  }
  state.counters["distributed_s"] = runs[ranks].distributed;
  state.counters["serial_s"] = runs[ranks].wall - runs[ranks].distributed;
  state.counters["cpu_s"] = runs[ranks].cpu;
  state.counters["load"] = runs[ranks].load;
  if (!runs[ranks].ok) state.SkipWithError("asm-plan failed or did not report its distributed seconds");
}
BENCHMARK(BM_Plan40)->ArgName("ranks")->Arg(1)->Arg(2)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  root = fs::temp_directory_path() / ("asmplan-bench-mpi-" + std::to_string(::getpid()));
  write_product(root / "product");
  const bool parsed = asmplan::bench::run_benchmarks(argc, argv);
  int status = parsed ? 0 : 1;
  if (parsed && runs[1].ok && runs[2].ok) {
    for (const char* file : {"relations.json", "plan.json", "pareto.csv"})
      if (slurp(root / "out1" / file) != slurp(root / "out2" / file)) {
        std::fprintf(stderr, "bench_mpi: %s differs between 1 and 2 ranks\n", file);
        status = 1;
      }
    const double efficiency = runs[1].distributed / (2.0 * runs[2].distributed);
    // The same ratio at the cores each run got on average (CPU / wall; 1 and 2 on an idle
    // machine, where it equals `efficiency`): on a machine others load it tells the code's loss
    // from the load's. Conservative: the 2-rank run's CPU includes its repeated serial part.
    const double share1 = runs[1].cpu / runs[1].wall, share2 = runs[2].cpu / runs[2].wall;
    const double efficiency_at_share = runs[1].distributed * share1 / (share2 * runs[2].distributed);
    std::printf("40 parts: 1 rank %.1f s (%.1f s distributed, %.1f s serial, %.1f s CPU, load %.1f); 2 ranks %.1f s "
                "(%.1f s distributed, %.1f s serial, %.1f s CPU, load %.1f); efficiency of the distributable part %.1f %% "
                "(gate %.0f %%); at the cores each run got (%.2f, %.2f) %.1f %%\n",
                runs[1].wall, runs[1].distributed, runs[1].wall - runs[1].distributed, runs[1].cpu, runs[1].load, runs[2].wall,
                runs[2].distributed, runs[2].wall - runs[2].distributed, runs[2].cpu, runs[2].load, 100.0 * efficiency,
                100.0 * kEfficiencyGate, share1, share2, 100.0 * efficiency_at_share);
    if (efficiency < kEfficiencyGate) status = 1;
  } else if (parsed) {
    status = 1;
  }
  fs::remove_all(root);
  return status;
}
