// End-to-end checks of `asm-relations INPUT --inspect [--json] [--unit U]` (the built binary).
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

/// A 10 x 20 x 30 box (mm) with its corner at the origin, as an indexed OBJ object.
const char* const kBoxObj =
    "o block\n"
    "v 0 0 0\nv 10 0 0\nv 10 20 0\nv 0 20 0\nv 0 0 30\nv 10 0 30\nv 10 20 30\nv 0 20 30\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

struct Result {
  int exit_code = -1;
  std::string out, err;
};

class InspectCli : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    root_ = fs::temp_directory_path() / ("asmplan-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "in");
    fs::create_directories(root_ / "capture");
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path input(const std::string& name, const std::string& content) const {
    std::ofstream(root_ / "in" / name, std::ios::binary) << content;
    return root_ / "in" / name;
  }
  static std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  /// Runs the binary from inside the inputs folder, so a stray output file would show up there.
  Result run(const std::string& arguments) const {
    const std::string command = "cd '" + (root_ / "in").string() + "' && '" + kBinary.string() + "' " + arguments + " > '" +
                                (root_ / "capture" / "out").string() + "' 2> '" + (root_ / "capture" / "err").string() + "'";
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(root_ / "capture" / "out");
    r.err = slurp(root_ / "capture" / "err");
    return r;
  }
  std::set<std::string> input_files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(root_ / "in")) names.insert(entry.path().filename().string());
    return names;
  }
  /// Exit 2, one line "asm-relations: error: ..." containing `fragment`, nothing on stdout, no new file.
  void expect_bad_input(const std::string& arguments, const std::string& fragment) const {
    const std::set<std::string> before = input_files();
    const Result r = run(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
    EXPECT_THAT(r.err, StartsWith("asm-relations: error: ")) << arguments;
    EXPECT_THAT(r.err, HasSubstr(fragment)) << arguments;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(input_files(), before) << arguments;
  }
  fs::path root_;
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
