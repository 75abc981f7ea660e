#include "apps/cli.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "geometry/errors.hpp"

namespace asmplan::cli {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asmplan_cli_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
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

TEST(Cli, WritesAtomicallyAndLeavesNoTemporary) {
  const auto dir = fresh_dir("atomic");
  write_atomically(dir / "out.json", "{\"a\": 1}");
  std::ifstream in(dir / "out.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\"a\": 1}");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
}

TEST(Cli, MissingOutputDirectoryIsAnInputErrorNamingOptionAndPath) {
  const auto dir = fresh_dir("missing");
  try {
    require_output_directory(dir / "nope" / "plan.json", "-o");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("-o: cannot write"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos);
  }
  EXPECT_THROW(write_atomically(dir / "nope" / "plan.json", "x"), InputError);
  EXPECT_NO_THROW(require_output_directory(dir / "plan.json", "-o"));
}

}  // namespace
}  // namespace asmplan::cli
