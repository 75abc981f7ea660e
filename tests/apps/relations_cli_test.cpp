// End-to-end checks of `asm-relations INPUT... [-o] [--csv] [--dot] [--compare] ...` (the built binary).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

class RelationsCli : public CliHarness {
 protected:
  RelationsCli() : CliHarness(tool("asm-relations"), "relations-cli") {}

  static std::string primitive(const std::string& name) { return quoted(kDatasets / "primitives" / name / "assembly.json"); }
};

TEST_F(RelationsCli, ChainsawWritesJsonCsvAndDot) {
  const Result r = run(chainsaw() + " -o relations.json --csv matrices --dot parts.dot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // files requested: stdout stays quiet
  for (const char* stage : {": load: 14 parts", ": contacts: ", ": classification: ", ": removal: "})
    EXPECT_THAT(r.err, HasSubstr(stage));

  const auto doc = nlohmann::json::parse(slurp(work("relations.json")));
  EXPECT_EQ(doc["format"], "asmplan.relations");
  EXPECT_EQ(doc["unit"], "mm");
  EXPECT_EQ(doc["method"], "table");
  EXPECT_EQ(doc["frame"], "contact");
  ASSERT_EQ(doc["parts"].size(), 14U);
  EXPECT_EQ(doc["matrices"]["free"].size(), 14U);
  EXPECT_EQ(doc["removal"].size(), 14U);
  EXPECT_EQ(doc["motions"][4], "+Tz");
  EXPECT_GT(doc["tolerance"].get<double>(), 0.0);

  const std::string contact_csv = slurp(work("matrices/contact.csv"));
  EXPECT_THAT(contact_csv, StartsWith(",P1,P2,P3,"));
  EXPECT_EQ(lines(contact_csv), 15U);
  EXPECT_TRUE(fs::exists(work("matrices/free_+Tz.csv")));
  EXPECT_TRUE(fs::exists(work("matrices/doc_kinematic.csv")));
  const std::string dot = slurp(work("parts.dot"));
  EXPECT_THAT(dot, StartsWith("graph"));
  EXPECT_THAT(dot, HasSubstr("screw_hole"));
  // Nothing but the three outputs.
  std::set<std::string> top;
  for (const auto& e : fs::directory_iterator(root_ / "work")) top.insert(e.path().filename().string());
  EXPECT_EQ(top, (std::set<std::string>{"matrices", "parts.dot", "relations.json"}));
}

TEST_F(RelationsCli, SummaryOnStdoutWithoutOutputFiles) {
  const Result r = run(primitive("captured_r0_mm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 parts, 1 contacting pair"));
  EXPECT_THAT(r.out, HasSubstr("cylinder"));
  EXPECT_THAT(r.out, HasSubstr("no/no"));
  EXPECT_THAT(r.out, HasSubstr("X^cf = 0 (no straight way out):\n  B from A\n  A from B"));
  EXPECT_TRUE(work_files().empty());
}

TEST_F(RelationsCli, JsonToStdoutMethodFrameAndUnitTolerance) {
  // plane_r1_pose_cm is in centimetres: --tolerance 0.01 is 0.1 mm.
  const Result r = run(primitive("plane_r1_pose_cm") + " -o - --method kinematic --frame world --tolerance 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(doc["tolerance"].get<double>(), 0.1);
  EXPECT_EQ(doc["method"], "kinematic");
  EXPECT_EQ(doc["frame"], "world");
  EXPECT_EQ(doc["matrices"]["doc"], doc["matrices"]["doc_kinematic"]);
  EXPECT_EQ(doc["matrices"]["contact"][0][1], 1);
}

TEST_F(RelationsCli, ThreadCountDoesNotChangeTheResult) {
  const Result one = run(primitive("screw_hole_r1_pose_cm") + " -o - --threads 1");
  const Result two = run(primitive("screw_hole_r1_pose_cm") + " -o - --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
}

TEST_F(RelationsCli, CompareAcrossADirectoryOfAssemblies) {
  const std::string dir = quoted(kDatasets / "primitives");
  const Result r = run(dir + " --compare --compare-csv pairs.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("agreement"));
  EXPECT_THAT(r.out, HasSubstr("screw_hole"));
  const std::string csv = slurp(work("pairs.csv"));
  EXPECT_THAT(csv, StartsWith("assembly,reference,moving,category,doc_table,doc_kinematic,difference,free_motions,"));
  EXPECT_THAT(csv, HasSubstr("primitives/captured_r0_mm,A,B,cylinder,8,8,0,+Tz -Tz +Rz -Rz,0,0\n"));
  std::size_t cases = 0;
  for (const auto& e : fs::directory_iterator(kDatasets / "primitives")) cases += fs::exists(e.path() / "assembly.json") ? 1 : 0;
  EXPECT_EQ(lines(csv), cases + 1);  // one contacting pair per case, plus the header
  const std::string summary = slurp(work("pairs.summary.csv"));
  EXPECT_THAT(summary, StartsWith("category,pairs,agree,agreement,mean_difference,mean_absolute_difference\n"));
  EXPECT_THAT(summary, HasSubstr("\nall," + std::to_string(cases) + ","));
}

/// kBoxObj's box moved by (dx, dy, dz) as a second OBJ object named `name` (vertices 9-16).
std::string second_box(const std::string& name, double dx, double dy, double dz) {
  std::ostringstream obj;
  obj << "o " << name << "\n";
  for (int corner = 0; corner < 8; ++corner) {
    const int xy = corner % 4;  // kBoxObj's order: (0,0) (10,0) (10,20) (0,20), bottom then top
    obj << "v " << dx + ((xy == 1 || xy == 2) ? 10 : 0) << ' ' << dy + (xy >= 2 ? 20 : 0) << ' '
        << dz + (corner >= 4 ? 30 : 0) << "\n";
  }
  obj << "f 9 12 11\nf 9 11 10\nf 13 14 15\nf 13 15 16\nf 9 10 14\nf 9 14 13\nf 10 11 15\nf 10 15 14\n"
         "f 11 12 16\nf 11 16 15\nf 12 9 13\nf 12 13 16\n";
  return obj.str();
}

TEST_F(RelationsCli, SinglePartAndSeparatePartsAreWellFormedResults) {
  input("block.obj", kBoxObj);
  const Result single = run("block.obj -o -");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto doc = nlohmann::json::parse(single.out);
  ASSERT_EQ(doc["findings"].size(), 1U);
  EXPECT_EQ(doc["findings"][0]["kind"], "single_part");

  // The same box twice, 20 mm apart: two parts, nothing touching.
  input("apart.obj", std::string(kBoxObj) + second_box("other", 30, 0, 0));
  const Result apart = run("apart.obj");
  ASSERT_EQ(apart.exit_code, 0) << apart.err;
  EXPECT_THAT(apart.out, HasSubstr("2 parts, 0 contacting pairs"));
  EXPECT_THAT(apart.out, HasSubstr("isolated: part 'block' touches no other part"));
  EXPECT_THAT(apart.out, HasSubstr("isolated: part 'other' touches no other part"));
}

TEST_F(RelationsCli, InterpenetratingPartsAreAWarningNamingBothPartsAndTheDepth) {
  // The box and a copy moved by (5, 5, 5): they overlap by 5 mm along every axis (SPEC 3).
  input("overlap.obj", std::string(kBoxObj) + second_box("intruder", 5, 5, 5));
  const Result r = run("overlap.obj -o relations.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("asm-relations: warning: overlap.obj: parts 'block' and 'intruder' interpenetrate by 5 mm"));
  const auto doc = nlohmann::json::parse(slurp(work("relations.json")));
  ASSERT_FALSE(doc["findings"].empty());
  EXPECT_EQ(doc["findings"][0]["kind"], "interference");
  // Never silently a contact, but the pair stays in the contact graph marked interfering (SPEC 3).
  EXPECT_EQ(doc["matrices"]["contact"][0][1], 1);
  ASSERT_FALSE(doc["contacts"].empty());
  EXPECT_EQ(doc["contacts"][0]["interference_depth"], 5.0);
  EXPECT_TRUE(doc["contacts"][0]["patches"].empty());
  const Result summary = run("overlap.obj");
  EXPECT_THAT(summary.out, HasSubstr("interfering by 5.000 mm"));
}

TEST_F(RelationsCli, ImpossibleOptionsExitTwoWithOneLine) {
  const std::string in = primitive("plane_r0_mm");
  expect_bad_input(in + " --tolerance 0", "--tolerance");
  expect_bad_input(in + " --tolerance -1", "--tolerance");
  expect_bad_input(in + " --tolerance nan", "--tolerance");
  expect_bad_input(in + " --threads 0", "--threads");
  expect_bad_input(in + " --method guess", "--method");
  expect_bad_input(in + " --frame body", "--frame");
  expect_bad_input(in + " --unit ft", "--unit");
  expect_bad_input(in + " --json", "--json");
  expect_bad_input(in + " --compare-csv x.csv", "--compare");
  expect_bad_input(in + " --inspect -o x.json", "--inspect");
  expect_bad_input(in + " " + primitive("plane_r1_pose_cm") + " -o x.json", "-o writes one relations.json; 2 inputs");
  expect_bad_input(quoted(kDatasets / "primitives") + " --dot x.dot", "--dot");
  expect_bad_input("", "input");
}

TEST_F(RelationsCli, FailuresLeaveExistingOutputsUntouched) {
  input("relations.json", "old");
  expect_bad_input("absent.stl -o relations.json", "absent.stl: no such file");
  EXPECT_EQ(slurp(work("relations.json")), "old");
  expect_bad_input(primitive("plane_r0_mm") + " -o missing/relations.json", "missing");
  EXPECT_EQ(slurp(work("relations.json")), "old");
}

}  // namespace
}  // namespace asmplan::cli_testing
