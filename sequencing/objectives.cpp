#include "sequencing/objectives.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "geometry/errors.hpp"

namespace asmplan::sequencing {

namespace {

/// The sum of `terms` in ascending order. Two orders whose objective adds the same terms in another
/// sequence (a reversed stretch of the path, a part moved where its score does not change) are
/// equal in exact arithmetic; summed step by step they differ in the last bit, and that bit alone
/// made one of them dominate, or look non-dominated beside, the other: pareto.csv then listed
/// orders the enumeration shows dominated (tests/sequencing/sequence_cli_oracle_test.cpp). A fixed
/// summation order gives equal terms equal bits.
double order_independent_sum(std::vector<double> terms) {
  std::sort(terms.begin(), terms.end());
  double sum = 0.0;
  for (double t : terms) sum += t;
  return sum;
}

/// US / US_max with the convention 0 / 0 = 0 (every score of that task zero).
double normalised(double score, double max) { return max > 0.0 ? score / max : 0.0; }

}  // namespace

const char* to_string(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::difficulty: return "difficulty";
    case ObjectiveKind::efficiency: return "efficiency";
    case ObjectiveKind::uncertainty: return "uncertainty";
  }
  return "?";
}

std::vector<ObjectiveKind> parse_objectives(std::string_view text) {
  std::vector<ObjectiveKind> kinds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view name = text.substr(start, comma - start);
    ObjectiveKind kind;
    if (name == "d" || name == "difficulty") kind = ObjectiveKind::difficulty;
    else if (name == "e" || name == "efficiency") kind = ObjectiveKind::efficiency;
    else if (name == "u" || name == "uncertainty") kind = ObjectiveKind::uncertainty;
    else if (name.empty() && text.empty()) throw InputError("--objectives: the list is empty, expected some of d,e,u");
    else throw InputError("--objectives: unknown objective \"" + std::string(name) + "\", expected d, e or u");
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
      throw InputError("--objectives: \"" + std::string(name) + "\" is given twice");
    kinds.push_back(kind);
    start = comma + 1;
  }
  std::sort(kinds.begin(), kinds.end());
  return kinds;
}

Objectives::Objectives(const relations::RelationSet& rs)
    : parts_(rs.size()), doc_(rs.doc), distance_(rs.size(), rs.size()) {
  std::map<std::string, int> label_ids;
  for (const auto& p : rs.parts) label_.push_back(label_ids.emplace(p.label, static_cast<int>(label_ids.size())).first->second);
  for (int i = 0; i < parts_; ++i)
    for (int k = 0; k < parts_; ++k) {
      distance_(i, k) = (rs.parts[static_cast<std::size_t>(i)].centroid - rs.parts[static_cast<std::size_t>(k)].centroid).norm();
      max_distance_ = std::max(max_distance_, distance_(i, k));
    }
  if (rs.motion && !rs.motion->uncertainty.empty()) {
    scores_ = rs.motion->uncertainty;
    // US^T_max: the largest score of task T anywhere in the motion data (docs/formats.md).
    for (auto& s : scores_) {
      pick_max_ = std::max(pick_max_, s.pick);
      transport_max_ = std::max(transport_max_, s.transport);
      relations::PartMask context(static_cast<std::size_t>((parts_ + 63) / 64), 0);
      for (const auto& a : s.assembly) {
        assembly_max_ = std::max(assembly_max_, a.score);
        transport_max_ = std::max(transport_max_, a.transport.value_or(0.0));
        for (std::size_t w = 0; w < context.size(); ++w) context[w] |= a.with[w];
      }
      context_.push_back(std::move(context));
    }
  }
}

int Objectives::max_constraint(std::span<const int> order) const {
  int h = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    int sum = 0;
    for (std::size_t i = 0; i < k; ++i) sum += doc_(order[i], order[k]);
    h = std::max(h, sum);
  }
  return h;
}

double Objectives::difficulty(std::span<const int> order) const {
  if (parts_ < 2) return 0.0;
  return max_constraint(order) / (12.0 * (parts_ - 1));
}

int Objectives::task_changes(std::span<const int> order) const {
  int changes = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    changes += label_[static_cast<std::size_t>(order[k])] != label_[static_cast<std::size_t>(order[k - 1])] ? 1 : 0;
  return changes;
}

double Objectives::travel(std::span<const int> order) const {
  std::vector<double> steps;
  steps.reserve(order.size());
  for (std::size_t k = 1; k < order.size(); ++k) steps.push_back(distance_(order[k], order[k - 1]));
  return order_independent_sum(std::move(steps));
}

double Objectives::efficiency(std::span<const int> order) const {
  if (parts_ < 2) return 0.0;
  const double changes = static_cast<double>(task_changes(order)) / (parts_ - 1);
  const double path = max_distance_ > 0.0 ? travel(order) / (parts_ * max_distance_) : 0.0;
  return (changes + path) / 2.0;
}

const relations::MotionData::AssemblyScore* Objectives::assembly_entry(int part, const PartSet& earlier) const {
  const auto& scores = scores_[static_cast<std::size_t>(part)];
  const auto& context = context_[static_cast<std::size_t>(part)];
  const auto words = earlier.words();
  for (const auto& a : scores.assembly) {
    bool match = true;
    for (std::size_t w = 0; w < context.size() && match; ++w) match = (words[w] & context[w]) == a.with[w];
    if (match) return &a;
  }
  return nullptr;
}

double Objectives::assembly_term(const relations::MotionData::AssemblyScore* entry) const {
  return entry != nullptr ? normalised(entry->score, assembly_max_) : 1.0;
}

double Objectives::transport_term(int part, const relations::MotionData::AssemblyScore* entry) const {
  const double part_score = scores_[static_cast<std::size_t>(part)].transport;
  return normalised(entry != nullptr ? entry->transport.value_or(part_score) : part_score, transport_max_);
}

double Objectives::assembly_uncertainty(int part, const PartSet& earlier) const {
  return assembly_term(assembly_entry(part, earlier));
}

double Objectives::transport_uncertainty(int part, const PartSet& earlier) const {
  return transport_term(part, assembly_entry(part, earlier));
}

double Objectives::uncertainty(std::span<const int> order) const {
  PartSet earlier(parts_);
  std::vector<double> steps;
  steps.reserve(order.size());
  for (const int k : order) {
    const auto& s = scores_[static_cast<std::size_t>(k)];
    const auto* entry = assembly_entry(k, earlier);  // one lookup serves the transport and assembly terms
    steps.push_back(normalised(s.pick, pick_max_) + transport_term(k, entry) + assembly_term(entry));
    earlier.insert(k);
  }
  return order_independent_sum(std::move(steps)) / (3.0 * parts_);
}

}  // namespace asmplan::sequencing
