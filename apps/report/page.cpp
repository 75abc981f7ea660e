#include "apps/report/page.hpp"

#include <cstdio>
#include <sstream>
#include <string_view>

#include "apps/report/gltf.hpp"
#include "apps/report/grasps.hpp"
#include "apps/report/tool_paths.hpp"
#include "apps/report/page_script.hpp"
#include "apps/report/plots.hpp"
#include "apps/report/viewer_assets.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::report {

namespace {
using nlohmann::json;

/// Laptop screen: one readable column; print: A4 portrait, figures kept whole, no 3-D canvas.
constexpr const char* kStyle = R"CSS(
body { font: 15px/1.45 system-ui, sans-serif; color: #222; max-width: 1180px; margin: 0 auto; padding: 0 20px 40px; }
h1 { font-size: 1.7em; margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.15em; margin-top: 1.8em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.vector { white-space: nowrap; }
figure { display: inline-block; margin: 0 12px 12px 0; vertical-align: top; break-inside: avoid; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.88em; color: #444; }
.steps figure { width: 360px; }
.legend span { display: inline-block; margin-right: 14px; }
.legend i { display: inline-block; width: 14px; height: 14px; margin-right: 5px; vertical-align: -2px; border: 1px solid #888; }
.absent { color: #8a5300; background: #fff6e5; padding: 4px 8px; border-left: 3px solid #e0a030; }
.plots svg { margin: 0 10px 10px 0; max-width: 100%; height: auto; }
#viewer { width: 100%; height: 440px; border: 1px solid #ddd; }
.print-note { display: none; }
@page { size: A4 portrait; margin: 15mm; }
@media print {
  body { font-size: 10.5pt; max-width: none; padding: 0; }
  table { font-size: 8.5pt; }
  th, td { padding: 2px 4px; }
  #viewer, .slider { display: none; }
  .print-note { display: block; }
  h2 { break-after: avoid; }
  table, figure, svg { break-inside: avoid; }
  .steps figure { width: 31%; margin-right: 1.5%; }
  a { color: inherit; text-decoration: none; }
}
)CSS";

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string absent(const std::string& what) { return "<p class=\"absent\">Absent: " + escape(what) + "</p>\n"; }

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\">\n<h2>" + escape(title) + "</h2>\n" + body + "</section>\n";
}

/// A JSON value in a table cell: numbers to 4 decimals, strings as they are, null as a dash.
std::string cell(const json& value) {
  if (value.is_null()) return "&mdash;";
  if (value.is_number_float()) return fixed(value.get<double>(), 4);
  if (value.is_string()) return escape(value.get<std::string>());
  return escape(value.dump());
}

/// SPEC 2 / 5.2: threaded parts are driven by the screwdriver, all others taken by the gripper.
std::string tool_for(const std::string& label) {
  return label == "screw" || label == "bolt" || label == "nut" ? "screwdriver" : "gripper";
}

/// A unit vector as "(0, 0, -1)": three decimals without trailing zeros, no negative zero, kept
/// narrow for the A4 table.
std::string vector_text(const json& v) {
  if (!v.is_array() || v.size() != 3) return "&mdash;";
  std::string text = "(";
  for (std::size_t i = 0; i < 3; ++i) {
    std::string component = fixed(v[i].get<double>(), 3);
    while (component.back() == '0') component.pop_back();
    if (component.back() == '.') component.pop_back();
    if (i > 0) text += ", ";
    text += component == "-0" ? "0" : component;
  }
  return text + ")";
}

std::string status_section(const ReportInputs& in) {
  auto row = [](const std::string& file, bool present, const std::string& from) {
    return "<tr><td>" + escape(file) + "</td><td>" + (present ? "present" : "<b>absent</b>") + "</td><td>" +
           escape(from) + "</td></tr>\n";
  };
  std::string policies = std::to_string(in.policies.size()) + " file(s)";
  std::string body = "<table><tr><th>input</th><th>status</th><th>written by</th></tr>\n";
  body += row("relations.json", in.relations.has_value(), "asm-relations");
  body += row("plan.json", in.plan.has_value(), "asm-sequence -o");
  body += row("pareto.csv", in.pareto.has_value(), "asm-sequence --pareto");
  body += row("comparison.json", in.comparison.has_value(), "asm-sequence --compare-algorithms");
  body += row("planner_comparison.json", in.planners.has_value(), "asm-motion compare-planners");
  body += row("grasps.json", in.grasps.has_value(), "asm-motion grasps");
  body += row("policy files (" + policies + ")", !in.policies.empty(), "asm-motion");
  body += row("assembly meshes" + (in.assembly ? " (" + in.assembly->source + ")" : std::string()), in.assembly.has_value(),
              "asm-report --input");
  return section("inputs", "Inputs in " + in.dir.string(), body + "</table>\n");
}

std::optional<std::vector<double>> chosen_objectives(const ReportInputs& in) {
  if (!in.plan || !in.pareto || !in.plan->contains("objectives")) return std::nullopt;
  std::vector<double> values;
  for (const auto& name : in.pareto->objectives) {
    const json& v = (*in.plan)["objectives"].value(name, json());
    if (!v.is_number()) return std::nullopt;
    values.push_back(v.get<double>());
  }
  return values;
}

std::string objectives_section(const ReportInputs& in) {
  if (!in.plan) return section("objectives", "Objectives", absent("no plan.json (asm-sequence -o)"));
  const json& plan = *in.plan;
  std::string body = "<p>Best order " + std::string(plan.value("available", false) ? "is <b>available</b>" : "is <b>not available</b>") +
                     " (SPEC 4.1); available rate " + fixed(100.0 * plan.value("available_rate", 0.0), 1) + " % of " +
                     std::to_string(plan.value("trials", 0)) + " trials (" + escape(plan.value("algorithm", "")) + ", " +
                     escape(plan.value("init", "")) + " initialisation, " + std::to_string(plan.value("generations", 0)) +
                     " generations, population " + std::to_string(plan.value("population", 0)) + ").</p>\n";
  body += "<table><tr><th>objective</th><th>best order</th><th>mean over trials</th><th>std</th><th>optimised</th></tr>\n";
  const json optimised = plan.value("optimised", json::array());
  for (const char* name : {"difficulty", "efficiency", "uncertainty"}) {
    const json stats = plan.contains("statistics") && plan["statistics"].is_object() ? plan["statistics"].value(name, json()) : json();
    const bool used = std::find(optimised.begin(), optimised.end(), name) != optimised.end();
    body += std::string("<tr><td>") + name + "</td><td class=\"num\">" + cell(plan["objectives"].value(name, json())) +
            "</td><td class=\"num\">" + cell(stats.is_object() ? stats.value("mean", json()) : json()) +
            "</td><td class=\"num\">" + cell(stats.is_object() ? stats.value("std", json()) : json()) + "</td><td>" +
            (used ? "yes" : "no") + "</td></tr>\n";
  }
  return section("objectives", "Objectives", body + "</table>\n");
}

/// The strings of a JSON array joined by spaces.
std::string joined(const json& strings) {
  std::string out;
  for (const auto& s : strings) {
    if (!out.empty()) out += ' ';
    out += s.get<std::string>();
  }
  return out;
}

/// Feasible grasps of `part` over all of them in each context, e.g. "pick 12/40, assembled/0 3/40".
std::string grasp_text(const ReportInputs& in, const std::string& part) {
  if (!in.grasp_set) return "&mdash;";
  for (const auto& p : in.grasp_set->parts) {
    if (p.part != part) continue;
    std::string text;
    for (std::size_t c = 0; c < in.grasp_set->contexts.size(); ++c) {
      std::size_t feasible = 0;
      for (const auto& g : p.grasps) feasible += g.feasible[c] ? 1 : 0;
      if (c > 0) text += ", ";
      text += escape(in.grasp_set->contexts[c]);
      text += ' ';
      text += std::to_string(feasible) + "/" + std::to_string(p.grasps.size());
    }
    return text;
  }
  return "&mdash;";
}

std::string uncertainty_text(const ReportInputs& in, const std::string& part) {
  if (!in.relations || !in.relations->motion || in.relations->motion->uncertainty.empty()) return "&mdash;";
  const int k = part_index(*in.relations, part);
  const auto& scores = in.relations->motion->uncertainty[static_cast<std::size_t>(k)];
  return "pick " + fixed(scores.pick, 3) + ", transport " + fixed(scores.transport, 3);
}

/// The fixture placement (SPEC 5.3) of the motion set a plan.json step uses, when Algorithm 2 chose one.
std::string placement_text(const json& step) {
  const json motion = step.value("motion", json());
  if (!motion.is_object() || !motion.contains("placement") || !motion["placement"].is_number_integer()) return "&mdash;";
  return std::to_string(motion["placement"].get<long long>());
}

/// Whether some step of the plan names its placement (the plan was made with a motion section).
bool plan_has_placements(const json& plan) {
  for (const auto& step : plan["steps"])
    if (placement_text(step) != "&mdash;") return true;
  return false;
}

std::string steps_section(const ReportInputs& in) {
  if (!in.plan || !in.plan->contains("steps")) return section("steps", "Steps", absent("no plan.json (asm-sequence -o)"));
  std::string body;
  if (!in.grasps) body += absent("grasps: no grasps.json (asm-motion grasps); column shows a dash");
  if (!plan_has_placements(*in.plan))
    body += absent("placements: no step has a motion set (asm-motion data, Algorithm 2); column shows a dash");
  if (!in.relations || !in.relations->motion)
    body += absent("uncertainty: relations.json has no motion section (asm-motion); column shows a dash");
  body += "<table><tr><th>#</th><th>part</th><th>label</th><th>tool</th><th>grasp</th><th>placement</th>"
          "<th>insertion direction</th><th>uncertainty</th><th>touches</th><th>violates</th></tr>\n";
  int position = 0;
  for (const auto& step : (*in.plan)["steps"]) {
    const std::string part = step.value("part", "");
    const std::string label = step.value("label", "");
    const std::string touches = joined(step.value("touches", json::array()));
    const std::string violates = joined(step.value("violates", json::array()));
    body += "<tr><td class=\"num\">" + std::to_string(++position) + "</td><td>" + escape(part) + "</td><td>" + escape(label) +
            "</td><td>" + tool_for(label) + "</td><td>" + grasp_text(in, part) + "</td><td>" + placement_text(step) + "</td><td class=\"vector\">" +
            vector_text(step.value("insertion", json())) + "</td><td>" + uncertainty_text(in, part) + "</td><td>" +
            escape(touches) + "</td><td>" + (violates.empty() ? "&mdash;" : escape(violates)) + "</td></tr>\n";
  }
  return section("steps", "Steps", body + "</table>\n");
}

std::string figure(const Picture& p) {
  return "<figure><img class=\"picture\" data-id=\"" + p.id + "\" data-width=\"" + std::to_string(p.width) +
         "\" data-height=\"" + std::to_string(p.height) + "\" width=\"" + std::to_string(p.width) + "\" height=\"" +
         std::to_string(p.height) + "\" alt=\"" + escape(p.caption) + "\" src=\"data:image/png;base64," + base64(p.png) +
         "\"><figcaption>" + escape(p.caption) + "</figcaption></figure>\n";
}

std::string category_legend(const relations::RelationSet& relations) {
  std::string legend = "<p class=\"legend\">";
  for (const auto category : {relations::Category::plane, relations::Category::two_planes,
                              relations::Category::three_planes, relations::Category::four_planes,
                              relations::Category::five_planes, relations::Category::cylinder,
                              relations::Category::screw_hole, relations::Category::other}) {
    std::size_t count = 0;
    for (const auto& contact : relations.contacts) count += contact.category == category ? 1 : 0;
    legend += "<span><i style=\"background:" + hex(category_colour(category)) + "\"></i>" +
              relations::to_string(category) + " (" + std::to_string(count) + ")</span>";
  }
  return legend + "</p>\n";
}

/// Swatches of the SPEC 2 task labels (part colours in step pictures, the 3-D view, graph nodes).
std::string label_legend() {
  std::string legend = "<p class=\"legend\">";
  for (const char* label : {"screw", "bolt", "nut", "plate", "graspable"})
    legend += "<span><i style=\"background:" + hex(label_colour(label)) + "\"></i>" + label + "</span>";
  return legend + "</p>\n";
}

std::string pictures_sections(const ReportInputs& in, const std::vector<Picture>& pictures) {
  const char* missing = !in.relations ? "no relations.json (asm-relations)" : "no assembly meshes (asm-report --input ASSEMBLY)";
  if (pictures.empty())
    return section("pictures", "Contacts and exploded view", absent(missing)) +
           section("step-pictures", "Assembly steps", absent(missing));
  std::string overview = category_legend(*in.relations) +
                         "<p>Counts are ordered contacts (reference, moving); a patch is drawn on both parts.</p>\n";
  std::string steps = label_legend() + "<div class=\"steps\">\n";
  for (const auto& p : pictures) (p.id.rfind("step-", 0) == 0 ? steps : overview) += figure(p);
  steps += "</div>\n<p>Earlier parts grey, the new part in its label's colour, its insertion direction as a red arrow.</p>\n";
  if (!in.plan) steps = absent("no plan.json (asm-sequence -o)");
  return section("pictures", "Contacts and exploded view", overview) + section("step-pictures", "Assembly steps", steps);
}

std::string viewer_section(const ReportInputs& in) {
  if (!in.assembly || !in.relations)
    return section("viewer-section", "3-D view", absent(!in.relations ? "no relations.json (asm-relations)"
                                                                       : "no assembly meshes (asm-report --input ASSEMBLY)"));
  return section("viewer-section", "3-D view",
                 "<div id=\"viewer\"></div>\n<p class=\"slider\"><label for=\"step-slider\">parts assembled: </label>"
                 "<input type=\"range\" id=\"step-slider\" min=\"1\" step=\"1\"> <span id=\"step-label\"></span> "
                 "(drag to orbit, wheel to zoom)</p>\n<p class=\"print-note\">The interactive 3-D view is on screen only.</p>\n");
}

std::string pareto_section(const ReportInputs& in) {
  if (!in.pareto) return section("pareto", "Pareto front", absent("no pareto.csv (asm-sequence --pareto)"));
  std::string body = "<p>" + std::to_string(in.pareto->values.size()) +
                     " non-dominated available orders over all trials; the plan's order ringed in red.</p>\n<div class=\"plots\">";
  for (const auto& svg : pareto_svgs(*in.pareto, chosen_objectives(in))) body += svg + "\n";
  return section("pareto", "Pareto front", body + "</div>\n");
}

std::string comparison_section(const ReportInputs& in) {
  const char* title = "Available rate per algorithm";
  if (!in.comparison) return section("comparison", title, absent("no comparison.json (asm-sequence --compare-algorithms)"));
  std::string body = "<p>Share of trials whose best solution is available (SPEC 4.3), each " +
                     escape(in.comparison->compared.empty() ? std::string("row") : in.comparison->compared) +
                     " run with the same trials, generations, initialisation and seed.</p>\n<div class=\"plots\">" +
                     rate_bars_svg(*in.comparison) + "</div>\n";
  return section("comparison", title, body);
}

std::string planners_section(const ReportInputs& in) {
  const char* title = "Planners compared (the report's Fig. 7)";
  if (!in.planners) return section("planners", title, absent("no planner_comparison.json (asm-motion compare-planners)"));
  std::string body = "<p>Per motion planner, on the same Algorithm 2 tasks and seeds: the available rate of the orders "
                     "optimised on its motion section (SPEC 4.3), the share of its policies' beliefs in contact, and the "
                     "mean +- sd of their uncertainty score US (eq. 4; 1 for every RRT-family plan, SPEC 5.7).</p>\n"
                     "<div class=\"plots\">" + planner_bars_svg(*in.planners) + "</div>\n";
  return section("planners", title, body);
}

std::string relations_sections(const ReportInputs& in) {
  if (!in.relations)
    return section("part-graph", "Part graph", absent("no relations.json (asm-relations)")) +
           section("matrices", "Matrices", absent("no relations.json (asm-relations)"));
  const auto& rs = *in.relations;
  std::string graph = "<p>Nodes are parts filled by task label (base in bold), edges contacts coloured by category "
                      "and labelled category table/kinematic DoC.</p>\n" + label_legend() + category_legend(rs) +
                      "<div class=\"plots\">" + part_graph_svg(rs) + "</div>\n";
  std::string matrices = "<div class=\"plots\"><figure>" + heat_map_svg(rs.doc, rs.parts, 12, "#d62728") +
                         "<figcaption>X<sup>cs</sup>: degree of constraint of moving part k (column) by reference "
                         "part i (row), 0..12 (SPEC 3.2)</figcaption></figure><figure>" +
                         heat_map_svg(rs.free, rs.parts, 1, "#2ca02c") +
                         "<figcaption>X<sup>cf</sup>: 1 where part k can leave part i along a straight line "
                         "(SPEC 3.3)</figcaption></figure></div>\n";
  return section("part-graph", "Part graph", graph) + section("matrices", "Matrices", matrices);
}

/// A motion file's summary: format, version and the size of each array field.
std::string motion_file_row(const JsonFile& file) {
  std::string fields;
  for (const auto& [key, value] : file.document.items())
    if (value.is_array()) fields += (fields.empty() ? "" : ", ") + key + " (" + std::to_string(value.size()) + ")";
  return "<tr><td>" + escape(file.name) + "</td><td>" + cell(file.document.value("format", json())) + "</td><td>" +
         cell(file.document.value("version", json())) + "</td><td>" + escape(fields) + "</td></tr>\n";
}

/// Whether a policy is drawn over the parts: its poses must be in the product's frame, which the
/// assembly task's world is (motion/tasks.hpp); pick and transport would plan in the cell.
bool drawn_over_parts(const ReportInputs& in, const ToolPaths& paths) {
  return in.assembly && in.relations && paths.task == "assembly";
}

std::string motion_section(const ReportInputs& in, const std::vector<Picture>& grasp_figures,
                           const std::vector<Picture>& path_figures) {
  std::string body;
  if (!in.grasps) body += absent("grasps: no grasps.json (asm-motion grasps)");
  else if (grasp_figures.empty()) body += absent("grasp pictures: no assembly meshes (asm-report --input ASSEMBLY)");
  else {
    body += "<p class=\"legend\"><span><i style=\"background:#14a028\"></i>feasible in the context</span>"
            "<span><i style=\"background:#d21e1e\"></i>infeasible (collision or out of reach)</span> "
            "Dots: contact points (gripper pads joined by a line, the screwdriver's bit contact).</p>\n<div class=\"steps\">\n";
    for (const auto& p : grasp_figures) body += figure(p);
    body += "</div>\n";
  }
  if (in.policies.empty()) body += absent("tool paths: no asmplan.policy files (asm-motion)");
  if (!path_figures.empty()) {
    body += "<p class=\"legend\"><span><i style=\"background:#000\"></i>explored (the part's centroid under every "
            "belief's mean pose, edge to its parent)</span><span><i style=\"background:#d62728\"></i>chosen (the main "
            "branch's mean path)</span> Over the parts present when it was planned, seen from the pictures' direction; "
            "paths behind a part drawn faded; the start ringed green.</p>\n<div class=\"steps\">\n";
    for (const auto& p : path_figures) body += figure(p);
    body += "</div>\n";
  }
  std::string alone;
  for (const auto& paths : in.tool_paths)
    if (!drawn_over_parts(in, paths))
      alone += "<figure>" + tool_paths_svg(paths) + "<figcaption>" + escape(paths.part) + ", " + escape(paths.task) + " (" +
               escape(paths.planner) + ", " + (paths.solved ? "solved" : "not solved") + ", " +
               std::to_string(paths.beliefs.size()) + " beliefs)</figcaption></figure>\n";
  if (!alone.empty()) {
    body += absent(in.assembly ? "tool paths over the parts: only for assembly tasks (their poses are in the product's frame)"
                               : "tool paths over the parts: no assembly meshes (asm-report --input ASSEMBLY); drawn alone");
    body += "<p class=\"legend\"><span><i style=\"background:#000\"></i>explored (every belief's mean, edge to its "
            "parent)</span><span><i style=\"background:#d62728\"></i>chosen (the main branch's mean path)</span> "
            "Pose translations, mm, seen from the pictures' direction; the start ringed green.</p>\n<div class=\"plots\">\n" +
            alone + "</div>\n";
  }
  if (in.grasps || !in.policies.empty()) {
    body += "<table><tr><th>file</th><th>format</th><th>version</th><th>lists</th></tr>\n";
    if (in.grasps) body += motion_file_row(*in.grasps);
    for (const auto& policy : in.policies) body += motion_file_row(policy);
    body += "</table>\n";
  }
  return section("motion", "Grasps and tool paths", body);
}

/// Warnings and findings of every stage: loading, relations, sequencing, motion files.
std::string findings_section(const ReportInputs& in) {
  std::string rows;
  auto add = [&rows](const std::string& stage, const std::string& kind, const std::string& message) {
    rows += "<tr><td>" + escape(stage) + "</td><td>" + escape(kind) + "</td><td>" + escape(message) + "</td></tr>\n";
  };
  if (in.assembly)
    for (const auto& f : in.assembly->findings) add("load", f.kind, (f.part.empty() ? "" : f.part + ": ") + f.message);
  if (in.relations)
    for (const auto& f : in.relations->findings) add("relations", f.kind, f.message);
  if (in.plan) {
    for (const auto& w : in.plan->value("warnings", json::array())) add("sequence", "warning", w.get<std::string>());
    for (const auto& c : in.plan->value("culprits", json::array()))
      add("sequence", "culprit", c.value("part", "") + ": " + c.value("reason", ""));
  }
  std::vector<const JsonFile*> motion_files;
  if (in.grasps) motion_files.push_back(&*in.grasps);
  for (const auto& policy : in.policies) motion_files.push_back(&policy);
  for (const JsonFile* file : motion_files)
    for (const char* key : {"warnings", "findings"})
      for (const auto& w : file->document.value(key, json::array()))
        add("motion (" + file->name + ")", key, w.is_string() ? w.get<std::string>() : w.value("message", w.dump()));
  const std::string body = rows.empty() ? "<p>No stage reported findings or warnings.</p>\n"
                                        : "<table><tr><th>stage</th><th>kind</th><th>message</th></tr>\n" + rows + "</table>\n";
  return section("findings", "Findings and warnings", body);
}

/// The viewer's data: plan order (part names) and the scene as base64 GLB; "</" escaped so the
/// JSON cannot close its <script> element.
std::string report_data(const ReportInputs& in) {
  json data;
  data["order"] = json::array();
  if (in.relations) {
    if (in.plan) data["order"] = (*in.plan)["order"];
    else
      for (const auto& part : in.relations->parts) data["order"].push_back(part.name);
  }
  data["glb"] = in.assembly && in.relations ? json(base64(scene_glb(*in.assembly, *in.relations))) : json(nullptr);
  std::string text = data.dump();
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 2)) text.replace(at, 2, "<\\/");
  return text;
}

/// Named after the product when its meshes are given, else after the folder.
std::string title(const ReportInputs& in) {
  if (in.assembly) return "Assembly plan: " + in.assembly->source;
  return "Assembly plan report: " + in.dir.string();
}
}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    std::uint32_t chunk = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (left > 1) chunk |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (left > 2) chunk |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    out += kAlphabet[(chunk >> 18) & 63];
    out += kAlphabet[(chunk >> 12) & 63];
    out += left > 1 ? kAlphabet[(chunk >> 6) & 63] : '=';
    out += left > 2 ? kAlphabet[chunk & 63] : '=';
  }
  return out;
}

