#include "sequencing/plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <span>
#include <sstream>

#include "relations/relations_io.hpp"
#include "sequencing/availability.hpp"

namespace asmplan::sequencing {

using nlohmann::json;

namespace {

constexpr ObjectiveKind kAllObjectives[] = {ObjectiveKind::difficulty, ObjectiveKind::efficiency, ObjectiveKind::uncertainty};

bool computable(const AssemblyProblem& problem, ObjectiveKind kind) {
  return kind != ObjectiveKind::uncertainty || problem.objective_functions().has_uncertainty();
}

const std::string& name_of(const AssemblyProblem& problem, int part) {
  return problem.relations().parts[static_cast<std::size_t>(part)].name;
}

/// Every objective of an order (selected or not): the value when available, null when it has no
/// data, 1 when the order is not available (SPEC 4.1).
json objectives_json(const AssemblyProblem& problem, const TrialBest& best) {
  json out = json::object();
  for (ObjectiveKind kind : kAllObjectives) {
    if (!computable(problem, kind)) out[to_string(kind)] = nullptr;
    else out[to_string(kind)] = best.available() ? problem.objective(kind, best.order) : 1.0;
  }
  return out;
}

/// Mean and (population) standard deviation of each objective over the available trials' bests.
json statistics_json(const AssemblyProblem& problem, const TrialsResult& result) {
  json out = json::object();
  for (ObjectiveKind kind : kAllObjectives) {
    if (!computable(problem, kind)) {
      out[to_string(kind)] = nullptr;
      continue;
    }
    std::vector<double> values;
    for (const auto& b : result.best)
      if (b.available()) values.push_back(problem.objective(kind, b.order));
    if (values.empty()) {
      out[to_string(kind)] = nullptr;
      continue;
    }
    // Welford's update: exact for equal values (std 0), stable otherwise.
    double mean = 0.0, squares = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double delta = values[i] - mean;
      mean += delta / static_cast<double>(i + 1);
      squares += delta * (values[i] - mean);
    }
    const double variance = squares / static_cast<double>(values.size());
    out[to_string(kind)] = {{"mean", mean}, {"std", std::sqrt(variance)}};
  }
  return out;
}

bool mask_has(const relations::PartMask& mask, int part) {
  return (mask[static_cast<std::size_t>(part) / 64] >> (part % 64)) & 1U;
}

/// A grasp T_AG as {"translation": [x, y, z] mm, "quaternion": [w, x, y, z]}.
json grasp_json(const relations::MotionData::SetDetail& d) {
  return {{"translation", json::array({d.grasp_translation.x(), d.grasp_translation.y(), d.grasp_translation.z()})},
          {"quaternion", json::array({d.grasp_quaternion[0], d.grasp_quaternion[1], d.grasp_quaternion[2], d.grasp_quaternion[3]})}};
}

/// The first motion set of the part at `position` feasible with every earlier part (strict eq. 2).
std::optional<std::size_t> feasible_set(const relations::MotionData& motion, const Order& order, std::size_t position) {
  const auto& sets = motion.set_masks[static_cast<std::size_t>(order[position])];
  for (std::size_t s = 0; s < sets.size(); ++s)
    if (std::all_of(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(position), [&](int q) { return mask_has(sets[s], q); }))
      return s;
  return std::nullopt;
}

/// The way the part at `position` comes in: its motion set's, when the motion section says (a
/// part free both ways may be planned against the relations' first free direction), else
/// insertion_direction's.
std::optional<Eigen::Vector3d> step_insertion(const AssemblyProblem& problem, const Order& order, std::size_t position) {
  const auto& motion = problem.relations().motion;
  if (position > 0 && motion && !motion->set_details.empty())
    if (const auto s = feasible_set(*motion, order, position))
      if (const auto& way = motion->set_details[static_cast<std::size_t>(order[position])][*s].insertion) return way;
  return insertion_direction(problem.relations(), order, position);
}

/// How the part at `position` of `order` is assembled (SPEC 4.1 eq. 2, 5.8): the first of its
/// motion sets feasible with every earlier part, with its placement, tool, grasp and policy files
/// (assembly, pick, transport) when the motion section describes its sets; when none is, `set`
/// null and `blocked_by` the earlier parts outside the set that leaves the fewest of them out (the
/// culprits; every earlier part when the part has no set, and then `why`, the motion section's
/// reason, when it gives one). null for the base and without motion sets.
json step_motion_json(const AssemblyProblem& problem, const Order& order, std::size_t position) {
  const auto& motion = problem.relations().motion;
  if (position == 0 || !motion || motion->set_masks.empty()) return nullptr;
  const auto k = static_cast<std::size_t>(order[position]);
  if (const auto s = feasible_set(*motion, order, position)) {
    json out = {{"set", *s}};
    if (!motion->set_details.empty()) {
      const auto& d = motion->set_details[k][*s];
      out["placement"] = d.placement;
      out["tool"] = d.tool;
      out["grasp"] = grasp_json(d);
      out["policy"] = d.policy.empty() ? json(nullptr) : json(d.policy);
      out["pick_policy"] = d.pick_policy.empty() ? json(nullptr) : json(d.pick_policy);
      out["transport_policy"] = d.transport_policy.empty() ? json(nullptr) : json(d.transport_policy);
    }
    return out;
  }
  const auto& sets = motion->set_masks[k];
  std::vector<int> best_missing;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    std::vector<int> missing;
    for (std::size_t q = 0; q < position; ++q)
      if (!mask_has(sets[s], order[q])) missing.push_back(order[q]);
    if (s == 0 || missing.size() < best_missing.size()) best_missing = std::move(missing);
  }
  if (sets.empty()) best_missing.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(position));
  json blocked = json::array();
  for (int i : best_missing) blocked.push_back(name_of(problem, i));
  json out = {{"set", nullptr}, {"blocked_by", std::move(blocked)}};
  if (sets.empty() && !motion->reasons.empty()) out["why"] = motion->reasons[k];
  return out;
}

}  // namespace

