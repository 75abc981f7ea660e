#pragma once
/// Length units of input files and manifests; everything inside asmplan is millimetres.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace asmplan::geometry {

/// Millimetres per one `unit` for "m", "cm", "mm", "in"; nullopt for anything else.
std::optional<double> millimetres_per_unit(std::string_view unit);

/// The units accepted by millimetres_per_unit, for error messages: "m, cm, mm, in".
std::string known_units();

/**
 * Unit of the numbers assimp delivers for `file` when nobody says otherwise:
 * "m" for glTF/GLB (metres by the glTF 2.0 specification) and COLLADA (assimp applies the file's
 * <unit> element and delivers metres), "mm" for every other format (STL, OBJ, PLY, 3MF, FBX...).
 */
std::string default_unit_for(const std::filesystem::path& file);

}  // namespace asmplan::geometry
