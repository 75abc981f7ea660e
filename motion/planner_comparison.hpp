#pragma once
/// The report's planner comparison (Fig. 7; SPEC 5.6-5.7, 4.2-4.3): per planner, what its motion
/// section (Algorithm 2 on the same tasks and seeds) holds, US (eq. 4) and the share of contact
/// states of its policies, and how the orders optimised on that section fare (available rate,
/// f_u). The orders come from the sequencing library, which motion does not link: the caller
/// (asm-motion compare-planners) runs the trials and fills OrderSummary. The file is
/// `asmplan.planner_comparison` (docs/formats.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/algorithm2.hpp"

namespace asmplan::motion {

inline constexpr const char* kPlannerComparisonFormat = "asmplan.planner_comparison";
inline constexpr int kPlannerComparisonVersion = 1;

/// Mean and population standard deviation of `count` values (both 0 when there are none).
struct MeanStd {
  double mean = 0.0, sd = 0.0;
  std::size_t count = 0;
};
MeanStd mean_and_std(const std::vector<double>& values);

/// One planner's Algorithm 2 run, as Fig. 7 compares it.
struct SectionSummary {
  std::size_t plans = 0;        ///< (part, subassembly) tasks
  std::size_t blocked = 0;      ///< blocked starts (tasks.hpp): not planned
  std::size_t solved = 0;       ///< solved by the planner itself
  std::size_t by_fallback = 0;  ///< solved by Algorithm2Options::fallback after the planner failed
  MeanStd us;                   ///< US (eq. 4) of every solved plan (the section's assembly scores)
  MeanStd contact_share;        ///< PolicyScore::contact_share of every solved plan
  double seconds = 0.0;         ///< wall time of the planning (differs between runs)
};

/// `result` of run_algorithm2 with Algorithm2Options::planner = `planner`.
SectionSummary summarise_section(const Algorithm2Result& result, const std::string& planner);

/// The optimised orders on one section (SPEC 4.3): the trials' available rate and f_u (eq. 5) of
/// the available trials' best orders (none when no trial is available).
struct OrderSummary {
  double available_rate = 0.0;
  std::size_t available_trials = 0, trials = 0;
  std::optional<MeanStd> f_u;
};

struct PlannerRow {
  std::string planner;
  SectionSummary section;
  OrderSummary orders;
};

/// What every row ran with (the file's header).
struct ComparisonRun {
  std::string input, relations;  ///< file names
  Algorithm2Options motion;      ///< planner unused; the rest as every row ran
  std::size_t trials = 0, generations = 0, population = 0;
  std::uint64_t seed = 0;                 ///< of the trials
  std::vector<std::string> optimised;     ///< objective names
  std::string feasibility;
};

/// The asmplan.planner_comparison document (docs/formats.md) as JSON text, rows in the given order.
std::string planner_comparison_json(const ComparisonRun& run, const std::vector<PlannerRow>& rows);

/// The Fig. 7 table: one line per planner (plans, solved, fallback, time, contact share, US mean
/// +- sd, available rate, f_u mean +- sd) under a header line.
std::string planner_comparison_table(const std::vector<PlannerRow>& rows);

}  // namespace asmplan::motion
