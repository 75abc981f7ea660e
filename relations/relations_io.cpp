#include "relations/relations_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <set>
#include <sstream>
#include <system_error>

#include "geometry/json_strict.hpp"
#include "geometry/readable_file.hpp"
#include "relations/part_graph.hpp"

namespace asmplan::relations {

using nlohmann::json;

namespace {

// SPEC 2: the task labels a part may carry.
constexpr std::array<std::string_view, 5> kLabels = {"screw", "bolt", "nut", "plate", "graspable"};

std::size_t words_for(std::size_t bits) { return (bits + 63) / 64; }

/// Validates one document; every message starts with the source name and the field path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw RelationsFormatError(source_ + ": " + field + " " + what);
  }

  const json& member(const json& object, const std::string& field, const std::string& key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(field.empty() ? key : field + "." + key, "is missing");
    return *it;
  }

  const json* optional_member(const json& object, const std::string& key) const {
    const auto it = object.find(key);
    return it == object.end() || it->is_null() ? nullptr : &*it;
  }

  void expect_object(const json& value, const std::string& field) const {
    if (!value.is_object()) fail(field, "must be an object");
  }

  /// An object whose keys are all in `known`: a misspelt optional field must not be silently
  /// dropped (issue 12).
  void expect_object(const json& value, const std::string& field, std::initializer_list<std::string_view> known) const {
    expect_object(value, field);
    for (const auto& item : value.items())
      if (std::find(known.begin(), known.end(), item.key()) == known.end())
        fail(field.empty() ? item.key() : field + "." + item.key(), "is not a field of this object (misspelt?)");
  }

  void expect_array(const json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "must be an array");
  }

  void expect_size(const json& value, const std::string& field, std::size_t size, const std::string& what) const {
    expect_array(value, field);
    if (value.size() != size)
      fail(field, "has " + std::to_string(value.size()) + " entries, expected " + std::to_string(size) + " (" + what + ")");
  }

  std::string string(const json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, "must be a string");
    return value.get<std::string>();
  }

  double number(const json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "must be a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(field, "must be finite");
    return x;
  }

  double non_negative(const json& value, const std::string& field) const {
    const double x = number(value, field);
    if (x < 0.0) fail(field, "must not be negative, got " + value.dump());
    return x;
  }

  long long integer(const json& value, const std::string& field) const {
    if (value.is_number_integer()) return value.get<long long>();
    if (value.is_number_float()) {
      const double x = value.get<double>();
      if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) return static_cast<long long>(x);
    }
    fail(field, "must be an integer, got " + value.dump());
  }

  int integer_in(const json& value, const std::string& field, long long low, long long high) const {
    const long long x = integer(value, field);
    if (x < low || x > high)
      fail(field, "must be in " + std::to_string(low) + ".." + std::to_string(high) + ", got " + std::to_string(x));
    return static_cast<int>(x);
  }

  /// JSON true/false only (a part's `base`: 1 reads as an index, not a flag).
  bool strict_boolean(const json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, "must be true or false, got " + value.dump());
    return value.get<bool>();
  }

  bool boolean(const json& value, const std::string& field) const {
    if (value.is_boolean()) return value.get<bool>();
    if (value.is_number_integer() && (value.get<long long>() == 0 || value.get<long long>() == 1))
      return value.get<long long>() == 1;
    fail(field, "must be true or false");
  }

  Eigen::Vector3d vec3(const json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 3) fail(field, "must be an array of 3 numbers");
    return {number(value[0], field + "[0]"), number(value[1], field + "[1]"), number(value[2], field + "[2]")};
  }

  /// An n x n matrix of integers in low..high.
  IntMatrix matrix(const json& value, const std::string& field, int n, int low, int high) const {
    if (!value.is_array()) fail(field, "must be an array of " + std::to_string(n) + " rows");
    if (static_cast<int>(value.size()) != n)
      fail(field, "has " + std::to_string(value.size()) + " rows, expected " + std::to_string(n) + " (one per part)");
    IntMatrix m(n, n);
    for (int i = 0; i < n; ++i) {
      const json& row = value[static_cast<std::size_t>(i)];
      const std::string row_field = field + "[" + std::to_string(i) + "]";
      if (!row.is_array() || static_cast<int>(row.size()) != n)
        fail(row_field, "must be a row of " + std::to_string(n) + " entries (one per part)");
      for (int k = 0; k < n; ++k)
        m(i, k) = integer_in(row[static_cast<std::size_t>(k)], row_field + "[" + std::to_string(k) + "]", low, high);
    }
    return m;
  }

  /// A bitmask of `bits` entries: a hex string (the mask as one hexadecimal number, bit b =
  /// entry b) or an array of `bits` 0/1 values.
  std::vector<std::uint64_t> mask(const json& value, const std::string& field, std::size_t bits,
                                  const std::string& what) const {
    std::vector<std::uint64_t> words(words_for(bits), 0);
    if (value.is_string()) {
      std::string text = value.get<std::string>();
      if (text.rfind("0x", 0) == 0 || text.rfind("0X", 0) == 0) text.erase(0, 2);
      if (text.empty()) fail(field, "must be a hexadecimal mask, got \"\"");
      for (std::size_t d = 0; d < text.size(); ++d) {
        const char c = text[text.size() - 1 - d];  // least significant digit last
        int digit = -1;
        if (c >= '0' && c <= '9') digit = c - '0';
        if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
        if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
        if (digit < 0) fail(field, "must be a hexadecimal mask, got \"" + value.get<std::string>() + "\"");
        for (std::size_t b = 0; b < 4; ++b) {
          if (((digit >> b) & 1) == 0) continue;
          const std::size_t bit = 4 * d + b;
          if (bit >= bits)
            fail(field, "sets bit " + std::to_string(bit) + " but there are only " + std::to_string(bits) + " " + what);
          words[bit / 64] |= std::uint64_t{1} << (bit % 64);
        }
      }
      return words;
    }
    if (!value.is_array()) fail(field, "must be a hexadecimal string or an array of 0/1");
    if (value.size() != bits)
      fail(field, "has " + std::to_string(value.size()) + " entries, expected " + std::to_string(bits) + " (" + what + ")");
    for (std::size_t b = 0; b < bits; ++b)
      if (integer_in(value[b], field + "[" + std::to_string(b) + "]", 0, 1) == 1)
        words[b / 64] |= std::uint64_t{1} << (b % 64);
    return words;
  }

 private:
  std::string source_;
};

