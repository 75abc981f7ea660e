// End-to-end checks of `asm-sequence` (the built binary): outputs, determinism across --threads,
// exit codes and one-line messages for bad input and impossible options, no half-written files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using Files = std::set<std::string>;

/// Three parts, hand-written with only the needed fields; the screw can only follow the pin.
const char* const kMinimal = R"({
  "parts": [
    {"name": "base", "label": "plate", "base": true, "centroid": [0, 0, 0]},
    {"name": "pin", "label": "graspable", "centroid": [0, 0, 10]},
    {"name": "screw", "label": "screw", "centroid": [5, 0, 10]}],
  "matrices": {
    "contact": [[0, 1, 0], [1, 0, 1], [0, 1, 0]],
    "free": [[0, 1, 1], [1, 0, 1], [1, 0, 0]],
    "doc": [[0, 8, 0], [8, 0, 10], [0, 10, 0]]}})";

class SequenceCli : public CliHarness {
 protected:
  SequenceCli() : CliHarness(tool("asm-sequence"), "seq-cli") {}
};

TEST_F(SequenceCli, WritesPlanAndParetoFront) {
  const Result r = run(chainsaw_like() + " -o plan.json --pareto pareto.csv --trials 20 --generations 60");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_THAT(r.err, HasSubstr("asm-sequence: 20/20 trials, 100.0 % available\n"));
  const auto plan = nlohmann::json::parse(slurp(work("plan.json")));
  EXPECT_EQ(plan["format"], "asmplan.plan");
  EXPECT_EQ(plan["version"], 2);
  EXPECT_TRUE(plan["available"].get<bool>());
  EXPECT_EQ(plan["order"].size(), 14U);
  EXPECT_EQ(plan["order"][0], "body");
  EXPECT_EQ(plan["labels"][0], "graspable");
  EXPECT_EQ(plan["trials"], 20);
  EXPECT_EQ(plan["generations"], 60);
  EXPECT_EQ(plan["population"], 92);
  EXPECT_EQ(plan["algorithm"], "nsga3");
  EXPECT_EQ(plan["init"], "ccgi");
  EXPECT_EQ(plan["feasibility"], "strict");
  EXPECT_EQ(plan["available_rate"], 1.0);
  EXPECT_TRUE(plan["objectives"]["uncertainty"].is_null());
  EXPECT_GT(plan["objectives"]["efficiency"].get<double>(), 0.0);
  EXPECT_TRUE(plan["statistics"]["difficulty"].contains("std"));
  ASSERT_EQ(plan["steps"].size(), 14U);
  EXPECT_EQ(plan["steps"][1]["insertion"].size(), 3U);
  const std::string csv = slurp(work("pareto.csv"));
  EXPECT_THAT(csv, StartsWith("order,difficulty,efficiency\nbody "));
  EXPECT_EQ(work_files(), (Files{"pareto.csv", "plan.json"}));  // no temporary files left
}

