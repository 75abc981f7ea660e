#include "sequencing/problem.hpp"

#include <algorithm>
#include <numeric>

#include "geometry/errors.hpp"

namespace asmplan::sequencing {

AssemblyProblem::AssemblyProblem(const relations::RelationSet& relations, ProblemOptions options)
    : relations_(relations),
      options_(std::move(options)),
      base_(relations_.base_index()),
      constraints_(relations_, options_.feasibility),
      objectives_(relations_) {
  if (options_.objectives.empty()) throw InputError("no objective selected, expected some of d,e,u");
  const auto& kinds = options_.objectives;
  if (std::find(kinds.begin(), kinds.end(), ObjectiveKind::uncertainty) != kinds.end() && !objectives_.has_uncertainty())
    throw InputError("objective u (uncertainty) needs motion.uncertainty in the relations, which has none");
}

double AssemblyProblem::objective(ObjectiveKind kind, const Order& order) const {
  switch (kind) {
    case ObjectiveKind::difficulty: return objectives_.difficulty(order);
    case ObjectiveKind::efficiency: return objectives_.efficiency(order);
    case ObjectiveKind::uncertainty: return objectives_.uncertainty(order);
  }
  return 1.0;
}

Evaluation AssemblyProblem::evaluate(const Order& order) const {
  Evaluation e;
  e.violation = constraints_.violations(order);
  e.f.resize(options_.objectives.size(), 1.0);  // SPEC 4.1: every objective 1 when not available
  if (e.violation == 0)
    for (std::size_t j = 0; j < options_.objectives.size(); ++j) e.f[j] = objective(options_.objectives[j], order);
  return e;
}

bool better_solution(const Evaluation& a, const Evaluation& b) {
  const bool a_available = a.violation <= 0.0, b_available = b.violation <= 0.0;
  if (a_available != b_available) return a_available;
  if (!a_available) return a.violation < b.violation;
  const double sum_a = std::accumulate(a.f.begin(), a.f.end(), 0.0), sum_b = std::accumulate(b.f.begin(), b.f.end(), 0.0);
  if (sum_a != sum_b) return sum_a < sum_b;
  return *std::max_element(a.f.begin(), a.f.end()) < *std::max_element(b.f.begin(), b.f.end());
}

}  // namespace asmplan::sequencing
