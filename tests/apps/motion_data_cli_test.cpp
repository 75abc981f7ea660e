// End-to-end checks of `asm-motion data` (the built binaries) on the chainsaw: the copy of
// relations.json gains a readable motion section, --threads 1 and 2 write the same bytes, progress
// goes to stderr, and bad options exit 2 with one line and no file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

class MotionDataCli : public CliHarness {
 protected:
  MotionDataCli() : CliHarness(tool("asm-motion"), "motion-data-cli") {}
  void SetUp() override {
    CliHarness::SetUp();
    const Result r = run(tool("asm-relations"), chainsaw() + " -o relations.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  /// A small, reproducible run: contexts of at most one part, 1 placement, 60 expansions per plan.
  std::string data(const std::string& output, int threads) const {
    return "data " + chainsaw() + " --relations relations.json --planner rrtconnect --max-context 1 --placements 1 "
           "--iterations 60 --time-limit 60 --threads " + std::to_string(threads) + " -o " + output;
  }
};

TEST_F(MotionDataCli, MotionSectionIsReadableAndTheSameOnOneAndTwoThreads) {
  const Result one = run(data("one.json", 1) + " --policies policies");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.err, HasSubstr("plans, "));
  EXPECT_THAT(one.err, HasSubstr("s left"));
  EXPECT_THAT(one.out, HasSubstr("14 parts, "));
  // Both with --policies: the section's set_details name the policy files (relative to the folder).
  const Result two = run(data("two.json", 2) + " --policies policies2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_TRUE(same_text(work("one.json"), work("two.json")));

  // One asmplan.policy per planned (part, subassembly): 1 or 2 per part with a context of <= 1;
  // one per part and grasp class for its pick (PART_pickC.json), and the transports
  // (PART_MASK_transportC.json), each file's task as its name says.
  std::map<std::string, std::size_t> policies;
  for (const auto& entry : fs::directory_iterator(work("policies"))) {
    const std::string name = entry.path().filename().string();
    const std::string task = name.find("_pick") != std::string::npos        ? "pick"
                             : name.find("_transport") != std::string::npos ? "transport"
                                                                            : "assembly";
    ++policies[task];
    const nlohmann::json policy = nlohmann::json::parse(slurp(entry.path()));
    EXPECT_EQ(policy["format"], "asmplan.policy") << name;
    EXPECT_EQ(policy["task"], task) << name;
  }
  EXPECT_GE(policies["assembly"], 14U);
  EXPECT_LE(policies["assembly"], 28U);
  EXPECT_GE(policies["pick"], 13U);  // every part but perhaps the base has a grasp class
  EXPECT_GE(policies["transport"], 13U);
  const nlohmann::json doc = nlohmann::json::parse(slurp(work("one.json")));
  EXPECT_EQ(doc["format"], "asmplan.relations");
  const nlohmann::json& motion = doc["motion"];
  ASSERT_EQ(motion["sets"].size(), 14U);
  ASSERT_EQ(motion["uncertainty"].size(), 14U);
  ASSERT_EQ(motion["feasible"].size(), 14U);
  // At most one context part: 1 or 2 subassemblies per part, an entry for each solved one.
  for (const nlohmann::json& scores : motion["uncertainty"]) {
    EXPECT_LE(scores["assembly"].size(), 2U);
    EXPECT_EQ(scores["pick"], 1.0);  // RRT-Connect's plans score 1 (SPEC 5.7)
    EXPECT_EQ(scores["transport"], 1.0);
  }
  ASSERT_EQ(motion["reasons"].size(), 14U);
  EXPECT_EQ(doc["version"], 3);
  // asm-sequence reads it back (the documented format): a plan with three objectives.
  const Result planned = run(tool("asm-sequence"), "one.json --objectives d,e,u --trials 2 --generations 5 -o plan.json");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(work("plan.json")))["optimised"].size(), 3U);
}

TEST_F(MotionDataCli, BadOptionsExitTwoWithOneLine) {
  expect_bad_input("data " + chainsaw() + " --relations relations.json --planner foo -o m.json",
                   "--planner: unknown planner \"foo\"");
  expect_bad_input("data " + chainsaw() + " --relations relations.json --placements 0 -o m.json", "--placements");
  expect_bad_input("data " + chainsaw() + " --relations relations.json --iterations 0 -o m.json", "--iterations");
  expect_bad_input("data " + chainsaw() + " --relations relations.json -o relations.json", "-o: refusing to write");
  expect_bad_input("data " + chainsaw() + " --relations " + chainsaw_like() + " -o m.json", "--relations: part 'body'");
}

}  // namespace
}  // namespace asmplan::cli_testing