std::string report_html(const ReportInputs& in, const PictureSizes& sizes) {
  const bool scene = in.assembly && in.relations;
  const std::vector<Picture> pictures =
      scene ? render_pictures(*in.assembly, *in.relations, in.plan ? &*in.plan : nullptr, sizes) : std::vector<Picture>{};
  const std::vector<Picture> grasp_figures =
      scene && in.grasp_set ? grasp_pictures(*in.assembly, *in.relations, *in.grasp_set) : std::vector<Picture>{};
  std::vector<Picture> path_figures;
  for (const auto& paths : in.tool_paths)
    if (drawn_over_parts(in, paths))
      path_figures.push_back(tool_paths_picture(*in.assembly, *in.relations, paths, sizes.step_width, sizes.step_height));
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"asm-report "
       << ASMPLAN_VERSION << "\">\n<meta name=\"format\" content=\"asmplan.report\">\n<meta name=\"version\" content=\"1\">\n<title>" << escape(title(in)) << "</title>\n<style>" << kStyle << "</style>\n<script>"
       << kErrorHookJs << "</script>\n</head>\n<body>\n<h1>" << escape(title(in)) << "</h1>\n"
       << "<p>Written by asm-report " << ASMPLAN_VERSION << " (asmplan.report, version 1) from the files below.</p>\n"
       << status_section(in) << objectives_section(in) << steps_section(in) << pictures_sections(in, pictures)
       << viewer_section(in) << pareto_section(in) << comparison_section(in) << planners_section(in) << relations_sections(in) << motion_section(in, grasp_figures, path_figures) << findings_section(in)
       << "<script type=\"application/json\" id=\"report-data\">" << report_data(in) << "</script>\n"
       << "<script>" << three_js() << "</script>\n<script>" << gltf_loader_js() << "</script>\n<script>"
       << orbit_controls_js() << "</script>\n<script>" << kViewerJs << "</script>\n</body>\n</html>\n";
  return page.str();
}

}  // namespace asmplan::report
