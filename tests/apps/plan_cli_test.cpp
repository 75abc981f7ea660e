// End-to-end checks of `asm-plan` (the built binary): a STEP file, a folder of meshes and a
// manifest each give relations.json (with the motion section), plan.json (three objectives) and
// pareto.csv; --threads 1 and 2 write the same bytes; bad input exits 2 and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using nlohmann::json;

const std::string kQuick = " --planner rrtconnect --max-context 2 --placements 1 --iterations 60 --trials 4 --generations 20";

class PlanCli : public CliHarness {
 protected:
  PlanCli() : CliHarness(tool("asm-plan"), "plan-cli") {}
  /// Runs asm-plan on `input` into `dir` and checks the three files; returns the part count.
  std::size_t plan(const std::string& input, const std::string& dir, int threads) const {
    const Result r = run(input + " -o " + dir + kQuick + " --threads " + std::to_string(threads));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json relations = json::parse(slurp(work(dir + "/relations.json")));
    EXPECT_EQ(relations["format"], "asmplan.relations");
    EXPECT_EQ(relations["motion"]["sets"].size(), relations["parts"].size());
    const json plan = json::parse(slurp(work(dir + "/plan.json")));
    EXPECT_EQ(plan["format"], "asmplan.plan");
    EXPECT_EQ(plan["optimised"], json::array({"difficulty", "efficiency", "uncertainty"}));
    EXPECT_EQ(plan["order"].size(), relations["parts"].size());
    EXPECT_THAT(slurp(work(dir + "/pareto.csv")), ::testing::StartsWith("order,"));
    return relations["parts"].size();
  }
};

TEST_F(PlanCli, StepFileMeshFolderAndManifest) {
  EXPECT_EQ(plan(quoted(kDatasets / "step" / "plate_bolts" / "plate_bolts.step"), "step", 2), 5U);
  fs::create_directories(work("meshes"));
  for (const char* name : {"A.stl", "B.stl"})
    fs::copy_file(kDatasets / "primitives" / "captured_r0_mm" / name, work("meshes") / name);
  EXPECT_EQ(plan("meshes", "folder", 2), 2U);
  EXPECT_EQ(plan(quoted(kDatasets / "primitives" / "captured_r0_mm" / "assembly.json"), "manifest", 2), 2U);
}

TEST_F(PlanCli, SameSeedSameBytesOnOneAndTwoThreads) {
  const std::string input = quoted(kDatasets / "step" / "plate_bolts" / "plate_bolts.step");
  plan(input, "one", 1);
  plan(input, "two", 2);
  for (const char* name : {"relations.json", "plan.json", "pareto.csv"})
    EXPECT_TRUE(same_text(work(std::string("one/") + name), work(std::string("two/") + name)));
}

TEST_F(PlanCli, BadInputExitsTwoAndWritesNothing) {
  expect_bad_input("nothing.stl -o out", "nothing.stl");
  expect_bad_input(quoted(kDatasets / "step" / "plate_bolts" / "plate_bolts.step") + " -o out --planner foo",
                   "--planner: unknown planner \"foo\"");
  expect_bad_input(quoted(kDatasets / "step" / "plate_bolts" / "plate_bolts.step") + " -o out --iterations 0", "--iterations");
}

TEST_F(PlanCli, NumericOptionsAreRangeCheckedBeforeAnyWork) {
  // CLI11 wrapped "-1" into 2^64 - 1: asm-plan then planned every motion for twenty minutes before
  // it tried to allocate 2^64 trials.
  const std::string step = quoted(kDatasets / "step" / "plate_bolts" / "plate_bolts.step");
  expect_bad_input(step + " -o out --trials -1", "--trials must be a whole number in 1..100000, not '-1'");
  expect_bad_input(step + " -o out --generations 1e20", "--generations must be a whole number in 1..1000000, not '1e20'");
  expect_bad_input(step + " -o out --seed -1", "--seed must be a whole number in 0..18446744073709551615, not '-1'");
  expect_bad_input(step + " -o out --threads -1", "--threads must be a whole number in 1..4096, not '-1'");
  expect_bad_input(step + " -o out --threads 0", "--threads must be a whole number in 1..4096, not '0'");
}

}  // namespace
}  // namespace asmplan::cli_testing
