// The asmplan.cell manifest: reader (field-path errors, unknown keys rejected) and writer.
// docs/formats.md.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "geometry/json_fields.hpp"
#include "geometry/units.hpp"
#include "motion/cell.hpp"
#include "motion/urdf_arm.hpp"

namespace asmplan::motion {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using geometry::FieldErrors;
using nlohmann::json;

/// Field readers of one manifest: the errors and the unit every length is scaled by.
struct Reader {
  const FieldErrors& errors;
  double mm = 1.0;

  [[nodiscard]] double length(const json& value, const std::string& path) const {
    const double x = geometry::number_field(value, path, errors);
    if (!(x > 0.0) || !std::isfinite(x)) errors.fail(path, "expected a positive length");
    return mm * x;
  }
  [[nodiscard]] Vector3d size(const json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) errors.fail(path, "expected an array of 3 positive lengths");
    Vector3d out;
    for (int i = 0; i < 3; ++i) out[i] = length(value[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]");
    return out;
  }
  [[nodiscard]] Isometry3d pose(const json& value, const std::string& path) const {
    return geometry::pose_field(value, path, errors, mm);
  }
  /// object[key] as a length when present, else `fallback` (already in mm).
  [[nodiscard]] double optional_length(const json& object, const std::string& key, const std::string& path,
                                       double fallback) const {
    return object.contains(key) ? length(object[key], path + "." + key) : fallback;
  }
  [[nodiscard]] const json& object(const json& parent, const std::string& key, const std::string& path,
                                   const std::set<std::string>& allowed) const {
    const json& value = geometry::required(parent, key, path, errors);
    if (!value.is_object()) errors.fail(path, "expected an object");
    geometry::reject_unknown_fields(value, allowed, path, errors);
    return value;
  }
};

Table read_table(const json& root, const Reader& r) {
  const json& t = r.object(root, "table", "table", {"size", "centre"});
  Table table;
  table.size = r.size(geometry::required(t, "size", "table.size", r.errors), "table.size");
  if (t.contains("centre")) {
    const json& c = t["centre"];
    if (!c.is_array() || c.size() != 2) r.errors.fail("table.centre", "expected an array of 2 numbers");
    for (int i = 0; i < 2; ++i)
      table.centre[i] = r.mm * geometry::number_field(c[static_cast<std::size_t>(i)], "table.centre[" + std::to_string(i) + "]", r.errors);
  }
  return table;
}

Fixture read_fixture(const json& root, const Reader& r) {
  const json& f = r.object(root, "fixture", "fixture", {"size", "pose"});
  Fixture fixture;
  fixture.size = r.size(geometry::required(f, "size", "fixture.size", r.errors), "fixture.size");
  fixture.T_WX = r.pose(geometry::required(f, "pose", "fixture.pose", r.errors), "fixture.pose");
  return fixture;
}

/// A resting pose: as given when it has a translation, else its rotation with the part centred
/// on the pocket floor, lowest point on it.
Isometry3d resting_pose(const json& value, const std::string& path, const geometry::Part& part, const Reader& r) {
  const Isometry3d given = value.is_null() ? Isometry3d::Identity() : r.pose(value, path);
  if (!value.is_null() && (value.contains("translation") || value.contains("matrix"))) return given;
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : part.mesh.vertices) box.extend(given.linear() * v);
  Isometry3d T = given;
  T.translation() = -Vector3d(box.center().x(), box.center().y(), box.min().z());
  return T;
}

