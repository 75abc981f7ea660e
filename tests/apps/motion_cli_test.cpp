// End-to-end checks of `asm-motion grasps` (the built binary): the asmplan.grasps file and its
// summary table agree, the cell it writes reads back to the same answer, --threads does not change
// it, and bad input exits 2 with one line naming the option or field, leaving no file behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using nlohmann::json;

class MotionCli : public CliHarness {
 protected:
  MotionCli() : CliHarness(tool("asm-motion"), "motion-cli") {}
};

TEST_F(MotionCli, GraspsFileAndTableAgree) {
  const Result r = run("grasps " + chainsaw() + " --part P2 --part P4 --placements 2 -o grasps.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json g = json::parse(slurp(work("grasps.json")));
  EXPECT_EQ(g["format"], "asmplan.grasps");
  EXPECT_EQ(g["version"], 1);
  EXPECT_EQ(g["cell"], "default");
  EXPECT_EQ(g["base"], "P1");
  ASSERT_EQ(g["contexts"].size(), 3U);
  EXPECT_EQ(g["contexts"][0]["name"], "pick");
  EXPECT_EQ(g["contexts"][1]["name"], "assembled/0");
  EXPECT_EQ(g["contexts"][1]["placement_kind"], "assembled");
  EXPECT_EQ(g["contexts"][2]["placement_kind"], "resting");
  ASSERT_EQ(g["parts"].size(), 2U);
  EXPECT_EQ(g["parts"][0]["name"], "P2");
  EXPECT_EQ(g["parts"][0]["tool"], "gripper");
  EXPECT_EQ(g["parts"][1]["name"], "P4");
  EXPECT_EQ(g["parts"][1]["tool"], "screwdriver");

  // Table: a header, then one row per part with feasible/total per context, as in the file.
  std::istringstream table(r.out);
  std::string line;
  std::getline(table, line);
  EXPECT_THAT(line, ::testing::MatchesRegex("part +tool +pick +assembled/0 +assembled/1"));
  for (const json& part : g["parts"]) {
    int feasible[3] = {0, 0, 0};
    for (const json& grasp : part["grasps"]) {
      ASSERT_EQ(grasp["feasibility"].size(), 3U);
      for (int c = 0; c < 3; ++c) {
        const json& f = grasp["feasibility"][static_cast<std::size_t>(c)];
        feasible[c] += f["feasible"].get<bool>() ? 1 : 0;
        EXPECT_EQ(f.contains("reason"), !f["feasible"].get<bool>());
      }
    }
    const std::size_t total = part["grasps"].size();
    ASSERT_GT(total, 0U);
    std::getline(table, line);
    std::string expected = part["name"].get<std::string>() + " +" + part["tool"].get<std::string>();
    for (int c = 0; c < 3; ++c) {
      expected += " +" + std::to_string(feasible[c]) + "/" + std::to_string(total);
      EXPECT_EQ(part["summary"][g["contexts"][static_cast<std::size_t>(c)]["name"].get<std::string>()]["feasible"], feasible[c]);
    }
    EXPECT_THAT(line, ::testing::MatchesRegex(expected));
    EXPECT_GT(feasible[0], 0) << part["name"] << " in its tray";
  }
  // The gripper spans the motor (datasets/chainsaw/README.md) between opposite faces: across its
  // body, flange or boss (diameters 52, 64, 40, as 48-gons a little less), end to end (70), across
  // the flange (6), or from the flange's underside to the top (z 50..100) at a fingertip depth that
  // ends the pads 1 mm short of a neighbour's face (motion/grasps).
  for (const json& grasp : g["parts"][0]["grasps"]) {
    const double w = grasp["width"].get<double>();
    const bool known = std::abs(w - 52.0) < 1.0 || std::abs(w - 64.0) < 1.0 || std::abs(w - 40.0) < 1.0 ||
                       std::abs(w - 70.0) < 1e-6 || std::abs(w - 6.0) < 1e-6 || std::abs(w - 50.0) < 1e-6;
    EXPECT_TRUE(known) << w;
  }
}

TEST_F(MotionCli, WrittenCellReadsBackToTheSameGrasps) {
  ASSERT_EQ(run("grasps " + chainsaw() + " --part P3 --placements 1 --write-cell cell.json -o a.json").exit_code, 0);
  const Result r = run("grasps " + chainsaw() + " --part P3 --placements 1 --cell cell.json --threads 1 -o b.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json a = json::parse(slurp(work("a.json"))), b = json::parse(slurp(work("b.json")));
  EXPECT_EQ(b["cell"], "cell.json");
  a.erase("cell");
  b.erase("cell");
  // The cell's poses pass through rpy text, so IK's residuals (all far below 0.1 mm when reached)
  // move in their last digits; every verdict, reason and pose stays the same.
  for (json* g : {&a, &b})
    for (json& part : (*g)["parts"])
      for (json& grasp : part["grasps"])
        for (json& f : grasp["feasibility"])
          if (f.contains("ik")) {
            f["ik"].erase("position_error_mm");
            f["ik"].erase("rotation_error_deg");
          }
  EXPECT_TRUE(a == b);
}

TEST_F(MotionCli, RelationsGiveLabelsAndTolerance) {
  // asm-relations' output, with P4 relabelled by hand from bolt to graspable: the gripper takes it,
  // and every check uses the file's tolerance as eps_c.
  const Result made = run(tool("asm-relations"), chainsaw() + " -o r.json");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  json relations = json::parse(slurp(work("r.json")));
  for (json& part : relations["parts"])
    if (part["name"] == "P4") part["label"] = "graspable";
  input("edited.json", relations.dump());
  const Result r = run("grasps " + chainsaw() + " --relations edited.json --part P4 --part P2 --placements 1 -o g.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json g = json::parse(slurp(work("g.json")));
  ASSERT_EQ(g["parts"].size(), 2U);
  EXPECT_EQ(g["parts"][0]["name"], "P2");  // input order, whatever the order of --part
  EXPECT_EQ(g["parts"][1]["name"], "P4");
  EXPECT_EQ(g["parts"][1]["label"], "graspable");
  EXPECT_EQ(g["parts"][1]["tool"], "gripper");
  for (const json& part : g["parts"]) EXPECT_DOUBLE_EQ(part["eps_c"].get<double>(), relations["tolerance"].get<double>());
}

TEST_F(MotionCli, BadInputExitsTwoWithOneLine) {
  expect_bad_input("grasps " + chainsaw() + " --placements 0 -o g.json", "--placements must be at least 1, got 0");
  expect_bad_input("grasps " + chainsaw() + " --part P99 -o g.json", "--part: no part named 'P99' in the input");
  expect_bad_input("grasps " + chainsaw() + " --part P2 -o missing/g.json", "-o: cannot write missing/g.json");
  expect_bad_input("grasps " + quoted(work("nothing.obj")) + " -o g.json", "nothing.obj");
  input("cell.json", R"({"format": "asmplan.cell", "version": 2})");
  expect_bad_input("grasps " + chainsaw() + " --part P2 --cell cell.json -o g.json", "cell.json: version: unsupported version 2");
  expect_bad_input("grasps " + chainsaw() + " --relations " + chainsaw_like() + " -o g.json", "--relations: part 'body'");
  expect_bad_input("grasps " + chainsaw() + " --threads -1 -o g.json", "--threads must be a whole number in 1..4096, not '-1'");
  expect_bad_input("data " + chainsaw() + " --relations r.json --threads -2 -o r2.json", "--threads must be a whole number in 1..4096, not '-2'");
  expect_bad_input("data " + chainsaw() + " --relations r.json --seed 1.5 -o r2.json", "--seed must be a whole number");
  expect_bad_input("grasps", "");
  expect_bad_input("", "");
}

}  // namespace
}  // namespace asmplan::cli_testing
