// asm-plan on the STEP product fixture (datasets/step_products.cpp; docs/performance.md "asm-plan
// over every bundled product"): with trays that fit the grasps (motion/cell.hpp), the second shaft
// collar lies on the face that goes against its bracket and can be placed with every other part
// in; the product still has no available order, and the plan says why: each dowel pin stands 3 mm
// out of the plate, where a pad touches it over less than SPEC 5.2's 20 mm^2, and every other grasp
// of it hits the plate, the base, which is in every subassembly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

class FixtureTraysCli : public CliHarness {
 protected:
  FixtureTraysCli() : CliHarness(tool("asm-plan"), "fixture-trays-cli") {}
};

TEST_F(FixtureTraysCli, TheDowelPinsKeepTheFixtureUnavailableAndThePlanSaysTheBaseBlocksThem) {
  const Result r = run(quoted(kDatasets / "step" / "fixture" / "fixture.step") +
                       " -o out --planner rrtconnect --trials 10 --generations 20 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json relations = json::parse(slurp(work("out/relations.json")));
  const json plan = json::parse(slurp(work("out/plan.json")));
  std::vector<std::string> names;
  for (const json& p : relations["parts"]) names.push_back(p["name"]);
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  ASSERT_EQ(names.size(), 16u);
  // shaft_collar_2: one motion set, feasible with all 15 other parts present.
  const json& collar_sets = relations["motion"]["sets"][index("shaft_collar_2")];
  ASSERT_EQ(collar_sets.size(), 1u);
  const std::string mask = collar_sets[0];
  EXPECT_EQ(std::stoul(mask, nullptr, 16), 0xffffUL & ~(1UL << index("shaft_collar_2")));
  EXPECT_EQ(plan["available_rate"], 0.0);
  for (const std::string pin : {"dowel_pin", "dowel_pin_2"}) {
    EXPECT_TRUE(relations["motion"]["sets"][index(pin)].empty()) << pin;
    const auto culprit = std::find_if(plan["culprits"].begin(), plan["culprits"].end(),
                                      [&](const json& c) { return c["part"] == pin; });
    ASSERT_NE(culprit, plan["culprits"].end()) << pin;
    EXPECT_THAT((*culprit)["reason"].get<std::string>(), HasSubstr("hit the base part 'base_plate'")) << pin;
  }
}

}  // namespace
}  // namespace asmplan::cli_testing
