// --checkpoint of asm-sequence (trials) and asm-motion data (plans), issue 13: each tool is killed
// with SIGKILL three times at random moments after it recorded some new work, then run to the end
// with the same options; its outputs equal the uninterrupted run's byte for byte, and the
// checkpoint holds every job exactly once (nothing lost, nothing repeated). Mismatched options or
// inputs are refused with one line, exit 2.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <random>
#include <thread>

#include "tests/apps/cli_harness.hpp"

namespace {

namespace fs = std::filesystem;
using asmplan::cli_testing::quoted;
using asmplan::cli_testing::Result;
using asmplan::cli_testing::slurp;
using asmplan::cli_testing::same_text;
using ::testing::HasSubstr;

/// Job index -> how many records of it the checkpoint holds (the header line excluded).
std::map<std::size_t, int> recorded_jobs(const fs::path& checkpoint) {
  std::map<std::size_t, int> jobs;
  std::istringstream in(slurp(checkpoint));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) ++jobs[std::stoul(line.substr(0, line.find(' ')))];
  return jobs;
}

class CheckpointKill : public asmplan::cli_testing::CliHarness {
 protected:
  explicit CheckpointKill(const std::string& tool) : CliHarness(fs::path(ASMPLAN_BINARY_DIR) / "apps" / tool, std::string("ckpt-") + tool), tool_(tool) {}

  /// Starts the tool (exec'ed, so the signal hits it and not a shell), waits until the checkpoint
  /// has more records than before plus a random 0-`jitter_ms`, and kills it. Returns false when the
  /// run ended by itself first.
  bool run_and_kill(const std::string& arguments, const fs::path& checkpoint, std::mt19937& rng, int jitter_ms) {
    const std::size_t before = fs::exists(checkpoint) ? recorded_jobs(checkpoint).size() : 0;
    const std::string command = "cd " + quoted(work("")) + " && exec " + quoted(fs::path(ASMPLAN_BINARY_DIR) / "apps" / tool_) +
                                " " + arguments + " > /dev/null 2>&1";
    const pid_t child = ::fork();
    if (child == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (;;) {
      int status = 0;
      if (::waitpid(child, &status, WNOHANG) == child) return false;
      if (fs::exists(checkpoint) && recorded_jobs(checkpoint).size() > before) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, jitter_ms)(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }

  /// Three kills, then a full run; outputs compared with `reference` (file names in work/).
  void expect_kills_change_nothing(const std::string& arguments, const std::vector<std::string>& outputs,
                                   const std::vector<std::string>& reference, std::size_t jobs, int jitter_ms) {
    std::mt19937 rng(13);
    const fs::path checkpoint = work("run.ckpt");
    for (int kill = 0; kill < 3; ++kill) EXPECT_TRUE(run_and_kill(arguments + " --checkpoint run.ckpt", checkpoint, rng, jitter_ms)) << kill;
    for (const std::string& output : outputs) EXPECT_FALSE(fs::exists(work(output))) << output << " written by a killed run";
    const std::size_t before_last = recorded_jobs(checkpoint).size();
    EXPECT_GT(before_last, 0U);
    EXPECT_LT(before_last, jobs);
    const Result last = run(arguments + " --checkpoint run.ckpt");
    ASSERT_EQ(last.exit_code, 0) << last.err;
    EXPECT_THAT(last.err, HasSubstr(std::string("resuming, ") + std::to_string(before_last) + " of " + std::to_string(jobs)));
    for (std::size_t i = 0; i < outputs.size(); ++i) EXPECT_TRUE(same_text(work(reference[i]), work(outputs[i])));
    const std::map<std::size_t, int> recorded = recorded_jobs(checkpoint);
    EXPECT_EQ(recorded.size(), jobs);
    for (const auto& [job, count] : recorded) EXPECT_EQ(count, 1) << "job " << job << " recorded " << count << " times";
  }

  std::string tool_;
};

class SequenceCheckpoint : public CheckpointKill {
 protected:
  SequenceCheckpoint() : CheckpointKill("asm-sequence") {}
  static std::string options(const std::string& plan, const std::string& pareto, int threads = 1) {
    return quoted(fs::path(ASMPLAN_SOURCE_DIR) / "tests/data/chainsaw_like_relations.json") +
           " --trials 60 --generations 150 --seed 5 --threads " + std::to_string(threads) + " -o " + plan + " --pareto " + pareto;
  }
};

TEST_F(SequenceCheckpoint, KilledThreeTimesThenResumedWritesTheUninterruptedOutput) {
  ASSERT_EQ(run(options("plan0.json", "pareto0.csv")).exit_code, 0);
  expect_kills_change_nothing(options("plan.json", "pareto.csv"), {"plan.json", "pareto.csv"}, {"plan0.json", "pareto0.csv"}, 60, 40);
}

TEST_F(SequenceCheckpoint, OtherOptionsOrInputsAreRefused) {
  ASSERT_EQ(run(options("plan.json", "pareto.csv") + " --checkpoint run.ckpt").exit_code, 0);
  const std::string before = slurp(work("run.ckpt"));
  expect_error(options("p.json", "p.csv") + " --checkpoint run.ckpt --population 40", "--checkpoint: run.ckpt was written by another run");
  fs::copy_file(fs::path(ASMPLAN_SOURCE_DIR) / "tests/data/chainsaw_like_relations.json", work("relations.json"));
  std::ofstream(work("relations.json"), std::ios::binary | std::ios::app) << "\n";  // the same document, other bytes
  expect_error("relations.json --trials 60 --generations 150 --seed 5 -o p.json --checkpoint run.ckpt", "was written by another run");
  EXPECT_FALSE(fs::exists(work("p.json")));
  EXPECT_EQ(slurp(work("run.ckpt")), before);
  // --threads does not change results, so it may change between runs.
  const Result other_threads = run(options("p.json", "p.csv", 2) + " --checkpoint run.ckpt");
  ASSERT_EQ(other_threads.exit_code, 0) << other_threads.err;
  EXPECT_TRUE(same_text(work("plan.json"), work("p.json")));
  expect_error(options("p2.json", "p2.csv") + " --checkpoint plan.json", "plan.json");
}

class MotionCheckpoint : public CheckpointKill {
 protected:
  MotionCheckpoint() : CheckpointKill("asm-motion") {}
  void SetUp() override {
    CheckpointKill::SetUp();
    const std::string relations = quoted(fs::path(ASMPLAN_BINARY_DIR) / "apps" / "asm-relations");
    ASSERT_EQ(std::system(("cd " + quoted(work("")) + " && " + relations + " " + chainsaw() + " -o relations.json 2> /dev/null").c_str()), 0);
  }
  static std::string chainsaw() { return quoted(fs::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json"); }
  static std::string options(const std::string& output) {
    return "data " + chainsaw() + " --relations relations.json --planner rrtconnect --max-context 1 --placements 1 "
           "--iterations 60 --time-limit 60 --threads 1 -o " + output;
  }
};

TEST_F(MotionCheckpoint, KilledThreeTimesThenResumedWritesTheUninterruptedMotionSection) {
  ASSERT_EQ(run(options("reference.json")).exit_code, 0);
  // 28 jobs: 14 plans, then one picking job per part. Each part's one context part is the base
  // P1 (the base's own context is another part), which every order places first, so each part is
  // planned with it present only (the base alone), each plan with its transports.
  expect_kills_change_nothing(options("motion.json"), {"motion.json"}, {"reference.json"}, 28, 150);
}

}  // namespace
