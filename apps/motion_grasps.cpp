// asm-motion grasps: every part's grasp candidates and their feasibility in its tray and at its
// assembled pose in the complete product at each fixture placement (SPEC 5.2, 5.3, 5.9), written
// as asmplan.grasps (docs/formats.md) with a feasible / total table on stdout.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "apps/cli.hpp"
#include "apps/inputs.hpp"
#include "apps/motion_commands.hpp"
#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "motion/cell.hpp"
#include "motion/product_grasps.hpp"
#include "parallel/jobs.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::cli {

namespace {

using motion::Feasibility;
using motion::Grasp;
using motion::ProductGrasps;
using nlohmann::json;

struct GraspsOptions {
  std::string input, relations, cell, output, write_cell;
  std::optional<std::string> unit;
  std::vector<std::string> parts;
  int placements = 4;
  std::size_t threads = 0;
};

std::vector<std::size_t> selected_parts(const geometry::Assembly& assembly, const std::vector<std::string>& names) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    if (names.empty() || std::find(names.begin(), names.end(), assembly.parts[i].name) != names.end()) out.push_back(i);
  for (const std::string& name : names)
    if (std::none_of(assembly.parts.begin(), assembly.parts.end(), [&](const geometry::Part& p) { return p.name == name; }))
      throw InputError("--part: no part named '" + name + "' in the input");
  return out;
}

json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

/// A rigid transform as the manifests read it: a 4 x 4 row-major matrix.
json matrix_json(const Eigen::Isometry3d& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back(json::array({T(r, 0), T(r, 1), T(r, 2), T(r, 3)}));
  return rows;
}

json feasibility_json(const Feasibility& f) {
  json out = {{"feasible", f.feasible()}};
  if (!f.feasible()) out["reason"] = f.reason();
  if (!f.obstacles.empty()) out["obstacles"] = f.obstacles;
  if (f.hits_part) out["hits_part"] = true;
  if (!f.approach_obstacles.empty()) out["approach_obstacles"] = f.approach_obstacles;
  if (f.reach)
    out["ik"] = {{"reached", f.reach->reachable()},
                 {"position_error_mm", f.reach->position_error_mm},
                 {"rotation_error_deg", f.reach->rotation_error_deg}};
  return out;
}

json grasp_json(const Grasp& g, const motion::PartGrasps& part, std::size_t index) {
  json feasibility = json::array();
  for (const auto& column : part.feasibility) feasibility.push_back(feasibility_json(column[index]));
  json out = {{"T_AG", matrix_json(g.T_AG)}, {"com_distance", g.com_distance}, {"feasibility", feasibility}};
  if (g.tool == motion::Tool::gripper) {
    out["width"] = g.width;
    out["contacts"] = json::array({vector_json(g.contact_positive), vector_json(g.contact_negative)});
    out["pad_area"] = g.pad_area;
  } else {
    out["contact"] = vector_json(g.contact_positive);
  }
  return out;
}

json contexts_json(const ProductGrasps& grasps, const motion::Cell& cell) {
  json out = json::array({{{"name", grasps.contexts.front()}, {"kind", "pick"}}});
  for (std::size_t k = 0; k < grasps.placements.size(); ++k) {
    const motion::Placement& p = grasps.placements[k];
    out.push_back({{"name", grasps.contexts[k + 1]},
                   {"kind", "assembled"},
                   {"placement", k},
                   {"placement_kind", p.kind == motion::Placement::Kind::assembled ? "assembled" : "resting"},
                   {"down_A", vector_json(p.down_A)},
                   {"T_WA", matrix_json(cell.fixture.T_WX * p.T_X_A)}});
  }
  return out;
}

json grasps_json(const GraspsOptions& o, const geometry::Assembly& assembly, const motion::Cell& cell,
                 const ProductGrasps& grasps) {
  json parts = json::array();
  for (const motion::PartGrasps& pg : grasps.parts) {
    const geometry::Part& part = assembly.parts[pg.part];
    json list = json::array(), summary = json::object();
    for (std::size_t g = 0; g < pg.candidates.size(); ++g) list.push_back(grasp_json(pg.candidates[g], pg, g));
    for (std::size_t c = 0; c < grasps.contexts.size(); ++c)
      summary[grasps.contexts[c]] = {{"feasible", pg.feasible_count(c)}, {"total", pg.candidates.size()}};
    Eigen::Isometry3d T_TA;
    const int tray = cell.tray_of(part.name, &T_TA);
    parts.push_back({{"name", part.name},
                     {"label", geometry::to_string(part.label)},
                     {"tool", motion::to_string(pg.tool)},
                     {"eps_c", pg.eps_c},
                     {"tray", cell.trays[static_cast<std::size_t>(tray)].name},
                     {"T_WA_pick", matrix_json(cell.trays[static_cast<std::size_t>(tray)].T_WT * T_TA)},
                     {"summary", summary},
                     {"grasps", list}});
  }
  return {{"format", "asmplan.grasps"},
          {"version", 1},
          {"tool_version", ASMPLAN_VERSION},
          {"input", std::filesystem::path(o.input).filename().string()},
          {"cell", o.cell.empty() ? "default" : std::filesystem::path(o.cell).filename().string()},
          {"unit", "mm"},
          {"base", assembly.parts[assembly.base_index()].name},
          {"contexts", contexts_json(grasps, cell)},
          {"parts", parts}};
}

