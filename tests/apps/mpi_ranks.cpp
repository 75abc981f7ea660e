// The tools under mpirun (issue 13, built with ASMPLAN_MPI): asm-sequence's plan.json and
// pareto.csv, asm-motion data's relations.json (its motion section), asm-motion grasps'
// grasps.json and asm-plan's three files from 2 and 3 oversubscribed ranks, with 1 or 2 threads
// each, equal the one-process run's byte for byte, also when only rank 0 can read the input
// files; a checkpoint written by one process is resumed by 3 ranks to the same output.
#include "tests/apps/cli_harness.hpp"
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using asmplan::cli_testing::quoted;
using asmplan::cli_testing::Result;
using asmplan::cli_testing::slurp;
using asmplan::cli_testing::same_text;

std::string tool(const std::string& name) { return quoted(fs::path(ASMPLAN_BINARY_DIR) / "apps" / name); }
std::string chainsaw() { return quoted(fs::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json"); }

/// The lines of `err` that a tool wrote (they start with "asm-"): the MPI runtime adds its own,
/// e.g. hwloc's warning on a machine without /sys (a chroot) and mpirun's notice of an exit code.
std::vector<std::string> tool_lines(const std::string& err) {
  std::vector<std::string> out;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("asm-", 0) == 0) out.push_back(line);
  return out;
}

/// Runs `mpirun -np N TOOL ...` (as root too: CI runs as root).
class MpiRuns : public asmplan::cli_testing::CliHarness {
 protected:
  MpiRuns() : CliHarness(ASMPLAN_MPIEXEC, "mpi-ranks") {}
  Result ranks(int n, const std::string& command) const {
    return run("--oversubscribe --allow-run-as-root -np " + std::to_string(n) + " " + command);
  }
  /// A one-process run (no mpirun) in the work folder; its exit code as std::system returns it.
  Result alone(const std::string& command) const {
    const std::string line = "cd " + quoted(work("")) + " && " + command + " > /dev/null 2>&1";
    Result out;
    out.exit_code = std::system(line.c_str());
    return out;
  }
  void expect_same(const std::vector<std::string>& reference, const std::vector<std::string>& other) const {
    for (std::size_t i = 0; i < reference.size(); ++i) {
      ASSERT_TRUE(fs::exists(work(other[i]))) << other[i];
      EXPECT_TRUE(same_text(work(reference[i]), work(other[i])));
    }
  }
  /// `command -o one.json` alone on 1 thread, on 2 ranks of 1 thread (two.json) and on 3 ranks of
  /// 2 threads (three.json): the three files are equal.
  void expect_same_on_one_two_and_three_ranks(const std::string& command) const {
    ASSERT_EQ(alone(command + " --threads 1 -o one.json").exit_code, 0);
    const Result two = ranks(2, command + " --threads 1 -o two.json");
    ASSERT_EQ(two.exit_code, 0) << two.err;
    const Result three = ranks(3, command + " --threads 2 -o three.json");
    ASSERT_EQ(three.exit_code, 0) << three.err;
    expect_same({"one.json", "one.json"}, {"two.json", "three.json"});
  }
};

TEST_F(MpiRuns, SequenceOutputsEqualTheOneProcessRun) {
  const std::string common = tool("asm-sequence") + " " + quoted(fs::path(ASMPLAN_SOURCE_DIR) / "tests/data/chainsaw_like_relations.json") +
                             " --trials 30 --generations 80 --seed 3";
  ASSERT_EQ(alone(common + " --threads 1 -o plan.json --pareto pareto.csv").exit_code, 0);
  const Result two = ranks(2, common + " --threads 1 -o plan2.json --pareto pareto2.csv");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  expect_same({"plan.json", "pareto.csv"}, {"plan2.json", "pareto2.csv"});
  const Result three = ranks(3, common + " --threads 2 -o plan3.json --pareto pareto3.csv");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  expect_same({"plan.json", "pareto.csv"}, {"plan3.json", "pareto3.csv"});
  // Only the root reports: one progress line per 2 trials (5 % rounded up), not one per rank.
  EXPECT_EQ(tool_lines(three.err).size(), 15U) << three.err;
}

TEST_F(MpiRuns, SequenceCheckpointOfOneProcessResumesUnderThreeRanks) {
  const std::string common = tool("asm-sequence") + " " + quoted(fs::path(ASMPLAN_SOURCE_DIR) / "tests/data/chainsaw_like_relations.json") +
                             " --trials 30 --generations 80 --seed 3";
  ASSERT_EQ(alone(common + " -o plan.json").exit_code, 0);
  ASSERT_EQ(alone(common + " -o partial.json --checkpoint run.ckpt").exit_code, 0);
  // Keep the header and the first 10 records: a run stopped after 10 trials.
  std::istringstream in(slurp(work("run.ckpt")));
  std::string line, kept;
  for (int i = 0; i < 11 && std::getline(in, line); ++i) kept += line + "\n";
  std::ofstream(work("run.ckpt"), std::ios::binary | std::ios::trunc) << kept;
  const Result resumed = ranks(3, common + " -o resumed.json --checkpoint run.ckpt");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.err, ::testing::HasSubstr("resuming, 10 of 30 trials done"));
  expect_same({"plan.json"}, {"resumed.json"});
  EXPECT_EQ(asmplan::cli_testing::lines(slurp(work("run.ckpt"))), 31U);
}

