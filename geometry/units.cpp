#include "geometry/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace asmplan::geometry {

namespace {
constexpr std::array<std::pair<std::string_view, double>, 4> kUnits{{
    {"m", 1000.0},
    {"cm", 10.0},
    {"mm", 1.0},
    {"in", 25.4},
}};

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
}  // namespace

std::optional<double> millimetres_per_unit(std::string_view unit) {
  for (const auto& [name, mm] : kUnits)
    if (unit == name) return mm;
  return std::nullopt;
}

std::string known_units() {
  std::string out;
  for (const auto& [name, mm] : kUnits) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string default_unit_for(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  if (ext == ".gltf" || ext == ".glb" || ext == ".dae") return "m";
  return "mm";
}

}  // namespace asmplan::geometry