std::vector<Tray> read_trays(const json& root, const Reader& r, const geometry::Assembly& assembly) {
  const json& list = geometry::required(root, "trays", "trays", r.errors);
  if (!list.is_array() || list.empty()) r.errors.fail("trays", "expected a non-empty array");
  std::map<std::string, const geometry::Part*> parts;
  for (const geometry::Part& p : assembly.parts) parts.emplace(p.name, &p);
  std::map<std::string, std::string> holder;  // part -> tray path
  std::vector<Tray> trays;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "trays[" + std::to_string(i) + "]";
    const json& t = list[i];
    if (!t.is_object()) r.errors.fail(path, "expected an object");
    geometry::reject_unknown_fields(t, {"name", "pose", "pocket", "wall", "floor", "parts"}, path, r.errors);
    Tray tray;
    tray.name = t.contains("name") ? geometry::string_field(t["name"], path + ".name", r.errors) : path;
    tray.T_WT = r.pose(geometry::required(t, "pose", path + ".pose", r.errors), path + ".pose");
    tray.pocket = r.size(geometry::required(t, "pocket", path + ".pocket", r.errors), path + ".pocket");
    tray.wall = r.optional_length(t, "wall", path, tray.wall);
    tray.floor = r.optional_length(t, "floor", path, tray.floor);
    const json& members = geometry::required(t, "parts", path + ".parts", r.errors);
    if (!members.is_array() || members.empty()) r.errors.fail(path + ".parts", "expected a non-empty array");
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::string part_path = path + ".parts[" + std::to_string(k) + "]";
      const json& m = members[k];
      if (!m.is_object()) r.errors.fail(part_path, "expected an object");
      geometry::reject_unknown_fields(m, {"part", "pose"}, part_path, r.errors);
      const std::string name = geometry::string_field(geometry::required(m, "part", part_path + ".part", r.errors),
                                                      part_path + ".part", r.errors);
      const auto found = parts.find(name);
      if (found == parts.end()) r.errors.fail(part_path + ".part", "no part named '" + name + "' in the assembly");
      const auto [it, inserted] = holder.emplace(name, path);
      if (!inserted) r.errors.fail(part_path + ".part", "part '" + name + "' is already in " + it->second);
      tray.parts.push_back({name, resting_pose(m.contains("pose") ? m["pose"] : json(), part_path + ".pose", *found->second, r)});
    }
    trays.push_back(std::move(tray));
  }
  for (const geometry::Part& p : assembly.parts)
    if (!holder.contains(p.name)) r.errors.fail("trays", "no tray holds part '" + p.name + "'");
  return trays;
}

GripperSpec read_gripper(const json& root, const Reader& r) {
  GripperSpec g;
  if (!root.contains("gripper")) return g;
  const json& j = r.object(root, "gripper", "gripper",
                           {"stroke", "finger_width", "finger_thickness", "finger_length", "pad_length", "palm"});
  g.stroke = r.optional_length(j, "stroke", "gripper", g.stroke);
  g.finger_width = r.optional_length(j, "finger_width", "gripper", g.finger_width);
  g.finger_thickness = r.optional_length(j, "finger_thickness", "gripper", g.finger_thickness);
  g.finger_length = r.optional_length(j, "finger_length", "gripper", g.finger_length);
  g.pad_length = r.optional_length(j, "pad_length", "gripper", g.pad_length);
  if (j.contains("palm")) g.palm = r.size(j["palm"], "gripper.palm");
  return g;
}

ScrewdriverSpec read_screwdriver(const json& root, const Reader& r) {
  ScrewdriverSpec s;
  if (!root.contains("screwdriver")) return s;
  const json& j = r.object(root, "screwdriver", "screwdriver", {"bit_radius", "bit_length", "body_radius", "body_length"});
  s.bit_radius = r.optional_length(j, "bit_radius", "screwdriver", s.bit_radius);
  s.bit_length = r.optional_length(j, "bit_length", "screwdriver", s.bit_length);
  s.body_radius = r.optional_length(j, "body_radius", "screwdriver", s.body_radius);
  s.body_length = r.optional_length(j, "body_length", "screwdriver", s.body_length);
  return s;
}

/// One modified-DH row (motion/arm.hpp DhRow): a and d are lengths in the cell's unit (so are a
/// prismatic joint's limits), alpha, theta and a revolute joint's limits in rad.
DhRow read_dh_row(const json& value, const std::string& path, const Reader& r) {
  if (!value.is_object()) r.errors.fail(path, "expected an object");
  geometry::reject_unknown_fields(value, {"a", "alpha", "d", "theta", "type", "lower", "upper"}, path, r.errors);
  const auto number = [&](const char* key, double fallback) {
    return value.contains(key) ? geometry::number_field(value[key], path + "." + key, r.errors) : fallback;
  };
  DhRow row;
  const std::string type = value.contains("type") ? geometry::string_field(value["type"], path + ".type", r.errors) : "revolute";
  if (type == "prismatic") row.type = JointType::prismatic;
  else if (type != "revolute") r.errors.fail(path + ".type", "unknown joint type '" + type + "' (expected revolute or prismatic)");
  const double limit_unit = row.type == JointType::prismatic ? r.mm : 1.0;
  row.a = r.mm * number("a", 0.0);
  row.alpha = number("alpha", 0.0);
  row.d = r.mm * number("d", 0.0);
  row.theta = number("theta", 0.0);
  row.lower = limit_unit * geometry::number_field(geometry::required(value, "lower", path + ".lower", r.errors), path + ".lower", r.errors);
  row.upper = limit_unit * geometry::number_field(geometry::required(value, "upper", path + ".upper", r.errors), path + ".upper", r.errors);
  if (row.lower > row.upper) r.errors.fail(path, "lower limit above upper limit");
  return row;
}

