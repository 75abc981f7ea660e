#include "geometry/mesh_structure.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace asmplan::geometry {

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

/// Whitespace-separated tokens of `text`, one at a time, never copying.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}
  /// The next token, or "" at the end.
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

/// A whole token as an unsigned integer (no sign, no exponent: "1e9" is not a count).
std::optional<std::uint64_t> to_count(std::string_view token) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

/// A whole token as a signed integer (face indices; "-1" is read, then rejected as an index).
std::optional<std::int64_t> to_integer(std::string_view token) {
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

std::string index_problem(const std::string& where, std::int64_t index, std::uint64_t vertices) {
  return where + " uses vertex index " + std::to_string(index) + " but only " + std::to_string(vertices) +
         " vertices are declared";
}

/// What is wrong with the text `item` as a vertex index of face `face` of a `format` (PLY, OFF)
/// file of `vertices` vertices: not an integer, or out of range; nullopt when it is a valid index.
std::optional<std::string> index_text_problem(std::string_view format, std::uint64_t face, std::string_view item,
                                              std::uint64_t vertices) {
  const auto index = to_integer(item);
  if (!index)
    return std::string(format) + " face " + std::to_string(face) + ": vertex index '" + std::string(item) + "' is not an integer";
  if (*index < 0 || static_cast<std::uint64_t>(*index) >= vertices)
    return index_problem(std::string(format) + " face " + std::to_string(face), *index, vertices);
  return std::nullopt;
}

// ---- PLY (Greg Turk's format, as http://paulbourke.net/dataformats/ply/ describes it) ----

struct PlyProperty {
  std::string name;
  bool list = false;
  int count_bytes = 0;  ///< lists: size of the count type
  int value_bytes = 0;  ///< size of the (item) type
  bool count_signed = false, value_signed = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyEncoding { ascii, little, big };

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  ///< offset of the first byte after end_header's line
};

/// Size in bytes and signedness of a PLY scalar type; 0 when unknown.
std::pair<int, bool> ply_type(std::string_view type) {
  if (type == "char" || type == "int8") return {1, true};
  if (type == "uchar" || type == "uint8") return {1, false};
  if (type == "short" || type == "int16") return {2, true};
  if (type == "ushort" || type == "uint16") return {2, false};
  if (type == "int" || type == "int32") return {4, true};
  if (type == "uint" || type == "uint32") return {4, false};
  if (type == "float" || type == "float32") return {4, true};
  if (type == "double" || type == "float64") return {8, true};
  return {0, false};
}

/// Parses the header; a problem phrase on failure.
std::optional<std::string> parse_ply_header(std::string_view content, PlyHeader& header) {
  std::size_t pos = 0;
  bool first = true;
  while (pos < content.size()) {
    const std::size_t newline = content.find('\n', pos);
    if (newline == std::string_view::npos) break;
    Tokens line(content.substr(pos, newline - pos));
    pos = newline + 1;
    const std::string_view keyword = line.next();
    if (first) {
      if (keyword != "ply") return "PLY file does not start with a 'ply' line";
      first = false;
      continue;
    }
    if (keyword == "end_header") {
      header.body = pos;
      return std::nullopt;
    }
    if (keyword == "format") {
      const std::string_view encoding = line.next();
      if (encoding == "ascii") header.encoding = PlyEncoding::ascii;
      else if (encoding == "binary_little_endian") header.encoding = PlyEncoding::little;
      else if (encoding == "binary_big_endian") header.encoding = PlyEncoding::big;
      else return "PLY header: unknown format '" + std::string(encoding) + "'";
    } else if (keyword == "element") {
      PlyElement element;
      element.name = std::string(line.next());
      const std::string_view count = line.next();
      const auto value = to_count(count);
      if (!value) return "PLY header: element '" + element.name + "' has count '" + std::string(count) + "', not a whole number";
      element.count = *value;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) return "PLY header: property before any element";
      PlyProperty property;
      std::string_view type = line.next();
      if (type == "list") {
        property.list = true;
        const std::string_view count_type = line.next();
        std::tie(property.count_bytes, property.count_signed) = ply_type(count_type);
        if (property.count_bytes == 0 || count_type == "float" || count_type == "float32" || count_type == "double" ||
            count_type == "float64")
          return "PLY header: list count type '" + std::string(count_type) + "' is not an integer type";
        type = line.next();
      }
      std::tie(property.value_bytes, property.value_signed) = ply_type(type);
      if (property.value_bytes == 0) return "PLY header: unknown property type '" + std::string(type) + "'";
      property.name = std::string(line.next());
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      // A line this check would skip may mean something else to assimp, which then reads the body
      // with another layout than the one checked (found by fuzz_mesh_reader: an abort).
      return "PLY header: unknown line starting '" + std::string(keyword.substr(0, 32)) + "'";
    }
  }
  return "PLY header has no end_header line";
}