std::string index_field(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

void read_header(const Reader& r, const json& doc, RelationSet& rs) {
  if (const json* format = r.optional_member(doc, "format")) {
    const std::string text = r.string(*format, "format");
    if (text != kRelationsFormat) r.fail("format", "is \"" + text + "\", expected \"" + kRelationsFormat + "\"");
  }
  if (const json* version = r.optional_member(doc, "version")) {
    const long long v = r.integer(*version, "version");
    if (v < kRelationsOldestVersion || v > kRelationsVersion)
      r.fail("version", "is " + std::to_string(v) + ", this reader understands versions " + std::to_string(kRelationsOldestVersion) +
                            " to " + std::to_string(kRelationsVersion));
  }
  if (const json* unit = r.optional_member(doc, "unit")) rs.unit = r.string(*unit, "unit");
  if (const json* tolerance = r.optional_member(doc, "tolerance")) rs.tolerance = r.non_negative(*tolerance, "tolerance");
  if (const json* derivation = r.optional_member(doc, "tolerance_derivation")) {
    const std::string field = "tolerance_derivation";
    r.expect_object(*derivation, field);
    ToleranceDerivation& d = rs.tolerance_derivation;
    d.source = r.string(r.member(*derivation, field, "source"), field + ".source");
    if (d.source != "default" && d.source != "option")
      r.fail(field + ".source", "is \"" + d.source + "\", expected \"default\" or \"option\"");
    if (d.source == "default") {
      d.fraction = r.non_negative(r.member(*derivation, field, "fraction"), field + ".fraction");
      d.diagonal = r.non_negative(r.member(*derivation, field, "diagonal"), field + ".diagonal");
    }
  }
  if (const json* method = r.optional_member(doc, "method")) {
    const std::string text = r.string(*method, "method");
    if (text == "table") rs.method = DocMethod::table;
    else if (text == "kinematic") rs.method = DocMethod::kinematic;
    else r.fail("method", "is \"" + text + "\", expected \"table\" or \"kinematic\"");
  }
  if (const json* frame = r.optional_member(doc, "frame")) {
    rs.frame = r.string(*frame, "frame");
    if (rs.frame != "contact" && rs.frame != "world") r.fail("frame", "is \"" + rs.frame + "\", expected \"contact\" or \"world\"");
  }
  if (const json* motions = r.optional_member(doc, "motions")) {
    r.expect_size(*motions, "motions", kMotionNames.size(), "the 12 elementary motions");
    for (std::size_t j = 0; j < kMotionNames.size(); ++j)
      if (r.string((*motions)[j], index_field("motions", j)) != kMotionNames[j])
        r.fail(index_field("motions", j), "must be \"" + std::string(kMotionNames[j]) + "\" (fixed order)");
  }
}

void read_parts(const Reader& r, const json& doc, RelationSet& rs) {
  const json& parts = r.member(doc, "", "parts");
  r.expect_array(parts, "parts");
  if (parts.empty()) r.fail("parts", "is empty");
  std::set<std::string> names;
  std::vector<std::string> bases;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string field = index_field("parts", i);
    const json& p = parts[i];
    r.expect_object(p, field, {"index", "name", "label", "base", "centroid", "volume"});
    PartInfo info;
    info.index = static_cast<int>(i);
    if (const json* index = r.optional_member(p, "index"))
      if (r.integer(*index, field + ".index") != static_cast<long long>(i))
        r.fail(field + ".index", "is " + index->dump() + ", expected " + std::to_string(i) + " (its position)");
    info.name = r.string(r.member(p, field, "name"), field + ".name");
    if (info.name.empty()) r.fail(field + ".name", "is empty");
    if (!names.insert(info.name).second) r.fail(field + ".name", "\"" + info.name + "\" is used by two parts");
    info.label = r.string(r.member(p, field, "label"), field + ".label");
    if (std::find(kLabels.begin(), kLabels.end(), info.label) == kLabels.end())
      r.fail(field + ".label", "of part \"" + info.name + "\" is \"" + info.label + "\", expected screw, bolt, nut, plate or graspable");
    if (const json* base = r.optional_member(p, "base")) info.base = r.strict_boolean(*base, field + ".base");
    if (info.base) bases.push_back("\"" + info.name + "\"");
    info.centroid = r.vec3(r.member(p, field, "centroid"), field + ".centroid");
    if (const json* volume = r.optional_member(p, "volume")) info.volume = r.non_negative(*volume, field + ".volume");
    rs.parts.push_back(std::move(info));
  }
  if (bases.empty()) r.fail("parts", "has no base part (set \"base\": true on exactly one part)");
  if (bases.size() > 1)
    r.fail("parts", "has " + std::to_string(bases.size()) + " base parts (" + bases[0] + ", " + bases[1] + (bases.size() > 2 ? ", ..." : "") +
                        "), expected exactly one");
}