/// The cell's `arm` entry (docs/formats.md: arm descriptions): panda, a DH table or a URDF chain.
ArmDescription read_arm(const json& root, const Reader& r) {
  const json& a = r.object(root, "arm", "arm", {"model", "dh", "flange_d", "urdf", "base_link", "tip_link", "base_pose"});
  ArmDescription arm;
  const std::string model = a.contains("model") ? geometry::string_field(a["model"], "arm.model", r.errors) : "panda";
  const std::map<std::string, std::vector<std::string>> keys_of = {
      {"panda", {}}, {"dh", {"dh", "flange_d"}}, {"urdf", {"urdf", "base_link", "tip_link"}}};
  const auto own = keys_of.find(model);
  if (own == keys_of.end()) r.errors.fail("arm.model", "unknown model '" + model + "' (expected panda, dh or urdf)");
  for (const char* key : {"dh", "flange_d", "urdf", "base_link", "tip_link"})
    if (a.contains(key) && std::find(own->second.begin(), own->second.end(), key) == own->second.end())
      r.errors.fail(std::string("arm.") + key, "not a field of model " + model);
  if (model == "urdf") {
    arm.model = ArmDescription::Model::urdf;
    const std::filesystem::path file = geometry::string_field(geometry::required(a, "urdf", "arm.urdf", r.errors), "arm.urdf", r.errors);
    arm.urdf = file.is_absolute() ? file : r.errors.file().parent_path() / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(arm.urdf, ec)) r.errors.fail("arm.urdf", "no such file " + arm.urdf.string());
    try {
      arm.urdf_xml = read_urdf(arm.urdf);
    } catch (const ArmError& error) {
      r.errors.fail("arm.urdf", error.what());
    }
    arm.base_link = geometry::string_field(geometry::required(a, "base_link", "arm.base_link", r.errors), "arm.base_link", r.errors);
    arm.tip_link = geometry::string_field(geometry::required(a, "tip_link", "arm.tip_link", r.errors), "arm.tip_link", r.errors);
  } else if (model == "dh") {
    arm.model = ArmDescription::Model::dh;
    const json& rows = geometry::required(a, "dh", "arm.dh", r.errors);
    if (!rows.is_array() || rows.empty()) r.errors.fail("arm.dh", "expected a non-empty array of rows");
    for (std::size_t i = 0; i < rows.size(); ++i) arm.dh.push_back(read_dh_row(rows[i], "arm.dh[" + std::to_string(i) + "]", r));
    arm.flange_d = a.contains("flange_d") ? r.mm * geometry::number_field(a["flange_d"], "arm.flange_d", r.errors) : 0.0;
  }
  arm.T_W_B = r.pose(geometry::required(a, "base_pose", "arm.base_pose", r.errors), "arm.base_pose");
  return arm;
}

json dh_json(const std::vector<DhRow>& rows) {
  json out = json::array();
  for (const DhRow& row : rows)
    out.push_back({{"a", row.a}, {"alpha", row.alpha}, {"d", row.d}, {"theta", row.theta},
                   {"type", row.type == JointType::prismatic ? "prismatic" : "revolute"}, {"lower", row.lower}, {"upper", row.upper}});
  return out;
}

json vector_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

json pose_json(const Isometry3d& T) {
  const Vector3d ypr = T.linear().eulerAngles(2, 1, 0);  // R = Rz(yaw) Ry(pitch) Rx(roll)
  return {{"translation", vector_json(T.translation())}, {"rpy", vector_json(Vector3d(ypr[2], ypr[1], ypr[0]))}};
}

}  // namespace

