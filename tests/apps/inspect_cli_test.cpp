// End-to-end checks of `asm-relations INPUT --inspect [--json] [--unit U]` (the built binary).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

class InspectCli : public CliHarness {
 protected:
  InspectCli() : CliHarness(tool("asm-relations"), "inspect-cli") {}
};

TEST_F(InspectCli, PrintsThePartsTable) {
  input("block.obj", kBoxObj);
  const Result r = run("block.obj --inspect");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  EXPECT_THAT(r.out, HasSubstr("block"));
  EXPECT_THAT(r.out, HasSubstr("6000"));                   // volume, mm^3
  EXPECT_THAT(r.out, HasSubstr("(5.000, 10.000, 15.000)"));  // centre of mass
  EXPECT_THAT(r.out, HasSubstr("(10.000, 20.000, 30.000)"));  // bbox max
}

TEST_F(InspectCli, JsonDocumentWithUnitOverride) {
  input("block.obj", kBoxObj);
  const Result r = run("block.obj --inspect --json --unit cm");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["format"], "asmplan.inspect");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["tool_version"], ASMPLAN_VERSION);
  EXPECT_EQ(doc["unit"], "mm");
  EXPECT_EQ(doc["source_unit"], "cm");
  ASSERT_EQ(doc["parts"].size(), 1u);
  const auto& part = doc["parts"][0];
  EXPECT_EQ(part["name"], "block");
  EXPECT_EQ(part["label"], "graspable");
  EXPECT_EQ(part["base"], true);
  EXPECT_EQ(part["triangles"], 12);
  EXPECT_NEAR(part["volume"].get<double>(), 6e6, 1.0);
  EXPECT_NEAR(part["center_of_mass"][2].get<double>(), 150.0, 1e-3);
  EXPECT_NEAR(part["bbox"]["max"][1].get<double>(), 200.0, 1e-3);
  EXPECT_TRUE(part["findings"].empty());
  EXPECT_TRUE(doc["findings"].empty());
}

TEST_F(InspectCli, LabelsFromShapeWithTheirReasonAndRecognisedSurfaces) {
  // Vendor file names say nothing (SPEC 3): the STL files of datasets/contacts/vendor_names alone,
  // without their manifest.
  const fs::path generated = kDatasets / "contacts" / "vendor_names";
  fs::create_directories(work("vendor"));
  for (const char* name : {"01_BASE.stl", "07_DIN933_M6.stl", "15_SLBNR6.stl"})
    fs::copy_file(generated / name, work("vendor") / name);
  const Result r = run("vendor --inspect");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("15_SLBNR6: nut (shape: nut, polygonal prism 11.5 mm across, 5.2 mm long, with a coaxial bore)"));
  EXPECT_THAT(r.out, HasSubstr("07_DIN933_M6: bolt (shape: bolt, polygonal head 11.5 mm across on a 6.4 mm shank"));
  EXPECT_THAT(r.out, HasSubstr("01_BASE: graspable (no label word in the name, no fastener or plate shape)"));
  // Recognised surfaces: the plate's hole and the bolt's shank (r 3.2, full rings), the plate's faces
  // largest first (60 x 40 less the hole: 2400 - 16 x 3.2^2 x sin(2 pi / 32) = 2368.04 mm^2).
  EXPECT_THAT(r.out, HasSubstr("cylinder (hole) r 3.200 mm, length 8.000 mm, arc 360.0 deg, axis (0.000, 0.000,"));
  EXPECT_THAT(r.out, HasSubstr("cylinder (shaft) r 3.200 mm, length 22.000 mm, arc 360.0 deg"));
  EXPECT_THAT(r.out, HasSubstr("plane 2368.04 mm^2, normal (0.000, 0.000, 1.000)"));
  const Result json = run("vendor --inspect --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto doc = nlohmann::json::parse(json.out);
  ASSERT_EQ(doc["parts"].size(), 3u);
  EXPECT_EQ(doc["parts"][2]["label"], "nut");
  EXPECT_EQ(doc["parts"][2]["label_reason"].get<std::string>().rfind("shape: nut", 0), 0u);
  ASSERT_EQ(doc["parts"][0]["surfaces"]["cylinders"].size(), 1u);
  EXPECT_NEAR(doc["parts"][0]["surfaces"]["cylinders"][0]["radius"].get<double>(), 3.2, 1e-3);
  EXPECT_EQ(doc["parts"][0]["surfaces"]["cylinders"][0]["shaft"], false);
  // The shape labels feed the categories (screw_hole needs a fastener, SPEC 3.2), and the summary
  // prints each removable part's directions: the nut unscrews straight down its axis.
  const Result summary = run("vendor");
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  // One tolerance for the assembly with its derivation (SPEC 3): box (-30, -20, -14)..(30, 20, 12.2).
  EXPECT_THAT(summary.out, HasSubstr("tolerance 0.0767 mm (0.1 % of the 76.7 mm assembly diagonal)"));
  EXPECT_THAT(summary.out, HasSubstr("07_DIN933_M6 15_SLBNR6    screw_hole"));
  EXPECT_THAT(summary.out, HasSubstr("15_SLBNR6: 1 of "));
  EXPECT_THAT(summary.out, HasSubstr("candidate directions: (0.000, 0.000, -1.000)"));
}