/// 12 named matrices (object keyed by motion name) or an array of 12 in kMotionNames order.
void read_free_motion(const Reader& r, const json& value, RelationSet& rs) {
  const int n = rs.size();
  const std::string field = "matrices.free_motion";
  if (value.is_object()) {
    for (std::size_t j = 0; j < kMotionNames.size(); ++j) {
      const std::string name(kMotionNames[j]);
      rs.free_motion[j] = r.matrix(r.member(value, field, name), field + "." + name, n, 0, 1);
    }
    for (const auto& item : value.items())
      if (std::find(kMotionNames.begin(), kMotionNames.end(), item.key()) == kMotionNames.end())
        r.fail(field + "." + item.key(), "is not one of the 12 elementary motions");
    return;
  }
  r.expect_size(value, field, kMotionNames.size(), "one matrix per elementary motion");
  for (std::size_t j = 0; j < kMotionNames.size(); ++j)
    rs.free_motion[j] = r.matrix(value[j], index_field(field, j), n, 0, 1);
}

void read_matrices(const Reader& r, const json& doc, RelationSet& rs) {
  const int n = rs.size();
  const json& matrices = r.member(doc, "", "matrices");
  r.expect_object(matrices, "matrices", {"contact", "free", "doc", "doc_table", "doc_kinematic", "free_motion"});
  rs.contact = r.matrix(r.member(matrices, "matrices", "contact"), "matrices.contact", n, 0, 1);
  rs.free = r.matrix(r.member(matrices, "matrices", "free"), "matrices.free", n, 0, 1);
  rs.doc = r.matrix(r.member(matrices, "matrices", "doc"), "matrices.doc", n, 0, 12);
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k)
      if (rs.contact(i, k) != rs.contact(k, i))
        r.fail("matrices.contact", "is not symmetric: [" + std::to_string(i) + "][" + std::to_string(k) + "] = " +
                                       std::to_string(rs.contact(i, k)) + " but [" + std::to_string(k) + "][" +
                                       std::to_string(i) + "] = " + std::to_string(rs.contact(k, i)));
  if (const json* m = r.optional_member(matrices, "doc_table")) rs.doc_table = r.matrix(*m, "matrices.doc_table", n, 0, 12);
  if (const json* m = r.optional_member(matrices, "doc_kinematic"))
    rs.doc_kinematic = r.matrix(*m, "matrices.doc_kinematic", n, 0, 12);
  if (const json* m = r.optional_member(matrices, "free_motion")) read_free_motion(r, *m, rs);

  // Derived when missing (docs/formats.md): the main matrix is the one its method names, and the
  // kinematic DoC is 12 minus the free elementary motions where parts touch (SPEC 3.1).
  if (rs.doc_table.size() == 0 && rs.method == DocMethod::table) rs.doc_table = rs.doc;
  if (rs.doc_kinematic.size() == 0 && rs.method == DocMethod::kinematic) rs.doc_kinematic = rs.doc;
  if (rs.doc_kinematic.size() == 0 && rs.free_motion[0].size() != 0) {
    rs.doc_kinematic = IntMatrix::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) {
        if (i == k || rs.contact(i, k) == 0) continue;
        int free_count = 0;
        for (const auto& m : rs.free_motion) free_count += m(i, k);
        rs.doc_kinematic(i, k) = 12 - free_count;
      }
  }
}

