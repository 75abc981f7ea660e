#include "sequencing/constraints.hpp"

#include <algorithm>
#include <bit>

namespace asmplan::sequencing {

namespace {

using Mask = std::vector<std::uint64_t>;

std::size_t word_count(int parts) { return static_cast<std::size_t>((parts + 63) / 64); }

void set_bit(Mask& mask, int i) { mask[static_cast<std::size_t>(i) / 64] |= std::uint64_t{1} << (i % 64); }
bool bit(std::span<const std::uint64_t> mask, std::size_t i) { return (mask[i / 64] >> (i % 64)) & 1U; }

int popcount(const Mask& mask) {
  int n = 0;
  for (auto w : mask) n += std::popcount(w);
  return n;
}

bool is_subset(const Mask& a, const Mask& b) {
  for (std::size_t w = 0; w < a.size(); ++w)
    if ((a[w] & ~b[w]) != 0) return false;
  return true;
}

/// Blockers of removal direction d of part k: every other part that d is not free from (SPEC 3.3).
std::vector<Mask> strict_removal_blockers(const relations::Removal& removal, int parts) {
  std::vector<Mask> options;
  for (std::size_t d = 0; d < removal.directions.size(); ++d) {
    Mask blockers(word_count(parts), 0);
    for (int i = 0; i < parts; ++i)
      if (i != removal.part && !removal.free(i, d)) set_bit(blockers, i);
    options.push_back(std::move(blockers));
  }
  return options;
}

/// The single option of the pairwise test: part k needs matrix(i, k) = 1 for every earlier i.
std::vector<Mask> pairwise_blockers(const relations::IntMatrix& matrix, int k) {
  const int parts = static_cast<int>(matrix.rows());
  Mask blockers(word_count(parts), 0);
  for (int i = 0; i < parts; ++i)
    if (i != k && matrix(i, k) == 0) set_bit(blockers, i);
  return {blockers};
}

/// Blockers of motion set s of part k: the parts it is not feasible with (SPEC 4.1 eq. 2).
std::vector<Mask> motion_set_blockers(const std::vector<relations::PartMask>& sets, int k, int parts) {
  std::vector<Mask> options;
  for (const auto& feasible_with : sets) {
    Mask blockers(word_count(parts), 0);
    for (int i = 0; i < parts; ++i)
      if (i != k && !bit(feasible_with, static_cast<std::size_t>(i))) set_bit(blockers, i);
    options.push_back(std::move(blockers));
  }
  return options;
}

/// X^mf(i, k) from the motion sets when the file gives only those: some set of k feasible with i.
relations::IntMatrix feasible_from_sets(const std::vector<std::vector<relations::PartMask>>& sets, int parts) {
  relations::IntMatrix feasible = relations::IntMatrix::Zero(parts, parts);
  for (int k = 0; k < parts; ++k)
    for (const auto& mask : sets[static_cast<std::size_t>(k)])
      for (int i = 0; i < parts; ++i)
        if (bit(mask, static_cast<std::size_t>(i))) feasible(i, k) = 1;
  return feasible;
}

/// Pairs where the removal masks and matrices.free disagree (a part free from i along some
/// candidate direction exactly when X^cf(i, k) = 1, SPEC 3.3), for a warning.
std::string removal_disagreement(const relations::RelationSet& rs) {
  int count = 0;
  std::string first;
  for (const auto& r : rs.removal)
    for (int i = 0; i < rs.size(); ++i) {
      if (i == r.part) continue;
      bool any_free = false;
      for (std::size_t d = 0; d < r.directions.size() && !any_free; ++d) any_free = r.free(i, d);
      if (any_free != (rs.free(i, r.part) == 1)) {
        if (count++ == 0)
          first = "\"" + rs.parts[static_cast<std::size_t>(r.part)].name + "\" w.r.t. \"" + rs.parts[static_cast<std::size_t>(i)].name + "\"";
      }
    }
  if (count == 0) return {};
  return "removal masks and matrices.free disagree for " + std::to_string(count) + " pair(s), first " + first +
         "; strict feasibility follows the masks";
}

}  // namespace

const char* to_string(Feasibility feasibility) { return feasibility == Feasibility::strict ? "strict" : "pairwise"; }

void BlockerSets::add_part(const std::vector<std::vector<std::uint64_t>>& option_blockers) {
  // Keep only minimal blocker sets: an option blocked by a superset of another's blockers is
  // never the one that makes a step feasible.
  std::vector<const Mask*> sorted;
  for (const auto& m : option_blockers) sorted.push_back(&m);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Mask* a, const Mask* b) { return popcount(*a) < popcount(*b); });
  std::vector<const Mask*> kept;
  for (const Mask* m : sorted)
    if (std::none_of(kept.begin(), kept.end(), [&](const Mask* k) { return is_subset(*k, *m); })) kept.push_back(m);
  for (const Mask* m : kept) masks_.insert(masks_.end(), m->begin(), m->end());
  ++added_;
  begin_[static_cast<std::size_t>(added_)] = masks_.size() / std::max<std::size_t>(words_, 1);
}

