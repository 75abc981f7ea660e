#pragma once
/// Shared fixture of the end-to-end tests of the built tools: every test gets a fresh temporary
/// root holding a `work` folder (the inputs, and the current directory of every run, so relative
/// outputs and any stray file land there) and a `capture` folder for the run's stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace asmplan::cli_testing {

// What every CLI test uses, so that its file does not repeat the declarations.
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

/// A 10 x 20 x 30 box (mm) with its corner at the origin, as an indexed OBJ object named `block`.
inline const char* const kBoxObj =
    "o block\n"
    "v 0 0 0\nv 10 0 0\nv 10 20 0\nv 0 20 0\nv 0 0 30\nv 10 0 30\nv 10 20 30\nv 0 20 30\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

/// One run of a tool: its exit code (-1 when it did not exit normally) and what it printed.
struct Result {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Whether two files' texts are equal; otherwise where they first differ (line, byte offset, and
/// 60 bytes of each from there). gtest's EXPECT_EQ on strings prints an edit-distance diff that is
/// quadratic in memory: two differing outputs of a few MB took 24 GB and the test was killed.
inline ::testing::AssertionResult same_text(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::string x = slurp(a), y = slurp(b);
  if (x == y) return ::testing::AssertionSuccess();
  const std::size_t at = static_cast<std::size_t>(std::mismatch(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(std::min(x.size(), y.size())), y.begin()).first - x.begin());
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const auto from = [at](const std::string& s) { return at < s.size() ? s.substr(at, 60) : std::string("(end)"); };
  return ::testing::AssertionFailure() << a << " and " << b << " differ at line " << line << ", byte " << at
                                       << ":\n  " << from(x) << "\n  " << from(y);
}

/// The path in single quotes for the shell; appended piecewise (GCC 12 reports a false -Wrestrict
/// on "'" + string).
inline std::string quoted(const std::filesystem::path& path) {
  std::string out = "'";
  out += path.string();
  out += "'";
  return out;
}

inline std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// The built tool `name` (asm-relations, asm-motion, ...).
inline std::filesystem::path tool(const std::string& name) { return std::filesystem::path(ASMPLAN_BINARY_DIR) / "apps" / name; }

/// The datasets asm-datasets generates into the build tree.
inline const std::filesystem::path kDatasets = std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets";

/// The generated chainsaw's manifest, and the same quoted for the shell.
inline const std::filesystem::path kChainsaw = kDatasets / "chainsaw" / "assembly.json";
inline std::string chainsaw() { return quoted(kChainsaw); }

/// The hand-kept 14-part relations.json fixture (tests/data), quoted for the shell.
inline std::string chainsaw_like() {
  return quoted(std::filesystem::path(ASMPLAN_SOURCE_DIR) / "tests/data/chainsaw_like_relations.json");
}

class CliHarness : public ::testing::Test {
 protected:
  /// `binary`: the tool under test (its file name prefixes its error lines); `tag` names the
  /// temporary root, asmplan-<tag>-<pid>-<n>.
  CliHarness(std::filesystem::path binary, std::string tag) : binary_(std::move(binary)), tag_(std::move(tag)) {}

  void SetUp() override {
    static int counter = 0;
    root_ = std::filesystem::temp_directory_path() /
            ("asmplan-" + tag_ + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "work");
    std::filesystem::create_directories(root_ / "capture");
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path work(const std::string& name) const { return root_ / "work" / name; }

  /// Writes `content` to work/`name`; returns its path.
  std::filesystem::path input(const std::string& name, const std::string& content) const {
    std::ofstream(work(name), std::ios::binary) << content;
    return work(name);
  }

  /// Runs the tool under test inside the work folder, so relative outputs (and any stray file) land there.
  Result run(const std::string& arguments) const { return run(binary_, arguments); }

  /// Runs `binary` as `run` does (another tool, to make its output an input).
  Result run(const std::filesystem::path& binary, const std::string& arguments) const {
    const std::string command = "cd '" + (root_ / "work").string() + "' && '" + binary.string() + "' " + arguments +
                                " > '" + (root_ / "capture" / "out").string() + "' 2> '" +
                                (root_ / "capture" / "err").string() + "'";
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(root_ / "capture" / "out");
    r.err = slurp(root_ / "capture" / "err");
    return r;
  }

  /// Everything in the work folder, as paths relative to it (subfolders and their files included).
  std::set<std::string> work_files() const {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root_ / "work"))
      names.insert(std::filesystem::relative(entry.path(), root_ / "work").string());
    return names;
  }

  /// A failing run: exit 2, nothing on stdout, one line "<tool>: error: ..." on stderr containing `fragment`.
  void expect_error(const std::string& arguments, const std::string& fragment) const {
    const Result r = run(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << arguments << "\n" << r.out;
    EXPECT_THAT(r.err, ::testing::StartsWith(binary_.filename().string() + ": error: ")) << arguments;
    EXPECT_THAT(r.err, ::testing::HasSubstr(fragment)) << arguments;
    EXPECT_EQ(lines(r.err), 1U) << arguments << "\n" << r.err;
  }

  /// expect_error, and the work folder unchanged (no output, no temporary left behind).
  void expect_bad_input(const std::string& arguments, const std::string& fragment) const {
    const std::set<std::string> before = work_files();
    expect_error(arguments, fragment);
    EXPECT_EQ(work_files(), before) << arguments;
  }

  std::filesystem::path root_;

 private:
  std::filesystem::path binary_;
  std::string tag_;
};

}  // namespace asmplan::cli_testing
