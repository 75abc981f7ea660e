#include "geometry/labels.hpp"

#include <cctype>
#include <stdexcept>

namespace asmplan::geometry {

namespace {

bool starts_new_word(char previous, char current) {
  const auto p = static_cast<unsigned char>(previous);
  const auto c = static_cast<unsigned char>(current);
  if (std::islower(p) && std::isupper(c)) return true;
  return (std::isdigit(p) != 0) != (std::isdigit(c) != 0);
}

std::size_t largest_volume(const std::vector<Part>& parts, const std::vector<std::size_t>& candidates) {
  std::size_t best = candidates.front();
  for (std::size_t i : candidates)
    if (parts[i].mass.volume > parts[best].mass.volume) best = i;
  return best;
}

}  // namespace

std::vector<std::string> name_words(const std::string& name) {
  std::vector<std::string> words;
  std::string word;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      if (!word.empty()) words.push_back(word);
      word.clear();
      continue;
    }
    if (!word.empty() && starts_new_word(name[i - 1], c)) {
      words.push_back(word);
      word.clear();
    }
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

TaskLabel label_from_name(const std::string& name) {
  for (const std::string& word : name_words(name)) {
    if (word == "washer") return TaskLabel::plate;
    if (word == "graspable") continue;  // not a word SPEC 2 matches
    if (const auto label = parse_task_label(word)) return *label;
  }
  return TaskLabel::graspable;
}

bool name_says_base(const std::string& name) {
  for (const std::string& word : name_words(name))
    if (word == "base") return true;
  return false;
}

std::size_t choose_base(const std::vector<Part>& parts, const std::optional<std::string>& named,
                        std::vector<Finding>& findings) {
  if (parts.empty()) throw std::logic_error("choose_base: no parts");
  if (named) {
    for (std::size_t i = 0; i < parts.size(); ++i)
      if (parts[i].name == *named) return i;
    throw std::logic_error("choose_base: no part named " + *named);
  }
  std::vector<std::size_t> based;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (name_says_base(parts[i].name)) based.push_back(i);
  if (based.size() == 1) return based.front();
  if (based.size() > 1) {
    const std::size_t chosen = largest_volume(parts, based);
    findings.push_back({"", "base", std::to_string(based.size()) + " part names say base; chose the largest, '" +
                                        parts[chosen].name + "'"});
    return chosen;
  }
  std::vector<std::size_t> all(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) all[i] = i;
  return largest_volume(parts, all);
}

}  // namespace asmplan::geometry
