#pragma once
// The sequencing trials as the tools run them (asm-sequence, asm-plan, asm-motion
// compare-planners): the bounds of their numeric options and the progress line.
#include <cstdint>
#include <cstdio>
#include <string>

namespace asmplan::cli {

// What one run can honour (issue 12): a trial keeps its population and archive in memory and
// reports progress only between trials, so a single trial is bounded in evaluations too.
inline constexpr std::uint64_t kMaxTrials = 100000;  // every trial keeps its Pareto archive until the merge
inline constexpr std::uint64_t kMaxGenerations = 1000000;
inline constexpr std::uint64_t kMaxPopulation = 100000;
inline constexpr std::uint64_t kMaxEvaluationsPerTrial = 1000000000;  ///< generations x population

/// One stderr line per finished trial: `prefix` ("asm-sequence: ", "asm-motion: rrt: ") then
/// "done/total trials, x.x % available".
inline void print_trial_progress(const std::string& prefix, std::size_t done, std::size_t total, std::size_t available) {
  std::fprintf(stderr, "%s%zu/%zu trials, %.1f %% available\n", prefix.c_str(), done, total,
               100.0 * static_cast<double>(available) / static_cast<double>(done));
}

}  // namespace asmplan::cli
