#include "apps/report/inputs.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::report {

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The output folder as the report sees it: its files, with the pending ones in place of theirs.
class Folder {
 public:
  Folder(fs::path dir, const PendingFiles& pending) : dir_(std::move(dir)), pending_(pending) {}
  [[nodiscard]] fs::path path(const std::string& name) const { return dir_ / name; }
  [[nodiscard]] bool has(const std::string& name) const {
    std::error_code ec;
    return pending_.count(name) > 0 || fs::exists(path(name), ec);
  }
  [[nodiscard]] std::string text(const std::string& name) const {
    const auto it = pending_.find(name);
    return it != pending_.end() ? it->second : read_text(path(name));
  }
  [[nodiscard]] json document(const std::string& name) const {
    try {
      return json::parse(text(name));
    } catch (const json::parse_error& e) {
      throw InputError(path(name).string() + ": not JSON: " + e.what());
    }
  }
  /// A pending relations.json is the writer's own output; one on disk gets the reader's file checks.
  [[nodiscard]] relations::RelationSet relations(const std::string& name) const {
    return pending_.count(name) > 0 ? relations::relations_from_json(document(name), path(name).string())
                                    : relations::read_relations(path(name));
  }
  /// Names of the folder's and the pending *.json files, sorted.
  [[nodiscard]] std::vector<std::string> json_names() const {
    std::vector<std::string> names;
    for (const auto& [name, content] : pending_)
      if (fs::path(name).extension() == ".json") names.push_back(name);
    std::error_code ec;
    if (fs::is_directory(dir_, ec))
      for (const auto& entry : fs::directory_iterator(dir_)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && entry.path().extension() == ".json" && pending_.count(name) == 0) names.push_back(name);
      }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path dir_;
  const PendingFiles& pending_;
};

/// Throws unless `document` is an object whose `format` is `format`.
void require_format(const json& document, const std::string& format, const fs::path& path) {
  if (!document.is_object() || !document.contains("format") || document["format"] != format)
    throw InputError(path.string() + ": format: expected \"" + format + "\"");
}

/// One CSV record split into cells (double-quoted cells with doubled inner quotes).
std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') cells.back() += c;
      else if (i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) throw InputError(where + ": unterminated quote");
  return cells;
}

double parse_number(const std::string& cell, const std::string& where) {
  try {
    std::size_t used = 0;
    const double value = std::stod(cell, &used);
    if (used == cell.size()) return value;
  } catch (const std::exception&) {
  }
  throw InputError(where + ": \"" + cell + "\" is not a number");
}

/// Part names of a plan's `order` that relations.json lacks are bad input.
void check_plan_parts(const json& plan, const relations::RelationSet& relations, const fs::path& path) {
  if (!plan.contains("order") || !plan["order"].is_array()) throw InputError(path.string() + ": order: missing");
  for (std::size_t i = 0; i < plan["order"].size(); ++i) {
    const json& name = plan["order"][i];
    if (!name.is_string() || part_index(relations, name.get<std::string>()) < 0)
      throw InputError(path.string() + ": order[" + std::to_string(i) + "]: " + name.dump() +
                       " is no part of relations.json");
  }
}

void check_assembly_parts(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                          const fs::path& path) {
  for (const auto& part : relations.parts) {
    const bool found = std::any_of(assembly.parts.begin(), assembly.parts.end(),
                                   [&](const geometry::Part& p) { return p.name == part.name; });
    if (!found) throw InputError("--input " + path.string() + ": has no part " + part.name + " of relations.json");
  }
}

void check_grasp_parts(const GraspSet& grasps, const relations::RelationSet& relations, const fs::path& path) {
  for (std::size_t p = 0; p < grasps.parts.size(); ++p)
    if (part_index(relations, grasps.parts[p].part) < 0)
      throw InputError(path.string() + ".parts[" + std::to_string(p) + "].name: \"" + grasps.parts[p].part +
                       "\" is no part of relations.json");
}

