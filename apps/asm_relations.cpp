/// asm-relations: from an assembled product to its constraint matrices (SPEC 3): relations.json,
/// CSV matrices, the part graph as DOT, the table-vs-kinematic comparison; --inspect shows the parts.
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "apps/cli.hpp"
#include "geometry/errors.hpp"
#include "geometry/inspect.hpp"
#include "geometry/json_fields.hpp"
#include "geometry/load.hpp"
#include "geometry/units.hpp"
#include "relations/analyze.hpp"
#include "relations/compare.hpp"
#include "relations/relations_io.hpp"
#include "relations/surface_summary.hpp"

namespace {

using namespace asmplan;
using geometry::shortest;

struct Options {
  std::vector<std::string> inputs;
  std::optional<std::string> output, csv_dir, dot_file, compare_csv, unit, deflection;
  std::string method = "table", frame = "contact";
  std::optional<double> tolerance;
  std::size_t threads = 0;  ///< 0: oneTBB's default
  bool compare = false, inspect = false, json = false;
};

/// --deflection: "0.05" in the input's unit, or "0.02%" of the STEP file's bounding-box diagonal.
geometry::Deflection deflection_of(const Options& o) {
  if (!o.deflection) return {};
  std::string text = *o.deflection;
  const bool relative = text.ends_with('%');
  if (relative) text.pop_back();
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(value) || value <= 0.0)
    throw InputError("--deflection must be a positive length in the input's unit (0.05) or a percentage of the diagonal "
                     "(0.02%), not '" + *o.deflection + "'");
  return {relative ? value / 100.0 : value, relative};
}

geometry::LoadOptions load_options(const Options& o) { return {o.unit, deflection_of(o)}; }

/// Options CLI11 cannot check alone; thrown before anything is read, so nothing is written.
void validate(const Options& o, std::size_t input_count) {
  deflection_of(o);
  if (o.tolerance && !(std::isfinite(*o.tolerance) && *o.tolerance > 0.0))
    throw InputError("--tolerance must be a positive number in the input's unit, not " + shortest(*o.tolerance));
  if (input_count > 1) {
    if (o.output) throw InputError("-o writes one relations.json; " + std::to_string(input_count) + " inputs given");
    if (o.csv_dir) throw InputError("--csv writes one assembly's matrices; " + std::to_string(input_count) + " inputs given");
    if (o.dot_file) throw InputError("--dot writes one part graph; " + std::to_string(input_count) + " inputs given");
  }
}

/// The --compare-csv summary file: FILE with its extension replaced by .summary.csv.
std::filesystem::path compare_summary_path(const std::filesystem::path& pairs) {
  std::filesystem::path summary = pairs;
  summary.replace_extension();
  summary += ".summary.csv";
  return summary;
}

/// Every output path checked and claimed before anything is loaded (issue 12: no output may be an
/// input or another output, every folder must exist and be writable).
cli::OutputSet claim_outputs(const Options& o, const std::vector<relations::NamedInput>& inputs) {
  std::vector<std::filesystem::path> paths(o.inputs.begin(), o.inputs.end());
  for (const auto& input : inputs) paths.push_back(input.path);
  cli::OutputSet outputs(paths);
  if (o.csv_dir) outputs.claim_directory(*o.csv_dir, "--csv");  // first: files may go into it
  if (o.output && *o.output != "-") outputs.claim(*o.output, "-o");
  if (o.csv_dir) {
    for (const std::string& name : relations::relations_csv_names()) outputs.claim(std::filesystem::path(*o.csv_dir) / name, "--csv");
  }
  if (o.dot_file) outputs.claim(*o.dot_file, "--dot");
  if (o.compare_csv) {
    outputs.claim(*o.compare_csv, "--compare-csv");
    outputs.claim(compare_summary_path(*o.compare_csv), "--compare-csv");
  }
  return outputs;
}

void progress_line(const std::string& input, std::string_view stage, std::string_view summary, double seconds) {
  char time[32];
  std::snprintf(time, sizeof time, "%.2f s", seconds);
  std::cerr << "asm-relations: " << input << ": " << stage << ": " << summary << " (" << time << ")\n";
}

void warning_line(const std::string& input, const std::string& message) {
  std::cerr << "asm-relations: warning: " << input << ": " << message << "\n";
}

