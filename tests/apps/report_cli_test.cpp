// End-to-end checks of `asm-report` (the built binary) on the chainsaw's real outputs
// (asm-relations, asm-sequence), on folders missing inputs, and on bad input; and the browser
// test: headless Chromium opens the chainsaw report and the page's #selftest reports what it
// decoded and drew.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "apps/report/inputs.hpp"
#include "geometry/render.hpp"
#include "tests/apps/cli_harness.hpp"

namespace {

namespace fs = std::filesystem;
using asmplan::cli_testing::Result;
using asmplan::cli_testing::slurp;
using ::testing::HasSubstr;
using ::testing::Not;

/// A path (or URL) in single quotes for the shell.
std::string sh(const fs::path& path) { return asmplan::cli_testing::quoted(path); }

fs::path tool(const std::string& name) { return fs::path(ASMPLAN_BINARY_DIR) / "apps" / name; }
fs::path chainsaw_assembly() { return fs::path(ASMPLAN_BINARY_DIR) / "datasets/chainsaw/assembly.json"; }

/// Runs a shell command; its exit code.
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// How often `needle` occurs in `text`.
std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

/// The chainsaw's outputs as `make run` writes them (a short optimisation), made once per run
/// of the test program and removed at its end.
struct ChainsawOutputs {
  fs::path dir = fs::temp_directory_path() / ("asmplan-report-chainsaw-" + std::to_string(::getpid()));
  ChainsawOutputs() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path relations = dir / "relations.json";
    EXPECT_EQ(shell(sh(tool("asm-relations")) + " " + sh(chainsaw_assembly()) + " -o " + sh(relations) + " 2>/dev/null"), 0);
    EXPECT_EQ(shell(sh(tool("asm-sequence")) + " " + sh(relations) + " -o " + sh(dir / "plan.json") + " --pareto " +
                    sh(dir / "pareto.csv") + " --compare-algorithms " + sh(dir / "comparison.json") +
                    " --trials 20 --generations 100 2>/dev/null"), 0);
    // The report's Fig. 7 for two planners on contexts of no part (14 plans each, seconds).
    EXPECT_EQ(shell(sh(tool("asm-motion")) + " compare-planners " + sh(chainsaw_assembly()) + " --relations " + sh(relations) +
                    " --planners rrt,rrtconnect --max-context 0 --placements 1 --iterations 60 --trials 5 --generations 20 -o " +
                    sh(dir / "planner_comparison.json") + " >/dev/null 2>&1"), 0);
  }
  ~ChainsawOutputs() { fs::remove_all(dir); }
};

const fs::path& chainsaw_outputs() {
  static const ChainsawOutputs outputs;
  return outputs.dir;
}

class ReportCli : public asmplan::cli_testing::CliHarness {
 protected:
  ReportCli() : CliHarness(tool("asm-report"), "report") {}

  /// A copy of the chainsaw outputs in work/`name` without the files listed.
  fs::path outputs_without(const std::string& name, const std::vector<std::string>& left_out) const {
    const fs::path dir = work(name);
    fs::create_directories(dir);
    for (const char* file : {"relations.json", "plan.json", "pareto.csv", "comparison.json", "planner_comparison.json"})
      if (std::find(left_out.begin(), left_out.end(), file) == left_out.end())
        fs::copy_file(chainsaw_outputs() / file, dir / file);
    return dir;
  }
};