json plan_steps_json(const AssemblyProblem& problem, const Order& order) {
  const auto& rs = problem.relations();
  json steps = json::array();
  PartSet earlier(problem.parts());
  for (std::size_t p = 0; p < order.size(); ++p) {
    const int k = order[p];
    json touches = json::array();
    int constraint = 0;
    for (std::size_t q = 0; q < p; ++q) {
      if (rs.contact(order[q], k) == 1) touches.push_back(name_of(problem, order[q]));
      constraint += rs.doc(order[q], k);
    }
    json step = {{"part", name_of(problem, k)},
                 {"label", rs.parts[static_cast<std::size_t>(k)].label},
                 {"touches", std::move(touches)},
                 {"constraint", constraint}};
    const auto insertion = step_insertion(problem, order, p);
    step["insertion"] = insertion ? json::array({insertion->x(), insertion->y(), insertion->z()}) : json(nullptr);
    json violated = json::array();
    if (p > 0) {
      const StepViolations v = problem.constraints().check(k, earlier);
      if (v.sequence) violated.push_back("sequence");
      if (v.connection) violated.push_back("connection");
      if (v.motion) violated.push_back("motion");
    }
    step["violates"] = std::move(violated);
    step["motion"] = step_motion_json(problem, order, p);
    steps.push_back(std::move(step));
    earlier.insert(k);
  }
  return steps;
}

