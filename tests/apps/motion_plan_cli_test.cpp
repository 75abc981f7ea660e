// End-to-end checks of `asm-motion plan` (the built binary, SPEC 5.5-5.8, issue 9): an RRT-Connect
// plan of the chainsaw's motor into its base writes an asmplan.policy whose poses are those the
// dataset's geometry gives, the same seed writes the same policy, and bad input exits 2 with one
// line naming the option, leaving no file behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using nlohmann::json;

/// The motor P2 into the base P1 alone, noise-free (RRT-Connect: one particle per belief).
std::string motor_into_base(const std::string& extra) {
  return "plan " + chainsaw() + " --part P2 --with P1 --planner rrtconnect --time-limit 5 " + extra;
}

/// Within 1e-6 mm: the task inserts along the relations' removal direction (subassembly_task_options),
/// a computed unit vector within about 1e-9 of the axis.
void expect_translation(const json& pose, double x, double y, double z) {
  ASSERT_EQ(pose["translation"].size(), 3U);
  EXPECT_NEAR(pose["translation"][0].get<double>(), x, 1e-6);
  EXPECT_NEAR(pose["translation"][1].get<double>(), y, 1e-6);
  EXPECT_NEAR(pose["translation"][2].get<double>(), z, 1e-6);
}

void expect_identity_rotation(const json& pose) {
  ASSERT_EQ(pose["quaternion"].size(), 4U);
  EXPECT_NEAR(std::abs(pose["quaternion"][0].get<double>()), 1.0, 1e-9);
}

class MotionPlanCli : public CliHarness {
 protected:
  MotionPlanCli() : CliHarness(tool("asm-motion"), "plan-cli") {}
};