Patch read_patch(const Reader& r, const json& p, const std::string& field) {
  r.expect_object(p, field, {"kind", "area", "normal", "points", "axis_point", "axis", "radius", "axis_min", "axis_max",
                             "moving_is_shaft", "angular_extent", "thread", "thread_extent"});
  Patch patch;
  const std::string kind = r.string(r.member(p, field, "kind"), field + ".kind");
  if (kind == "plane") patch.kind = Patch::Kind::plane;
  else if (kind == "cylinder") patch.kind = Patch::Kind::cylinder;
  else r.fail(field + ".kind", "is \"" + kind + "\", expected \"plane\" or \"cylinder\"");
  if (const json* points = r.optional_member(p, "points")) {
    r.expect_array(*points, field + ".points");
    for (std::size_t i = 0; i < points->size(); ++i) patch.points.push_back(r.vec3((*points)[i], index_field(field + ".points", i)));
  }
  if (const json* normal = r.optional_member(p, "normal")) patch.normal = r.vec3(*normal, field + ".normal");
  if (const json* area = r.optional_member(p, "area")) patch.area = r.non_negative(*area, field + ".area");
  if (patch.kind == Patch::Kind::cylinder) {
    patch.axis_point = r.vec3(r.member(p, field, "axis_point"), field + ".axis_point");
    patch.axis = r.vec3(r.member(p, field, "axis"), field + ".axis");
    patch.radius = r.non_negative(r.member(p, field, "radius"), field + ".radius");
    patch.axis_min = r.number(r.member(p, field, "axis_min"), field + ".axis_min");
    patch.axis_max = r.number(r.member(p, field, "axis_max"), field + ".axis_max");
    patch.moving_is_shaft = r.boolean(r.member(p, field, "moving_is_shaft"), field + ".moving_is_shaft");
    patch.angular_extent = r.non_negative(r.member(p, field, "angular_extent"), field + ".angular_extent");
    if (const json* thread = r.optional_member(p, "thread")) patch.thread = r.boolean(*thread, field + ".thread");
    if (patch.thread) {
      const json& extent = r.member(p, field, "thread_extent");
      r.expect_size(extent, field + ".thread_extent", 2, "min and max along the axis");
      patch.thread_min = r.number(extent[0], field + ".thread_extent");
      patch.thread_max = r.number(extent[1], field + ".thread_extent");
    }
  }
  return patch;
}

void read_contacts(const Reader& r, const json& doc, RelationSet& rs) {
  const json* contacts = r.optional_member(doc, "contacts");
  if (contacts == nullptr) return;
  r.expect_array(*contacts, "contacts");
  const int n = rs.size();
  for (std::size_t c = 0; c < contacts->size(); ++c) {
    const std::string field = index_field("contacts", c);
    const json& e = (*contacts)[c];
    r.expect_object(e, field, {"reference", "moving", "category", "doc_table", "doc_kinematic", "area", "frame", "free_motion", "patches",
                        "interference_depth"});
    Contact contact;
    contact.reference = r.integer_in(r.member(e, field, "reference"), field + ".reference", 0, n - 1);
    contact.moving = r.integer_in(r.member(e, field, "moving"), field + ".moving", 0, n - 1);
    if (contact.reference == contact.moving) r.fail(field, "has the same part as reference and moving");
    if (rs.contact(contact.reference, contact.moving) == 0)
      r.fail(field, "is a contact between \"" + rs.parts[static_cast<std::size_t>(contact.reference)].name + "\" and \"" +
                        rs.parts[static_cast<std::size_t>(contact.moving)].name + "\" but matrices.contact says they do not touch");
    const std::string category = r.string(r.member(e, field, "category"), field + ".category");
    const auto parsed = parse_category(category);
    if (!parsed || *parsed == Category::none) r.fail(field + ".category", "\"" + category + "\" is not a contact category");
    contact.category = *parsed;
    contact.doc_table = r.integer_in(r.member(e, field, "doc_table"), field + ".doc_table", 0, 12);
    contact.doc_kinematic = r.integer_in(r.member(e, field, "doc_kinematic"), field + ".doc_kinematic", 0, 12);
    if (const json* area = r.optional_member(e, "area")) contact.area = r.non_negative(*area, field + ".area");
    if (const json* frame = r.optional_member(e, "frame")) {
      r.expect_object(*frame, field + ".frame", {"origin", "axes"});
      contact.frame.origin = r.vec3(r.member(*frame, field + ".frame", "origin"), field + ".frame.origin");
      const json& axes = r.member(*frame, field + ".frame", "axes");
      r.expect_size(axes, field + ".frame.axes", 3, "x, y and z axis");
      for (int a = 0; a < 3; ++a)
        contact.frame.axes.col(a) = r.vec3(axes[static_cast<std::size_t>(a)], index_field(field + ".frame.axes", static_cast<std::size_t>(a)));
    }
    if (const json* free_motion = r.optional_member(e, "free_motion")) {
      r.expect_size(*free_motion, field + ".free_motion", 12, "one per elementary motion");
      for (std::size_t j = 0; j < 12; ++j) contact.free_motion[j] = r.boolean((*free_motion)[j], index_field(field + ".free_motion", j));
    }
    if (const json* depth = r.optional_member(e, "interference_depth"))
      contact.interference_depth = r.non_negative(*depth, field + ".interference_depth");
    if (const json* patches = r.optional_member(e, "patches")) {
      r.expect_array(*patches, field + ".patches");
      for (std::size_t p = 0; p < patches->size(); ++p)
        contact.patches.push_back(read_patch(r, (*patches)[p], index_field(field + ".patches", p)));
    }
    rs.contacts.push_back(std::move(contact));
  }
}