TEST_F(SequenceCli, ChainsawPlansRespectTheDocumentedPrecedences) {
  // The generated chainsaw (datasets/chainsaw) through asm-relations, then asm-sequence; every
  // precedence of its expected.json must hold in the plan's order.
  const Result made = run(tool("asm-relations"), chainsaw() + " -o chainsaw.json");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const Result r = run("chainsaw.json --trials 20 --generations 200 -o plan.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(slurp(work("plan.json")));
  EXPECT_EQ(plan["available_rate"], 1.0);
  EXPECT_EQ(plan["feasibility"], "strict");
  const auto expected = nlohmann::json::parse(slurp(kDatasets / "chainsaw" / "expected.json"));
  ASSERT_FALSE(expected["precedences"].empty());
  std::map<std::string, std::size_t> position;
  for (std::size_t p = 0; p < plan["order"].size(); ++p) position[plan["order"][p].get<std::string>()] = p;
  EXPECT_EQ(position[expected["base"].get<std::string>()], 0U);
  for (const auto& pair : expected["precedences"])
    EXPECT_LT(position.at(pair[0].get<std::string>()), position.at(pair[1].get<std::string>())) << pair.dump();
  for (std::size_t p = 1; p < plan["steps"].size(); ++p) {
    EXPECT_EQ(plan["steps"][p]["insertion"].size(), 3U);
    EXPECT_FALSE(plan["steps"][p]["touches"].empty());
  }
}

TEST_F(SequenceCli, PlanGoesToStandardOutputWithoutOutputOption) {
  input("minimal.json", kMinimal);
  const Result r = run("minimal.json --trials 2 --generations 5 --population 4 --objectives e");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_EQ(plan["order"], nlohmann::json::parse(R"(["base", "pin", "screw"])"));
  EXPECT_EQ(plan["optimised"], nlohmann::json::parse(R"(["efficiency"])"));
  EXPECT_EQ(plan["feasibility"], "pairwise");  // no removal masks
  EXPECT_THAT(r.err, HasSubstr("asm-sequence: warning: the relations have no removal masks"));
  EXPECT_TRUE(plan["steps"][1]["insertion"].is_null());
}

TEST_F(SequenceCli, OutputDoesNotDependOnThreads) {
  for (const std::string algorithm : {"nsga3", "mopso"}) {
    const std::string common = chainsaw_like() + " --trials 16 --generations 40 --seed 7 --algorithm " + algorithm;
    ASSERT_EQ(run(common + " --threads 1 -o one.json --pareto one.csv").exit_code, 0);
    ASSERT_EQ(run(common + " --threads 2 -o two.json --pareto two.csv").exit_code, 0);
    EXPECT_TRUE(same_text(work("one.json"), work("two.json"))) << algorithm;
    EXPECT_TRUE(same_text(work("one.csv"), work("two.csv"))) << algorithm;
  }
  // A different seed gives another run (the statistics differ).
  ASSERT_EQ(run(chainsaw_like() + " --trials 16 --generations 40 --seed 8 -o other.json").exit_code, 0);
  EXPECT_NE(slurp(work("other.json")), slurp(work("one.json")));
}

TEST_F(SequenceCli, ProductWithoutAvailableOrderIsReportedNotAnError) {
  std::string isolated = kMinimal;
  isolated.replace(isolated.find("[[0, 1, 0], [1, 0, 1], [0, 1, 0]]"), 33, "[[0, 1, 0], [1, 0, 0], [0, 0, 0]]");
  input("isolated.json", isolated);
  const Result r = run("isolated.json --trials 3 --generations 5 -o plan.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(slurp(work("plan.json")));
  EXPECT_FALSE(plan["available"].get<bool>());
  EXPECT_EQ(plan["available_rate"], 0.0);
  EXPECT_EQ(plan["available_order_exists"], false);
  ASSERT_EQ(plan["culprits"].size(), 1U);
  EXPECT_EQ(plan["culprits"][0]["part"], "screw");
  EXPECT_THAT(r.err, HasSubstr("3/3 trials, 0.0 % available"));
}

TEST_F(SequenceCli, BadInputExitsTwoWithOneLine) {
  input("minimal.json", kMinimal);
  expect_error("missing.json", "missing.json: no such file");
  input("broken.json", "{\"parts\": [");
  expect_error("broken.json", "broken.json: malformed JSON: parse error at line 1, column 12");
  input("plan.json", R"({"format": "asmplan.plan", "version": 1})");
  expect_error("plan.json", "plan.json: format is \"asmplan.plan\", expected \"asmplan.relations\"");
  std::string two_bases = kMinimal;
  two_bases.replace(two_bases.find("\"label\": \"graspable\""), 20, "\"label\": \"graspable\", \"base\": true");
  input("bases.json", two_bases);
  expect_error("bases.json", "bases.json: parts has 2 base parts (\"base\", \"pin\"), expected exactly one");
  std::string short_doc = kMinimal;
  short_doc.replace(short_doc.find("[[0, 8, 0], [8, 0, 10], [0, 10, 0]]"), 35, "[[0, 8, 0], [8, 0, 10]]");
  input("short.json", short_doc);
  expect_error("short.json", "short.json: matrices.doc has 2 rows, expected 3 (one per part)");
  // The inputs only.
  EXPECT_EQ(work_files(), (Files{"bases.json", "broken.json", "minimal.json", "plan.json", "short.json"}));
}

TEST_F(SequenceCli, ImpossibleOptionsExitTwoWithOneLine) {
  input("minimal.json", kMinimal);
  expect_error("minimal.json --trials 0", "--trials must be a whole number in 1..100000, not '0'");
  expect_error("minimal.json --population 3", "--population must be a whole number in 4..100000, not '3'");
  expect_error("minimal.json --algorithm cmaes", "--algorithm: unknown algorithm \"cmaes\"");
  expect_error("minimal.json --init greedy", "--init: unknown initialisation \"greedy\"");
  expect_error("minimal.json --feasibility loose", "--feasibility: unknown mode \"loose\"");
  expect_error("minimal.json --objectives d,u", "objective u (uncertainty) needs motion.uncertainty");
  expect_error("minimal.json --objectives ''", "--objectives: the list is empty");
  expect_error("minimal.json --objectives d,x", "--objectives: unknown objective \"x\"");
  expect_error("minimal.json --threads 0", "--threads must be a whole number in 1..4096, not '0'");
  expect_error("minimal.json --trials many", "--trials");
  expect_error("", "relations is required");
  EXPECT_EQ(work_files(), (Files{"minimal.json"}));
}

TEST_F(SequenceCli, FailedWriteLeavesNoFile) {
  input("minimal.json", kMinimal);
  expect_error("minimal.json --trials 1 --generations 2 -o nowhere/plan.json", "nowhere");
  EXPECT_FALSE(fs::exists(work("nowhere")));
  // An existing plan is kept whole when a later run fails before writing.
  ASSERT_EQ(run("minimal.json --trials 1 --generations 2 -o plan.json").exit_code, 0);
  const std::string before = slurp(work("plan.json"));
  expect_error("minimal.json --trials 0 -o plan.json", "--trials");
  EXPECT_EQ(slurp(work("plan.json")), before);
  EXPECT_EQ(work_files(), (Files{"minimal.json", "plan.json"}));
}

}  // namespace
}  // namespace asmplan::cli_testing
