#pragma once
/// Loading an assembly: one multi-mesh file, a directory of mesh files, or an asmplan.assembly manifest.
#include <filesystem>
#include <optional>
#include <string>

#include "geometry/assembly.hpp"

namespace asmplan::geometry {

struct LoadOptions {
  std::optional<std::string> unit;  ///< overrides the file's/manifest's unit: "m","cm","mm","in"
};

/// Coordinates beyond this (after conversion to mm) are rejected: 10 km is no assembly, but a wrong unit.
inline constexpr double kMaxCoordinateMm = 1e7;

/**
 * Loads a single multi-mesh file, a directory of mesh files, or a JSON manifest (asmplan.assembly v1);
 * returns parts in mm, assembled pose, cleaned, labelled, base chosen, mass properties filled.
 *  - file (not .json): one part per scene node with triangles, node transforms applied, named from
 *    the file (unnamed -> file stem; repeated names get _2, _3... in node order);
 *  - directory: one part per mesh file assimp reads (all its meshes merged), name = file stem,
 *    files in name order;
 *  - .json: the manifest (read_manifest); each part's file is one part, posed by its `pose`.
 * Unit: options.unit, else the manifest's `unit`, else the format's default (default_unit_for).
 * Findings: per part from clean_mesh; assembly-level `unit` when a file or directory read without
 * a unit is under 1 mm across (likely metres), `base` when several names say base.
 * @throws MeshError / ManifestError / InputError with a one-line message naming file, part or field.
 */
Assembly load_assembly(const std::filesystem::path& input, const LoadOptions& options = {});

}  // namespace asmplan::geometry