/// One entry per part, ordered by part index; the base (which never moves) may be left out.
void read_removal(const Reader& r, const json& doc, RelationSet& rs) {
  const json* removal = r.optional_member(doc, "removal");
  if (removal == nullptr) return;
  r.expect_array(*removal, "removal");
  const int n = rs.size();
  std::vector<std::optional<Removal>> by_part(static_cast<std::size_t>(n));
  for (std::size_t e = 0; e < removal->size(); ++e) {
    const std::string field = index_field("removal", e);
    const json& entry = (*removal)[e];
    r.expect_object(entry, field, {"part", "directions", "free_mask"});
    Removal out;
    out.part = r.integer_in(r.member(entry, field, "part"), field + ".part", 0, n - 1);
    if (by_part[static_cast<std::size_t>(out.part)]) r.fail(field + ".part", "repeats part " + std::to_string(out.part));
    const json& directions = r.member(entry, field, "directions");
    r.expect_array(directions, field + ".directions");
    for (std::size_t d = 0; d < directions.size(); ++d) {
      const Eigen::Vector3d v = r.vec3(directions[d], index_field(field + ".directions", d));
      if (v.norm() < 1e-12) r.fail(index_field(field + ".directions", d), "is the zero vector");
      // A unit vector as written is kept bit for bit, so that writing and reading back is exact
      // (normalising twice can move the last bit).
      out.directions.push_back(std::abs(v.norm() - 1.0) < 1e-12 ? v : v.normalized());
    }
    const std::size_t bits = out.directions.size();
    const json& masks = r.member(entry, field, "free_mask");
    r.expect_size(masks, field + ".free_mask", static_cast<std::size_t>(n), "one mask per part");
    for (int i = 0; i < n; ++i) {
      auto words = r.mask(masks[static_cast<std::size_t>(i)], index_field(field + ".free_mask", static_cast<std::size_t>(i)), bits,
                          "directions");
      if (i == out.part)  // the part itself: all ones by convention (relation_set.hpp)
        for (std::size_t b = 0; b < bits; ++b) words[b / 64] |= std::uint64_t{1} << (b % 64);
      out.free_mask.push_back(std::move(words));
    }
    by_part[static_cast<std::size_t>(out.part)] = std::move(out);
  }
  const int base = rs.base_index();
  for (int k = 0; k < n; ++k) {
    auto& entry = by_part[static_cast<std::size_t>(k)];
    if (!entry) {
      if (k != base) r.fail("removal", "has no entry for part \"" + rs.parts[static_cast<std::size_t>(k)].name + "\"");
      entry = Removal{k, {}, std::vector<std::vector<std::uint64_t>>(static_cast<std::size_t>(n))};
    }
    rs.removal.push_back(std::move(*entry));
  }
}

/// motion.set_details: one entry per motion set of `sets` (which must be given), docs/formats.md.
void read_set_details(const Reader& r, const json& details, MotionData& data) {
  if (data.set_masks.empty()) r.fail("motion.set_details", "is given without motion.sets");
  r.expect_size(details, "motion.set_details", data.set_masks.size(), "one list per part");
  for (std::size_t k = 0; k < data.set_masks.size(); ++k) {
    const std::string field = index_field("motion.set_details", k);
    r.expect_size(details[k], field, data.set_masks[k].size(), "one entry per motion set of motion.sets");
    std::vector<MotionData::SetDetail> list;
    for (std::size_t s = 0; s < details[k].size(); ++s) {
      const std::string sf = index_field(field, s);
      const json& e = details[k][s];
      r.expect_object(e, sf, {"placement", "tool", "grasp", "policy", "pick_policy", "transport_policy", "insertion"});
      MotionData::SetDetail d;
      d.placement = r.integer_in(r.member(e, sf, "placement"), sf + ".placement", 0, 1 << 20);
      d.tool = r.string(r.member(e, sf, "tool"), sf + ".tool");
      if (d.tool != "gripper" && d.tool != "screwdriver") r.fail(sf + ".tool", "must be \"gripper\" or \"screwdriver\"");
      const json& grasp = r.member(e, sf, "grasp");
      r.expect_object(grasp, sf + ".grasp", {"translation", "quaternion"});
      d.grasp_translation = r.vec3(r.member(grasp, sf + ".grasp", "translation"), sf + ".grasp.translation");
      const json& q = r.member(grasp, sf + ".grasp", "quaternion");
      r.expect_size(q, sf + ".grasp.quaternion", 4, "w, x, y, z");
      for (Eigen::Index c = 0; c < 4; ++c)
        d.grasp_quaternion[c] = r.number(q[static_cast<std::size_t>(c)], index_field(sf + ".grasp.quaternion", static_cast<std::size_t>(c)));
      if (std::abs(d.grasp_quaternion.norm() - 1.0) > 1e-6) r.fail(sf + ".grasp.quaternion", "must have unit length");
      const json& policy = r.member(e, sf, "policy");
      if (!policy.is_null()) d.policy = r.string(policy, sf + ".policy");
      for (const auto& [key, file] : {std::pair{"pick_policy", &d.pick_policy}, std::pair{"transport_policy", &d.transport_policy}})
        if (const json* given = r.optional_member(e, key)) *file = r.string(*given, sf + "." + key);
      if (const json* given = r.optional_member(e, "insertion")) {
        d.insertion = r.vec3(*given, sf + ".insertion");
        if (std::abs(d.insertion->norm() - 1.0) > 1e-6) r.fail(sf + ".insertion", "must have unit length");
      }
      list.push_back(std::move(d));
    }
    data.set_details.push_back(std::move(list));
  }
}

