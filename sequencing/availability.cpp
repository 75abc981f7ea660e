#include "sequencing/availability.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>

#include "sequencing/ccgi.hpp"

namespace asmplan::sequencing {

namespace {

/// The most permissive earlier sets that meet eq. 3 for `part`: {base} when it touches the base,
/// else {base, j} per neighbour j. Sequence and motion feasibility only get harder as parts are
/// added, so if none of these works, no earlier set does.
bool placeable_somewhere(const AssemblyProblem& problem, const relations::PartGraph& graph, int part) {
  const int n = problem.parts(), base = problem.base();
  for (auto v : boost::make_iterator_range(boost::adjacent_vertices(static_cast<std::size_t>(part), graph))) {
    PartSet earlier(n);
    earlier.insert(base);
    earlier.insert(static_cast<int>(v));
    if (problem.constraints().check(part, earlier).count() == 0) return true;
  }
  return false;
}

/// Exact search over buildable subassemblies (sets containing the base, grown one feasible step at
/// a time). Returns whether the full set is buildable and the parts missing from the largest
/// buildable sets (those with the most parts).
std::pair<bool, std::uint64_t> search_part_sets(const AssemblyProblem& problem) {
  const int n = problem.parts();
  const std::uint64_t full = (std::uint64_t{1} << n) - 1;
  std::vector<char> buildable(std::size_t{1} << n, 0);
  const std::uint64_t start = std::uint64_t{1} << problem.base();
  buildable[start] = 1;
  int largest = 0;
  std::uint64_t missing = 0;
  // Supersets have larger numbers than their subsets, so one ascending pass sees every set after
  // all the sets it can grow from.
  for (std::uint64_t set = start; set <= full; ++set) {
    if (!buildable[set]) continue;
    const PartSet earlier(n, set);
    for (int k = 0; k < n; ++k) {
      const std::uint64_t bit = std::uint64_t{1} << k;
      if ((set & bit) == 0 && problem.constraints().check(k, earlier).count() == 0) buildable[set | bit] = 1;
    }
    const int size = std::popcount(set);
    if (size > largest) {
      largest = size;
      missing = 0;
    }
    if (size == largest) missing |= full & ~set;
  }
  return {buildable[full] != 0, missing};
}

/// Beyond the exact search: one buildable subassembly grown greedily (every part that can be added
/// next, in index order, until none can). Reaching every part is an available order; otherwise
/// the parts left out hold a precedence cycle or need one (another growth order might reach
/// further, so this names culprits without deciding existence). Returns the parts left out.
std::vector<int> left_out_by_greedy_growth(const AssemblyProblem& problem) {
  const int n = problem.parts();
  PartSet built(n);
  built.insert(problem.base());
  std::vector<char> placed(static_cast<std::size_t>(n), 0);
  placed[static_cast<std::size_t>(problem.base())] = 1;
  for (bool grew = true; grew;) {
    grew = false;
    for (int k = 0; k < n; ++k)
      if (!placed[static_cast<std::size_t>(k)] && problem.constraints().check(k, built).count() == 0) {
        built.insert(k);
        placed[static_cast<std::size_t>(k)] = 1;
        grew = true;
      }
  }
  std::vector<int> left;
  for (int k = 0; k < n; ++k)
    if (!placed[static_cast<std::size_t>(k)]) left.push_back(k);
  return left;
}

/// Why part k has no motion set at all, as the motion section says (SPEC 5.8); "" when it has one
/// or the section gives no reasons.
std::string no_motion_set_reason(const AssemblyProblem& problem, int k) {
  const auto& motion = problem.relations().motion;
  if (!motion || motion->set_masks.empty() || motion->reasons.empty()) return "";
  const auto part = static_cast<std::size_t>(k);
  return motion->set_masks[part].empty() ? motion->reasons[part] : "";
}

}  // namespace

AvailabilityReport analyse_availability(const AssemblyProblem& problem, const relations::PartGraph& graph) {
  const int n = problem.parts();
  std::map<int, std::string> reasons;
  for (int part : unreachable_parts(graph, problem.base()))
    reasons.emplace(part, "not connected to the base in the contact graph (eq. 3)");
  for (int k = 0; k < n; ++k)
    if (const std::string why = no_motion_set_reason(problem, k); k != problem.base() && !why.empty())
      reasons.emplace(k, "has no motion set (eq. 2): " + why);
  for (int k = 0; k < n; ++k)
    if (k != problem.base() && !reasons.contains(k) && !placeable_somewhere(problem, graph, k))
      reasons.emplace(k, "cannot be placed after any set of earlier parts (removal or motion blocked by the base or by every part it touches)");

  AvailabilityReport report;
  if (n <= kExactAvailabilityParts) {
    const auto [exists, missing] = search_part_sets(problem);
    report.exists = exists;
    for (int k = 0; k < n && !exists; ++k)
      if ((missing >> k) & 1U)
        reasons.emplace(k, "cannot be added to the largest buildable subassemblies (a precedence cycle, or it needs a part that cannot be placed)");
  } else if (!reasons.empty()) {
    report.exists = false;
  } else {
    // Issue 12: a precedence cycle in more than kExactAvailabilityParts parts gave no culprit at all.
    const std::vector<int> left = left_out_by_greedy_growth(problem);
    if (left.empty()) report.exists = true;
    for (int k : left)
      reasons.emplace(k, "cannot be added after the " + std::to_string(n - static_cast<int>(left.size())) +
                             " parts a greedy build places (a precedence cycle, or it needs a part that cannot be placed)");
  }
  for (auto& [part, reason] : reasons) report.culprits.push_back({part, std::move(reason)});
  return report;
}

}  // namespace asmplan::sequencing