TEST_F(MpiRuns, MotionSectionEqualsTheOneProcessRun) {
  ASSERT_EQ(alone(tool("asm-relations") + " " + chainsaw() + " -o relations.json").exit_code, 0);
  const std::string common = tool("asm-motion") + " data " + chainsaw() +
                             " --relations relations.json --planner rrtconnect --max-context 1 --placements 1 --iterations 60 --time-limit 60";
  expect_same_on_one_two_and_three_ranks(common);
  EXPECT_NE(slurp(work("one.json")).find("\"motion\""), std::string::npos);
}

TEST_F(MpiRuns, GraspsEqualTheOneProcessRun) {
  // product_grasps' candidates (per part) and checks (per part and context) are distribute jobs.
  expect_same_on_one_two_and_three_ranks(tool("asm-motion") + " grasps " + chainsaw() + " --placements 2");
  EXPECT_NE(slurp(work("one.json")).find("assembled/1"), std::string::npos);
}

TEST_F(MpiRuns, PlanOutputsEqualTheOneProcessRun) {
  const std::string common = tool("asm-plan") + " " + chainsaw() +
                             " --planner rrtconnect --max-context 1 --placements 1 --iterations 60 --trials 8 --generations 20";
  ASSERT_EQ(alone(common + " --threads 1 -o one").exit_code, 0);
  const Result two = ranks(2, common + " --threads 1 -o two");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  expect_same({"one/relations.json", "one/plan.json", "one/pareto.csv"}, {"two/relations.json", "two/plan.json", "two/pareto.csv"});
}