std::vector<JsonFile> read_policies(const Folder& folder) {
  std::vector<JsonFile> policies;
  for (const auto& name : folder.json_names()) {
    // Only policy files are read in full; others (relations, plan) are skipped by their format.
    json document;
    try {
      document = json::parse(folder.text(name));
    } catch (const json::parse_error&) {
      continue;
    }
    if (document.is_object() && document.value("format", "") == "asmplan.policy")
      policies.push_back({name, std::move(document)});
  }
  return policies;
}

/// Everything but the assembly, from `folder`.
ReportInputs read_folder(const fs::path& dir, const Folder& folder) {
  ReportInputs inputs;
  inputs.dir = dir;
  if (folder.has("relations.json")) inputs.relations = folder.relations("relations.json");
  if (folder.has("plan.json")) {
    inputs.plan = folder.document("plan.json");
    require_format(*inputs.plan, "asmplan.plan", folder.path("plan.json"));
    if (inputs.relations) check_plan_parts(*inputs.plan, *inputs.relations, folder.path("plan.json"));
  }
  if (folder.has("pareto.csv"))
    inputs.pareto = parse_pareto_csv(folder.text("pareto.csv"), folder.path("pareto.csv").string());
  if (folder.has("comparison.json")) {
    const json document = folder.document("comparison.json");
    require_format(document, "asmplan.comparison", folder.path("comparison.json"));
    inputs.comparison = parse_comparison(document, folder.path("comparison.json").string());
  }
  if (folder.has("planner_comparison.json")) {
    const json document = folder.document("planner_comparison.json");
    require_format(document, "asmplan.planner_comparison", folder.path("planner_comparison.json"));
    inputs.planners = parse_planner_comparison(document, folder.path("planner_comparison.json").string());
  }
  if (folder.has("grasps.json")) {
    JsonFile grasps{"grasps.json", folder.document("grasps.json")};
    require_format(grasps.document, "asmplan.grasps", folder.path("grasps.json"));
    inputs.grasp_set = parse_grasps(grasps.document, folder.path("grasps.json").string());
    if (inputs.relations) check_grasp_parts(*inputs.grasp_set, *inputs.relations, folder.path("grasps.json"));
    inputs.grasps = std::move(grasps);
  }
  inputs.policies = read_policies(folder);
  for (const auto& policy : inputs.policies) {
    const std::string source = folder.path(policy.name).string();
    inputs.tool_paths.push_back(parse_policy(policy.document, policy.name, source));
    if (inputs.relations && part_index(*inputs.relations, inputs.tool_paths.back().part) < 0)
      throw InputError(source + ": part: \"" + inputs.tool_paths.back().part + "\" is no part of relations.json");
  }
  return inputs;
}
}  // namespace

int part_index(const relations::RelationSet& relations, const std::string& name) {
  for (const auto& part : relations.parts)
    if (part.name == name) return part.index;
  return -1;
}

RateComparison parse_comparison(const json& document, const std::string& source) {
  RateComparison comparison;
  comparison.compared = document.value("compared", "");
  if (!document.contains("rows") || !document["rows"].is_array() || document["rows"].empty())
    throw InputError(source + ": rows: expected a non-empty array");
  const json& rows = document["rows"];
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string where = source + ": rows[" + std::to_string(r) + "]";
    const json& row = rows[r];
    if (!row.is_object() || !row.contains("name") || !row["name"].is_string()) throw InputError(where + ".name: expected a string");
    const json& rate = row.value("available_rate", json());
    if (!rate.is_number() || rate.get<double>() < 0.0 || rate.get<double>() > 1.0)
      throw InputError(where + ".available_rate: expected a number in [0, 1]");
    const json& trials = row.value("trials", json());
    if (!trials.is_number_integer() || trials.get<long>() < 1) throw InputError(where + ".trials: expected a whole number >= 1");
    comparison.names.push_back(row["name"].get<std::string>());
    comparison.rates.push_back(rate.get<double>());
    comparison.trials.push_back(trials.get<long>());
  }
  return comparison;
}

