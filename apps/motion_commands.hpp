#pragma once
/// The subcommands of asm-motion (apps/asm_motion.cpp): each adds itself to the command line and
/// returns what to run when it was the one parsed. Options live in state owned by `run`, so a
/// subcommand is self-contained in its own .cpp (motion_grasps.cpp, motion_plan.cpp).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "geometry/assembly.hpp"
#include "motion/algorithm2.hpp"
#include "motion/cell.hpp"
#include "relations/relation_set.hpp"

namespace CLI {
class App;
}

namespace asmplan::cli {

/// One subcommand: its CLI11 node (parsed when `*app` is true) and its body, returning the exit
/// code. `run` throws InputError for bad input; asm_motion.cpp wraps it in cli::run.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// `asm-motion grasps INPUT [--relations relations.json] [--cell cell.json] [--part NAME]
/// [--placements N] -o grasps.json` (SPEC 5.2, 5.3, 5.9; format asmplan.grasps, docs/formats.md).
Subcommand add_grasps_command(CLI::App& parent);

/// --relations: the labels, base and contact tolerance asm-relations used (or a hand edit of
/// them) replace the loader's; the parts must be the input's, by name (`file` names them in
/// errors). Returns eps_c in mm. Implemented in apps/motion_grasps.cpp.
double apply_relations(const relations::RelationSet& relations, const std::string& file, geometry::Assembly& assembly);

/// `asm-motion data INPUT --relations relations.json ... -o relations.json`: Algorithm 2 over every
/// part (SPEC 5.8, motion/algorithm2.hpp), the motion section in a copy of relations.json.
Subcommand add_data_command(CLI::App& parent);

/// What Algorithm 2 runs on (apps/motion_data.cpp): the product, its relations.json (labels, base,
/// tolerance applied to the product; the parts in the input's order, else InputError naming
/// --relations) and the cell (--cell, else the default cell); eps_c in mm (apply_relations).
struct MotionInputs {
  geometry::Assembly assembly;
  relations::RelationSet relations;
  motion::Cell cell;
  double eps_c = 0.0;
};
MotionInputs read_motion_inputs(const std::string& input, const std::optional<std::string>& unit,
                                const std::string& relations_file, const std::string& cell_file);

/// Algorithm 2's options but the planner (--fallback, --fallback-iterations, --placements,
/// --max-context, --time-limit, --iterations, --particles, --gamma, --seed), shown with the
/// defaults `a` holds; shared by `data` and `compare-planners`.
void add_algorithm2_options(CLI::App& app, motion::Algorithm2Options& a);


/// `asm-motion compare-planners INPUT --relations relations.json ... -o comparison.json`: the
/// report's Fig. 7 (motion/planner_comparison.hpp), implemented in apps/motion_compare.cpp.
Subcommand add_compare_command(CLI::App& parent);

/// `asm-motion plan ...` (SPEC 5.5-5.8), implemented in apps/motion_plan.cpp.
Subcommand add_plan_command(CLI::App& parent);

}  // namespace asmplan::cli
