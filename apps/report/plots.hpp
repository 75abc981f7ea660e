#pragma once
/// The report's SVG plots (issue 11): the Pareto front (one scatter plot with two objectives, the
/// three pairwise projections with three), the part graph laid out by Graphviz, and matrices as
/// heat maps. Each returns one inline `<svg>` element.
#include <optional>
#include <string>
#include <vector>

#include "apps/report/inputs.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::report {

/** Scatter plots of the front: one per pair of objectives (objective a on x, b on y, a < b), each
 *  `<svg class="pareto-plot">` with one `<circle class="marker">` per row; `chosen` (the plan's
 *  objectives, same order as front.objectives) is drawn as a ring of class `chosen`. */
std::vector<std::string> pareto_svgs(const ParetoFront& front, const std::optional<std::vector<double>>& chosen);

/** The available rate of each row of `comparison` as a bar (`<svg class="rate-plot">`, one
 *  `<rect class="bar">` per row in file order, 0-100 % axis, the rate written above each bar). */
std::string rate_bars_svg(const RateComparison& comparison);

/** The report's Fig. 7 from planner_comparison.json (`<svg class="planner-plot">`): three panels
 *  side by side, available rate (0-100 %), share of contact states (0-100 %) and US (mean as the
 *  bar, +- sd as a `<line class="error-bar">`, axis 0 to max(1, mean + sd)), each with one
 *  `<rect class="bar">` per planner in file order that has the value (a dash where it has none). */
std::string planner_bars_svg(const PlannerComparison& comparison);

/** The part graph of `relations` (relations::part_graph_dot) laid out by Graphviz `dot`: nodes
 *  filled with the colour of their task label, edges coloured by contact category and labelled
 *  "category table/kinematic DoC". @throws std::runtime_error when Graphviz fails. */
std::string part_graph_svg(const relations::RelationSet& relations);

/** `matrix` as a heat map (`<svg class="heat-map">`), one `<rect>` per cell, white at 0 to
 *  `colour` at `max_value`, the value written in each cell, part names on both axes (rows =
 *  reference part i, columns = moving part k, SPEC 3.1). */
std::string heat_map_svg(const relations::IntMatrix& matrix, const std::vector<relations::PartInfo>& parts,
                         int max_value, const std::string& colour);

/// `text` with &, <, >, " escaped for HTML and SVG.
std::string escape(const std::string& text);

}  // namespace asmplan::report
