#include "geometry/assembly.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace asmplan::geometry {

namespace {
constexpr std::array<std::pair<TaskLabel, const char*>, 5> kLabelNames{{
    {TaskLabel::screw, "screw"},
    {TaskLabel::bolt, "bolt"},
    {TaskLabel::nut, "nut"},
    {TaskLabel::plate, "plate"},
    {TaskLabel::graspable, "graspable"},
}};
}  // namespace

const char* to_string(TaskLabel label) {
  for (const auto& [value, name] : kLabelNames)
    if (value == label) return name;
  throw std::logic_error("unknown TaskLabel value");
}

std::optional<TaskLabel> parse_task_label(const std::string& text) {
  for (const auto& [value, name] : kLabelNames)
    if (text == name) return value;
  return std::nullopt;
}

bool is_threaded(TaskLabel label) {
  return label == TaskLabel::screw || label == TaskLabel::bolt || label == TaskLabel::nut;
}

std::size_t Assembly::base_index() const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].is_base) return i;
  throw std::logic_error("assembly " + source + " has no base part");
}

}  // namespace asmplan::geometry