namespace {

/// `row[key]`'s mean (and std) when the field is a {mean, std} object; nullopt for null.
std::optional<std::pair<double, double>> optional_mean_std(const json& row, const std::string& key, const std::string& where,
                                                           double max_mean) {
  const json& field = row.value(key, json());
  if (field.is_null()) return std::nullopt;
  const auto number_in = [&](const char* name, double hi) {
    const json& v = field.is_object() ? field.value(name, json()) : json();
    if (!v.is_number() || !(v.get<double>() >= 0.0) || v.get<double>() > hi)
      throw InputError(where + "." + key + "." + name + (hi > 1.0 ? ": expected a number >= 0" : ": expected a number in [0, 1]"));
    return v.get<double>();
  };
  const double mean = number_in("mean", max_mean);
  return std::make_pair(mean, number_in("std", std::numeric_limits<double>::max()));
}

}  // namespace

PlannerComparison parse_planner_comparison(const json& document, const std::string& source) {
  if (!document.contains("rows") || !document["rows"].is_array() || document["rows"].empty())
    throw InputError(source + ": rows: expected a non-empty array");
  PlannerComparison comparison;
  const json& rows = document["rows"];
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string where = source + ": rows[" + std::to_string(r) + "]";
    const json& row = rows[r];
    if (!row.is_object() || !row.contains("planner") || !row["planner"].is_string())
      throw InputError(where + ".planner: expected a string");
    PlannerComparison::Row out;
    out.planner = row["planner"].get<std::string>();
    const json& rate = row.value("available_rate", json());
    if (!rate.is_number() || rate.get<double>() < 0.0 || rate.get<double>() > 1.0)
      throw InputError(where + ".available_rate: expected a number in [0, 1]");
    out.available_rate = rate.get<double>();
    const json& trials = row.value("trials", json());
    if (!trials.is_number_integer() || trials.get<long>() < 1) throw InputError(where + ".trials: expected a whole number >= 1");
    out.trials = trials.get<long>();
    if (const auto share = optional_mean_std(row, "contact_share", where, 1.0)) out.contact_share = share->first;
    out.us = optional_mean_std(row, "us", where, std::numeric_limits<double>::max());
    comparison.rows.push_back(std::move(out));
  }
  return comparison;
}

ParetoFront parse_pareto_csv(const std::string& text, const std::string& source) {
  ParetoFront front;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(number);
    const std::vector<std::string> cells = split_csv_line(line, where);
    if (front.objectives.empty()) {
      if (cells.size() < 2 || cells[0] != "order") throw InputError(where + ": header must be order,<objective>...");
      front.objectives.assign(cells.begin() + 1, cells.end());
      continue;
    }
    if (cells.size() != front.objectives.size() + 1)
      throw InputError(where + ": " + std::to_string(cells.size()) + " cells, header has " +
                       std::to_string(front.objectives.size() + 1));
    front.orders.push_back(cells[0]);
    std::vector<double> values;
    for (std::size_t c = 1; c < cells.size(); ++c) values.push_back(parse_number(cells[c], where));
    front.values.push_back(std::move(values));
  }
  if (front.objectives.empty()) throw InputError(source + ": empty, expected a header order,<objective>...");
  return front;
}

ReportInputs read_report_inputs(const fs::path& dir, const std::optional<fs::path>& assembly,
                                const std::optional<std::string>& unit) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
  const PendingFiles none;
  ReportInputs inputs = read_folder(dir, Folder(dir, none));
  if (assembly) {
    inputs.assembly = geometry::load_assembly(*assembly, geometry::LoadOptions{unit, {}});
    if (inputs.relations) check_assembly_parts(*inputs.assembly, *inputs.relations, *assembly);
  }
  return inputs;
}

ReportInputs read_report_inputs(const fs::path& dir, const PendingFiles& pending, geometry::Assembly assembly) {
  ReportInputs inputs = read_folder(dir, Folder(dir, pending));
  if (inputs.relations) check_assembly_parts(assembly, *inputs.relations, assembly.source);
  inputs.assembly = std::move(assembly);
  return inputs;
}

}  // namespace asmplan::report