bool BlockerSets::satisfied(int part, const PartSet& earlier) const {
  const std::size_t first = begin_[static_cast<std::size_t>(part)], last = begin_[static_cast<std::size_t>(part) + 1];
  for (std::size_t o = first; o < last; ++o)
    if (!earlier.intersects(std::span(masks_).subspan(o * words_, words_))) return true;
  return false;
}

std::span<const std::uint64_t> BlockerSets::blockers(int part, std::size_t option) const {
  return std::span(masks_).subspan((begin_[static_cast<std::size_t>(part)] + option) * words_, words_);
}

Constraints::Constraints(const relations::RelationSet& rs, Feasibility feasibility)
    : parts_(rs.size()), words_(word_count(rs.size())), sequence_feasibility_(feasibility), sequence_(rs.size()),
      motion_(rs.size()), contact_(static_cast<std::size_t>(rs.size()) * word_count(rs.size()), 0) {
  const int n = parts_;
  if (sequence_feasibility_ == Feasibility::strict && rs.removal.empty()) {
    sequence_feasibility_ = Feasibility::pairwise;
    warnings_.push_back("the relations have no removal masks; strict sequence feasibility falls back to pairwise (eq. 1)");
  }
  if (sequence_feasibility_ == Feasibility::strict)
    if (auto disagreement = removal_disagreement(rs); !disagreement.empty()) warnings_.push_back(std::move(disagreement));
  for (int k = 0; k < n; ++k)
    sequence_.add_part(sequence_feasibility_ == Feasibility::strict
                           ? strict_removal_blockers(rs.removal[static_cast<std::size_t>(k)], n)
                           : pairwise_blockers(rs.free, k));

  if (rs.motion && (rs.motion->feasible.size() != 0 || !rs.motion->set_masks.empty())) {
    has_motion_ = true;
    motion_feasibility_ = feasibility;
    if (motion_feasibility_ == Feasibility::strict && rs.motion->set_masks.empty()) {
      motion_feasibility_ = Feasibility::pairwise;
      warnings_.push_back("the motion data has no motion sets; strict motion feasibility falls back to pairwise (eq. 2)");
    }
    const relations::IntMatrix feasible =
        rs.motion->feasible.size() != 0 ? rs.motion->feasible : feasible_from_sets(rs.motion->set_masks, n);
    for (int k = 0; k < n; ++k)
      motion_.add_part(motion_feasibility_ == Feasibility::strict
                           ? motion_set_blockers(rs.motion->set_masks[static_cast<std::size_t>(k)], k, n)
                           : pairwise_blockers(feasible, k));
  }

  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      if (i != k && rs.contact(i, k) == 1)
        contact_[static_cast<std::size_t>(k) * words_ + static_cast<std::size_t>(i) / 64] |= std::uint64_t{1} << (i % 64);
}

int Constraints::violations(std::span<const int> order) const {
  if (words_ == 1) {  // the common case, without allocating a PartSet
    std::uint64_t earlier = 0;
    int count = 0;
    for (std::size_t p = 0; p < order.size(); ++p) {
      const int k = order[p];
      if (p > 0)
        count += int{!sequence_.satisfied(k, earlier)} + int{(contact_[static_cast<std::size_t>(k)] & earlier) == 0} +
                 int{has_motion_ && !motion_.satisfied(k, earlier)};
      earlier |= std::uint64_t{1} << k;
    }
    return count;
  }
  PartSet earlier(parts_);
  int count = 0;
  for (std::size_t p = 0; p < order.size(); ++p) {
    if (p > 0) count += check(order[p], earlier).count();
    earlier.insert(order[p]);
  }
  return count;
}

}  // namespace asmplan::sequencing
