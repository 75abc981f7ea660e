#pragma once
/// The outputs of asm-sequence: plan.json ("asmplan.plan", version 2: steps carry their motion), pareto.csv
/// and the algorithm comparison ("asmplan.comparison", version 1), documented in docs/formats.md.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "relations/part_graph.hpp"
#include "sequencing/problem.hpp"
#include "sequencing/trials.hpp"

namespace asmplan::sequencing {

inline constexpr const char* kPlanFormat = "asmplan.plan";
inline constexpr int kPlanVersion = 2;

/// The insertion direction of the part at `position` of `order`: the first of its removal
/// directions free w.r.t. all earlier parts, negated; nullopt for the base, without removal data,
/// or when no single direction is free from all of them (possible under pairwise feasibility).
std::optional<Eigen::Vector3d> insertion_direction(const relations::RelationSet& relations, const Order& order,
                                                   std::size_t position);

/// plan.json's `steps` for `order` (docs/formats.md): per part its label, the earlier parts it
/// touches, its constraint, insertion direction, violated constraints and its motion (the set
/// used: placement, tool, grasp, policy file; or the earlier parts that block it).
nlohmann::json plan_steps_json(const AssemblyProblem& problem, const Order& order);

/// plan.json for a finished run. `source` is the relations file name recorded in the plan.
nlohmann::json plan_json(const AssemblyProblem& problem, const relations::PartGraph& graph, const TrialOptions& options,
                         const TrialsResult& result, const std::string& source);

/// pareto.csv: header `order,<objective>...` (the optimised objectives), then one line per
/// non-dominated available order, part names joined by single spaces.
std::string pareto_csv(const AssemblyProblem& problem, const TrialsResult& result);

inline constexpr const char* kComparisonFormat = "asmplan.comparison";
inline constexpr int kComparisonVersion = 1;

/** The comparison file of `asm-sequence --compare-algorithms`: per algorithm run with `options`
 *  otherwise unchanged (same trials, generations, population asked, init, seed, objectives), a row
 *  `{name, available_rate, available_trials, trials, population}` (SPEC 4.3's available rate, the
 *  population the algorithm used), rows in the order given. */
nlohmann::json comparison_json(const AssemblyProblem& problem, const TrialOptions& options,
                               const std::vector<std::pair<Algorithm, TrialsResult>>& runs, const std::string& source);

}  // namespace asmplan::sequencing
