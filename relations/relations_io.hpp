#pragma once
/// relations.json (format "asmplan.relations", version 1) reader and writer, CSV matrices and the
/// part graph as DOT. The format is documented in docs/formats.md; the reader accepts a hand-written
/// file holding only `parts` (name, label, base, centroid) and `matrices` contact, free and doc.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/errors.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::relations {

/// A relations.json that cannot be read: malformed JSON, wrong format or version, a missing or
/// mistyped field, sizes that disagree. The one-line message names the file and the field.
class RelationsFormatError : public InputError {
 public:
  using InputError::InputError;
};

inline constexpr const char* kRelationsFormat = "asmplan.relations";
/// Version 2 (issue 10): the motion section's per-subassembly transport scores, set details'
/// pick and transport policies and per-part reasons; a version 1 file reads as before.
inline constexpr int kRelationsVersion = 3;
inline constexpr int kRelationsOldestVersion = 1;

/// Reads and validates a relations.json. Throws RelationsFormatError.
RelationSet read_relations(const std::filesystem::path& path);

/// Validates and converts a parsed document; `source_name` prefixes every error message.
/// Missing optional parts: doc_table / doc_kinematic are taken from `doc` when `method` says so,
/// doc_kinematic is derived from free_motion when that is given, otherwise they stay empty (0 x 0);
/// free_motion, contacts, removal, motion and findings stay empty.
RelationSet relations_from_json(const nlohmann::json& document, const std::string& source_name);

/// The whole set as a relations.json document (empty matrices and sections are left out).
nlohmann::json to_json(const RelationSet& relations);

/// One matrix as CSV: a header row of part names (first cell empty), then one row per reference
/// part i starting with its name.
std::string relations_csv(const IntMatrix& matrix, const std::vector<PartInfo>& parts);

/// The file names of every matrix CSV a relation set can have: contact, free, doc, doc_table,
/// doc_kinematic, free_<motion> for the 12 motions, each `<name>.csv`.
std::vector<std::string> relations_csv_names();

/// Every non-empty matrix as (`<name>.csv`, CSV text), names as relations_csv_names().
std::vector<std::pair<std::string, std::string>> relations_csv_files(const RelationSet& relations);

/// The part graph (parts as nodes, the base drawn bold, contacts as edges labelled with category
/// and table/kinematic DoC) in Graphviz DOT.
std::string part_graph_dot(const RelationSet& relations);

/// One CSV cell: `text` as it is, or in double quotes (inner quotes doubled) when it holds a comma,
/// a double quote or a newline.
std::string csv_field(const std::string& text);

/// Bitmask helpers of the file's hex encoding: the mask as one hexadecimal number, bit b = entry b.
std::string mask_to_hex(const std::vector<std::uint64_t>& words, std::size_t bits);

}  // namespace asmplan::relations
