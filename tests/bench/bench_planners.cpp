// Planner cost (SPEC 5.6; docs/performance.md: planners): our RRT-Connect against OMPL's
// RRTConnect with FCL state validity (OBBRSS BVH per mesh), on the same tasks in the same run,
// 20 seeds each: success rate and median solve time (CPU time of the calling thread, so other
// jobs on the shared cores do not inflate it). Same range (a fifth of the workspace diagonal),
// same edge resolution, same start, goal and workspace; the SO(3) part of OMPL's SE(3) distance is
// weighted by rho as ours is. OMPL and FCL are linked into this benchmark only.
//
// The belief planners: CERRT, ConCERRT and RRT-Connect on a cube localised into a corner by
// contact, same seeds: success, median time, mean US (SPEC 5.7), contact share, beliefs.
//
// The contact query where the belief planners spend their time (issue 9): contact states of the
// Factory round peg at its inserted (goal) pose, where the whole bore is within eps_c; and a
// rigid sweep (translation and rotation, conservative advancement on the sweep probes) from the
// pre-insertion pose to the goal tilted by 2 degrees, which must stop on the plate.
//
// The belief planners on peg-in-hole (belief_peg/): the Factory pegs and the generated 0.1 mm peg,
// 20 seeds of 10 s each, issue 9's table.
//
// Own checks (exit status 1): the inserted peg's contact state is the problem's goal contact and
// not empty; our RRT-Connect reaches the goal in >= 95 % of the runs of every
// task (SPEC 5.6 acceptance for the RRT family); on the corner, mean US(ConCERRT) < mean
// US(CERRT) < US(RRT-Connect) = 1 (the report's ordering); on the generated peg, CERRT and
// ConCERRT each reach the goal in >= 90 % of the runs with mean US < 1 (issue 9).
#include <benchmark/benchmark.h>

#include <fcl/fcl.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <string>
#include <vector>

#include "geometry/load.hpp"
#include "geometry/primitives.hpp"
#include "motion/planners/planner.hpp"
#include "motion/tasks.hpp"
#include "motion/uncertainty.hpp"
#include "../motion/peg_fixture.hpp"

namespace {

using namespace asmplan;
using namespace asmplan::motion;
using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr int kSeeds = 20;
constexpr double kTimeLimit = 10.0;  // s per run

double thread_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// A task: the planning problem and its meshes for FCL (static bodies, moving links).
struct Task {
  std::string name;
  TaskWorld world;
  std::unique_ptr<CollisionWorld> own_world;  // for tasks not built by assembly_task
  PlanningProblem problem;
};

Isometry3d at(const Vector3d& t) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = t;
  return T;
}

/// A cube going around a wall that blocks the straight line (tests/motion/planner_test.cpp).
std::unique_ptr<Task> wall_task() {
  auto task = std::make_unique<Task>();
  task->name = "wall_detour";
  task->own_world = std::make_unique<CollisionWorld>(
      std::vector<StaticBody>{{make_shape("floor", geometry::box({-150, -150, -20}, {150, 150, 0})), Isometry3d::Identity()},
                              {make_shape("wall", geometry::box({-5, -60, 0}, {5, 60, 80})), Isometry3d::Identity()}},
      0.4);
  PlanningProblem& p = task->problem;
  p.world = task->own_world.get();
  p.body = MovingBody{{Link{make_shape("cube", geometry::box({-10, -10, -10}, {10, 10, 10})), Isometry3d::Identity()}}};
  p.rho = p.body.radius();
  p.workspace = Eigen::AlignedBox3d(Vector3d(-120, -120, 10.5), Vector3d(120, 120, 60));
  p.start = at({-60, 0, 30});
  p.goal = at({60, 0, 30});
  return task;
}