TEST_F(ReportCli, ChainsawReportIsOneSelfContainedPage) {
  const fs::path dir = outputs_without("out", {});
  const Result r = run(sh(dir) + " --input " + sh(chainsaw_assembly()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(dir / "report.html");
  EXPECT_THAT(page, ::testing::StartsWith("<!DOCTYPE html>"));
  // 2 overview pictures + 14 steps, all data URIs; nothing loaded from elsewhere.
  EXPECT_EQ(count(page, "<img class=\"picture\""), 16U);
  EXPECT_EQ(count(page, "src=\"data:image/png;base64,"), 16U);
  EXPECT_EQ(count(page, " src=\"http"), 0U);
  EXPECT_EQ(count(page, "<link"), 0U);
  EXPECT_EQ(count(page, "<script src"), 0U);
  // Present inputs give no absent notes but grasps and policies, which make run does not write.
  EXPECT_EQ(count(page, "class=\"absent\""), 5U) << "grasp, placement and uncertainty columns, grasps, tool paths";
  // The Pareto plot has one marker per row of pareto.csv; two objectives: one plot.
  const auto front = asmplan::report::parse_pareto_csv(slurp(dir / "pareto.csv"), "pareto.csv");
  EXPECT_EQ(count(page, "<circle class=\"marker\""), front.values.size());
  EXPECT_EQ(count(page, "<svg class=\"pareto-plot\""), 1U);
  // One bar per algorithm compared (asm-sequence --compare-algorithms: nsga3, nsga2, mopso).
  EXPECT_EQ(count(page, "<svg class=\"rate-plot\""), 1U);
  // And the planner plot (Fig. 7): rrt and rrtconnect in its three panels, every one with a value.
  EXPECT_EQ(count(page, "<svg class=\"planner-plot\""), 1U);
  EXPECT_EQ(count(page, "<rect class=\"bar\""), 3U + 3U * 2U);
  // Two heat maps of 14 x 14 cells, the part graph with 14 nodes.
  EXPECT_EQ(count(page, "<svg class=\"heat-map\""), 2U);
  EXPECT_EQ(count(page, "class=\"node\""), 14U);
  // Steps table: 14 rows, the tool by label.
  EXPECT_THAT(page, HasSubstr("<td>screwdriver</td>"));
  EXPECT_THAT(page, HasSubstr("<td>gripper</td>"));
  // The chainsaw's bolts stand along z, heads on top (datasets/chainsaw/README.md): inserted straight down.
  EXPECT_THAT(page, HasSubstr("<td>bolt</td><td>screwdriver</td><td>&mdash;</td><td>&mdash;</td><td class=\"vector\">(0, 0, -1)</td>"));
}

TEST_F(ReportCli, MissingInputsAreNamedInTheirSections) {
  const fs::path empty = work("empty");
  fs::create_directories(empty);
  ASSERT_EQ(run(sh(empty)).exit_code, 0);
  const std::string page = slurp(empty / "report.html");
  for (const char* note : {"no plan.json", "no pareto.csv", "no comparison.json", "no planner_comparison.json", "no relations.json", "no grasps.json",
                           "no asmplan.policy files"})
    EXPECT_THAT(page, HasSubstr(note));
  EXPECT_EQ(count(page, "<img class=\"picture\""), 0U);

  // Relations without meshes: no pictures, the note names --input; plots still drawn.
  const fs::path no_meshes = outputs_without("no_meshes", {});
  ASSERT_EQ(run(sh(no_meshes) + " -o " + sh(work("r.html"))).exit_code, 0);
  const std::string second = slurp(work("r.html"));
  EXPECT_THAT(second, HasSubstr("no assembly meshes (asm-report --input ASSEMBLY)"));
  EXPECT_EQ(count(second, "<svg class=\"heat-map\""), 2U);
  EXPECT_FALSE(fs::exists(no_meshes / "report.html"));

  // No plan: pictures without steps, no Pareto front.
  const fs::path no_plan = outputs_without("no_plan", {"plan.json", "pareto.csv"});
  ASSERT_EQ(run(sh(no_plan) + " --input " + sh(chainsaw_assembly())).exit_code, 0);
  const std::string third = slurp(no_plan / "report.html");
  EXPECT_EQ(count(third, "<img class=\"picture\""), 2U);
  EXPECT_THAT(third, HasSubstr("no pareto.csv"));

  // A policy file among the outputs: its tool paths are drawn, the absent note goes.
  input("no_plan/policy_P2.json", R"({"format": "asmplan.policy", "part": "P2", "task": "assembly", "planner": "rrtconnect",
    "solved": true, "beliefs": [{"id": 0, "parent": -1, "mean": {"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]}},
    {"id": 1, "parent": 0, "mean": {"translation": [0, 0, 50], "quaternion": [1, 0, 0, 0]}}],
    "mean_path": [{"translation": [0, 0, 50], "quaternion": [1, 0, 0, 0]},
                  {"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]}]})");
  ASSERT_EQ(run(sh(no_plan)).exit_code, 0);
  const std::string fourth = slurp(no_plan / "report.html");
  EXPECT_EQ(count(fourth, "<svg class=\"tool-paths\""), 1U);
  EXPECT_THAT(fourth, Not(HasSubstr("no asmplan.policy files")));
  EXPECT_THAT(fourth, HasSubstr("tool paths over the parts: no assembly meshes"));
  EXPECT_THAT(fourth, HasSubstr("P2, assembly (rrtconnect, solved, 2 beliefs)"));
  // With the meshes the paths are drawn over the 13 other parts, ray-traced, instead of alone.
  ASSERT_EQ(run(sh(no_plan) + " --input " + sh(chainsaw_assembly())).exit_code, 0);
  const std::string fifth = slurp(no_plan / "report.html");
  EXPECT_EQ(count(fifth, "<svg class=\"tool-paths\""), 0U);
  EXPECT_EQ(count(fifth, "data-id=\"tool-paths-policy_P2\""), 1U);
  EXPECT_THAT(fifth, HasSubstr("P2, assembly (rrtconnect, solved, 2 beliefs) among 13 parts"));
  // A task planned in the cell (not the product's frame) is drawn alone, and the page says why.
  input("no_plan/policy_P3.json", R"({"format": "asmplan.policy", "part": "P3", "task": "pick", "planner": "rrt",
    "solved": false, "beliefs": [{"id": 0, "parent": -1, "mean": {"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]}}],
    "mean_path": []})");
  ASSERT_EQ(run(sh(no_plan) + " --input " + sh(chainsaw_assembly())).exit_code, 0);
  const std::string sixth = slurp(no_plan / "report.html");
  EXPECT_EQ(count(sixth, "<svg class=\"tool-paths\""), 1U);
  EXPECT_EQ(count(sixth, "data-id=\"tool-paths-"), 1U);
  EXPECT_THAT(sixth, HasSubstr("only for assembly tasks"));
}

TEST_F(ReportCli, ComparisonRowsAreEachAlgorithmRunWithTheSameOptions) {
  const auto comparison = nlohmann::json::parse(slurp(chainsaw_outputs() / "comparison.json"));
  EXPECT_EQ(comparison["format"], "asmplan.comparison");
  EXPECT_EQ(comparison["compared"], "algorithm");
  ASSERT_EQ(comparison["rows"].size(), 3U);
  const auto plan = nlohmann::json::parse(slurp(chainsaw_outputs() / "plan.json"));
  for (std::size_t r = 0; r < 3; ++r) {
    const auto& row = comparison["rows"][r];
    EXPECT_EQ(row["name"], std::vector<std::string>({"nsga3", "nsga2", "mopso"})[r]);
    EXPECT_EQ(row["trials"], 20);
    EXPECT_DOUBLE_EQ(row["available_rate"].get<double>(), row["available_trials"].get<double>() / 20.0);
  }
  // The run's own algorithm (nsga3) is the plan; another row is what a run of that algorithm gives
  // (MOPSO: 80 % of these 20 trials where NSGA-III finds 100 %, so a copied row would show).
  EXPECT_EQ(comparison["rows"][0]["available_rate"], plan["available_rate"]);
  const fs::path mopso = work("mopso.json");
  ASSERT_EQ(shell(sh(tool("asm-sequence")) + " " + sh(chainsaw_outputs() / "relations.json") + " -o " + sh(mopso) +
                  " --algorithm mopso --trials 20 --generations 100 2>/dev/null"), 0);
  const auto mopso_plan = nlohmann::json::parse(slurp(mopso));
  EXPECT_EQ(comparison["rows"][2]["available_rate"], mopso_plan["available_rate"]);
  EXPECT_EQ(comparison["rows"][2]["population"], mopso_plan["population"]);
  EXPECT_NE(comparison["rows"][2]["available_rate"], comparison["rows"][0]["available_rate"]);
  // The comparison file is one more output of the set: refused before any work when it is -o's too.
  const fs::path same = work("same.json");
  EXPECT_EQ(shell(sh(tool("asm-sequence")) + " " + sh(chainsaw_outputs() / "relations.json") + " -o " + sh(same) +
                  " --compare-algorithms " + sh(same) + " --trials 2 2>" + sh(work("err.txt"))), 2);
  EXPECT_THAT(slurp(work("err.txt")), HasSubstr("--compare-algorithms: cannot write"));
  EXPECT_FALSE(fs::exists(same));
}

TEST_F(ReportCli, AsmPlanWritesThePageAsmReportMakesOfItsFolder) {
  const fs::path step = fs::path(ASMPLAN_BINARY_DIR) / "datasets/step/plate_bolts/plate_bolts.step";
  const std::string quick = " --planner rrtconnect --max-context 2 --placements 1 --iterations 60 --trials 4 --generations 20";
  ASSERT_EQ(shell("cd " + sh(work(".")) + " && " + sh(tool("asm-plan")) + " " + sh(step) + " -o plan" + quick +
                  " >/dev/null 2>&1"), 0);
  const std::string page = slurp(work("plan/report.html"));
  ASSERT_THAT(page, ::testing::StartsWith("<!DOCTYPE html>"));
  // plate_bolts has 5 parts: the assembly, the exploded view and 5 steps; relations.json with its
  // motion section, plan.json and pareto.csv are all drawn from.
  EXPECT_EQ(count(page, "<img class=\"picture\""), 7U);
  for (const char* note : {"no relations.json", "no plan.json", "no pareto.csv", "no motion section", "no assembly meshes",
                           "no step has a motion set"})
    EXPECT_THAT(page, Not(HasSubstr(note)));
  // Each step whose motion set plan.json names shows its placement (one computed: 0), and only those.
  std::size_t placed = 0;
  const nlohmann::json plan = nlohmann::json::parse(slurp(work("plan/plan.json")));
  for (const auto& s : plan["steps"])
    placed += s.contains("motion") && s["motion"].is_object() && s["motion"]["placement"] == 0 ? 1 : 0;
  EXPECT_GE(placed, 1U);
  EXPECT_EQ(count(page, "</td><td>0</td><td class=\"vector\">"), placed);
  ASSERT_EQ(run("plan --input " + sh(step) + " -o again.html").exit_code, 0);
  EXPECT_TRUE(slurp(work("again.html")) == page) << "asm-plan's report.html differs from asm-report's page of its folder";
}

TEST_F(ReportCli, BadInputIsOneLineExitTwoAndNoPage) {
  expect_bad_input(sh(work("missing")), "missing: not a folder");
  const fs::path dir = outputs_without("bad", {});
  input("bad/plan.json", "{\"format\": \"asmplan.plan\", \"order\": [\"P1\", \"nope\"]}");
  expect_bad_input(sh(dir), "plan.json: order[1]: \"nope\" is no part of relations.json");
  input("bad/plan.json", "{\"format\": \"something.else\"}");
  expect_bad_input(sh(dir), "plan.json: format: expected \"asmplan.plan\"");
  fs::remove(dir / "plan.json");
  input("bad/pareto.csv", "order,difficulty\nP1 P2,abc\n");
  expect_bad_input(sh(dir), "pareto.csv:2: \"abc\" is not a number");
  fs::remove(dir / "pareto.csv");
  input("bad/comparison.json", R"({"format": "asmplan.comparison", "rows": [{"name": "nsga3", "available_rate": 1.5, "trials": 4}]})");
  expect_bad_input(sh(dir), "comparison.json: rows[0].available_rate: expected a number in [0, 1]");
  fs::remove(dir / "comparison.json");
  input("bad/planner_comparison.json", R"({"format": "asmplan.planner_comparison", "rows": [{"planner": "rrt",
    "available_rate": 1, "trials": 4, "contact_share": {"mean": 1.5, "std": 0}}]})");
  expect_bad_input(sh(dir), "planner_comparison.json: rows[0].contact_share.mean: expected a number in [0, 1]");
  fs::remove(dir / "planner_comparison.json");
  input("bad/grasps.json", R"({"format": "asmplan.grasps", "contexts": [{"name": "pick"}],
    "parts": [{"name": "P1", "grasps": [{"contact": [0, 0, 0], "feasibility": [{}]}]}]})");
  expect_bad_input(sh(dir), "grasps.json.parts[0].grasps[0].feasibility[0].feasible: missing");
  input("bad/grasps.json", R"({"format": "asmplan.grasps", "contexts": [{"name": "pick"}], "parts": [{"name": "P99", "grasps": []}]})");
  expect_bad_input(sh(dir), "grasps.json.parts[0].name: \"P99\" is no part of relations.json");
  fs::remove(dir / "grasps.json");
  input("bad/policy.json", R"({"format": "asmplan.policy", "beliefs": [{"id": 0, "parent": -1}], "mean_path": []})");
  expect_bad_input(sh(dir), "policy.json: beliefs[0].mean: missing");
  input("bad/policy.json", R"({"format": "asmplan.policy", "beliefs": [{"id": 0, "parent": -1,
    "mean": {"translation": [0, 0, 0]}}], "mean_path": []})");
  expect_bad_input(sh(dir), "policy.json: beliefs[0].mean.quaternion: missing");
  input("bad/policy.json", R"({"format": "asmplan.policy", "part": "P99", "beliefs": [], "mean_path": []})");
  expect_bad_input(sh(dir), "policy.json: part: \"P99\" is no part of relations.json");
  fs::remove(dir / "policy.json");
  // An assembly that is not the one relations.json describes.
  input("block.obj", asmplan::cli_testing::kBoxObj);
  expect_bad_input(sh(dir) + " --input " + sh(work("block.obj")), "has no part P1 of relations.json");
  expect_bad_input(sh(dir) + " -o " + sh(work("nowhere/r.html")), "-o: cannot write");
}

/// Headless Chromium (Debian's) on file://`page`#selftest: the DOM after the page's scripts ran.
std::string browser_dom(const fs::path& page, const fs::path& profile) {
  const fs::path dom = profile.parent_path() / "dom.html";
  const std::string command = "chromium --headless --no-sandbox --disable-gpu-sandbox --use-angle=swiftshader "
                              "--enable-unsafe-swiftshader --user-data-dir=" + sh(profile) +
                              " --window-size=1280,900 --virtual-time-budget=30000 --dump-dom " +
                              sh("file://" + page.string() + "#selftest") + " > " + sh(dom) + " 2>/dev/null";
  EXPECT_EQ(shell(command), 0) << command;
  return slurp(dom);
}

TEST_F(ReportCli, BrowserLoadsEveryPictureThe3dViewAndTheSlider) {
  const fs::path dir = outputs_without("out", {});
  // A real policy (asm-motion plan), so the tool-path picture over the scene is loaded too.
  ASSERT_EQ(shell(sh(tool("asm-motion")) + " plan " + sh(chainsaw_assembly()) + " --part P8 --planner rrtconnect "
                  "--time-limit 5 -o " + sh(dir / "policy_P8.json") + " >/dev/null 2>&1"), 0);
  ASSERT_EQ(run(sh(dir) + " --input " + sh(chainsaw_assembly())).exit_code, 0);
  const std::string dom = browser_dom(dir / "report.html", work("profile"));
  std::smatch match;
  const std::regex result("<pre id=\"selftest-result\">([^<]*)</pre>");
  ASSERT_TRUE(std::regex_search(dom, match, result)) << "no self-test result in the DOM (" << dom.size() << " bytes)";
  // The JSON is HTML text: only &quot; & &amp; &lt; &gt; need undoing.
  std::string text = match[1];
  for (const auto& [entity, character] : std::vector<std::pair<std::string, std::string>>{
           {"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1))
      text.replace(at, entity.size(), character);
  const auto self = nlohmann::json::parse(text);
  EXPECT_TRUE(self["errors"].empty()) << self["errors"].dump();
  ASSERT_EQ(self["pictures"].size(), 17U) << "2 overview, 14 steps, 1 tool-path picture";
  EXPECT_EQ(self["pictures"][16]["id"], "tool-paths-policy_P8");
  for (const auto& picture : self["pictures"]) {
    EXPECT_TRUE(picture["decoded"].get<bool>()) << picture.dump();
    EXPECT_EQ(picture["width"], picture["expected"][0]) << picture.dump();
    EXPECT_EQ(picture["height"], picture["expected"][1]) << picture.dump();
    EXPECT_GT(picture["width"].get<int>(), 0);
  }
  EXPECT_TRUE(self["viewer"]["loaded"].get<bool>());
  EXPECT_EQ(self["viewer"]["meshes"], 14);
  // The slider at 1, 7 and 14 parts: three.js draws one call per visible part.
  ASSERT_EQ(self["viewer"]["drawn"].size(), 3U) << self.dump();
  for (const auto& [value, drawn] : std::vector<std::pair<int, int>>{{1, 1}, {7, 7}, {14, 14}}) {
    const auto it = std::find_if(self["viewer"]["drawn"].begin(), self["viewer"]["drawn"].end(),
                                 [&](const nlohmann::json& entry) { return entry[0] == value; });
    ASSERT_NE(it, self["viewer"]["drawn"].end());
    EXPECT_EQ((*it)[1], drawn) << "slider at " << value;
  }
  const auto front = asmplan::report::parse_pareto_csv(slurp(dir / "pareto.csv"), "pareto.csv");
  ASSERT_EQ(self["pareto"].size(), 1U);
  EXPECT_EQ(self["pareto"][0], front.values.size());
  const auto comparison = nlohmann::json::parse(slurp(dir / "comparison.json"));
  ASSERT_EQ(self["rates"].size(), 1U);
  EXPECT_EQ(self["rates"][0], comparison["rows"].size());
  EXPECT_THAT(self["absent"].dump(), Not(HasSubstr("viewer-section")));
  EXPECT_THAT(self["absent"].dump(), Not(HasSubstr("comparison")));
  // The planner plot: 3 panels x 2 planners of bars; US 1 +- 0 for the RRT family, so no error bar.
  ASSERT_EQ(self["planners"].size(), 1U);
  EXPECT_EQ(self["planners"][0], nlohmann::json::parse("[6, 0]"));
  EXPECT_THAT(self["absent"].dump(), Not(HasSubstr("planners")));
}

TEST_F(ReportCli, BrowserScreenshotHasTheWindowSize) {
  const fs::path dir = outputs_without("out", {});
  ASSERT_EQ(run(sh(dir) + " --input " + sh(chainsaw_assembly())).exit_code, 0);
  const fs::path shot = work("screenshot.png");
  const std::string command = "chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
                              "--user-data-dir=" + sh(work("profile")) + " --window-size=1280,2400 "
                              "--virtual-time-budget=30000 --hide-scrollbars --screenshot=" + sh(shot) + " " +
                              sh("file://" + (dir / "report.html").string()) + " >/dev/null 2>&1";
  ASSERT_EQ(shell(command), 0) << command;
  const asmplan::geometry::Image image = asmplan::geometry::decode_png(slurp(shot));
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 2400);
  // Not blank: the page's text and pictures put dark pixels on the white page.
  std::size_t dark = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) dark += image.rgb[i] < 100 ? 1 : 0;
  EXPECT_GT(dark, 1000U);
}

}  // namespace
