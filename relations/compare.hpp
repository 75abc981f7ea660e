#pragma once
/// What asm-relations prints: `--compare`, the two degree-of-constraint methods side by side
/// (SPEC 3.2: comparing them is a research use of the tool), per contacting pair and summarised per
/// category, over one or several assemblies; and the summary of one analysis.
#include <array>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "relations/relation_set.hpp"

namespace asmplan::relations {

/// One contacting pair (reference < moving) of one assembly.
struct ComparisonRow {
  std::string assembly;  ///< the input's name as given
  std::string reference, moving;
  Category category = Category::none;
  int doc_table = 0, doc_kinematic = 0;
  std::array<bool, 12> free_motion{};  ///< of moving w.r.t. reference, kMotionNames order
  bool moving_removable = false;     ///< X^cf(reference, moving)
  bool reference_removable = false;  ///< X^cf(moving, reference)
};

/// Agreement of the methods within one category (or all of them: category = none).
struct CategorySummary {
  Category category = Category::none;
  int pairs = 0;
  int agree = 0;                 ///< pairs with doc_table == doc_kinematic
  double mean_difference = 0.0;  ///< mean of doc_kinematic - doc_table
  double mean_absolute_difference = 0.0;
};

struct Comparison {
  std::vector<ComparisonRow> rows;         ///< inputs in order, then contacts in file order
  std::vector<CategorySummary> categories;  ///< categories that occur, in enum order
  CategorySummary total;                   ///< every row (category none)
};

/// A named relation set, one per input of --compare.
struct NamedRelations {
  std::string name;
  RelationSet relations;
};

/// One input of a run: the name it is reported under and what load_assembly reads.
struct NamedInput {
  std::string name;
  std::filesystem::path path;
};

/**
 * The inputs of a run, in order. A path is one input named as given, except a directory:
 *  - holding `assembly.json`: that manifest;
 *  - else with subdirectories holding `assembly.json` (a directory of assemblies, --compare's
 *    research use): one input per such subdirectory in name order, named `<dir>/<subdirectory>`;
 *  - else: the directory itself (one part per mesh file, load_assembly).
 * Nothing is read beyond the directory listings; missing paths are left for the loader to report.
 */
std::vector<NamedInput> expand_inputs(const std::vector<std::string>& paths);

/// Rows for every contact with reference < moving (contact lists hold both orders) and the summary.
Comparison compare_methods(const std::vector<NamedRelations>& inputs);

/// The moving part's free elementary motions as "+Tz -Tz +Rz -Rz" (kMotionNames order), "none"
/// when there are none.
std::string free_motion_names(const std::array<bool, 12>& free_motion);

/// Human-readable: the pairs table, then the summary table (pairs, agreement, mean differences).
void print_comparison(const Comparison& comparison, std::ostream& out);

/// The summary of one analysis: parts, tolerance, method, frame; a table of the contacting pairs
/// (category, both DoCs, area, removability both ways); the pairs with X^cf = 0; the parts that can
/// leave the complete product along one candidate direction free w.r.t. all others at once (the
/// strict check of SPEC 4.1: the possible last steps of assembly); the findings.
void print_relations(const RelationSet& relations, std::ostream& out);

/// CSV, one row per pair: assembly,reference,moving,category,doc_table,doc_kinematic,difference,
/// free_motions,moving_removable,reference_removable (docs/formats.md: compare CSV). Fields with
/// commas or quotes are quoted.
std::string comparison_csv(const Comparison& comparison);

/// CSV of the summary: category,pairs,agree,agreement,mean_difference,mean_absolute_difference,
/// then a row "all".
std::string comparison_summary_csv(const Comparison& comparison);

}  // namespace asmplan::relations