/// A cube localised into a corner by contact (tests/motion/planner_test.cpp): floor and two walls,
/// the goal touching all three, orientation exact (no action here can localise it).
std::unique_ptr<Task> corner_task() {
  auto task = std::make_unique<Task>();
  task->name = "corner";
  const auto fixed = [](const char* name, const Vector3d& lo, const Vector3d& hi) {
    return StaticBody{make_shape(name, geometry::box(lo, hi)), Isometry3d::Identity()};
  };
  task->own_world = std::make_unique<CollisionWorld>(
      std::vector<StaticBody>{fixed("floor", {-150, -150, -20}, {150, 150, 0}), fixed("wall_x", {-100, -150, 0}, {-80, 150, 60}),
                              fixed("wall_y", {-80, -100, 0}, {150, -80, 60})},
      0.4);
  PlanningProblem& p = task->problem;
  p.world = task->own_world.get();
  p.body = MovingBody{{Link{make_shape("cube", geometry::box({-10, -10, -10}, {10, 10, 10})), Isometry3d::Identity()}}};
  p.rho = p.body.radius();
  p.workspace = Eigen::AlignedBox3d(Vector3d(-75, -75, 5), Vector3d(60, 60, 60));
  p.start = at({0, 0, 40});
  p.goal = at({-70 + 0.05, -70 + 0.05, 10 + 0.05});
  p.goal_contact = p.world->contact_state(p.body, p.goal);
  p.noise.sigma_angle = 0.0;
  p.sample_angle = 0.0;
  return task;
}

std::unique_ptr<Task> factory_task(const std::string& manifest) {
  auto task = std::make_unique<Task>();
  task->name = std::filesystem::path(manifest).stem().string();
  const geometry::Assembly a =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_SOURCE_DIR) / "datasets" / "factory_insertion" / manifest);
  task->problem = assembly_task(a, 1, {true, false}, {}, task->world);
  return task;
}

const std::vector<std::unique_ptr<Task>>& tasks() {
  static const std::vector<std::unique_ptr<Task>> all = [] {
    std::vector<std::unique_ptr<Task>> v;
    v.push_back(wall_task());
    v.push_back(factory_task("round_peg.json"));
    v.push_back(factory_task("rectangular_peg.json"));
    return v;
  }();
  return all;
}

std::shared_ptr<fcl::CollisionGeometryd> fcl_mesh(const geometry::Mesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

/// OMPL's RRTConnect with FCL validity on the task: whether it solved, and its CPU time.
std::pair<bool, double> ompl_run(const Task& task, std::uint64_t seed) {
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  const PlanningProblem& p = task.problem;
  std::vector<fcl::CollisionObjectd> statics;
  for (const StaticBody& b : p.world->bodies()) statics.emplace_back(fcl_mesh(b.shape->mesh()), b.T_WS);
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> links;
  for (const Link& l : p.body.links) links.push_back(fcl_mesh(l.shape->mesh()));

  ompl::RNG::setSeed(seed);
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int k = 0; k < 3; ++k) {
    bounds.setLow(static_cast<unsigned>(k), p.workspace.min()[k]);
    bounds.setHigh(static_cast<unsigned>(k), p.workspace.max()[k]);
  }
  space->setBounds(bounds);
  space->setSubspaceWeight(1, p.rho);
  og::SimpleSetup ss(space);
  const auto pose_of = [](const ob::State* s) {
    const auto* se3 = s->as<ob::SE3StateSpace::StateType>();
    const auto& r = se3->rotation();
    Isometry3d T = Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    T.translation() = Vector3d(se3->getX(), se3->getY(), se3->getZ());
    return T;
  };
  ss.setStateValidityChecker([&](const ob::State* s) {
    const Isometry3d T = pose_of(s);
    for (std::size_t l = 0; l < links.size(); ++l) {
      fcl::CollisionObjectd moving(links[l], T * p.body.links[l].T_BL);
      for (const auto& o : statics) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(&moving, &o, request, result) > 0) return false;
      }
    }
    return true;
  });
  const double diagonal = p.workspace.sizes().norm();
  const double resolution = std::max(p.world->eps_c(), 0.005 * diagonal);  // ours (geometric_planners.cpp)
  ss.getSpaceInformation()->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
  const auto set = [&](ob::ScopedState<ob::SE3StateSpace>& s, const Isometry3d& T) {
    const Eigen::Quaterniond q(T.linear());
    s->setXYZ(T.translation().x(), T.translation().y(), T.translation().z());
    s->rotation().w = q.w();
    s->rotation().x = q.x();
    s->rotation().y = q.y();
    s->rotation().z = q.z();
  };
  ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
  set(start, p.start);
  set(goal, p.goal);
  ss.setStartAndGoalStates(start, goal, 1e-6);
  if (seed == 1 && !ss.getSpaceInformation()->isValid(goal.get()))
    std::fprintf(stderr, "%s: FCL finds the goal pose in collision (the meshes touch or overlap there)\n", task.name.c_str());
  auto planner = std::make_shared<og::RRTConnect>(ss.getSpaceInformation());
  planner->setRange(0.2 * diagonal);
  ss.setPlanner(planner);
  ss.setup();
  const double t0 = thread_seconds();
  const ob::PlannerStatus status = ss.solve(kTimeLimit);
  const double t = thread_seconds() - t0;
  return {status == ob::PlannerStatus::EXACT_SOLUTION, t};
}

