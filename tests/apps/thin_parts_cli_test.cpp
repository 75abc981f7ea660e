// asm-plan on the STEP product rod_brackets (datasets/step_products.cpp): the rod (r 5 mm, lying in
// its tray) is taken by its fingertips (motion/grasps.hpp, GraspOptions::tip_clearance), so the
// product has available orders: the base plate, then a bracket, the rod through its bore, the other
// bracket slid onto the rod; or the rod after both brackets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

using nlohmann::json;

class ThinPartsCli : public CliHarness {
 protected:
  ThinPartsCli() : CliHarness(tool("asm-plan"), "thin-parts-cli") {}
};

TEST_F(ThinPartsCli, TheRodOfRodBracketsIsPickedByItsFingertipsAndEveryTrialIsAvailable) {
  const Result r = run(quoted(kDatasets / "step" / "rod_brackets" / "rod_brackets.step") +
                       " -o out --planner rrtconnect --trials 20 --generations 40 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("no grasp usable at a placement is feasible in its tray")));
  const json relations = json::parse(slurp(work("out/relations.json")));
  const json plan = json::parse(slurp(work("out/plan.json")));
  std::vector<std::string> names;
  for (const json& p : relations["parts"]) names.push_back(p["name"]);
  const auto rod = static_cast<std::size_t>(std::find(names.begin(), names.end(), "rod") - names.begin());
  ASSERT_LT(rod, names.size());
  EXPECT_EQ(relations["motion"]["reasons"][rod], "");
  EXPECT_FALSE(relations["motion"]["sets"][rod].empty());

  // The rod touches only the brackets (eq. 3) and every bracket may come before or after it (a
  // bracket after the rod slides onto it along its axis), so 4 of the 3! orders after the plate are
  // available: each trial of 4 parts finds one.
  EXPECT_EQ(plan["available_rate"], 1.0);
  EXPECT_EQ(plan["available_trials"], 20);
  const std::vector<std::string> order = plan["order"];
  const std::set<std::vector<std::string>> available = {
      {"base_plate", "bracket_left", "bracket_right", "rod"},
      {"base_plate", "bracket_right", "bracket_left", "rod"},
      {"base_plate", "bracket_left", "rod", "bracket_right"},
      {"base_plate", "bracket_right", "rod", "bracket_left"}};
  EXPECT_TRUE(available.count(order)) << plan["order"].dump();

  // The rod's grasp in its step: straight down across its diameter between the brackets, the
  // fingertips 1 mm (tip_clearance) above its lowest point: axis at z = 10 (plate) + 28 (bore) = 38,
  // lowest point 33, tips 34, the TCP half a pad (20 mm) above them at 54; y on the axis (30); x
  // with the 27 mm fingers clear of both uprights (x 20..28 and 92..100): 41.5..78.5.
  const json* step = nullptr;
  for (const json& s : plan["steps"])
    if (s["part"] == "rod") step = &s;
  ASSERT_NE(step, nullptr);
  const json& grasp = (*step)["motion"]["grasp"];
  EXPECT_EQ((*step)["motion"]["tool"], "gripper");
  EXPECT_NEAR(grasp["translation"][2].get<double>(), 54.0, 1e-6);
  EXPECT_NEAR(grasp["translation"][1].get<double>(), 30.0, 1e-6);
  EXPECT_GE(grasp["translation"][0].get<double>(), 41.5);
  EXPECT_LE(grasp["translation"][0].get<double>(), 78.5);
  // The approach z_G = R e_z points down: R_zz = 1 - 2 (x^2 + y^2) of the quaternion [w, x, y, z].
  const json& q = grasp["quaternion"];
  EXPECT_NEAR(1.0 - 2.0 * (std::pow(q[1].get<double>(), 2) + std::pow(q[2].get<double>(), 2)), -1.0, 1e-9);
}

}  // namespace
}  // namespace asmplan::cli_testing