Cell read_cell(const std::filesystem::path& file, const geometry::Assembly& assembly) {
  const FieldErrors errors(file, [](const std::string& message) { throw CellError(message); });
  const json root = geometry::parse_json_file(errors);
  if (!root.is_object()) errors.fail("(top level)", "expected a JSON object");
  geometry::reject_unknown_fields(
      root, {"format", "version", "unit", "table", "fixture", "trays", "gripper", "screwdriver", "arm"}, "", errors);
  const std::string format = geometry::string_field(geometry::required(root, "format", "format", errors), "format", errors);
  if (format != "asmplan.cell") errors.fail("format", "expected \"asmplan.cell\", got \"" + format + "\"");
  const json& version = geometry::required(root, "version", "version", errors);
  if (!version.is_number_integer() || version.get<long long>() != 1)
    errors.fail("version", "unsupported version " + version.dump() + " (this asmplan reads version 1)");
  Reader r{errors};
  if (root.contains("unit")) {
    const std::string unit = geometry::string_field(root["unit"], "unit", errors);
    const auto mm = geometry::millimetres_per_unit(unit);
    if (!mm) errors.fail("unit", "unknown unit '" + unit + "' (expected " + geometry::known_units() + ")");
    r.mm = *mm;
  }
  Cell cell;
  cell.table = read_table(root, r);
  cell.fixture = read_fixture(root, r);
  cell.trays = read_trays(root, r, assembly);
  cell.gripper = read_gripper(root, r);
  cell.screwdriver = read_screwdriver(root, r);
  cell.arm = read_arm(root, r);
  try {  // the tools' and the arm's consistency checks, reported against this file
    (void)Gripper(cell.gripper);
    (void)Screwdriver(cell.screwdriver);
    (void)make_arm(cell.arm);
  } catch (const InputError& e) {
    errors.fail_file(e.what());
  }
  return cell;
}

std::string cell_json(const Cell& cell) {
  json trays = json::array();
  for (const Tray& t : cell.trays) {
    json parts = json::array();
    for (const TrayPart& p : t.parts) parts.push_back({{"part", p.part}, {"pose", pose_json(p.T_TA)}});
    trays.push_back({{"name", t.name}, {"pose", pose_json(t.T_WT)}, {"pocket", vector_json(t.pocket)}, {"wall", t.wall},
                     {"floor", t.floor}, {"parts", parts}});
  }
  const GripperSpec& g = cell.gripper;
  const ScrewdriverSpec& s = cell.screwdriver;
  const ArmDescription& d = cell.arm;
  json arm = {{"base_pose", pose_json(d.T_W_B)}};
  switch (d.model) {
    case ArmDescription::Model::panda:
      arm["model"] = "panda";
      break;
    case ArmDescription::Model::dh:
      arm["model"] = "dh";
      arm["dh"] = dh_json(d.dh);
      arm["flange_d"] = d.flange_d;
      break;
    case ArmDescription::Model::urdf:
      arm["model"] = "urdf";
      arm["urdf"] = d.urdf.string();
      arm["base_link"] = d.base_link;
      arm["tip_link"] = d.tip_link;
      break;
  }
  const json root = {
      {"format", "asmplan.cell"},
      {"version", 1},
      {"unit", "mm"},
      {"table", {{"size", vector_json(cell.table.size)}, {"centre", vector_json(cell.table.centre)}}},
      {"fixture", {{"size", vector_json(cell.fixture.size)}, {"pose", pose_json(cell.fixture.T_WX)}}},
      {"trays", trays},
      {"gripper",
       {{"stroke", g.stroke},
        {"finger_width", g.finger_width},
        {"finger_thickness", g.finger_thickness},
        {"finger_length", g.finger_length},
        {"pad_length", g.pad_length},
        {"palm", vector_json(g.palm)}}},
      {"screwdriver",
       {{"bit_radius", s.bit_radius}, {"bit_length", s.bit_length}, {"body_radius", s.body_radius}, {"body_length", s.body_length}}},
      {"arm", arm}};
  return root.dump(2) + "\n";
}

}  // namespace asmplan::motion