TEST_F(InspectCli, ManifestWithFindings) {
  // Inside-out copy of the box: every face reversed.
  std::string inside_out = kBoxObj;
  std::string flipped;
  std::istringstream lines(inside_out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      std::string a, b, c;
      f >> a >> b >> c;
      line = "f " + a + " " + c + " " + b;
    }
    flipped += line + "\n";
  }
  input("lid.obj", flipped);
  input("a.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm",
    "parts": [{"name": "lid", "mesh": "lid.obj", "label": "plate"}]})");
  const Result r = run("a.json --inspect --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["parts"][0]["label"], "plate");
  ASSERT_EQ(doc["parts"][0]["findings"].size(), 1u);
  EXPECT_EQ(doc["parts"][0]["findings"][0]["kind"], "flipped");
  EXPECT_NEAR(doc["parts"][0]["volume"].get<double>(), 6000.0, 1e-3);
}

TEST_F(InspectCli, BadInputExitsTwoWithOneLine) {
  expect_bad_input("absent.stl --inspect", "absent.stl: no such file");
  input("empty.obj", "");
  expect_bad_input("empty.obj --inspect", "empty.obj: empty file");
  input("noise.xyz", "not a mesh\n");
  expect_bad_input("noise.xyz --inspect", "noise.xyz: assimp cannot read");
  input("cut.stl", std::string(80, '\0') + std::string("\x0c\x00\x00\x00", 4) + std::string(100, '\x01'));
  expect_bad_input("cut.stl --inspect", "cut.stl");
  input("nan.obj", "o tip\nv nan 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  expect_bad_input("nan.obj --inspect", "part 'tip'");
  input("sheet.obj", "o sheet\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  expect_bad_input("sheet.obj --inspect", "zero volume");
  input("block.obj", kBoxObj);
  input("dup.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm",
    "parts": [{"name": "a", "mesh": "block.obj"}, {"name": "a", "mesh": "block.obj"}]})");
  expect_bad_input("dup.json --inspect", "parts[1].name: duplicate part name 'a'");
  input("unit.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "furlong",
    "parts": [{"name": "a", "mesh": "block.obj"}]})");
  expect_bad_input("unit.json --inspect", "unit: unknown unit 'furlong'");
  input("gone.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm",
    "parts": [{"name": "a", "mesh": "missing.stl"}]})");
  expect_bad_input("gone.json --inspect", "parts[0].mesh: no such file");
  input("rpy.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm",
    "parts": [{"name": "a", "mesh": "block.obj", "pose": {"rpy": [0, 0]}}]})");
  expect_bad_input("rpy.json --inspect", "parts[0].pose.rpy");
  expect_bad_input("block.obj --inspect --unit ft", "--unit");
  expect_bad_input("--inspect", "input");
}

}  // namespace
}  // namespace asmplan::cli_testing