std::pair<bool, double> our_run(const Task& task, std::uint64_t seed) {
  PlanningProblem p = task.problem;
  p.seed = seed;
  auto planner = make_planner("rrtconnect");
  planner->setup(p);
  const double t0 = thread_seconds();
  const Policy policy = planner->solve(Termination::seconds(kTimeLimit));
  return {policy.solved, thread_seconds() - t0};
}

struct Outcome {
  double success = 0.0;
  double median = 0.0;
  double mean_us = 0.0;  ///< over the solved runs
  double contact_share = 0.0;
  double beliefs = 0.0;
};
std::map<std::string, Outcome> outcomes;  // "<task>/<planner>"

template <class Run>
void run_seeds(benchmark::State& state, const Task& task, const std::string& planner, Run run) {
  for (auto _ : state) {
    std::vector<double> times;
    int solved = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const auto [ok, t] = run(task, static_cast<std::uint64_t>(seed));
      solved += ok;
      if (ok) times.push_back(t);
    }
    std::sort(times.begin(), times.end());
    Outcome o;
    o.success = static_cast<double>(solved) / kSeeds;
    o.median = times.empty() ? 0.0 : times[times.size() / 2];
    outcomes[task.name + "/" + planner] = o;
    state.counters["success"] = o.success;
    state.counters["median_s"] = o.median;
  }
}

/// `planner` on `task` for seeds 1..seeds, each run stopped by its own `budget()` (a time limit
/// starts with its run): success share, median wall time of the solved runs (the particles run on
/// TBB workers, which the calling thread's CPU time misses), mean US, contact share and beliefs
/// over the solved ones; `iterations` sums every run's.
Outcome outcome_over_seeds(const Task& task, const std::string& planner, int seeds,
                           const std::function<Termination()>& budget, long& iterations) {
  std::vector<double> times;
  Outcome o;
  int solved = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    PlanningProblem p = task.problem;
    p.seed = static_cast<std::uint64_t>(seed);
    auto x = make_planner(planner);
    x->setup(p);
    const Policy policy = x->solve(budget());
    iterations += policy.iterations;
    if (!policy.solved) continue;
    const PolicyScore s = score(policy, p.gamma, p.rho);
    ++solved;
    times.push_back(policy.planning_time);
    o.mean_us += s.us;
    o.contact_share += s.contact_share;
    o.beliefs += s.beliefs;
  }
  std::sort(times.begin(), times.end());
  o.success = static_cast<double>(solved) / seeds;
  o.median = times.empty() ? 0.0 : times[times.size() / 2];
  if (solved > 0) {
    o.mean_us /= solved;
    o.contact_share /= solved;
    o.beliefs /= solved;
  }
  return o;
}

void report_outcome(benchmark::State& state, const Outcome& o) {
  state.counters["success"] = o.success;
  state.counters["median_s"] = o.median;
  state.counters["mean_US"] = o.mean_us;
  state.counters["contact_share"] = o.contact_share;
  state.counters["beliefs"] = o.beliefs;
}

