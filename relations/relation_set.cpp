#include "relations/relation_set.hpp"

#include <stdexcept>

namespace asmplan::relations {

namespace {
constexpr std::array<const char*, 9> kCategoryNames = {"none",       "plane",       "two_planes",
                                                       "three_planes", "four_planes", "five_planes",
                                                       "cylinder",   "screw_hole",  "other"};
}  // namespace

const char* to_string(Category category) { return kCategoryNames[static_cast<std::size_t>(category)]; }

std::optional<Category> parse_category(std::string_view text) {
  for (std::size_t i = 0; i < kCategoryNames.size(); ++i)
    if (text == kCategoryNames[i]) return static_cast<Category>(i);
  return std::nullopt;
}

// The report's Fig. 4 (SPEC 3.2).
std::optional<int> table_doc(Category category) {
  switch (category) {
    case Category::plane: return 5;
    case Category::two_planes: return 8;
    case Category::three_planes: return 9;
    case Category::four_planes: return 10;
    case Category::five_planes: return 11;
    case Category::cylinder: return 8;
    case Category::screw_hole: return 10;
    case Category::none:
    case Category::other: return std::nullopt;
  }
  return std::nullopt;
}

int RelationSet::base_index() const {
  for (const auto& p : parts)
    if (p.base) return p.index;
  throw std::logic_error("RelationSet without a base part");
}

}  // namespace asmplan::relations