std::string declared_phrase(const PlyElement& element, std::uint64_t present) {
  return "PLY header declares " + std::to_string(element.count) + " '" + element.name + "' elements but the file holds only " +
         std::to_string(present);
}

bool is_face_list(const PlyElement& element, const PlyProperty& property) {
  return element.name == "face" && property.list && (property.name == "vertex_indices" || property.name == "vertex_index");
}

/// Reads binary scalars of either byte order out of the body.
class BinaryBody {
 public:
  BinaryBody(std::string_view bytes, bool big) : bytes_(bytes), big_(big) {}
  [[nodiscard]] bool has(std::uint64_t count) const { return count <= bytes_.size() - pos_; }
  void skip(std::uint64_t count) { pos_ += static_cast<std::size_t>(count); }
  /// An integer of `size` bytes (call only when has(size)).
  std::int64_t integer(int size, bool is_signed) {
    std::uint64_t raw = 0;
    for (int b = 0; b < size; ++b) {
      const auto byte = static_cast<unsigned char>(bytes_[pos_ + static_cast<std::size_t>(big_ ? b : size - 1 - b)]);
      raw = (raw << 8) | byte;
    }
    pos_ += static_cast<std::size_t>(size);
    if (is_signed && size < 8 && (raw >> (8 * size - 1)) != 0) raw |= ~std::uint64_t{0} << (8 * size);  // sign-extend
    return static_cast<std::int64_t>(raw);
  }

 private:
  std::string_view bytes_;
  bool big_;
  std::size_t pos_ = 0;
};

std::uint64_t vertex_count(const PlyHeader& header) {
  for (const PlyElement& element : header.elements)
    if (element.name == "vertex") return element.count;
  return 0;
}

