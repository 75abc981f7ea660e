/// asm-relations: loads an assembly and reports on it. Modes: --inspect (the parts table).
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "geometry/inspect.hpp"
#include "geometry/load.hpp"

namespace {

struct Options {
  std::string input;
  std::optional<std::string> unit;
  bool inspect = false;
  bool json = false;
};

/// --inspect: parts table (or the asmplan.inspect JSON document) on stdout.
int run_inspect(const Options& options) {
  const asmplan::geometry::Assembly assembly =
      asmplan::geometry::load_assembly(options.input, asmplan::geometry::LoadOptions{options.unit});
  if (options.json)
    std::cout << asmplan::geometry::inspect_json(assembly).dump(2) << "\n";
  else
    asmplan::geometry::print_parts_table(assembly, std::cout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return asmplan::cli::run("asm-relations", [&] {
    CLI::App app{"asm-relations: contacts, degree of constraint and removal directions of an assembly"};
    Options options;
    app.add_option("input", options.input, "mesh file, directory of mesh files, or asmplan.assembly manifest (.json)")
        ->required();
    app.add_option("--unit", options.unit, "unit of the input numbers, overriding the file or manifest")
        ->check(CLI::IsMember({"m", "cm", "mm", "in"}));
    app.add_flag("--inspect", options.inspect, "print the parts table: label, base, volume, centre, bbox, findings")
        ->required();
    app.add_flag("--json", options.json, "with --inspect: print the asmplan.inspect JSON document instead");
    app.parse(argc, argv);
    return run_inspect(options);
  });
}