void read_motion(const Reader& r, const json& doc, RelationSet& rs) {
  const json* motion = r.optional_member(doc, "motion");
  if (motion == nullptr) return;
  r.expect_object(*motion, "motion", {"feasible", "sets", "uncertainty", "set_details", "reasons"});
  const int n = rs.size();
  const auto parts = static_cast<std::size_t>(n);
  MotionData data;
  if (const json* feasible = r.optional_member(*motion, "feasible")) data.feasible = r.matrix(*feasible, "motion.feasible", n, 0, 1);
  if (const json* sets = r.optional_member(*motion, "sets")) {
    r.expect_size(*sets, "motion.sets", parts, "one list of motion sets per part");
    for (std::size_t k = 0; k < parts; ++k) {
      const std::string field = index_field("motion.sets", k);
      r.expect_array((*sets)[k], field);
      std::vector<PartMask> masks;
      for (std::size_t s = 0; s < (*sets)[k].size(); ++s)
        masks.push_back(r.mask((*sets)[k][s], index_field(field, s), parts, "parts"));
      data.set_masks.push_back(std::move(masks));
    }
  }
  if (const json* uncertainty = r.optional_member(*motion, "uncertainty")) {
    r.expect_size(*uncertainty, "motion.uncertainty", parts, "one entry per part");
    for (std::size_t k = 0; k < parts; ++k) {
      const std::string field = index_field("motion.uncertainty", k);
      const json& e = (*uncertainty)[k];
      r.expect_object(e, field, {"pick", "transport", "assembly"});
      MotionData::Scores scores;
      scores.pick = r.non_negative(r.member(e, field, "pick"), field + ".pick");
      scores.transport = r.non_negative(r.member(e, field, "transport"), field + ".transport");
      const json& assembly = r.member(e, field, "assembly");
      r.expect_array(assembly, field + ".assembly");
      for (std::size_t a = 0; a < assembly.size(); ++a) {
        const std::string af = index_field(field + ".assembly", a);
        r.expect_object(assembly[a], af, {"with", "score", "transport"});
        MotionData::AssemblyScore score;
        score.with = r.mask(r.member(assembly[a], af, "with"), af + ".with", parts, "parts");
        if ((score.with[k / 64] >> (k % 64)) & 1U) r.fail(af + ".with", "contains the part itself");
        score.score = r.non_negative(r.member(assembly[a], af, "score"), af + ".score");
        if (const json* transport = r.optional_member(assembly[a], "transport"))
          score.transport = r.non_negative(*transport, af + ".transport");
        scores.assembly.push_back(std::move(score));
      }
      data.uncertainty.push_back(std::move(scores));
    }
  }
  if (const json* details = r.optional_member(*motion, "set_details")) read_set_details(r, *details, data);
  if (const json* reasons = r.optional_member(*motion, "reasons")) {
    r.expect_size(*reasons, "motion.reasons", parts, "one entry per part");
    for (std::size_t k = 0; k < parts; ++k) data.reasons.push_back(r.string((*reasons)[k], index_field("motion.reasons", k)));
  }
  rs.motion = std::move(data);
}

void read_findings(const Reader& r, const json& doc, RelationSet& rs) {
  const json* findings = r.optional_member(doc, "findings");
  if (findings == nullptr) return;
  r.expect_array(*findings, "findings");
  for (std::size_t f = 0; f < findings->size(); ++f) {
    const std::string field = index_field("findings", f);
    r.expect_object((*findings)[f], field, {"kind", "message"});
    rs.findings.push_back({r.string(r.member((*findings)[f], field, "kind"), field + ".kind"),
                           r.string(r.member((*findings)[f], field, "message"), field + ".message")});
  }
}

json vec3_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json matrix_json(const IntMatrix& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(std::move(row));
  }
  return rows;
}

json patch_json(const Patch& p) {
  json out = {{"kind", p.kind == Patch::Kind::plane ? "plane" : "cylinder"}, {"area", p.area}, {"normal", vec3_json(p.normal)}};
  json points = json::array();
  for (const auto& q : p.points) points.push_back(vec3_json(q));
  out["points"] = std::move(points);
  if (p.kind == Patch::Kind::cylinder) {
    out["axis_point"] = vec3_json(p.axis_point);
    out["axis"] = vec3_json(p.axis);
    out["radius"] = p.radius;
    out["axis_min"] = p.axis_min;
    out["axis_max"] = p.axis_max;
    out["moving_is_shaft"] = p.moving_is_shaft;
    out["angular_extent"] = p.angular_extent;
    if (p.thread) {
      out["thread"] = true;
      out["thread_extent"] = {p.thread_min, p.thread_max};
    }
  }
  return out;
}