TEST_F(MotionPlanCli, RrtConnectWritesTheMotorsPolicy) {
  const Result r = run(motor_into_base("--seed 3 -o p2.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_THAT(r.out, StartsWith("rrtconnect assembly of P2: solved in "));
  EXPECT_EQ(lines(r.out), 1U) << r.out;
  EXPECT_EQ(work_files(), (std::set<std::string>{"p2.json"}));

  const json p = json::parse(slurp(work("p2.json")));
  EXPECT_EQ(p["format"], "asmplan.policy");
  EXPECT_EQ(p["version"], 1);
  EXPECT_EQ(p["input"], kChainsaw.string());
  EXPECT_EQ(p["part"], "P2");
  EXPECT_EQ(p["task"], "assembly");
  EXPECT_EQ(p["placement"], 0);
  EXPECT_EQ(p["planner"], "rrtconnect");
  EXPECT_EQ(p["gamma"], 0.95);  // gamma^a, the assembly task's (SPEC 5.8)
  EXPECT_EQ(p["particles"], 20);
  EXPECT_EQ(p["seed"], 3);
  EXPECT_EQ(p["solved"], true);
  EXPECT_EQ(p["iterations"], 0);  // the straight insertion down the bore's axis is free: tried before any sample
  // Noise-free: one particle, no spread, the whole mass reaches the goal, US 1 (docs/formats.md).
  EXPECT_EQ(p["score"]["us"], 1.0);
  EXPECT_EQ(p["score"]["final_spread"], 0.0);
  EXPECT_EQ(p["score"]["reachability"], 1.0);

  ASSERT_EQ(p["branches"].size(), 1U);
  const json& branch = p["branches"][0];
  EXPECT_EQ(branch["tree"], 0);
  EXPECT_EQ(branch["reaches_goal"], true);
  EXPECT_EQ(branch["joins"], -1);
  const json& path = branch["path"];
  ASSERT_GE(path.size(), 2U);
  ASSERT_EQ(p["mean_path"].size(), path.size());
  EXPECT_EQ(p["score"]["beliefs"], path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const json& belief = p["beliefs"].at(path[i].get<std::size_t>());
    EXPECT_EQ(belief["id"], path[i]);
    ASSERT_EQ(belief["particles"].size(), 1U);
    EXPECT_EQ(belief["spread"], 0.0);
    EXPECT_EQ(p["mean_path"][i], belief["mean"]) << i;
    expect_identity_rotation(belief["mean"]);  // the task translates the motor along its axis only
  }
  EXPECT_EQ(p["beliefs"][path[0].get<std::size_t>()]["parent"], -1);

  // Start: the boss (r 20, z 30..50 in P1's bore r 20.2, whose countersink rises at 35 degrees
  // from (r 20.2, z 48.25) to the top face, datasets/chainsaw/README.md) lifted by s is closest to
  // the cone: its bottom rim (20, 30 + s) is 0.2 sin 35 + (s - 18.25) cos 35 from it. It is out of
  // its fit at the first half-millimetre step where that reaches the start slack 2 sigma_0 +
  // 2 sigma_angle rho + eps_c (motion/tasks.cpp) = 1 + 2 x 0.5 deg x 57.2 mm (rho = half of P2's
  // box diagonal |(64, 64, 70)|) + 0.249 mm (eps_c: the relations tolerance, 0.001 x the
  // chainsaw's diagonal 249.2 mm, as in Algorithm 2) = 2.25 mm: s >= 20.85, i.e. 21 mm; plus the
  // 5 mm pre-insertion clearance: z = 26, no contact.
  const json& start = p["beliefs"][path.front().get<std::size_t>()];
  expect_translation(start["mean"], 0.0, 0.0, 26.0);
  EXPECT_TRUE(start["particles"][0]["contact"].empty());
  // Goal: the assembled pose, boss in the bore and flange on P1's top face, in contact with P1.
  const json& goal = p["beliefs"][path.back().get<std::size_t>()];
  expect_translation(goal["mean"], 0.0, 0.0, 0.0);
  const json& contact = goal["particles"][0]["contact"];
  ASSERT_FALSE(contact.empty());
  for (const json& pair : contact) {
    EXPECT_EQ(pair["moving"]["body"], 0);
    EXPECT_EQ(pair["fixed"]["body"], 0);  // P1, the only part present
  }
}

// The bolt P13 through P14's foot into P1's step floor: zero radial clearance in both bores, so
// its goal is reachable only straight down the axis. With this seed (Algorithm 2's for P13 into
// {P1, P14}) the goal bias left the start root after the first samples and RRT-Connect ran
// 29,447 iterations in 5 s without a path; the straight motion tried first solves it at once.
TEST_F(MotionPlanCli, ABoltThroughTwoTightBoresGoesStraightDownItsAxis) {
  const Result r = run("plan " + chainsaw() +
                       " --part P13 --with P1,P14 --planner rrtconnect --seed 13260408897835207087 --time-limit 5 -o p13.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json p = json::parse(slurp(work("p13.json")));
  EXPECT_EQ(p["solved"], true);
  EXPECT_EQ(p["iterations"], 0);
  for (const json& mean : p["mean_path"]) {
    EXPECT_NEAR(mean["translation"][0].get<double>(), 0.0, 1e-6);  // on the bolt's axis all the way
    EXPECT_NEAR(mean["translation"][1].get<double>(), 0.0, 1e-6);
  }
}

TEST_F(MotionPlanCli, SameSeedWritesTheSamePolicyAndGammaIsRecorded) {
  ASSERT_EQ(run(motor_into_base("--seed 7 --gamma 0.5 -o a.json")).exit_code, 0);
  ASSERT_EQ(run(motor_into_base("--seed 7 --gamma 0.5 -o b.json")).exit_code, 0);
  json a = json::parse(slurp(work("a.json"))), b = json::parse(slurp(work("b.json")));
  EXPECT_EQ(a["gamma"], 0.5);
  a.erase("planning_time");  // wall time, the only field that may differ
  b.erase("planning_time");
  EXPECT_TRUE(a == b);
}

TEST_F(MotionPlanCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string in = chainsaw();
  expect_bad_input("plan " + in + " --part P99 -o p.json", "--part: no part named \"P99\" in the assembly");
  expect_bad_input("plan " + in + " --part P2 --with P1,P99 -o p.json", "--with: no part named \"P99\"");
  expect_bad_input("plan " + in + " --part P2 --with P2 -o p.json", "--with: the moving part \"P2\"");
  expect_bad_input("plan " + in + " --part P2 --task grab -o p.json", "--task: expected pick, transport or assembly, got \"grab\"");
  expect_bad_input("plan " + in + " --part P2 --placement -1 -o p.json", "--placement: expected a placement index >= 0");
  expect_bad_input("plan " + in + " --part P2 --task transport --placement 99 -o p.json", "--placement: the base part has");
  expect_bad_input("plan " + in + " --part P2 --task pick --grasp 100000 -o p.json", "--grasp: part \"P2\" has");
  expect_bad_input("plan " + in + " --part P2 --planner prm -o p.json", "--planner: unknown planner \"prm\"");
  expect_bad_input("plan " + in + " --part P2 --particles 0 -o p.json", "--particles: expected at least 1");
  expect_bad_input("plan " + in + " --part P2 --particles many -o p.json", "--particles");
  expect_bad_input("plan " + in + " --part P2 --time-limit 0 -o p.json", "--time-limit: expected a positive number");
  expect_bad_input("plan " + in + " --part P2 --time-limit inf -o p.json", "--time-limit: expected a positive number");
  expect_bad_input("plan " + in + " --part P2 --time-limit soon -o p.json", "--time-limit");
  expect_bad_input("plan " + in + " --part P2 --gamma 1.5 -o p.json", "--gamma: expected a value in [0, 1]");
  expect_bad_input("plan " + in + " --part P2 --gamma -0.5 -o p.json", "--gamma: expected a value in [0, 1]");
  expect_bad_input("plan " + in + " --part P2 --seed -1 -o p.json", "--seed must be a whole number");
  expect_bad_input("plan " + in + " --part P2 -o missing/p.json", "-o: cannot write missing/p.json");
  expect_bad_input("plan " + quoted(work("nothing.obj")) + " --part P2 -o p.json", "nothing.obj");
  expect_bad_input("plan " + in + " -o p.json", "--part");
}

}  // namespace
}  // namespace asmplan::cli_testing
