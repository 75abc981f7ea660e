// A STEP assembly end to end through the built tools: asm-relations reads the generated STEP
// product (OpenCASCADE), asm-sequence plans it; --deflection; bad STEP input exits 2 with one line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

const fs::path kStep = kDatasets / "step";

std::string product(const std::string& name) { return quoted(kStep / name / (name + ".step")); }

class StepCli : public CliHarness {
 protected:
  StepCli() : CliHarness(tool("asm-relations"), "step-cli") {}

  /// asm-sequence on work/`arguments`, in the work folder; its exit code.
  int sequence(const std::string& arguments) const { return run(tool("asm-sequence"), arguments).exit_code; }

  /// Triangles over all parts, from `asm-relations INPUT --inspect --json` with `options`.
  int triangles(const std::string& input, const std::string& options) const {
    const Result r = run(input + " --inspect --json " + options);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto inspect = nlohmann::json::parse(r.out);
    int n = 0;
    for (const auto& p : inspect["parts"]) n += p["triangles"].get<int>();
    return n;
  }
};

TEST_F(StepCli, RodBracketsGoThroughRelationsAndSequence) {
  const Result r = run(product("rod_brackets") + " -o relations.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr(": load: 4 parts, read in m"));
  const auto relations = nlohmann::json::parse(slurp(work("relations.json")));
  EXPECT_EQ(relations["unit"], "mm");
  std::vector<std::string> names;
  for (const auto& p : relations["parts"]) names.push_back(p["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"base_plate", "bracket_left", "bracket_right", "rod"}));
  EXPECT_TRUE(relations["parts"][0]["base"].get<bool>());
  EXPECT_EQ(relations["matrices"]["contact"], nlohmann::json::parse("[[0,1,1,0],[1,0,0,1],[1,0,0,1],[0,1,1,0]]"));

  ASSERT_EQ(sequence("relations.json -o plan.json --trials 4 --generations 20 --seed 3"), 0);
  const auto plan = nlohmann::json::parse(slurp(work("plan.json")));
  EXPECT_TRUE(plan["available"].get<bool>());
  ASSERT_EQ(plan["order"].size(), 4U);
  EXPECT_EQ(plan["order"][0], "base_plate");
  // The rod touches only the brackets: one of them is in place before it (SPEC 4.1 eq. 3).
  const auto& order = plan["order"];
  const auto at = [&](const std::string& name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
  EXPECT_GT(at("rod"), std::min(at("bracket_left"), at("bracket_right")));
}

// plate_bolts through asm-plan: each nut (under the plate, its bore at the minor diameter on its
// bolt at the major one, SPEC 3's cosmetic threads) is planned onto its bolt, from below, and
// solved: its assembly task ends where the thread engages (motion/tasks.hpp), where before it
// ended inside the bolt and no nut could join a subassembly holding its bolt.
TEST_F(StepCli, PlateBoltsNutsAreAssembledOntoTheirBolts) {
  const Result r = run(tool("asm-plan"), product("plate_bolts") + " -o out --planner rrtconnect --trials 4 --generations 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto relations = nlohmann::json::parse(slurp(work("out/relations.json")));
  std::vector<std::string> names;
  for (const auto& p : relations["parts"]) names.push_back(p["name"]);
  ASSERT_EQ(names, (std::vector<std::string>{"plate", "hex_bolt_M6x18", "hex_nut_M6", "hex_bolt_M6x18_2", "hex_nut_M6_2"}));
  // Part masks in hex: plate bit 0, the bolts bits 1 and 3, so {plate, its bolt} is 03 and 09.
  const auto solved_with = [&](int nut) {
    std::set<std::string> with;
    for (const auto& entry : relations["motion"]["uncertainty"][static_cast<std::size_t>(nut)]["assembly"]) with.insert(entry["with"]);
    return with;
  };
  // Only subsets holding the plate, the base, are planned (every order starts with it).
  EXPECT_EQ(solved_with(2), (std::set<std::string>{"01", "03"}));
  EXPECT_EQ(solved_with(4), (std::set<std::string>{"01", "09"}));
  // The same rule for a bolt driven through the plate into a nut already there: both subsets of
  // {plate, its nut} holding the plate are solved.
  for (const int bolt : {1, 3}) {
    std::set<std::string> with;
    for (const auto& entry : relations["motion"]["uncertainty"][static_cast<std::size_t>(bolt)]["assembly"]) with.insert(entry["with"]);
    EXPECT_EQ(with.size(), 2U) << bolt;
  }
  // The nuts hang under the plate, so each is driven from its lower face (a socket over the bolt's
  // end): never at placement 0, where the plate lies on the fixture as modelled and that face
  // points down at the fixture. Every order then finds a motion set for every part.
  for (const int nut : {2, 4})
    for (const auto& set : relations["motion"]["set_details"][static_cast<std::size_t>(nut)]) {
      EXPECT_EQ(set["tool"], "screwdriver") << nut;
      EXPECT_NE(set["placement"], 0) << nut;
    }
  EXPECT_EQ(nlohmann::json::parse(slurp(work("out/plan.json")))["available_rate"], 1.0);
}

TEST_F(StepCli, FixtureProductIsAnalysedInItsInchUnit) {
  const Result r = run(product("fixture") + " -o relations.json --tolerance 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr(": load: 16 parts, read in in"));
  const auto relations = nlohmann::json::parse(slurp(work("relations.json")));
  EXPECT_NEAR(relations["tolerance"].get<double>(), 0.254, 1e-12);  // --tolerance is in the input's unit
  ASSERT_EQ(relations["parts"].size(), 16U);
  EXPECT_EQ(relations["parts"][2]["label"], "bolt");
  EXPECT_EQ(relations["parts"][4]["label"], "nut");
}

TEST_F(StepCli, DeflectionRefinesTheTessellation) {
  const int standard = triangles(product("rod_brackets"), "");
  EXPECT_GT(triangles(product("rod_brackets"), "--deflection 0.002%"), 2 * standard);
  EXPECT_GT(triangles(product("rod_brackets"), "--deflection 0.000005"), 2 * standard);  // metres: 5 micrometres
}

TEST_F(StepCli, BadDeflectionIsRejectedBeforeReading) {
  for (const std::string value : {"abc", "0", "-1", "-0.1%", "%", "1e400"})
    expect_bad_input(product("rod_brackets") + " --deflection " + quoted(fs::path(value)), "--deflection must be a positive length");
  expect_bad_input(product("rod_brackets") + " --deflection 5%", "is over 1 % of the product's diagonal");
}

TEST_F(StepCli, BadStepInputIsOneLineAndExit2) {
  input("notes.step", "just some notes\n");
  expect_bad_input("notes.step -o relations.json", "notes.step: not a STEP file");
  const std::string good = slurp(kStep / "plate_bolts" / "plate_bolts.step");
  input("cut.step", good.substr(0, good.size() / 3));
  expect_bad_input("cut.step -o relations.json", "cut.step: truncated STEP file");
  input("empty.stp", "");
  expect_bad_input("empty.stp --inspect", "empty.stp: empty file");
}

}  // namespace
}  // namespace asmplan::cli_testing