std::optional<std::string> check_ply_ascii(const PlyHeader& header, std::string_view body) {
  Tokens tokens(body);
  const std::uint64_t vertices = vertex_count(header);
  for (const PlyElement& element : header.elements) {
    for (std::uint64_t e = 0; e < element.count; ++e) {
      for (const PlyProperty& property : element.properties) {
        const std::string_view first = tokens.next();
        if (first.empty()) return declared_phrase(element, e);
        if (!property.list) continue;
        const auto length = to_count(first);
        if (!length) return "PLY " + element.name + " " + std::to_string(e) + ": list length '" + std::string(first) + "' is not a count";
        for (std::uint64_t i = 0; i < *length; ++i) {
          const std::string_view item = tokens.next();
          if (item.empty()) return declared_phrase(element, e);
          if (!is_face_list(element, property)) continue;
          if (auto problem = index_text_problem("PLY", e, item, vertices)) return problem;
        }
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_ply_binary(const PlyHeader& header, std::string_view body) {
  BinaryBody bytes(body, header.encoding == PlyEncoding::big);
  const std::uint64_t vertices = vertex_count(header);
  for (const PlyElement& element : header.elements) {
    for (std::uint64_t e = 0; e < element.count; ++e) {
      for (const PlyProperty& property : element.properties) {
        if (!property.list) {
          if (!bytes.has(static_cast<std::uint64_t>(property.value_bytes))) return declared_phrase(element, e);
          bytes.skip(static_cast<std::uint64_t>(property.value_bytes));
          continue;
        }
        if (!bytes.has(static_cast<std::uint64_t>(property.count_bytes))) return declared_phrase(element, e);
        const std::int64_t length = bytes.integer(property.count_bytes, property.count_signed);
        if (length < 0) return "PLY " + element.name + " " + std::to_string(e) + ": negative list length " + std::to_string(length);
        const auto length_bytes = static_cast<std::uint64_t>(length) * static_cast<std::uint64_t>(property.value_bytes);
        if (!bytes.has(length_bytes)) return declared_phrase(element, e);
        if (!is_face_list(element, property)) {
          bytes.skip(length_bytes);
          continue;
        }
        for (std::int64_t i = 0; i < length; ++i) {
          const std::int64_t index = bytes.integer(property.value_bytes, property.value_signed);
          if (index < 0 || static_cast<std::uint64_t>(index) >= vertices)
            return index_problem("PLY face " + std::to_string(e), index, vertices);
        }
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_ply(std::string_view content) {
  PlyHeader header;
  if (auto problem = parse_ply_header(content, header)) return problem;
  // Elements without properties take no bytes, so no file size bounds their count (found by
  // fuzz_mesh_structure: 1.6e19 of them kept the walk, and would keep assimp, busy forever).
  for (const PlyElement& element : header.elements)
    if (element.count > 0 && element.properties.empty())
      return "PLY header: element '" + element.name + "' declares " + std::to_string(element.count) + " entries but no properties";
  const std::string_view body = content.substr(header.body);
  return header.encoding == PlyEncoding::ascii ? check_ply_ascii(header, body) : check_ply_binary(header, body);
}

// ---- OFF (Geomview's Object File Format, as assimp's OFFLoader reads it) ----

/// The lines of `text` that carry data: comments (#...) and blank lines dropped.
class DataLines {
 public:
  explicit DataLines(std::string_view text) : text_(text) {}
  /// The next data line without its comment, or nullopt at the end.
  std::optional<std::string_view> next() {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      line = line.substr(0, line.find('#'));
      if (std::any_of(line.begin(), line.end(), [](char c) { return !is_space(c); })) return line;
    }
    return std::nullopt;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

std::size_t token_count(std::string_view line) {
  Tokens tokens(line);
  std::size_t n = 0;
  while (!tokens.next().empty()) ++n;
  return n;
}

/// The OFF keyword with its prefixes ([ST][C][N][4][n]OFF); a file may also start with the counts.
bool is_off_keyword(std::string_view token) { return token.size() >= 3 && token.substr(token.size() - 3) == "OFF"; }

std::optional<std::string> check_off(std::string_view content) {
  DataLines lines(content);
  std::size_t dimensions = 3;
  bool keyword_seen = false, dimension_pending = false;
  std::vector<std::uint64_t> counts;
  while (counts.size() < 3) {
    const auto line = lines.next();
    if (!line) return "OFF file ends before its vertex, face and edge counts";
    Tokens tokens(*line);
    for (std::string_view token = tokens.next(); !token.empty() && counts.size() < 3; token = tokens.next()) {
      if (!keyword_seen && counts.empty() && is_off_keyword(token)) {
        keyword_seen = true;
        dimension_pending = token.size() >= 4 && token[token.size() - 4] == 'n';
        continue;
      }
      if (token == "BINARY") return "binary OFF is not supported";
      const auto value = to_count(token);
      if (!value) return "OFF header: '" + std::string(token) + "' where a count was expected";
      if (dimension_pending) {
        dimension_pending = false;
        dimensions = static_cast<std::size_t>(std::min<std::uint64_t>(*value, 4));
        continue;
      }
      counts.push_back(*value);
    }
  }
  const std::uint64_t vertices = counts[0], faces = counts[1];
  for (std::uint64_t v = 0; v < vertices; ++v) {
    const auto line = lines.next();
    if (!line) return "OFF header declares " + std::to_string(vertices) + " vertices but the file holds only " + std::to_string(v);
    if (token_count(*line) < dimensions)
      return "OFF vertex " + std::to_string(v) + " has fewer than " + std::to_string(dimensions) + " coordinates";
  }
  for (std::uint64_t f = 0; f < faces; ++f) {
    const auto line = lines.next();
    if (!line) return "OFF header declares " + std::to_string(faces) + " faces but the file holds only " + std::to_string(f);
    Tokens tokens(*line);
    const std::string_view first = tokens.next();
    const auto corners = to_count(first);
    if (!corners) return "OFF face " + std::to_string(f) + ": corner count '" + std::string(first) + "' is not a count";
    for (std::uint64_t c = 0; c < *corners; ++c) {
      const std::string_view item = tokens.next();
      if (item.empty()) return "OFF face " + std::to_string(f) + " declares " + std::to_string(*corners) + " corners but lists " + std::to_string(c);
      if (auto problem = index_text_problem("OFF", f, item, vertices)) return problem;
    }
  }
  return std::nullopt;
}

}  // namespace

CountedFormat counted_format(std::string_view extension, std::string_view content, bool sniff) {
  const std::string ext = lower(extension);
  if (ext == ".ply") return CountedFormat::ply;
  if (ext == ".off") return CountedFormat::off;
  if (!sniff) return CountedFormat::none;
  // assimp's signature checks: PLY "ply" at the start, OFF the token "off" in the first 3 bytes.
  const std::string start = lower(content.substr(0, 3));
  if (start == "ply") return CountedFormat::ply;
  if (start == "off") return CountedFormat::off;
  return CountedFormat::none;
}

std::optional<std::string> counted_structure_problem(CountedFormat format, std::string_view content) {
  switch (format) {
    case CountedFormat::ply: return check_ply(content);
    case CountedFormat::off: return check_off(content);
    case CountedFormat::none: break;
  }
  return std::nullopt;
}

}  // namespace asmplan::geometry
