// End-to-end checks of `asm-motion compare-planners` (the report's Fig. 7, the built binaries) on
// the 4-part STEP product rod_brackets: every row is what `asm-motion data` and `asm-sequence`
// give on the same tasks, seeds and trials (the policies' US and contact share, the trials'
// available rate and f_u), the RRT family scores exactly 1, and bad input exits 2 with one line
// and no file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

/// The Algorithm 2 options every run of a test shares: one placement, a count of expansions per
/// plan (reproducible whatever the machine; 60 for the RRT family), 4 particles.
std::string budget(int iterations) {
  return " --placements 1 --iterations " + std::to_string(iterations) + " --time-limit 60 --particles 4 --seed 5 --threads 2";
}
/// asm-sequence's trials (compare-planners uses --seed for both).
constexpr const char* kTrials = " --trials 6 --generations 20";

class MotionCompareCli : public CliHarness {
 protected:
  MotionCompareCli() : CliHarness(tool("asm-motion"), "motion-compare-cli") {}
  void SetUp() override {
    CliHarness::SetUp();
    const Result r = run(tool("asm-relations"), product() + " -o relations.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static std::string product() { return quoted(kDatasets / "step" / "rod_brackets" / "rod_brackets.step"); }

  /// The motion section and policies `asm-motion data` writes for `planner` with the same options.
  json section(const std::string& planner, const std::string& fallback, int iterations, const std::string& policies) const {
    const Result r = run("data " + product() + " --relations relations.json --planner " + planner + " --fallback '" +
                         fallback + "'" + budget(iterations) + " --policies " + policies + " -o " + planner + ".json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(slurp(work(planner + ".json")));
  }

  /// asm-sequence on a section with compare-planners' trials: its plan.json.
  json sequence(const std::string& section_file) const {
    const Result r = run(tool("asm-sequence"), section_file + " --objectives d,e,u --seed 5 --threads 2" + std::string(kTrials) +
                                                   " -o plan_" + section_file);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(slurp(work("plan_" + section_file)));
  }

  /// The assembly tasks' policy files in `folder` (Algorithm 2 writes pick and transport ones too;
  /// the comparison is over the assembly plans).
  std::vector<json> assembly_policies(const std::string& folder) const {
    std::vector<json> out;
    for (const auto& entry : fs::directory_iterator(work(folder))) {
      json policy = json::parse(slurp(entry.path()));
      if (policy["task"] == "assembly") out.push_back(std::move(policy));
    }
    return out;
  }
  /// The `score` of every solved assembly policy in `folder`.
  std::vector<json> solved_scores(const std::string& folder) const {
    std::vector<json> out;
    for (const json& policy : assembly_policies(folder))
      if (policy["solved"].get<bool>()) out.push_back(policy["score"]);
    return out;
  }
};

TEST_F(MotionCompareCli, RowsAreWhatDataAndSequenceGiveAndTheRrtFamilyScoresOne) {
  const Result r = run("compare-planners " + product() + " --relations relations.json --planners rrt,rrtconnect" + budget(60) + kTrials +
                       " -o comparison.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("asm-motion: rrtconnect: "));
  EXPECT_THAT(r.err, HasSubstr("trials, "));
  // The Fig. 7 table: a header and one line per planner.
  EXPECT_EQ(lines(r.out), 3U) << r.out;
  EXPECT_THAT(r.out, HasSubstr("contact share"));

  const json doc = json::parse(slurp(work("comparison.json")));
  EXPECT_EQ(doc["format"], "asmplan.planner_comparison");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["compared"], "planner");
  EXPECT_EQ(doc["motion"]["fallback"], "");  // each planner on its own by default
  EXPECT_EQ(doc["sequence"]["trials"], 6);
  ASSERT_EQ(doc["rows"].size(), 2U);
  const std::vector<std::string> planners = {"rrt", "rrtconnect"};
  for (std::size_t p = 0; p < planners.size(); ++p) {
    const json& row = doc["rows"][p];
    const std::string& name = planners[p];
    EXPECT_EQ(row["planner"], name);
    // The same plans as asm-motion data's with the same options: one policy file per planned task.
    const json data = section(name, "", 60, "policies_" + name);
    const std::vector<json> scores = solved_scores("policies_" + name);
    const std::size_t files = assembly_policies("policies_" + name).size();
    EXPECT_EQ(row["plans"].get<std::size_t>(), files + row["blocked"].get<std::size_t>()) << name;
    ASSERT_EQ(row["solved"].get<std::size_t>(), scores.size()) << name;
    ASSERT_GT(scores.size(), 0U) << name;
    EXPECT_EQ(row["solved_by_fallback"], 0) << name;
    // SPEC 5.7: every RRT-family plan scores US 1, so f_u (eq. 5) is 1 for every order.
    EXPECT_EQ(row["us"]["mean"], 1.0) << name;
    EXPECT_EQ(row["us"]["std"], 0.0) << name;
    EXPECT_EQ(row["us"]["count"], scores.size()) << name;
    // The share of contact states: the mean of the policies' own contact_share.
    double share = 0.0;
    for (const json& s : scores) share += s["contact_share"].get<double>();
    EXPECT_NEAR(row["contact_share"]["mean"].get<double>(), share / static_cast<double>(scores.size()), 1e-12) << name;
    // The trials: asm-sequence's on the same section, seed and budget.
    const json plan = sequence(name + ".json");
    EXPECT_EQ(row["available_rate"], plan["available_rate"]) << name;
    EXPECT_EQ(row["available_trials"], plan["available_trials"]) << name;
    // f_u of the available trials' bests: 1 with every US 1 (none when no trial is available).
    if (row["available_trials"].get<int>() > 0) {
      EXPECT_EQ(row["f_u"]["mean"], 1.0) << name;
      EXPECT_EQ(row["f_u"]["mean"], plan["statistics"]["uncertainty"]["mean"]) << name;
    } else {
      EXPECT_TRUE(row["f_u"].is_null()) << name;
      EXPECT_TRUE(plan["statistics"]["uncertainty"].is_null()) << name;
    }
  }
  // RRT grows one tree from the start, so only the start node can touch a part (never on the
  // path's contact-free goal approach); RRT-Connect's goal root is the assembled pose, in contact.
  EXPECT_EQ(doc["rows"][1]["contact_share"]["mean"].get<double>() > 0.0, true);
}

TEST_F(MotionCompareCli, ABeliefPlannerWithAFallbackCountsBothAndScoresTheSection) {
  // 3 expansions: ConCERRT's are costly; the fallback (RRT-Connect, 2000) solves what it does not.
  const Result r = run("compare-planners " + product() + " --relations relations.json --planners concerrt --fallback rrtconnect" +
                       budget(3) + kTrials + " -o comparison.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json row = json::parse(slurp(work("comparison.json")))["rows"][0];
  const json data = section("concerrt", "rrtconnect", 3, "policies");
  const std::vector<json> scores = solved_scores("policies");
  EXPECT_EQ(row["solved"].get<std::size_t>() + row["solved_by_fallback"].get<std::size_t>(), scores.size());
  // US over the solved plans = the section's assembly scores (what f_u normalises).
  double sum = 0.0;
  std::size_t count = 0;
  for (const json& part : data["motion"]["uncertainty"])
    for (const json& entry : part["assembly"]) {
      sum += entry["score"].get<double>();
      ++count;
    }
  ASSERT_EQ(row["us"]["count"].get<std::size_t>(), count);
  EXPECT_NEAR(row["us"]["mean"].get<double>(), sum / static_cast<double>(count), 1e-12);
  const json plan = sequence("concerrt.json");
  EXPECT_EQ(row["available_rate"], plan["available_rate"]);
}

TEST_F(MotionCompareCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string head = "compare-planners " + product() + " --relations relations.json ";
  expect_bad_input(head + "--planners rrt,foo -o c.json", "--planners: unknown planner \"foo\"");
  expect_bad_input(head + "--planners rrt,rrt -o c.json", "--planners: \"rrt\" given twice");
  expect_bad_input(head + "--planners '' -o c.json", "--planners");
  expect_bad_input(head + "--trials 0 -o c.json", "--trials");
  expect_bad_input(head + "--generations -1 -o c.json", "--generations");
  expect_bad_input(head + "--iterations 0 -o c.json", "--iterations");
  expect_bad_input(head + "--fallback foo -o c.json", "--fallback: unknown planner");
  expect_bad_input(head + "-o relations.json", "-o: refusing to write");
  expect_bad_input(head + "-o missing/c.json", "-o: cannot write");
  expect_bad_input("compare-planners " + product() + " --relations " + chainsaw_like() + " -o c.json", "has 14 parts, the input 4");
}

}  // namespace
}  // namespace asmplan::cli_testing