/// SPEC 5.6 / report Fig. 7 on the corner task: CERRT, ConCERRT (gamma 0.95) and RRT-Connect,
/// kSeeds seeds of at most 4000 iterations each: success, median wall time, mean US, contact share.
void belief_seeds(benchmark::State& state, const Task& task, const std::string& planner) {
  for (auto _ : state) {
    long iterations = 0;
    const Outcome o = outcome_over_seeds(task, planner, kSeeds, [] { return Termination::iterations(4000); }, iterations);
    outcomes[task.name + "/" + planner] = o;
    report_outcome(state, o);
  }
}

/// CERRT and ConCERRT on peg-in-hole assembly tasks (sigma_0 = 0.5 mm and 0.5 deg, N = 20, gamma
/// 0.95): the Factory round and rectangular pegs and the generated 0.1 mm-clearance peg
/// (tests/motion/peg_fixture.hpp), kPegSeeds seeds of kTimeLimit each: success, median wall time
/// of the solved runs, mean US, contact share and beliefs (issue 9's table, docs/performance.md:
/// planners). Checked (exit status 1 otherwise): both solve the generated peg in >= 90 % of the
/// runs with mean US < 1; the Factory pegs are reported only (not solved yet).
constexpr int kPegSeeds = 20;
void peg_seeds(benchmark::State& state, const Task& task, const std::string& planner) {
  for (auto _ : state) {
    long iterations = 0;
    const Outcome o = outcome_over_seeds(task, planner, kPegSeeds, [] { return Termination::seconds(kTimeLimit); }, iterations);
    outcomes[task.name + "/" + planner] = o;
    report_outcome(state, o);
    state.counters["iterations_per_run"] = static_cast<double>(iterations) / kPegSeeds;
  }
}

/// The generated peg of tests/motion/peg_fixture.hpp as an assembly task.
std::unique_ptr<Task> generated_peg_task() {
  auto task = std::make_unique<Task>();
  task->name = "generated_peg";
  static const geometry::Assembly assembly = motion::testing::generated_peg_assembly();
  task->problem = assembly_task(assembly, 1, {true, false}, {}, task->world);
  return task;
}

/// CollisionWorld::contact_state of the peg at its goal pose, the per-particle query of every action.
bool g_inserted_contacts_ok = true;
void inserted_contacts(benchmark::State& state, const Task& task) {
  const PlanningProblem& p = task.problem;
  ContactState contact;
  for (auto _ : state) {
    contact = p.world->contact_state(p.body, p.goal);
    benchmark::DoNotOptimize(contact);
  }
  state.counters["pairs"] = static_cast<double>(contact.pairs.size());
  if (contact.pairs.empty() || !(contact == p.goal_contact)) g_inserted_contacts_ok = false;
}