/// Rank 0 alone reads the inputs (apps/inputs.hpp): OpenMPI's MPMD form starts rank 0 in `a` and
/// rank 1 in `b`, and the relative input paths (the product, relations.json, cell.json) exist only
/// under `a`, as on two nodes without a shared file system.
class RootReads : public MpiRuns {
 protected:
  void SetUp() override {
    MpiRuns::SetUp();
    fs::create_directories(work("a"));
    fs::create_directories(work("b"));
    fs::copy(fs::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw", work("a/chainsaw"), fs::copy_options::recursive);
  }
  /// `arguments` run alone in `a` (the reference); its exit code.
  int alone_in_a(const std::string& arguments) const {
    const std::string line = "cd " + quoted(work("a")) + " && " + arguments + " > /dev/null 2>&1";
    return std::system(line.c_str());
  }
  /// `arguments` as rank 0 in `a` and rank 1 in `b`.
  Result split(const std::string& arguments) const {
    return run("--oversubscribe --allow-run-as-root -np 1 --wdir " + quoted(work("a")) + " " + arguments + " : -np 1 --wdir " +
               quoted(work("b")) + " " + arguments);
  }
  /// `command` + "one.json" alone in `a`, then `command` + "two.json" split over `a` and `b`: the
  /// same bytes, and nothing written in `b`.
  void expect_split_equals_alone(const std::string& command) const {
    ASSERT_EQ(alone_in_a(command + "one.json"), 0) << command;
    const Result r = split(command + "two.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(same_text(work("a/one.json"), work("a/two.json"))) << command;
    EXPECT_TRUE(fs::is_empty(work("b"))) << command;
  }
};

TEST_F(RootReads, OutputsEqualTheOneProcessRunWithInputsOnRankZerosFolderOnly) {
  ASSERT_EQ(alone_in_a(tool("asm-relations") + " chainsaw/assembly.json -o relations.json"), 0);
  ASSERT_EQ(alone_in_a(tool("asm-motion") + " grasps chainsaw/assembly.json --placements 1 --write-cell cell.json -o grasps.json"), 0);
  const std::string data = tool("asm-motion") +
                           " data chainsaw/assembly.json --relations relations.json --cell cell.json --planner rrtconnect "
                           "--max-context 1 --placements 1 --iterations 60 --time-limit 60 --threads 1 -o ";
  expect_split_equals_alone(data);
  EXPECT_NE(slurp(work("a/one.json")).find("\"motion\""), std::string::npos);
  fs::rename(work("a/one.json"), work("a/motion.json"));
  expect_split_equals_alone(tool("asm-sequence") + " motion.json --trials 6 --generations 20 --threads 1 -o ");
}

TEST_F(RootReads, ACellsUrdfArmIsReadOnRankZeroOnly) {
  // The cell names its arm's URDF file relative to itself; both exist only in `a`, so rank 1
  // builds the arm from the text rank 0 read with the cell.
  fs::copy(fs::path(ASMPLAN_SOURCE_DIR) / "tests/motion/data/panda_dh.urdf", work("a/panda_dh.urdf"));
  ASSERT_EQ(alone_in_a(tool("asm-motion") + " grasps chainsaw/assembly.json --placements 1 --write-cell panda.json -o g.json"), 0);
  std::string cell = slurp(work("a/panda.json"));
  const std::size_t model = cell.find("\"model\": \"panda\"");
  ASSERT_NE(model, std::string::npos) << cell.substr(0, 400);
  cell.replace(model, std::string("\"model\": \"panda\"").size(),
               "\"model\": \"urdf\", \"urdf\": \"panda_dh.urdf\", \"base_link\": \"panda_link0\", \"tip_link\": \"panda_link8\"");
  std::ofstream(work("a/cell.json")) << cell;
  expect_split_equals_alone(tool("asm-motion") + " grasps chainsaw/assembly.json --cell cell.json --placements 1 --threads 1 -o ");
}

TEST_F(RootReads, ABadInputOnRankZeroEndsBothRanksWithOneLine) {
  // The product exists only in `a`, the cell nowhere: rank 0 fails reading the cell, and rank 1,
  // which reads nothing, leaves with the error rank 0 broadcast instead of waiting for the cell.
  const Result r = split(tool("asm-motion") + " grasps chainsaw/assembly.json --cell missing.json -o grasps.json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::vector<std::string> lines = tool_lines(r.err);
  ASSERT_EQ(lines.size(), 1U) << r.err;
  EXPECT_EQ(lines[0], "asm-motion: error: missing.json: no such file");
  EXPECT_FALSE(fs::exists(work("a/grasps.json")));
  EXPECT_TRUE(fs::is_empty(work("b")));
}

TEST_F(MpiRuns, BadInputExitsTwoOnEveryRank) {
  const Result r = ranks(2, tool("asm-sequence") + " missing.json --trials 4");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // One line, from rank 0.
  const std::vector<std::string> lines = tool_lines(r.err);
  ASSERT_EQ(lines.size(), 1U) << r.err;
  EXPECT_THAT(lines[0], ::testing::StartsWith("asm-sequence: error: "));
}

}  // namespace