/// The stdout table: feasible / total per part and context.
std::string summary_table(const geometry::Assembly& assembly, const ProductGrasps& grasps) {
  std::size_t name_width = 4;
  for (const motion::PartGrasps& pg : grasps.parts) name_width = std::max(name_width, assembly.parts[pg.part].name.size());
  std::ostringstream out;
  const auto cell = [&out](const std::string& text, std::size_t width) {
    out << text << std::string(width > text.size() ? width - text.size() : 0, ' ') << "  ";
  };
  cell("part", name_width);
  cell("tool", 11);
  for (const std::string& c : grasps.contexts) cell(c, 12);
  out << "\n";
  for (const motion::PartGrasps& pg : grasps.parts) {
    cell(assembly.parts[pg.part].name, name_width);
    cell(motion::to_string(pg.tool), 11);
    for (std::size_t c = 0; c < grasps.contexts.size(); ++c)
      cell(std::to_string(pg.feasible_count(c)) + "/" + std::to_string(pg.candidates.size()), 12);
    out << "\n";
  }
  std::string text = out.str();
  // No trailing blanks on a line.
  std::string trimmed;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) trimmed += line.substr(0, line.find_last_not_of(' ') + 1) + "\n";
  return trimmed;
}

int run_grasps(const GraspsOptions& o) {
  if (o.placements < 1) throw InputError("--placements must be at least 1, got " + std::to_string(o.placements));
  cli::OutputSet outputs({o.input});
  parallel::on_root([&] {  // the root alone writes: the outputs are its paths
    if (!o.relations.empty()) outputs.add_inputs({o.relations}, "--relations");
    if (!o.cell.empty()) outputs.add_inputs({o.cell}, "--cell");
    outputs.claim(o.output, "-o");
    if (!o.write_cell.empty()) outputs.claim(o.write_cell, "--write-cell");
  });
  std::optional<tbb::global_control> threads;
  if (o.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.threads);

  geometry::Assembly assembly = load_assembly_on_root(o.input, geometry::LoadOptions{o.unit, {}});
  motion::ProductGraspOptions options;
  options.placements = o.placements;
  relations::RelationSet relations;  // without --relations: no removal data, parts lie as inserted along -z
  if (!o.relations.empty()) {
    relations = read_relations_on_root(o.relations);
    options.eps_c = apply_relations(relations, o.relations, assembly);
  }
  const std::vector<std::size_t> parts = selected_parts(assembly, o.parts);
  const motion::Cell cell = cell_on_root(o.cell, assembly, relations);

  const ProductGrasps grasps = motion::product_grasps(assembly, cell, parts, options);
  if (!parallel::is_root()) return 0;  // under mpirun every rank checks its share, the root writes
  if (!o.write_cell.empty()) outputs.set(o.write_cell, motion::cell_json(cell));
  outputs.set(o.output, grasps_json(o, assembly, cell, grasps).dump(1) + "\n");
  outputs.commit();
  std::cout << summary_table(assembly, grasps);
  return 0;
}

}  // namespace

double apply_relations(const relations::RelationSet& relations, const std::string& file, geometry::Assembly& assembly) {
  if (relations.parts.size() != assembly.parts.size())
    throw InputError("--relations: " + file + " has " + std::to_string(relations.parts.size()) + " parts, the input " +
                     std::to_string(assembly.parts.size()));
  for (const relations::PartInfo& info : relations.parts) {
    const auto part = std::find_if(assembly.parts.begin(), assembly.parts.end(),
                                   [&](const geometry::Part& p) { return p.name == info.name; });
    if (part == assembly.parts.end()) throw InputError("--relations: part '" + info.name + "' of " + file + " is not in the input");
    const auto label = geometry::parse_task_label(info.label);
    if (!label) throw InputError("--relations: part '" + info.name + "': unknown label '" + info.label + "'");
    part->label = *label;
    part->is_base = info.base;
  }
  return motion_eps_c(relations, "--relations");
}

Subcommand add_grasps_command(CLI::App& parent) {
  auto o = std::make_shared<GraspsOptions>();
  CLI::App* app = parent.add_subcommand("grasps", "grasp candidates and their feasibility per part and context (SPEC 5.2)");
  app->add_option("input", o->input, "the product: mesh file, directory, manifest or STEP file")->required();
  app->add_option("--relations", o->relations, "relations.json of the same product: labels, base and tolerance eps_c");
  app->add_option("--cell", o->cell, "asmplan.cell manifest (default: a cell built around the product)");
  app->add_option("--part", o->parts, "only these parts (repeatable; default: all)");
  app->add_option("--placements", o->placements, "fixture placements N^f (SPEC 5.3)")->capture_default_str();
  app->add_option("--unit", o->unit, "the input's unit when its files do not say: m, cm, mm, in");
  add_threads(*app, o->threads);
  app->add_option("--write-cell", o->write_cell, "also write the cell used (the default one, or --cell) as asmplan.cell");
  app->add_option("-o,--output", o->output, "grasps.json to write (asmplan.grasps)")->required();
  return {app, [o] { return run_grasps(*o); }};
}

}  // namespace asmplan::cli
