// End-to-end checks of `asm-relations INPUT... [-o] [--csv] [--dot] [--compare] ...` (the built binary).
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kBinary = fs::path(ASMPLAN_BINARY_DIR) / "apps" / "asm-relations";
const fs::path kDatasets = fs::path(ASMPLAN_BINARY_DIR) / "datasets";

struct Result {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The path in single quotes for the shell; appended piecewise (GCC 12 reports a false -Wrestrict
/// on "'" + string).
std::string quoted(const fs::path& path) {
  std::string out = "'";
  out += path.string();
  out += "'";
  return out;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

class RelationsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    root_ = fs::temp_directory_path() / ("asmplan-relations-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
    fs::create_directories(root_ / "capture");
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path work(const std::string& name) const { return root_ / "work" / name; }

  /// Runs the binary inside the work folder, so relative outputs (and any stray file) land there.
  Result run(const std::string& arguments) const {
    const std::string command = "cd '" + (root_ / "work").string() + "' && '" + kBinary.string() + "' " + arguments +
                                " > '" + (root_ / "capture" / "out").string() + "' 2> '" +
                                (root_ / "capture" / "err").string() + "'";
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(root_ / "capture" / "out");
    r.err = slurp(root_ / "capture" / "err");
    return r;
  }
  std::set<std::string> work_files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(root_ / "work"))
      names.insert(fs::relative(entry.path(), root_ / "work").string());
    return names;
  }
  /// Exit 2, one line "asm-relations: error: ..." containing `fragment`, nothing on stdout, the
  /// work folder unchanged (no output, no temporary left behind).
  void expect_bad_input(const std::string& arguments, const std::string& fragment) const {
    const std::set<std::string> before = work_files();
    const Result r = run(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
    EXPECT_THAT(r.err, StartsWith("asm-relations: error: ")) << arguments;
    EXPECT_THAT(r.err, HasSubstr(fragment)) << arguments;
    EXPECT_EQ(lines(r.err), 1U) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(work_files(), before) << arguments;
  }
  static std::string primitive(const std::string& name) { return quoted(kDatasets / "primitives" / name / "assembly.json"); }

  fs::path root_;
};

TEST_F(RelationsCli, ChainsawWritesJsonCsvAndDot) {
  const std::string chainsaw = quoted(kDatasets / "chainsaw" / "assembly.json");
  const Result r = run(chainsaw + " -o relations.json --csv matrices --dot parts.dot");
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

TEST_F(RelationsCli, SinglePartAndSeparatePartsAreWellFormedResults) {
  std::ofstream(work("block.obj")) << "o block\n"
                                      "v 0 0 0\nv 10 0 0\nv 10 20 0\nv 0 20 0\nv 0 0 30\nv 10 0 30\nv 10 20 30\nv 0 20 30\n"
                                      "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\n"
                                      "f 4 1 5\nf 4 5 8\n";
  const Result single = run("block.obj -o -");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto doc = nlohmann::json::parse(single.out);
  ASSERT_EQ(doc["findings"].size(), 1U);
  EXPECT_EQ(doc["findings"][0]["kind"], "single_part");

  // The same box twice, 20 mm apart: two parts, nothing touching.
  std::string two = slurp(work("block.obj"));
  two += "o other\n";
  for (const char* v : {"v 30 0 0\n", "v 40 0 0\n", "v 40 20 0\n", "v 30 20 0\n", "v 30 0 30\n", "v 40 0 30\n",
                        "v 40 20 30\n", "v 30 20 30\n"})
    two += v;
  two += "f 9 12 11\nf 9 11 10\nf 13 14 15\nf 13 15 16\nf 9 10 14\nf 9 14 13\nf 10 11 15\nf 10 15 14\nf 11 12 16\n"
         "f 11 16 15\nf 12 9 13\nf 12 13 16\n";
  std::ofstream(work("apart.obj")) << two;
  const Result apart = run("apart.obj");
  ASSERT_EQ(apart.exit_code, 0) << apart.err;
  EXPECT_THAT(apart.out, HasSubstr("2 parts, 0 contacting pairs"));
  EXPECT_THAT(apart.out, HasSubstr("isolated: part 'block' touches no other part"));
  EXPECT_THAT(apart.out, HasSubstr("isolated: part 'other' touches no other part"));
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
  std::ofstream(work("relations.json")) << "old";
  expect_bad_input("absent.stl -o relations.json", "absent.stl: no such file");
  EXPECT_EQ(slurp(work("relations.json")), "old");
  expect_bad_input(primitive("plane_r0_mm") + " -o missing/relations.json", "missing");
  EXPECT_EQ(slurp(work("relations.json")), "old");
}

}  // namespace