/// --tolerance in mm; an eps as large as the whole assembly would make every pair touch and
/// overflow the contact search's grid (1e308), so it is refused naming the assembly's size.
double tolerance_mm(double tolerance, const geometry::Assembly& assembly) {
  const double mm_per_unit = *geometry::millimetres_per_unit(assembly.source_unit);
  Eigen::AlignedBox3d box;
  for (const auto& part : assembly.parts) box.extend(part.bbox);
  const double diagonal_mm = box.diagonal().norm();
  if (!(tolerance * mm_per_unit < diagonal_mm))
    throw InputError("--tolerance " + shortest(tolerance) + " is not smaller than the whole assembly (" +
                     shortest(diagonal_mm / mm_per_unit) + " " + assembly.source_unit + " across)");
  return tolerance * mm_per_unit;
}

geometry::Assembly load(const relations::NamedInput& input, const Options& o, cli::OutputSet& outputs) {
  const auto start = std::chrono::steady_clock::now();
  geometry::Assembly assembly = geometry::load_assembly(input.path, load_options(o));
  // The loaded input against the options, before any progress is reported.
  for (const auto& part : assembly.parts) outputs.add_inputs({part.source}, "the file of part '" + part.name + "'");
  if (o.tolerance) tolerance_mm(*o.tolerance, assembly);
  progress_line(input.name, "load", std::to_string(assembly.parts.size()) + " parts, read in " + assembly.source_unit,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (const auto& finding : assembly.findings)
    if (finding.kind == "unit") warning_line(input.name, finding.message);
  return assembly;
}

/// The loader's findings (open and non-manifold meshes, repairs, unit and base hints) join the
/// analysis's in relations.json, after them (issue 12: only --inspect showed them).
void add_load_findings(const geometry::Assembly& assembly, relations::RelationSet& result) {
  for (const auto& f : assembly.findings)
    result.findings.push_back({f.kind, f.part.empty() ? f.message : "part '" + f.part + "': " + f.message});
}

/// "3 findings (open 1, non_manifold 1, interference 1)": kinds in order of first appearance.
std::string findings_summary(const std::vector<relations::RelationFinding>& findings) {
  std::vector<std::pair<std::string, int>> kinds;
  for (const auto& f : findings) {
    auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.first == f.kind; });
    if (it == kinds.end()) kinds.emplace_back(f.kind, 1);
    else ++it->second;
  }
  std::string text = std::to_string(findings.size()) + (findings.size() == 1 ? " finding (" : " findings (");
  for (std::size_t k = 0; k < kinds.size(); ++k) text += (k > 0 ? ", " : "") + kinds[k].first + " " + std::to_string(kinds[k].second);
  return text + ")";
}

/// Where this run lists the findings in full.
std::string where_findings_are(const Options& o) {
  if (o.output) return *o.output == "-" ? "listed under findings in the relations.json on stdout" : "listed under findings in " + *o.output;
  if (!o.csv_dir && !o.dot_file && !o.compare) return "listed in the summary's findings";
  return "write relations.json (-o) or run --inspect to see them";
}

relations::RelationSet analyse(const relations::NamedInput& input, const Options& o, cli::OutputSet& outputs) {
  const geometry::Assembly assembly = load(input, o, outputs);
  relations::AnalysisOptions options;
  // SPEC 3: eps is given in model units; everything inside is mm.
  if (o.tolerance) options.tolerance = tolerance_mm(*o.tolerance, assembly);
  options.method = o.method == "kinematic" ? relations::DocMethod::kinematic : relations::DocMethod::table;
  options.world_frame = o.frame == "world";
  relations::RelationSet result =
      relations::analyze(assembly, options, [&](std::string_view stage, std::string_view summary, double seconds) {
        progress_line(input.name, stage, summary, seconds);
      });
  // SPEC 3: interference is a warning naming both parts and the depth, never silently a contact.
  for (const auto& finding : result.findings)
    if (finding.kind == "interference") warning_line(input.name, finding.message);
  add_load_findings(assembly, result);
  if (!result.findings.empty()) warning_line(input.name, findings_summary(result.findings) + "; " + where_findings_are(o));
  return result;
}

int run_inspect(const std::vector<relations::NamedInput>& inputs, const Options& o) {
  for (const auto& input : inputs) {
    const geometry::Assembly assembly = geometry::load_assembly(input.path, load_options(o));
    std::vector<relations::SurfaceSummary> surfaces;
    for (const geometry::Part& part : assembly.parts) surfaces.push_back(relations::summarise_surfaces(part.mesh));
    if (o.json) {
      nlohmann::json doc = geometry::inspect_json(assembly);
      for (std::size_t i = 0; i < surfaces.size(); ++i) doc["parts"][i]["surfaces"] = relations::surfaces_json(surfaces[i]);
      std::cout << doc.dump(2) << "\n";
    } else {
      geometry::print_parts_table(assembly, std::cout);
      std::cout << "recognised surfaces (SPEC 3.2; planes largest first):\n";
      for (std::size_t i = 0; i < surfaces.size(); ++i) {
        std::cout << assembly.parts[i].name << ":\n";
        relations::print_surfaces(surfaces[i], std::cout);
      }
    }
  }
  return 0;
}

