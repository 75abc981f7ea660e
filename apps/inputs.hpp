#pragma once
/// A run's input files, read by rank 0 alone (issue 13: "rank 0 reads the inputs and writes the
/// outputs"; the ranks of an MPI run need no shared file system). Rank 0 reads and checks a file
/// as the one-process tools always did, encodes what it read as bytes (parallel/bytes.hpp) and
/// broadcasts them (parallel::from_root); every rank, rank 0 included, decodes the same bytes, so
/// all ranks compute from identical data and a run of one process takes the same path. A bad
/// input ends every rank with exit 2 and one line (parallel::from_root, cli::run).
///
/// Every distributed tool reads its inputs through these (asm-sequence, asm-motion data and
/// grasps, asm-plan). Not covered: a URDF arm's file (motion/arm.hpp), which every rank reads where
/// it builds the arm (docs/architecture.md: Beyond one machine).
#include <filesystem>
#include <string>

namespace asmplan::geometry {
struct Assembly;
struct LoadOptions;
}  // namespace asmplan::geometry
namespace asmplan::relations {
struct RelationSet;
}
namespace asmplan::motion {
struct Cell;
}

namespace asmplan::cli {

/// relations::read_relations on rank 0; its document (relations::to_json) on every rank.
/// Implemented in apps/input_relations.cpp (asmplan_cli: no geometry needed).
relations::RelationSet read_relations_on_root(const std::filesystem::path& file);

/// SPEC 5.4: the motion worlds' eps_c, the relations' one tolerance per assembly (SPEC 3) in mm.
/// @throws InputError "<what>: unknown unit 'u'" for a unit geometry::millimetres_per_unit lacks.
/// apps/input_product.cpp (the tools that plan motion).
double motion_eps_c(const relations::RelationSet& relations, const std::string& what);

/// geometry::load_assembly on rank 0; the loaded parts on every rank. apps/input_product.cpp.
geometry::Assembly load_assembly_on_root(const std::filesystem::path& input, const geometry::LoadOptions& options);

/// motion::read_cell of `file` on rank 0, or, when `file` is empty, the default cell of the
/// assembly and its relations (computed on every rank: no file). apps/input_product.cpp.
motion::Cell cell_on_root(const std::string& file, const geometry::Assembly& assembly, const relations::RelationSet& relations);

}  // namespace asmplan::cli
