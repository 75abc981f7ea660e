#include "apps/cli.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "geometry/errors.hpp"
#include "tests/apps/cli_harness.hpp"

namespace asmplan::cli {
namespace {

using ::testing::HasSubstr;
using cli_testing::slurp;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asmplan_cli_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::size_t entries(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}));
}

/// The message of the InputError `body` throws ("" when it throws none).
template <typename Body>
std::string error_of(Body body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Cli, InputErrorsExitTwoAndOtherFailuresExitOne) {
  EXPECT_EQ(run("t", [] { return 0; }), 0);
  EXPECT_EQ(run("t", []() -> int { throw InputError("bad field"); }), 2);
  EXPECT_EQ(run("t", []() -> int { throw std::logic_error("bug"); }), 1);
}

TEST(Cli, HelpIsPrintedAndStopsTheTool) {
  CLI::App app{"demo"};
  int value = 0;
  app.add_option("--value", value);
  char arg0[] = "demo", help[] = "--help";
  char* argv[] = {arg0, help};
  EXPECT_FALSE(parse(app, 2, argv));
}

TEST(Cli, UnknownOptionsExitTwo) {
  EXPECT_EQ(run("t",
                [] {
                  CLI::App app{"demo"};
                  char arg0[] = "demo", bad[] = "--no-such-option";
                  char* argv[] = {arg0, bad};
                  return parse(app, 2, argv) ? 0 : 3;
                }),
            2);
}

TEST(Cli, WholeNumbersAreDigitsWithinTheirRange) {
  EXPECT_EQ(whole_number("--n", "0", 0, 10), 0U);
  EXPECT_EQ(whole_number("--n", "10", 0, 10), 10U);
  EXPECT_EQ(whole_number("--seed", "18446744073709551615", 0, ~std::uint64_t{0}), ~std::uint64_t{0});
  // Wrapping, rounding and overflow are what CLI11's unsigned options did silently (issue 12).
  EXPECT_EQ(error_of([] { whole_number("--seed", "-1", 0, 100); }), "--seed must be a whole number in 0..100, not '-1'");
  for (const char* bad : {"1e20", "11", "", " 3", "3 ", "+3", "0x10", "18446744073709551616", "2.0"})
    EXPECT_THAT(error_of([&] { whole_number("--n", bad, 0, 10); }), HasSubstr("--n must be a whole number in 0..10")) << bad;
}

TEST(Cli, PlanProgressPrintsOneLinePerTwentiethAndTheLast) {
  // 37 plans (plate_bolts): steps 20 * done / 37 change 20 times, at 2, 4, 6, ..., 35 and 37.
  const auto progress = plan_progress_printer("tool: ");
  testing::internal::CaptureStderr();
  for (std::size_t done = 1; done <= 37; ++done) progress(done, 37, 0.1 * static_cast<double>(done));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 20);
  EXPECT_THAT(err, testing::StartsWith("tool: 2/37 plans, 0.2 s, about 4 s left\n"));
  EXPECT_THAT(err, testing::EndsWith("tool: 37/37 plans, 3.7 s, about 0 s left\n"));
}

TEST(OutputSet, WritesAllFilesAndLeavesNoTemporary) {
  const auto dir = fresh_dir("set");
  OutputSet set;
  set.claim(dir / "a.json", "-o");
  set.claim_directory(dir / "m", "--csv");
  set.claim(dir / "m" / "x.csv", "--csv");
  set.claim(dir / "m" / "unused.csv", "--csv");  // claimed, never given content: not written
  set.set(dir / "a.json", "{}");
  set.set(dir / "m" / "x.csv", "1,2\n");
  set.commit();
  EXPECT_EQ(slurp(dir / "a.json"), "{}");
  EXPECT_EQ(slurp(dir / "m" / "x.csv"), "1,2\n");
  EXPECT_EQ(entries(dir), 2U);
  EXPECT_EQ(entries(dir / "m"), 1U);
  std::filesystem::remove_all(dir);
}