/// CollisionWorld::first_contact from the peg's start to its goal tilted 2 degrees about x.
bool g_rigid_sweep_ok = true;
void rigid_sweep(benchmark::State& state, const Task& task) {
  const PlanningProblem& p = task.problem;
  Isometry3d tilted = p.goal;
  tilted.linear() = Eigen::AngleAxisd(2.0 * M_PI / 180.0, Vector3d::UnitX()).toRotationMatrix();
  Sweep sweep;
  for (auto _ : state) {
    sweep = p.world->first_contact(p.body, p.start, tilted);
    benchmark::DoNotOptimize(sweep);
  }
  state.counters["t"] = sweep.t;
  if (!sweep.hit || !(sweep.t < 1.0)) g_rigid_sweep_ok = false;
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  for (const auto& task : tasks()) {
    const Task* t = task.get();
    benchmark::RegisterBenchmark(("rrtconnect/ours/" + t->name).c_str(),
                                 [t](benchmark::State& s) { run_seeds(s, *t, "ours", our_run); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
    benchmark::RegisterBenchmark(("rrtconnect/ompl_fcl/" + t->name).c_str(),
                                 [t](benchmark::State& s) { run_seeds(s, *t, "ompl", ompl_run); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  static const std::unique_ptr<Task> corner = corner_task();
  for (const char* planner : {"rrtconnect", "cerrt", "concerrt"})
    benchmark::RegisterBenchmark((std::string("belief/") + planner + "/corner").c_str(),
                                 [planner](benchmark::State& s) { belief_seeds(s, *corner, planner); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  static const std::unique_ptr<Task> generated_peg = generated_peg_task();
  for (const Task* peg : {generated_peg.get(), tasks()[1].get(), tasks()[2].get()})
    for (const char* planner : {"cerrt", "concerrt"})
      benchmark::RegisterBenchmark((std::string("belief_peg/") + planner + "/" + peg->name).c_str(),
                                   [planner, peg](benchmark::State& s) { peg_seeds(s, *peg, planner); })
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
  {
    const Task* peg = tasks()[1].get();
    benchmark::RegisterBenchmark(("contacts/inserted/" + peg->name).c_str(),
                                 [peg](benchmark::State& s) { inserted_contacts(s, *peg); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("sweep/rigid/" + peg->name).c_str(), [peg](benchmark::State& s) { rigid_sweep(s, *peg); })
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  int status = 0;
  if (!g_inserted_contacts_ok) {
    std::fprintf(stderr, "bench_planners: contacts/inserted: the peg's contact state is empty or not the goal's\n");
    status = 1;
  }
  if (!g_rigid_sweep_ok) {
    std::fprintf(stderr, "bench_planners: sweep/rigid: the tilted peg's sweep does not stop before the goal\n");
    status = 1;
  }
  for (const auto& task : tasks()) {
    const auto ours = outcomes.find(task->name + "/ours");
    if (ours == outcomes.end()) continue;  // filtered out
    const auto ompl = outcomes.find(task->name + "/ompl");
    std::printf("%s: ours %.0f %% median %.4f s", task->name.c_str(), 100 * ours->second.success, ours->second.median);
    if (ompl != outcomes.end())
      std::printf(", OMPL+FCL %.0f %% median %.4f s", 100 * ompl->second.success, ompl->second.median);
    std::printf("\n");
    if (ours->second.success < 0.95) {
      std::fprintf(stderr, "bench_planners: %s: our RRT-Connect reached the goal in %.0f %% < 95 %% of runs\n",
                   task->name.c_str(), 100 * ours->second.success);
      status = 1;
    }
  }
  // Issue 9 on the generated peg: CERRT and ConCERRT reach the goal in >= 90 % of 20 runs of 10 s,
  // with US < 1. The report's ordering of their US is printed, not checked: it does not hold here
  // (docs/performance.md: both take the same one-action insertion on most seeds).
  for (const char* planner : {"cerrt", "concerrt"}) {
    const auto o = outcomes.find(std::string("generated_peg/") + planner);
    if (o == outcomes.end()) continue;  // filtered out
    std::printf("generated_peg: %s %.0f %% mean US %.3g\n", planner, 100 * o->second.success, o->second.mean_us);
    if (o->second.success < 0.9 || !(o->second.mean_us < 1.0)) {
      std::fprintf(stderr, "bench_planners: generated_peg: %s reached the goal in %.0f %% < 90 %% of runs or US >= 1\n",
                   planner, 100 * o->second.success);
      status = 1;
    }
  }
  // The report's ordering (Fig. 7): mean US(ConCERRT) < mean US(CERRT) < 1 = US(RRT-Connect).
  const auto cerrt = outcomes.find("corner/cerrt"), concerrt = outcomes.find("corner/concerrt"),
             rrt = outcomes.find("corner/rrtconnect");
  if (cerrt != outcomes.end() && concerrt != outcomes.end() && rrt != outcomes.end()) {
    std::printf("corner: mean US ConCERRT %.3g (%.0f %%), CERRT %.3g (%.0f %%), RRT-Connect %.3g (%.0f %%)\n",
                concerrt->second.mean_us, 100 * concerrt->second.success, cerrt->second.mean_us,
                100 * cerrt->second.success, rrt->second.mean_us, 100 * rrt->second.success);
    if (!(concerrt->second.mean_us < cerrt->second.mean_us && cerrt->second.mean_us < rrt->second.mean_us)) {
      std::fprintf(stderr, "bench_planners: corner: the US ordering ConCERRT < CERRT < RRT-Connect does not hold\n");
      status = 1;
    }
  }
  return status;
}
