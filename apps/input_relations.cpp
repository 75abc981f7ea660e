// relations.json read by rank 0 alone (apps/inputs.hpp): the bytes broadcast are the document
// relations::to_json writes, which relations_from_json reads back to the same set.
#include <nlohmann/json.hpp>

#include "apps/inputs.hpp"
#include "parallel/jobs.hpp"
#include "relations/relations_io.hpp"

namespace asmplan::cli {

relations::RelationSet read_relations_on_root(const std::filesystem::path& file) {
  const std::string document = parallel::from_root([&] { return relations::to_json(relations::read_relations(file)).dump(); });
  return relations::relations_from_json(nlohmann::json::parse(document), file.string());
}

}  // namespace asmplan::cli