TEST(OutputSet, RefusesInputsRepeatsDirectoriesAndMissingFolders) {
  const auto dir = fresh_dir("claims");
  std::ofstream(dir / "in.obj") << "v 0 0 0\n";
  std::filesystem::create_directories(dir / "sub");
  OutputSet set({dir / "in.obj"});
  EXPECT_EQ(error_of([&] { set.claim(dir / "in.obj", "-o"); }),
            "-o: refusing to write " + (dir / "in.obj").string() + ": it is an input of this run");
  // The same file by another spelling is still the input.
  EXPECT_THAT(error_of([&] { set.claim(dir / "sub" / ".." / "in.obj", "-o"); }), HasSubstr("it is an input of this run"));
  EXPECT_EQ(error_of([&] { set.claim(dir / "sub", "--dot"); }), "--dot: cannot write " + (dir / "sub").string() + ": it is a directory");
  EXPECT_THAT(error_of([&] { set.claim(dir / "nope" / "x.json", "-o"); }), HasSubstr("directory " + (dir / "nope").string() + " does not exist"));
  set.claim(dir / "out.json", "-o");
  EXPECT_EQ(error_of([&] { set.claim(dir / "out.json", "--pareto"); }),
            "--pareto: cannot write " + (dir / "out.json").string() + ": it is also -o's output");
  EXPECT_THAT(error_of([&] { set.claim_directory(dir / "in.obj", "--csv"); }), HasSubstr("exists and is not a directory"));
  // An input found later (a manifest's mesh) is checked against the claims made before.
  EXPECT_EQ(error_of([&] { set.add_inputs({dir / "out.json"}, "the file of part 'p'"); }),
            "-o: refusing to write " + (dir / "out.json").string() + ": it is the file of part 'p' of this run");
  std::filesystem::remove_all(dir);
}

TEST(OutputSet, AFailedWriteChangesNothing) {
  const auto dir = fresh_dir("atomic");
  std::ofstream(dir / "a.json") << "old";
  OutputSet set;
  set.claim(dir / "a.json", "-o");
  set.claim_directory(dir / "m", "--csv");
  set.claim(dir / "m" / "x.csv", "--csv");
  set.claim(dir / "b.dot", "--dot");
  // The temporary of b.dot (named by this process) is taken by a directory, so b.dot cannot be
  // written after a.json and m/x.csv were: none of them may change.
  std::filesystem::create_directories(dir / (".b.dot.tmp" + std::to_string(::getpid())));
  set.set(dir / "a.json", "new");
  set.set(dir / "m" / "x.csv", "1\n");
  set.set(dir / "b.dot", "graph {}");
  EXPECT_THAT(error_of([&] { set.commit(); }), HasSubstr("--dot: cannot write " + (dir / "b.dot").string() + ": "));
  EXPECT_EQ(slurp(dir / "a.json"), "old");
  EXPECT_FALSE(std::filesystem::exists(dir / "m"));  // the folder it created is gone again
  EXPECT_FALSE(std::filesystem::exists(dir / "b.dot"));
  EXPECT_EQ(entries(dir), 2U);  // a.json and the blocking directory: no temporary left
  std::filesystem::remove_all(dir);
}

TEST(OutputSet, WriteAtomicallyReplacesTheFileWhole) {
  const auto dir = fresh_dir("single");
  write_atomically(dir / "out.json", "{\"a\": 1}");
  EXPECT_EQ(slurp(dir / "out.json"), "{\"a\": 1}");
  EXPECT_EQ(entries(dir), 1U);
  EXPECT_THROW(write_atomically(dir / "nope" / "plan.json", "x"), InputError);
  std::filesystem::remove_all(dir);
}

/// The harness's file comparison says where two outputs first differ instead of diffing them.
TEST(CliHarness, SameTextNamesTheFirstDifference) {
  const auto dir = fresh_dir("same_text");
  std::ofstream(dir / "a") << "{\"x\": 1,\n \"y\": [2, 3]}";
  std::ofstream(dir / "b") << "{\"x\": 1,\n \"y\": [2, 4]}";
  std::ofstream(dir / "c") << "{\"x\": 1,\n";
  EXPECT_TRUE(cli_testing::same_text(dir / "a", dir / "a"));
  const ::testing::AssertionResult differ = cli_testing::same_text(dir / "a", dir / "b");
  EXPECT_FALSE(differ);
  EXPECT_THAT(differ.message(), HasSubstr("line 2, byte 19:\n  3]}\n  4]}"));
  const ::testing::AssertionResult shorter = cli_testing::same_text(dir / "a", dir / "c");
  EXPECT_FALSE(shorter);
  EXPECT_THAT(shorter.message(), HasSubstr("line 2, byte 9:\n   \"y\": [2, 3]}\n  (end)"));
}

}  // namespace
}  // namespace asmplan::cli