json contact_json(const Contact& c) {
  json free_motion = json::array();
  for (bool f : c.free_motion) free_motion.push_back(f ? 1 : 0);
  json patches = json::array();
  for (const auto& p : c.patches) patches.push_back(patch_json(p));
  json out = {{"reference", c.reference},
          {"moving", c.moving},
          {"category", to_string(c.category)},
          {"doc_table", c.doc_table},
          {"doc_kinematic", c.doc_kinematic},
          {"area", c.area},
          {"frame", {{"origin", vec3_json(c.frame.origin)},
                     {"axes", json::array({vec3_json(c.frame.axes.col(0)), vec3_json(c.frame.axes.col(1)),
                                           vec3_json(c.frame.axes.col(2))})}}},
          {"free_motion", std::move(free_motion)},
          {"patches", std::move(patches)}};
  if (c.interference_depth > 0.0) out["interference_depth"] = c.interference_depth;
  return out;
}

json file_or_null(const std::string& file) { return file.empty() ? json(nullptr) : json(file); }

json motion_json(const MotionData& m, std::size_t parts) {
  json out = json::object();
  if (m.feasible.size() != 0) out["feasible"] = matrix_json(m.feasible);
  if (!m.set_masks.empty()) {
    json sets = json::array();
    for (const auto& part_sets : m.set_masks) {
      json list = json::array();
      for (const auto& mask : part_sets) list.push_back(mask_to_hex(mask, parts));
      sets.push_back(std::move(list));
    }
    out["sets"] = std::move(sets);
  }
  if (!m.uncertainty.empty()) {
    json scores = json::array();
    for (const auto& s : m.uncertainty) {
      json assembly = json::array();
      for (const auto& a : s.assembly) {
        json entry = {{"with", mask_to_hex(a.with, parts)}, {"score", a.score}};
        if (a.transport) entry["transport"] = *a.transport;
        assembly.push_back(std::move(entry));
      }
      scores.push_back({{"pick", s.pick}, {"transport", s.transport}, {"assembly", std::move(assembly)}});
    }
    out["uncertainty"] = std::move(scores);
  }
  if (!m.set_details.empty()) {
    json details = json::array();
    for (const auto& part_details : m.set_details) {
      json list = json::array();
      for (const auto& d : part_details) {
        json entry = {{"placement", d.placement},
                      {"tool", d.tool},
                      {"grasp", {{"translation", vec3_json(d.grasp_translation)},
                                 {"quaternion", json::array({d.grasp_quaternion[0], d.grasp_quaternion[1],
                                                             d.grasp_quaternion[2], d.grasp_quaternion[3]})}}},
                      {"policy", file_or_null(d.policy)},
                      {"pick_policy", file_or_null(d.pick_policy)},
                      {"transport_policy", file_or_null(d.transport_policy)}};
        if (d.insertion) entry["insertion"] = vec3_json(*d.insertion);
        list.push_back(std::move(entry));
      }
      details.push_back(std::move(list));
    }
    out["set_details"] = std::move(details);
  }
  if (!m.reasons.empty()) out["reasons"] = m.reasons;
  return out;
}

std::string dot_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string mask_to_hex(const std::vector<std::uint64_t>& words, std::size_t bits) {
  const std::size_t digits = std::max<std::size_t>(1, (bits + 3) / 4);
  std::string out(digits, '0');
  for (std::size_t d = 0; d < digits; ++d) {
    const std::size_t bit = 4 * d;
    const std::uint64_t word = bit / 64 < words.size() ? words[bit / 64] : 0;
    const auto digit = static_cast<unsigned>((word >> (bit % 64)) & 0xFU);
    out[digits - 1 - d] = "0123456789abcdef"[digit];
  }
  return out;
}

RelationSet relations_from_json(const json& document, const std::string& source_name) {
  const Reader r(source_name);
  if (!document.is_object()) r.fail("(document)", "must be a JSON object");
  r.expect_object(document, "", {"format", "version", "tool_version", "unit", "tolerance", "method", "frame", "parts", "motions",
                                  "matrices", "contacts", "removal", "motion", "findings", "tolerance_derivation"});
  RelationSet rs;
  read_header(r, document, rs);
  read_parts(r, document, rs);
  read_matrices(r, document, rs);
  read_contacts(r, document, rs);
  read_removal(r, document, rs);
  read_motion(r, document, rs);
  read_findings(r, document, rs);
  return rs;
}

RelationSet read_relations(const std::filesystem::path& path) {
  if (const std::string reason = unreadable_file_reason(path); !reason.empty()) throw RelationsFormatError(path.string() + ": " + reason);
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json document;
  try {
    StrictJson parsed = parse_json_strict(text);
    if (!parsed.duplicate.empty())
      throw RelationsFormatError(path.string() + ": " + parsed.duplicate + " is given twice (a JSON object keeps one value per key)");
    document = std::move(parsed.document);
  } catch (const json::exception& e) {  // parse errors, and numbers beyond double (1e400)
    throw RelationsFormatError(path.string() + ": malformed JSON: " + json_error_text(e));
  }
  return relations_from_json(document, path.string());
}