/// Every output is composed, then the set is committed at once (cli::OutputSet), so a failure
/// leaves no partial set.
int run_analysis(const std::vector<relations::NamedInput>& inputs, const Options& o, cli::OutputSet& outputs) {
  std::vector<relations::NamedRelations> results;
  for (const auto& input : inputs) results.push_back({input.name, analyse(input, o, outputs)});

  const relations::RelationSet& first = results.front().relations;
  std::optional<std::string> json_text, dot_text;
  if (o.output) json_text = relations::to_json(first).dump(2) + "\n";
  if (o.dot_file) dot_text = relations::part_graph_dot(first);
  std::optional<relations::Comparison> comparison;
  if (o.compare) comparison = relations::compare_methods(results);

  if (json_text && *o.output != "-") outputs.set(*o.output, *json_text);
  if (o.csv_dir)
    for (auto& [name, text] : relations::relations_csv_files(first)) outputs.set(std::filesystem::path(*o.csv_dir) / name, std::move(text));
  if (dot_text) outputs.set(*o.dot_file, *dot_text);
  if (comparison && o.compare_csv) {
    outputs.set(*o.compare_csv, relations::comparison_csv(*comparison));
    outputs.set(compare_summary_path(*o.compare_csv), relations::comparison_summary_csv(*comparison));
  }
  outputs.commit();

  if (json_text && *o.output == "-") std::cout << *json_text;
  if (comparison) {
    relations::print_comparison(*comparison, std::cout);
  } else if (!o.output && !o.csv_dir && !o.dot_file) {
    for (std::size_t r = 0; r < results.size(); ++r) {
      if (results.size() > 1) std::cout << (r > 0 ? "\n" : "") << "== " << results[r].name << "\n";
      relations::print_relations(results[r].relations, std::cout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run("asm-relations", [&] {
    CLI::App app{"asm-relations: contacts, degree of constraint and removal directions of an assembly"};
    Options o;
    app.add_option("input", o.inputs,
                   "mesh file, STEP file, directory of mesh files, asmplan.assembly manifest (.json), or a directory "
                   "of assemblies (subdirectories with assembly.json)")
        ->required();
    auto* output = app.add_option("-o,--output", o.output, "write relations.json here ('-': stdout)");
    auto* csv = app.add_option("--csv", o.csv_dir, "write every matrix as DIR/<matrix>.csv");
    auto* dot = app.add_option("--dot", o.dot_file, "write the part graph as Graphviz DOT");
    app.add_option("--method", o.method, "which degree of constraint fills `doc`: table (default) or kinematic")
        ->check(CLI::IsMember({"table", "kinematic"}));
    app.add_option("--tolerance", o.tolerance, "contact tolerance eps in the input's unit (default: SPEC 3, 0.1 % of the assembly's bounding-box diagonal)");
    app.add_option("--frame", o.frame, "frame of the 12 elementary motions: contact (default) or world")
        ->check(CLI::IsMember({"contact", "world"}));
    cli::add_threads(app, o.threads);
    auto* compare = app.add_flag("--compare", o.compare,
                                 "print table vs kinematic DoC per contacting pair and per category, over all inputs");
    app.add_option("--compare-csv", o.compare_csv, "with --compare: write the pairs as CSV (summary beside it)")
        ->needs(compare);
    auto* inspect = app.add_flag("--inspect", o.inspect, "print the parts table: label, base, volume, centre, bbox, findings");
    app.add_flag("--json", o.json, "with --inspect: print the asmplan.inspect JSON document instead")->needs(inspect);
    app.add_option("--unit", o.unit, "unit of the input numbers, overriding the file or manifest")
        ->check(CLI::IsMember({"m", "cm", "mm", "in"}));
    app.add_option("--deflection", o.deflection,
                   "STEP tessellation chord error: a length in the input's unit, or a percentage of the bounding-box "
                   "diagonal (default 0.02%)");
    inspect->excludes(output)->excludes(csv)->excludes(dot)->excludes(compare);
    if (!cli::parse(app, argc, argv)) return 0;

    const std::vector<relations::NamedInput> inputs = relations::expand_inputs(o.inputs);
    validate(o, inputs.size());
    cli::OutputSet outputs = claim_outputs(o, inputs);
    std::unique_ptr<tbb::global_control> threads;
    if (o.threads > 0) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
    return o.inspect ? run_inspect(inputs, o) : run_analysis(inputs, o, outputs);
  });
}
