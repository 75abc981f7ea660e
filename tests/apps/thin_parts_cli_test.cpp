// asm-plan on the STEP product rod_brackets (datasets/step_products.cpp): the rod (r 5 mm, lying in
// its tray) is taken by its fingertips (motion/grasps.hpp, GraspOptions::tip_clearance), so the
// product has available orders: the base plate, then a bracket, the rod through its bore, the other
// bracket slid onto the rod; or the rod after both brackets. The same for each variant writing the
// rod's surface another way (analytic, surface of revolution, B-spline, extrusion of a B-spline
// circle): the same geometry, tessellated differently by OCCT, gets the same grasps (issue 10).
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

class ThinPartsCli : public CliHarness, public ::testing::WithParamInterface<std::string> {
 protected:
  ThinPartsCli() : CliHarness(tool("asm-plan"), "thin-parts-cli-" + GetParam()) {}
};

TEST_P(ThinPartsCli, TheRodOfRodBracketsIsPickedByItsFingertipsAndEveryTrialIsAvailable) {
  const Result r = run(quoted(kDatasets / "step" / GetParam() / (GetParam() + ".step")) +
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
  // at the rod's centre of mass, 60 (the best-ranked grasp, com_distance 0, with the 27 mm fingers
  // clear of both uprights, x 20..28 and 92..100). Up to the tessellations' differences: the
  // contacts lie on the mesh's chords, up to a sagitta inside the circle and unequally on the two
  // sides (the B-spline mesh puts the TCP 2.1e-3 mm off y = 30), the lowest vertex up to the
  // mesh's deflection above the circle's bottom; 0.05 mm covers both.
  const json* step = nullptr;
  for (const json& s : plan["steps"])
    if (s["part"] == "rod") step = &s;
  ASSERT_NE(step, nullptr);
  const json& grasp = (*step)["motion"]["grasp"];
  EXPECT_EQ((*step)["motion"]["tool"], "gripper");
  EXPECT_NEAR(grasp["translation"][2].get<double>(), 54.0, 0.05);
  EXPECT_NEAR(grasp["translation"][1].get<double>(), 30.0, 0.05);
  EXPECT_NEAR(grasp["translation"][0].get<double>(), 60.0, 0.05);
  // The approach z_G = R e_z points down: R_zz = 1 - 2 (x^2 + y^2) of the quaternion [w, x, y, z].
  const json& q = grasp["quaternion"];
  EXPECT_NEAR(1.0 - 2.0 * (std::pow(q[1].get<double>(), 2) + std::pow(q[2].get<double>(), 2)), -1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(RodSurfaces, ThinPartsCli,
                         ::testing::Values("rod_brackets", "rod_brackets_revolution", "rod_brackets_bspline", "rod_brackets_extrusion"));

}  // namespace
}  // namespace asmplan::cli_testing
