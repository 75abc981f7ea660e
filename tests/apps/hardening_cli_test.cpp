// Hostile input against both tools (issue 12): every case exits 2 with one line naming the file,
// field or option, writes nothing and overwrites nothing; none crashes, hangs or runs away.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli_testing {
namespace {

/// Two of kBoxObj's blocks side by side (b on a's +x face): a manifest of one mesh file.
const char* const kTwoBlocks = R"({"format": "asmplan.assembly", "version": 1, "unit": "mm", "parts": [
  {"name": "a", "mesh": "block.obj"},
  {"name": "b", "mesh": "block.obj", "pose": {"translation": [10, 0, 0]}}]})";

/// A PLY header for `vertices` vertices and `faces` triangles, then `body`.
std::string ply(long long vertices, long long faces, const std::string& body) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n" + body;
}

/// A tetrahedron's vertices and faces in PLY/OFF body form.
const char* const kTetraVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* const kTetraFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

class RelationsHardening : public CliHarness {
 protected:
  RelationsHardening() : CliHarness(tool("asm-relations"), "hardening-rel") {}
};

class SequenceHardening : public CliHarness {
 protected:
  SequenceHardening() : CliHarness(tool("asm-sequence"), "hardening-seq") {}
  /// relations.json of kTwoBlocks, written by asm-relations into the work folder.
  void write_relations() {
    input("block.obj", kBoxObj);
    input("two.json", kTwoBlocks);
    const Result r = run(tool("asm-relations"), "two.json -o relations.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

TEST_F(RelationsHardening, CountedMeshHeadersThatLieAreTheFilesError) {
  // Sanity: the well-formed tetrahedron reads.
  input("tetra.ply", ply(4, 4, std::string(kTetraVertices) + kTetraFaces));
  ASSERT_EQ(run("tetra.ply --inspect").exit_code, 0);
  // 5 faces declared, 1 given: assimp repeated the last face four times.
  input("faces.ply", ply(3, 5, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  expect_bad_input("faces.ply", "faces.ply: PLY header declares 5 'face' elements but the file holds only 1");
  // 200 bytes declaring 1e9 vertices: refused before assimp allocates 12 GB for them, in well under
  // the time assimp takes to fail the allocation.
  input("bomb.ply", ply(1000000000, 1, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  const auto start = std::chrono::steady_clock::now();
  expect_bad_input("bomb.ply", "bomb.ply: PLY header declares 1000000000 'vertex' elements but the file holds only 4");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // A face index past the vertex count was accepted silently.
  input("index.ply", ply(4, 4, std::string(kTetraVertices) + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 7\n"));
  expect_bad_input("index.ply", "index.ply: PLY face 3 uses vertex index 7 but only 4 vertices are declared");
  // Binary PLY: 2 vertices of 12 bytes declared, 1 present.
  input("short_binary.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                            "property float z\nend_header\n" + std::string(12, '\0'));
  expect_bad_input("short_binary.ply", "short_binary.ply: PLY header declares 2 'vertex' elements but the file holds only 1");
  // OFF declaring 9 faces with 2 present: assimp aborted (SIGABRT in TriangulateProcess).
  input("faces.off", "OFF\n4 9 0\n" + std::string(kTetraVertices) + "3 0 1 2\n3 0 1 3\n");
  expect_bad_input("faces.off", "faces.off: OFF header declares 9 faces but the file holds only 2");
  input("index.off", "OFF\n4 4 0\n" + std::string(kTetraVertices) + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -1\n");
  expect_bad_input("index.off", "index.off: OFF face 3 uses vertex index -1 but only 4 vertices are declared");
}

TEST_F(RelationsHardening, AnAssimpAbortIsAMeshErrorNotACrash) {
  // A face with no corners passes the count checks but makes assimp 5.2 abort (ai_assert in
  // TriangulateProcess): the forked reader turns that into this file's error.
  input("zero.ply", ply(3, 1, "0 0 0\n1 0 0\n0 1 0\n0\n"));
  expect_bad_input("zero.ply", "zero.ply: assimp crashed reading it (SIGABRT)");
  // The same file inside a directory or a manifest fails cleanly, naming it (and the part).
  fs::create_directories(work("dir"));
  input("dir/block.obj", kBoxObj);
  input("dir/zero.ply", ply(3, 1, "0 0 0\n1 0 0\n0 1 0\n0\n"));
  expect_bad_input("dir", "dir/zero.ply: assimp crashed reading it");
  input("block.obj", kBoxObj);
  input("with_zero.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm", "parts": [
    {"name": "a", "mesh": "block.obj"}, {"name": "z", "mesh": "zero.ply"}]})");
  expect_bad_input("with_zero.json", "(part 'z', with_zero.json parts[1].mesh)");
}

TEST_F(RelationsHardening, NoOutputMayBeAnInputOrAnotherOutput) {
  input("block.obj", kBoxObj);
  input("two.json", kTwoBlocks);
  input("x.json", "precious");
  const std::set<std::string> inputs = work_files();
  expect_bad_input("two.json -o two.json", "-o: refusing to write two.json: it is an input of this run");
  expect_bad_input("two.json -o block.obj", "-o: refusing to write block.obj: it is the file of part 'a' of this run");
  expect_bad_input("two.json -o ./block.obj", "-o: refusing to write ./block.obj: it is the file of part 'a' of this run");
  expect_bad_input("two.json --dot two.json", "--dot: refusing to write two.json");
  expect_bad_input("block.obj -o block.obj", "-o: refusing to write block.obj: it is an input of this run");
  expect_bad_input("two.json -o x.json --dot x.json", "--dot: cannot write x.json: it is also -o's output");
  expect_bad_input("two.json -o m/contact.csv --csv m", "--csv: cannot write m/contact.csv: it is also -o's output");
  expect_bad_input("two.json --compare --compare-csv x.csv --dot x.summary.csv",
                   "--compare-csv: cannot write x.summary.csv: it is also --dot's output");
  EXPECT_EQ(slurp(work("x.json")), "precious");
  EXPECT_EQ(slurp(work("block.obj")), kBoxObj);
  EXPECT_EQ(work_files(), inputs);
}

TEST_F(RelationsHardening, EveryOutputPathIsCheckedBeforeTheWork) {
  input("block.obj", kBoxObj);
  input("two.json", kTwoBlocks);
  fs::create_directories(work("folder"));
  // Was "cannot write folder: Success", after the whole analysis.
  expect_bad_input("two.json -o folder", "-o: cannot write folder: it is a directory");
  expect_bad_input("two.json -o r.json --dot folder", "--dot: cannot write folder: it is a directory");
  expect_bad_input("two.json --csv block.obj", "--csv: cannot write into block.obj: it exists and is not a directory");
  expect_bad_input("two.json -o r.json --dot none/parts.dot", "--dot: cannot write none/parts.dot: directory none does not exist");
  // The checks come before loading: a broken input is not even read.
  input("broken.json", "{");
  expect_bad_input("broken.json -o folder", "-o: cannot write folder: it is a directory");
}

TEST_F(RelationsHardening, TheOutputSetIsWrittenWhole) {
  input("block.obj", kBoxObj);
  input("two.json", kTwoBlocks);
  const Result r = run("two.json -o r.json --csv m --dot parts.dot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(work("r.json")))["matrices"]["contact"][0][1], 1);
  EXPECT_THAT(slurp(work("m/contact.csv")), ::testing::StartsWith(",a,b\n"));
  EXPECT_THAT(slurp(work("parts.dot")), HasSubstr("0 -- 1"));
  std::set<std::string> expected{"block.obj", "two.json", "r.json", "m", "parts.dot"};
  for (const auto& entry : fs::directory_iterator(work("m"))) expected.insert("m/" + entry.path().filename().string());
  EXPECT_EQ(work_files(), expected);  // no temporaries left
}

TEST_F(RelationsHardening, ToleranceBeyondTheAssemblyIsRefused) {
  input("block.obj", kBoxObj);
  input("two.json", kTwoBlocks);
  // The two blocks span 20 x 20 x 30 mm: a diagonal of 41.23 mm. 1e308 was an internal error (exit 1).
  expect_bad_input("two.json --tolerance 1e308 -o r.json", "--tolerance 1e+308 is not smaller than the whole assembly (41.2311 mm across)");
  expect_bad_input("two.json --tolerance 42 -o r.json", "--tolerance 42 is not smaller than the whole assembly");
  ASSERT_EQ(run("two.json --tolerance 41 -o r.json").exit_code, 0);
  expect_bad_input("two.json --threads 100000", "--threads must be a whole number in 1..4096, not '100000'");
}

TEST_F(RelationsHardening, ManifestsSayWhatIsWrongWhereItIs) {
  input("block.obj", kBoxObj);
  // A second `unit` changed the scale x1000 without a word.
  input("unit.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm", "unit": "m",
    "parts": [{"name": "a", "mesh": "block.obj"}]})");
  expect_bad_input("unit.json --inspect", "unit.json: unit: given twice");
  input("deep.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm",
    "parts": [{"name": "a", "mesh": "block.obj"}, {"name": "b", "mesh": "block.obj", "pose": {"rpy": [0, 0, 0], "rpy": [1, 0, 0]}}]})");
  expect_bad_input("deep.json --inspect", "deep.json: parts[1].pose.rpy: given twice");
  // One part `a` (block.obj) with a bad pose: each message is the pose's, at its field.
  struct PoseCase {
    const char* unit;
    const char* pose;
    const char* fragment;
  };
  const PoseCase cases[] = {
      {"mm", R"({"rpy": [0, 1e308, 0]})", "parts[0].pose.rpy[1]: angle 1e+308 is beyond a full turn"},
      {"mm", R"({"rpy": [0, 0, 90]})", "parts[0].pose.rpy[2]: angle 90 is beyond a full turn (radians, within +-6.2832; degrees given?)"},
      // A number beyond double was an uncaught nlohmann::out_of_range (exit 1).
      {"mm", R"({"translation": [1e400, 0, 0]})", "pose.json: not valid JSON: number overflow parsing '1e400'"},
      // An oversized pose was blamed on the mesh.
      {"m", R"({"translation": [0, 20000, 0]})", "pose.json: parts[0].pose: translation of 2e+07 mm is beyond 1e7 mm"},
      {"mm", R"({"translation": [9999995, 0, 0]})",
       "part 'a': vertex 2 has coordinate 1e+07 mm after its pose (pose.json parts[0].pose), beyond 1e7 mm (wrong unit or pose?)"},
  };
  for (const PoseCase& c : cases) {
    input("pose.json", std::string(R"({"format": "asmplan.assembly", "version": 1, "unit": ")") + c.unit +
                           R"(", "parts": [{"name": "a", "mesh": "block.obj", "pose": )" + c.pose + "}]}");
    expect_bad_input("pose.json --inspect", c.fragment);
  }
}

TEST_F(RelationsHardening, ASymlinkLoopIsNotAMissingFile) {
  fs::create_symlink("loop_b.obj", work("loop_a.obj"));
  fs::create_symlink("loop_a.obj", work("loop_b.obj"));
  // (expect_error: work_files() cannot list a folder holding a loop)
  expect_error("loop_a.obj -o r.json", "loop_a.obj: a symbolic link loop");
  input("looped.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm", "parts": [{"name": "a", "mesh": "loop_a.obj"}]})");
  expect_error("looped.json -o r.json", "parts[0].mesh: a symbolic link loop");
  EXPECT_FALSE(fs::exists(work("r.json")));
  fs::remove(work("loop_a.obj"));
  fs::remove(work("loop_b.obj"));
}

TEST_F(RelationsHardening, MeshFindingsReachRelationsJsonAndStderr) {
  // kBoxObj with a fin on its bottom edge 1-2: that edge has three triangles (non-manifold) and
  // the fin's two free edges are boundary edges (open). Only --inspect showed either.
  input("finned.obj", std::string(kBoxObj) + "v 5 -5 -5\nf 1 2 9\n");
  input("block.obj", kBoxObj);
  input("fin.json", R"({"format": "asmplan.assembly", "version": 1, "unit": "mm", "parts": [
    {"name": "a", "mesh": "finned.obj"}, {"name": "b", "mesh": "block.obj", "pose": {"translation": [10, 0, 0]}}]})");
  const Result r = run("fin.json -o r.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto findings = nlohmann::json::parse(slurp(work("r.json")))["findings"];
  std::map<std::string, std::string> by_kind;
  for (const auto& f : findings) by_kind[f["kind"].get<std::string>()] = f["message"].get<std::string>();
  EXPECT_EQ(by_kind["open"], "part 'a': mesh is not closed: 2 boundary edges; volume and centre are approximate");
  EXPECT_EQ(by_kind["non_manifold"], "part 'a': 1 edges shared by more than two triangles");
  EXPECT_THAT(r.err, HasSubstr("asm-relations: warning: fin.json: " + std::to_string(findings.size()) + " findings ("));
  EXPECT_THAT(r.err, HasSubstr("open 1"));
  EXPECT_THAT(r.err, HasSubstr("non_manifold 1"));
  EXPECT_THAT(r.err, HasSubstr("); listed under findings in r.json\n"));
  // Without output files the summary lists them, and the warning says so.
  const Result summary = run("fin.json");
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_THAT(summary.out, HasSubstr("part 'a': 1 edges shared by more than two triangles"));
  EXPECT_THAT(summary.err, HasSubstr("); listed in the summary's findings\n"));
}

TEST_F(SequenceHardening, NumericOptionsAreRangeChecked) {
  write_relations();
  // Each of these wrapped, ran forever or took gigabytes (issue 12).
  expect_bad_input("relations.json --trials -5", "--trials must be a whole number in 1..100000, not '-5'");
  expect_bad_input("relations.json --trials 1e8", "--trials must be a whole number in 1..100000, not '1e8'");
  expect_bad_input("relations.json --population 4000000000", "--population must be a whole number in 4..100000, not '4000000000'");
  expect_bad_input("relations.json --seed -1", "--seed must be a whole number in 0..18446744073709551615, not '-1'");
  expect_bad_input("relations.json --generations 1e20", "--generations must be a whole number in 1..1000000, not '1e20'");
  // No generation would run: it gave available: false with no culprits.
  expect_bad_input("relations.json --generations 0", "--generations must be a whole number in 1..1000000, not '0'");
  expect_bad_input("relations.json --generations 1000000 --population 10000",
                   "--generations x --population is 10000000000 evaluations per trial, more than 1000000000");
  expect_bad_input("relations.json --threads 5000", "--threads must be a whole number in 1..4096, not '5000'");
  ASSERT_EQ(run("relations.json --trials 2 --generations 3 --seed 18446744073709551615 -o plan.json").exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(work("plan.json")))["seed"], 18446744073709551615ULL);
}

/// `n` parts all resting on the base (part 0), nothing else touching; p1 and p2 block each other
/// (free[1][2] = free[2][1] = 0: neither can be placed once the other is in), so no order exists.
nlohmann::json star_with_cycle(int n) {
  nlohmann::json parts = nlohmann::json::array(), contact, free, doc;
  for (int i = 0; i < n; ++i) {
    std::string name = "p";  // appended piecewise: GCC 12 reports a false -Wrestrict on "p" + string
    name += std::to_string(i);
    parts.push_back({{"name", name}, {"label", "graspable"}, {"base", i == 0}, {"centroid", {0, 0, i}}});
    nlohmann::json c = nlohmann::json::array(), f = nlohmann::json::array(), d = nlohmann::json::array();
    for (int k = 0; k < n; ++k) {
      const bool touch = i != k && (i == 0 || k == 0);
      c.push_back(touch ? 1 : 0);
      d.push_back(touch ? 8 : 0);
      f.push_back((i == 1 && k == 2) || (i == 2 && k == 1) ? 0 : 1);
    }
    contact.push_back(c);
    free.push_back(f);
    doc.push_back(d);
  }
  return {{"parts", parts}, {"matrices", {{"contact", contact}, {"free", free}, {"doc", doc}}}};
}

TEST_F(SequenceHardening, APrecedenceCycleBeyondTwentyPartsNamesItsCulprit) {
  // Up to 20 parts the exact search names both; beyond, the plan said culprits: [].
  for (const int n : {6, 24}) {
    input("star.json", star_with_cycle(n).dump());
    const Result r = run("star.json --trials 2 --generations 3 -o plan.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto plan = nlohmann::json::parse(slurp(work("plan.json")));
    ASSERT_FALSE(plan["available"].get<bool>()) << n;
    std::set<std::string> culprits;
    for (const auto& c : plan["culprits"]) culprits.insert(c["part"].get<std::string>());
    if (n <= 20) {
      EXPECT_EQ(plan["available_order_exists"], false);
      EXPECT_EQ(culprits, (std::set<std::string>{"p1", "p2"}));
    } else {
      // The greedy build places p1 (and everything else) first, so p2 is the part left out.
      EXPECT_TRUE(plan["available_order_exists"].is_null());
      EXPECT_EQ(culprits, std::set<std::string>{"p2"});
      EXPECT_THAT(plan["culprits"][0]["reason"].get<std::string>(), HasSubstr("after the 23 parts a greedy build places"));
    }
  }
}

TEST_F(SequenceHardening, OutputsAreNeitherTheInputNorEachOther) {
  write_relations();
  const std::string before = slurp(work("relations.json"));
  const std::set<std::string> files = work_files();
  expect_bad_input("relations.json --trials 1 --generations 2 -o relations.json", "-o: refusing to write relations.json: it is an input");
  expect_bad_input("relations.json --trials 1 --generations 2 --pareto relations.json", "--pareto: refusing to write relations.json");
  expect_bad_input("relations.json --trials 1 --generations 2 -o x --pareto x", "--pareto: cannot write x: it is also -o's output");
  expect_bad_input("relations.json --trials 1 --generations 2 -o . ", "-o: cannot write .: it is a directory");
  EXPECT_EQ(slurp(work("relations.json")), before);
  EXPECT_EQ(work_files(), files);
}

TEST_F(SequenceHardening, RelationsFilesSayWhatIsWrongWhereItIs) {
  write_relations();
  auto doc = nlohmann::json::parse(slurp(work("relations.json")));
  fs::create_directories(work("folder.json"));
  expect_bad_input("folder.json", "folder.json: a directory, not a file");  // was an internal error
  auto unknown = doc;
  unknown["parts"][1]["centriod"] = {0, 0, 0};
  input("unknown.json", unknown.dump());
  expect_bad_input("unknown.json", "unknown.json: parts[1].centriod is not a field of this object (misspelt?)");
  auto flag = doc;
  flag["parts"][1]["base"] = 1;
  input("flag.json", flag.dump());
  expect_bad_input("flag.json", "flag.json: parts[1].base must be true or false, got 1");
  std::string huge = doc.dump();
  huge.replace(huge.find("\"tolerance\":"), 12, "\"tolerance\":1e400,\"x\":");
  input("huge.json", huge);
  expect_bad_input("huge.json", "huge.json: malformed JSON: number overflow parsing '1e400'");
  std::string twice = doc.dump();
  twice.replace(twice.find("\"unit\":"), 7, "\"unit\":\"m\",\"unit\":");
  input("twice.json", twice);
  expect_bad_input("twice.json", "twice.json: unit is given twice");
}

}  // namespace
}  // namespace asmplan::cli_testing