json to_json(const RelationSet& rs) {
  const auto n = static_cast<std::size_t>(rs.size());
  json doc;
  doc["format"] = kRelationsFormat;
  doc["version"] = kRelationsVersion;
  doc["tool_version"] = ASMPLAN_VERSION;
  doc["unit"] = rs.unit;
  doc["tolerance"] = rs.tolerance;
  if (!rs.tolerance_derivation.source.empty()) {
    json derivation = {{"source", rs.tolerance_derivation.source}};
    if (rs.tolerance_derivation.source == "default") {
      derivation["fraction"] = rs.tolerance_derivation.fraction;
      derivation["diagonal"] = rs.tolerance_derivation.diagonal;
    }
    doc["tolerance_derivation"] = std::move(derivation);
  }
  doc["method"] = rs.method == DocMethod::table ? "table" : "kinematic";
  doc["frame"] = rs.frame;
  json parts = json::array();
  for (const auto& p : rs.parts)
    parts.push_back({{"index", p.index}, {"name", p.name}, {"label", p.label}, {"base", p.base},
                     {"centroid", vec3_json(p.centroid)}, {"volume", p.volume}});
  doc["parts"] = std::move(parts);
  doc["motions"] = json::array();
  for (auto name : kMotionNames) doc["motions"].push_back(std::string(name));

  json matrices = {{"contact", matrix_json(rs.contact)}, {"free", matrix_json(rs.free)}, {"doc", matrix_json(rs.doc)}};
  if (rs.doc_table.size() != 0) matrices["doc_table"] = matrix_json(rs.doc_table);
  if (rs.doc_kinematic.size() != 0) matrices["doc_kinematic"] = matrix_json(rs.doc_kinematic);
  if (rs.free_motion[0].size() != 0) {
    json free_motion = json::object();
    for (std::size_t j = 0; j < kMotionNames.size(); ++j) free_motion[std::string(kMotionNames[j])] = matrix_json(rs.free_motion[j]);
    matrices["free_motion"] = std::move(free_motion);
  }
  doc["matrices"] = std::move(matrices);

  doc["contacts"] = json::array();
  for (const auto& c : rs.contacts) doc["contacts"].push_back(contact_json(c));
  if (!rs.removal.empty()) {
    json removal = json::array();
    for (const auto& r : rs.removal) {
      json directions = json::array();
      for (const auto& d : r.directions) directions.push_back(vec3_json(d));
      json masks = json::array();
      for (const auto& m : r.free_mask) masks.push_back(mask_to_hex(m, r.directions.size()));
      removal.push_back({{"part", r.part}, {"directions", std::move(directions)}, {"free_mask", std::move(masks)}});
    }
    doc["removal"] = std::move(removal);
  }
  if (rs.motion) doc["motion"] = motion_json(*rs.motion, n);
  doc["findings"] = json::array();
  for (const auto& f : rs.findings) doc["findings"].push_back({{"kind", f.kind}, {"message", f.message}});
  return doc;
}

std::string relations_csv(const IntMatrix& matrix, const std::vector<PartInfo>& parts) {
  std::ostringstream out;
  for (const auto& p : parts) out << ',' << csv_field(p.name);
  out << '\n';
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    out << csv_field(parts[static_cast<std::size_t>(i)].name);
    for (Eigen::Index k = 0; k < matrix.cols(); ++k) out << ',' << matrix(i, k);
    out << '\n';
  }
  return out.str();
}

namespace {

std::vector<std::pair<std::string, const IntMatrix*>> named_matrices(const RelationSet& rs) {
  std::vector<std::pair<std::string, const IntMatrix*>> named = {
      {"contact", &rs.contact}, {"free", &rs.free}, {"doc", &rs.doc}, {"doc_table", &rs.doc_table}, {"doc_kinematic", &rs.doc_kinematic}};
  for (std::size_t j = 0; j < kMotionNames.size(); ++j) named.emplace_back("free_" + std::string(kMotionNames[j]), &rs.free_motion[j]);
  return named;
}

}  // namespace

std::vector<std::string> relations_csv_names() {
  static const RelationSet empty;  // a named object: GCC 12 misreads a temporary's strings as uninitialised
  std::vector<std::string> names;
  for (const auto& [name, m] : named_matrices(empty)) names.push_back(name + ".csv");
  return names;
}

std::vector<std::pair<std::string, std::string>> relations_csv_files(const RelationSet& rs) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& [name, m] : named_matrices(rs))
    if (m->size() != 0) files.emplace_back(name + ".csv", relations_csv(*m, rs.parts));
  return files;
}

std::string part_graph_dot(const RelationSet& rs) {
  const PartGraph graph = build_part_graph(rs);
  std::ostringstream out;
  out << "graph parts {\n  node [shape=box];\n";
  for (auto v : boost::make_iterator_range(boost::vertices(graph))) {
    const VertexProps& p = graph[v];
    out << "  " << p.index << " [label=\"" << dot_escape(p.name) << "\\n" << dot_escape(p.label) << '"' << (rs.parts[v].base ? ", style=bold" : "")
        << "];\n";
  }
  for (auto e : boost::make_iterator_range(boost::edges(graph))) {
    const EdgeProps& c = graph[e];
    out << "  " << boost::source(e, graph) << " -- " << boost::target(e, graph) << " [label="
        << '"' << to_string(c.category) << ' ' << c.doc_table << '/' << c.doc_kinematic
        << (c.interference_depth > 0.0 ? " interfering\", style=dashed, color=red];\n" : "\"];\n");
  }
  out << "}\n";
  return out.str();
}

}  // namespace asmplan::relations
