#include "geometry/manifest.hpp"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/pose.hpp"
#include "geometry/units.hpp"

namespace asmplan::geometry {

namespace {

using nlohmann::json;

/// Reports problems as "<file>: <field path>: <problem>".
class FieldErrors {
 public:
  explicit FieldErrors(std::filesystem::path file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw ManifestError(file_.string() + ": " + field + ": " + problem);
  }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

json parse_json_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw ManifestError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ManifestError(file.string() + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw ManifestError(file.string() + ": empty file");
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw ManifestError(file.string() + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
}

void reject_unknown_fields(const json& object, const std::set<std::string>& allowed, const std::string& path,
                           const FieldErrors& errors) {
  for (const auto& [key, value] : object.items())
    if (!allowed.contains(key)) errors.fail(path.empty() ? key : path + "." + key, "unknown field");
}

const json& required(const json& object, const std::string& key, const std::string& path, const FieldErrors& errors) {
  const auto it = object.find(key);
  if (it == object.end()) errors.fail(path, "missing");
  return *it;
}

std::string string_field(const json& value, const std::string& path, const FieldErrors& errors) {
  if (!value.is_string()) errors.fail(path, "expected a string");
  const auto text = value.get<std::string>();
  if (text.empty()) errors.fail(path, "empty string");
  return text;
}

double number_field(const json& value, const std::string& path, const FieldErrors& errors) {
  if (!value.is_number()) errors.fail(path, "expected a number");
  return value.get<double>();
}

Eigen::Vector3d vector3_field(const json& value, const std::string& path, const FieldErrors& errors) {
  if (!value.is_array() || value.size() != 3) errors.fail(path, "expected an array of 3 numbers");
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) out[static_cast<Eigen::Index>(i)] = number_field(value[i], path + "[" + std::to_string(i) + "]", errors);
  return out;
}

Eigen::Matrix4d matrix4_field(const json& value, const std::string& path, const FieldErrors& errors) {
  if (!value.is_array() || value.size() != 4) errors.fail(path, "expected 4 rows of 4 numbers (row-major)");
  Eigen::Matrix4d m;
  for (std::size_t r = 0; r < 4; ++r) {
    const std::string row_path = path + "[" + std::to_string(r) + "]";
    if (!value[r].is_array() || value[r].size() != 4) errors.fail(row_path, "expected a row of 4 numbers");
    for (std::size_t c = 0; c < 4; ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          number_field(value[r][c], row_path + "[" + std::to_string(c) + "]", errors);
  }
  return m;
}

Eigen::Isometry3d pose_field(const json& value, const std::string& path, const FieldErrors& errors) {
  if (!value.is_object()) errors.fail(path, "expected an object with translation/rpy or matrix");
  reject_unknown_fields(value, {"translation", "rpy", "matrix"}, path, errors);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (value.contains("matrix")) {
    if (value.contains("translation") || value.contains("rpy"))
      errors.fail(path, "give either matrix or translation/rpy, not both");
    const Eigen::Matrix4d m = matrix4_field(value["matrix"], path + ".matrix", errors);
    if (!is_rigid(m)) errors.fail(path + ".matrix", "not a rigid transform (rotation must be orthonormal, det +1; last row 0 0 0 1)");
    pose.matrix() = m;
    return pose;
  }
  if (value.contains("rpy")) {
    const Eigen::Vector3d rpy = vector3_field(value["rpy"], path + ".rpy", errors);
    pose.linear() = rpy_rotation(rpy.x(), rpy.y(), rpy.z());
  }
  if (value.contains("translation")) pose.translation() = vector3_field(value["translation"], path + ".translation", errors);
  return pose;
}

ManifestPart part_field(const json& value, const std::string& path, const FieldErrors& errors) {
  if (!value.is_object()) errors.fail(path, "expected an object");
  reject_unknown_fields(value, {"name", "mesh", "label", "pose"}, path, errors);
  ManifestPart part;
  part.name = string_field(required(value, "name", path + ".name", errors), path + ".name", errors);
  const std::filesystem::path mesh = string_field(required(value, "mesh", path + ".mesh", errors), path + ".mesh", errors);
  part.mesh = mesh.is_absolute() ? mesh : errors.file().parent_path() / mesh;
  std::error_code ec;
  if (!std::filesystem::exists(part.mesh, ec)) errors.fail(path + ".mesh", "no such file " + part.mesh.string());
  if (value.contains("label")) {
    const std::string text = string_field(value["label"], path + ".label", errors);
    part.label = parse_task_label(text);
    if (!part.label) errors.fail(path + ".label", "unknown label '" + text + "' (expected screw, bolt, nut, plate, graspable)");
  }
  if (value.contains("pose")) part.pose = pose_field(value["pose"], path + ".pose", errors);
  return part;
}

void check_header(const json& root, const FieldErrors& errors) {
  const std::string format = string_field(required(root, "format", "format", errors), "format", errors);
  if (format != "asmplan.assembly") errors.fail("format", "expected \"asmplan.assembly\", got \"" + format + "\"");
  const json& version = required(root, "version", "version", errors);
  if (!version.is_number_integer() || version.get<long long>() != 1)
    errors.fail("version", "unsupported version " + version.dump() + " (this asmplan reads version 1)");
}

}  // namespace

Manifest read_manifest(const std::filesystem::path& file) {
  const FieldErrors errors(file);
  const json root = parse_json_file(file);
  if (!root.is_object()) errors.fail("(top level)", "expected a JSON object");
  reject_unknown_fields(root, {"format", "version", "unit", "base", "parts"}, "", errors);
  check_header(root, errors);
  Manifest manifest;
  manifest.unit = string_field(required(root, "unit", "unit", errors), "unit", errors);
  if (!millimetres_per_unit(manifest.unit))
    errors.fail("unit", "unknown unit '" + manifest.unit + "' (expected " + known_units() + ")");
  const json& parts = required(root, "parts", "parts", errors);
  if (!parts.is_array() || parts.empty()) errors.fail("parts", "expected a non-empty array");
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string path = "parts[" + std::to_string(i) + "]";
    manifest.parts.push_back(part_field(parts[i], path, errors));
    const auto [it, inserted] = seen.emplace(manifest.parts.back().name, i);
    if (!inserted)
      errors.fail(path + ".name", "duplicate part name '" + it->first + "' (also parts[" + std::to_string(it->second) + "])");
  }
  if (root.contains("base")) {
    manifest.base = string_field(root["base"], "base", errors);
    if (!seen.contains(*manifest.base)) errors.fail("base", "no part named '" + *manifest.base + "'");
  }
  return manifest;
}

}  // namespace asmplan::geometry
