// asm-report: the plan report page from an output folder (issue 11).
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/report/inputs.hpp"
#include "apps/report/page.hpp"

namespace {

using namespace asmplan;

int run(int argc, char** argv) {
  CLI::App app{"asm-report: one self-contained HTML page (pictures, plots, 3-D view) from the outputs in DIR"};
  std::string dir, input, output;
  std::optional<std::string> unit;
  app.add_option("dir", dir, "folder with relations.json, plan.json, pareto.csv, grasps.json, policy files")->required();
  app.add_option("--input", input, "the assembly (mesh file, folder or manifest) for pictures and the 3-D view");
  app.add_option("--unit", unit, "the assembly's unit when its files do not say: m, cm, mm, in (as asm-plan --unit)");
  app.add_option("-o,--output", output, "HTML file to write (default: DIR/report.html)");
  if (!cli::parse(app, argc, argv)) return 0;
  if (output.empty()) output = (std::filesystem::path(dir) / "report.html").string();
  const report::ReportInputs inputs =
      report::read_report_inputs(dir, input.empty() ? std::nullopt : std::optional<std::filesystem::path>(input), unit);
  // Claimed once DIR is known to be a readable folder and before the pictures are rendered.
  cli::OutputSet outputs;
  if (!input.empty()) outputs.add_inputs({input}, "--input");
  outputs.claim(output, "-o");
  outputs.set(output, report::report_html(inputs));
  outputs.commit();
  std::cerr << "asm-report: wrote " << output << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return asmplan::cli::run("asm-report", [&] { return run(argc, argv); });
}
