#pragma once
/// What the plan report reads from an output folder (issue 11): relations.json (asm-relations),
/// plan.json, pareto.csv and comparison.json (asm-sequence), planner_comparison.json (asm-motion compare-planners), grasps.json (asmplan.grasps) and policy files
/// (asmplan.policy, asm-motion) when present, and the assembly's meshes when given. Every file is
/// optional: the page says which sections are absent. A file that is present but unreadable is bad
/// input (InputError naming the file and field).
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apps/report/grasps.hpp"
#include "apps/report/tool_paths.hpp"
#include "geometry/assembly.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::report {

/// pareto.csv: the objective names of the header and one row per non-dominated order.
struct ParetoFront {
  std::vector<std::string> objectives;        ///< header after `order`
  std::vector<std::string> orders;            ///< part names joined by spaces
  std::vector<std::vector<double>> values;    ///< values[row][objective]
};

/// comparison.json (asmplan.comparison, asm-sequence --compare-algorithms): what was compared and
/// per row its name, available rate (SPEC 4.3) and trials.
struct RateComparison {
  std::string compared;  ///< "algorithm"
  std::vector<std::string> names;
  std::vector<double> rates;  ///< available_rate in [0, 1]
  std::vector<long> trials;
};

/// planner_comparison.json (asmplan.planner_comparison, asm-motion compare-planners; the report's
/// Fig. 7): per planner the available rate of the optimised orders, the mean share of contact
/// states of its policies and the mean +- sd of their US (none when the planner solved nothing).
struct PlannerComparison {
  struct Row {
    std::string planner;
    double available_rate = 0.0;  ///< [0, 1]
    long trials = 0;
    std::optional<double> contact_share;            ///< [0, 1]
    std::optional<std::pair<double, double>> us;    ///< mean, sd
  };
  std::vector<Row> rows;
};

/// A JSON file the report summarises: its file name and parsed document.
struct JsonFile {
  std::string name;
  nlohmann::json document;
};

struct ReportInputs {
  std::filesystem::path dir;
  std::optional<relations::RelationSet> relations;
  std::optional<nlohmann::json> plan;  ///< asmplan.plan
  std::optional<ParetoFront> pareto;
  std::optional<RateComparison> comparison;  ///< comparison.json
  std::optional<PlannerComparison> planners;  ///< planner_comparison.json
  std::optional<JsonFile> grasps;      ///< asmplan.grasps
  std::optional<GraspSet> grasp_set;   ///< what the pictures draw of `grasps`
  std::vector<JsonFile> policies;      ///< every DIR/*.json whose format is asmplan.policy, by name
  std::vector<ToolPaths> tool_paths;   ///< what the page draws of each of `policies`
  std::optional<geometry::Assembly> assembly;
};

/** Reads whatever of relations.json, plan.json, pareto.csv, grasps.json and policy files `dir`
 *  holds, and the assembly from `assembly` when given (read in `unit` when given, as --unit of the
 *  other tools). Checks that plan, Pareto front and
 *  assembly name the parts of relations.json.
 *  @throws InputError: `dir` not a folder, a present file malformed (names file and field). */
ReportInputs read_report_inputs(const std::filesystem::path& dir, const std::optional<std::filesystem::path>& assembly,
                                const std::optional<std::string>& unit = std::nullopt);

/// Files a run is about to write into the folder, by file name: read in place of the folder's
/// files of that name (the folder need not exist yet).
using PendingFiles = std::map<std::string, std::string>;

/** The inputs of a tool that writes its outputs and report.html in one output set (asm-plan): the
 *  folder as it will be once `pending` is written, and the assembly the run loaded. The page
 *  is then the one `asm-report DIR --input <the run's input>` makes from the written folder.
 *  @throws InputError: a file of the folder malformed (as above). */
ReportInputs read_report_inputs(const std::filesystem::path& dir, const PendingFiles& pending, geometry::Assembly assembly);

/** Parses pareto.csv text (docs/formats.md: header `order,<objective>...`, CSV quoting).
 *  @throws InputError naming `source` and the line. */
ParetoFront parse_pareto_csv(const std::string& text, const std::string& source);

/** The rows of a comparison.json document. @throws InputError naming `source` and the field
 *  (`rows[1].available_rate`) when missing, mistyped or out of range. */
RateComparison parse_comparison(const nlohmann::json& document, const std::string& source);

/** The rows of a planner_comparison.json document. @throws InputError naming `source` and the
 *  field (`rows[0].us.std`) when missing, mistyped or out of range. */
PlannerComparison parse_planner_comparison(const nlohmann::json& document, const std::string& source);

/// The index of the part named `name` in `relations`, or -1.
int part_index(const relations::RelationSet& relations, const std::string& name);

}  // namespace asmplan::report