namespace {

std::string number_text(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

}  // namespace

std::optional<Eigen::Vector3d> insertion_direction(const relations::RelationSet& rs, const Order& order, std::size_t position) {
  if (position == 0 || rs.removal.empty()) return std::nullopt;
  const relations::Removal& removal = rs.removal[static_cast<std::size_t>(order[position])];
  const std::span<const int> earlier(order.data(), position);
  for (std::size_t d = 0; d < removal.directions.size(); ++d)
    if (removal.free_from(earlier, d)) return -removal.directions[d];
  return std::nullopt;
}

json plan_json(const AssemblyProblem& problem, const relations::PartGraph& graph, const TrialOptions& options,
               const TrialsResult& result, const std::string& source) {
  const TrialBest& best = result.overall_best();
  json plan;
  plan["format"] = kPlanFormat;
  plan["version"] = kPlanVersion;
  plan["tool_version"] = ASMPLAN_VERSION;
  plan["source"] = source;
  plan["available"] = best.available();
  json order = json::array(), labels = json::array();
  for (int k : best.order) {
    order.push_back(name_of(problem, k));
    labels.push_back(problem.relations().parts[static_cast<std::size_t>(k)].label);
  }
  plan["order"] = std::move(order);
  plan["labels"] = std::move(labels);
  plan["objectives"] = objectives_json(problem, best);
  plan["violations"] = static_cast<int>(best.e.violation);
  json optimised = json::array();
  for (ObjectiveKind kind : problem.objective_kinds()) optimised.push_back(to_string(kind));
  plan["optimised"] = std::move(optimised);
  plan["available_rate"] = result.available_rate();
  plan["available_trials"] = result.available_trials();
  plan["trials"] = options.trials;
  plan["generations"] = options.generations;
  plan["population"] = result.population;
  plan["algorithm"] = to_string(options.algorithm);
  plan["init"] = to_string(options.init);
  plan["feasibility"] = to_string(problem.constraints().sequence_feasibility());
  plan["seed"] = options.seed;
  plan["rates"] = {{"crossover", options.rates.crossover},
                   {"swap", options.rates.swap},
                   {"insertion", options.rates.insertion},
                   {"cut_and_paste", options.rates.cut_and_paste},
                   {"break_and_join", options.rates.break_and_join}};
  plan["statistics"] = statistics_json(problem, result);
  plan["pareto_size"] = result.pareto.size();
  plan["steps"] = plan_steps_json(problem, best.order);
  json warnings = json::array();
  for (const auto& w : problem.warnings()) warnings.push_back(w);
  plan["warnings"] = std::move(warnings);
  if (!best.available()) {
    const AvailabilityReport report = analyse_availability(problem, graph);
    plan["available_order_exists"] = report.exists ? json(*report.exists) : json(nullptr);
    json culprits = json::array();
    for (const auto& c : report.culprits) culprits.push_back({{"part", name_of(problem, c.part)}, {"reason", c.reason}});
    plan["culprits"] = std::move(culprits);
  }
  return plan;
}

std::string pareto_csv(const AssemblyProblem& problem, const TrialsResult& result) {
  std::ostringstream out;
  out << "order";
  for (ObjectiveKind kind : problem.objective_kinds()) out << ',' << to_string(kind);
  out << '\n';
  for (const auto& member : result.pareto) {
    std::string names;
    for (int k : member.x) names += (names.empty() ? "" : " ") + name_of(problem, k);
    out << relations::csv_field(names);
    for (double f : member.e.f) out << ',' << number_text(f);
    out << '\n';
  }
  return out.str();
}

json comparison_json(const AssemblyProblem& problem, const TrialOptions& options,
                     const std::vector<std::pair<Algorithm, TrialsResult>>& runs, const std::string& source) {
  json optimised = json::array();
  for (ObjectiveKind kind : problem.objective_kinds()) optimised.push_back(to_string(kind));
  json rows = json::array();
  for (const auto& [algorithm, result] : runs)
    rows.push_back({{"name", to_string(algorithm)},
                    {"available_rate", result.available_rate()},
                    {"available_trials", result.available_trials()},
                    {"trials", result.best.size()},
                    {"population", result.population}});
  return {{"format", kComparisonFormat},
          {"version", kComparisonVersion},
          {"tool_version", ASMPLAN_VERSION},
          {"source", source},
          {"compared", "algorithm"},
          {"measure", "available_rate"},
          {"trials", options.trials},
          {"generations", options.generations},
          {"population", options.population},
          {"init", to_string(options.init)},
          {"feasibility", to_string(problem.constraints().sequence_feasibility())},
          {"optimised", std::move(optimised)},
          {"seed", options.seed},
          {"rows", std::move(rows)}};
}

}  // namespace asmplan::sequencing
