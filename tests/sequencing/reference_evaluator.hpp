#pragma once
// An evaluator of assembly orders written straight from SPEC 4.1-4.2 (and docs/formats.md for the
// motion section), with plain loops over the matrices and removal masks of a RelationSet and none of
// sequencing/'s machinery (no blocker sets, no part-set bitsets, no precomputed objectives). The
// oracle tests enumerate the truth with it, so a wrong rule in AssemblyProblem cannot agree with
// itself there.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "relations/relation_set.hpp"

namespace asmplan::sequencing::testing {

struct ReferenceOptions {
  bool strict = true;  ///< SPEC 4.1: strict eq. 1 and eq. 2 (one direction / motion set for all earlier parts at once)
  bool difficulty = true, efficiency = true, uncertainty = false;  ///< objectives, in the order d, e, u
};

struct ReferenceEvaluation {
  std::vector<double> f;  ///< the selected objectives; all 1 when not available
  int violations = 0;     ///< over steps k >= 2: one per violated constraint (sequence, connection, motion)
};

inline bool mask_has(const relations::PartMask& mask, int part) {
  return (mask[static_cast<std::size_t>(part) / 64] >> (part % 64)) & 1U;
}

/// SPEC 4.1 eq. 1: part order[k] can leave every earlier part. Strict: along one direction of its
/// candidate set D at once (with the matrices' X^cf when there are no removal masks); pairwise:
/// X^cf(order[i], order[k]) = 1 for every i < k.
inline bool reference_sequence_feasible(const relations::RelationSet& rs, const std::vector<int>& order, std::size_t k,
                                        bool strict) {
  const int part = order[k];
  if (strict && !rs.removal.empty()) {
    const relations::Removal& removal = rs.removal[static_cast<std::size_t>(part)];
    for (std::size_t d = 0; d < removal.directions.size(); ++d) {
      bool free_from_all = true;
      for (std::size_t i = 0; i < k; ++i) free_from_all = free_from_all && removal.free(order[i], d);
      if (free_from_all) return true;
    }
    return false;
  }
  for (std::size_t i = 0; i < k; ++i)
    if (rs.free(order[i], part) != 1) return false;
  return true;
}

/// SPEC 4.1 eq. 3: order[k] touches some earlier part.
inline bool reference_connected(const relations::RelationSet& rs, const std::vector<int>& order, std::size_t k) {
  for (std::size_t i = 0; i < k; ++i)
    if (rs.contact(order[i], order[k]) == 1) return true;
  return false;
}

/// SPEC 4.1 eq. 2 (docs/formats.md, `motion`): strict, one motion set of order[k] feasible with every
/// earlier part; pairwise, X^mf(order[i], order[k]) = 1 for each, where X^mf is `feasible` or, when
/// absent, "some set includes i". No motion data: no constraint.
inline bool reference_motion_feasible(const relations::RelationSet& rs, const std::vector<int>& order, std::size_t k,
                                      bool strict) {
  if (!rs.motion) return true;
  const relations::MotionData& m = rs.motion.value();
  const bool has_sets = !m.set_masks.empty(), has_matrix = m.feasible.size() > 0;
  if (!has_sets && !has_matrix) return true;
  const int part = order[k];
  const auto& sets = has_sets ? m.set_masks[static_cast<std::size_t>(part)] : std::vector<relations::PartMask>{};
  if (strict && has_sets) {
    for (const auto& set : sets) {
      bool with_all = true;
      for (std::size_t i = 0; i < k; ++i) with_all = with_all && mask_has(set, order[i]);
      if (with_all) return true;
    }
    return false;
  }
  for (std::size_t i = 0; i < k; ++i) {
    bool feasible = false;
    if (has_matrix) {
      feasible = m.feasible(order[i], part) == 1;
    } else {
      for (const auto& set : sets) feasible = feasible || mask_has(set, order[i]);
    }
    if (!feasible) return false;
  }
  return true;
}

/// SPEC 4.2 eqs. 6-7: f_d = H / (12 (N - 1)), H = max over k >= 2 of sum_{i<k} X^cs(P_{O_i}, P_{O_k}).
inline double reference_difficulty(const relations::RelationSet& rs, const std::vector<int>& order) {
  const double n = static_cast<double>(order.size());
  int h = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    int sum = 0;
    for (std::size_t i = 0; i < k; ++i) sum += rs.doc(order[i], order[k]);
    h = std::max(h, sum);
  }
  return h / (12.0 * (n - 1.0));
}

/// SPEC 4.2 eqs. 9-11: f_e = [N^tc / (N - 1) + D / (N D_max)] / 2, N^tc the label changes between
/// consecutive steps, D the path through consecutive part centres, D_max the largest distance
/// between any two part centres.
inline double reference_efficiency(const relations::RelationSet& rs, const std::vector<int>& order) {
  const double n = static_cast<double>(order.size());
  int changes = 0;
  double path = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto& now = rs.parts[static_cast<std::size_t>(order[k])];
    const auto& before = rs.parts[static_cast<std::size_t>(order[k - 1])];
    if (now.label != before.label) ++changes;
    path += (now.centroid - before.centroid).norm();
  }
  double longest = 0.0;
  for (const auto& a : rs.parts)
    for (const auto& b : rs.parts) longest = std::max(longest, (a.centroid - b.centroid).norm());
  const double path_term = longest > 0.0 ? path / (n * longest) : 0.0;
  return (changes / (n - 1.0) + path_term) / 2.0;
}

/// SPEC 4.2 eq. 5 with the lookup and normalisation of docs/formats.md: f_u = sum over the N steps
/// of (pick / pick_max + transport / transport_max + assembly / assembly_max) / 3N, the assembly
/// score from the entry whose `with` equals the earlier parts within the part's context (the union
/// of its entries' `with`), 1 when there is none; the transport score that entry's `transport`
/// when it has one, else the part's; transport_max over both kinds; x / 0 counts as 0.
inline double reference_uncertainty(const relations::RelationSet& rs, const std::vector<int>& order) {
  const auto& scores = rs.motion.value().uncertainty;
  double pick_max = 0.0, transport_max = 0.0, assembly_max = 0.0;
  for (const auto& s : scores) {
    pick_max = std::max(pick_max, s.pick);
    transport_max = std::max(transport_max, s.transport);
    for (const auto& a : s.assembly) {
      assembly_max = std::max(assembly_max, a.score);
      if (a.transport) transport_max = std::max(transport_max, *a.transport);
    }
  }
  const auto ratio = [](double score, double max) { return max > 0.0 ? score / max : 0.0; };
  const int parts = rs.size();
  double sum = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& s = scores[static_cast<std::size_t>(order[k])];
    double assembly = 1.0, transport = s.transport;
    for (const auto& entry : s.assembly) {
      bool equal = true;
      for (int p = 0; p < parts && equal; ++p) {
        bool in_context = false;
        for (const auto& other : s.assembly) in_context = in_context || mask_has(other.with, p);
        if (!in_context) continue;
        const bool earlier = std::find(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), p) !=
                             order.begin() + static_cast<std::ptrdiff_t>(k);
        equal = earlier == mask_has(entry.with, p);
      }
      if (equal) {
        assembly = ratio(entry.score, assembly_max);
        if (entry.transport) transport = *entry.transport;
        break;
      }
    }
    sum += ratio(s.pick, pick_max) + ratio(transport, transport_max) + assembly;
  }
  return sum / (3.0 * parts);
}

/// The whole of SPEC 4.1-4.2 for one order (base first).
inline ReferenceEvaluation reference_evaluate(const relations::RelationSet& rs, const std::vector<int>& order,
                                              const ReferenceOptions& options) {
  ReferenceEvaluation e;
  for (std::size_t k = 1; k < order.size(); ++k) {
    e.violations += reference_sequence_feasible(rs, order, k, options.strict) ? 0 : 1;
    e.violations += reference_connected(rs, order, k) ? 0 : 1;
    e.violations += reference_motion_feasible(rs, order, k, options.strict) ? 0 : 1;
  }
  const bool available = e.violations == 0;
  if (options.difficulty) e.f.push_back(available ? reference_difficulty(rs, order) : 1.0);
  if (options.efficiency) e.f.push_back(available ? reference_efficiency(rs, order) : 1.0);
  if (options.uncertainty) e.f.push_back(available ? reference_uncertainty(rs, order) : 1.0);
  return e;
}

/// Objective vectors equal up to the rounding of two different evaluation orders.
inline bool same_objectives(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-12) return false;
  return true;
}

/// Pareto dominance (all minimised) with the same rounding allowance.
inline bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i] + 1e-12) return false;
    better = better || a[i] < b[i] - 1e-12;
  }
  return better;
}

inline double sum_of(const std::vector<double>& f) { return std::accumulate(f.begin(), f.end(), 0.0); }

/// Every order of a product (base first) by the reference: the available ones, their distinct
/// non-dominated objective vectors and the best (SPEC 4.3: smallest sum, then smallest max).
struct Enumeration {
  std::vector<std::vector<double>> available;  ///< objective vectors of the available orders
  std::vector<std::vector<double>> front;      ///< the non-dominated ones, distinct
  std::vector<double> best;                    ///< empty when no order is available
  std::size_t orders = 0;
  [[nodiscard]] bool any_available() const { return !available.empty(); }
};

/// Enumerates all (N - 1)! orders; `visit(order, evaluation)` sees each one (to compare another
/// evaluator with the reference).
template <class Visit>
Enumeration enumerate_by_reference(const relations::RelationSet& rs, const ReferenceOptions& options, Visit visit) {
  std::vector<int> rest;
  for (int i = 0; i < rs.size(); ++i)
    if (i != rs.base_index()) rest.push_back(i);
  Enumeration out;
  const auto better = [](const std::vector<double>& a, const std::vector<double>& b) {
    const double sa = sum_of(a), sb = sum_of(b);
    if (std::abs(sa - sb) > 1e-12) return sa < sb;
    return *std::max_element(a.begin(), a.end()) < *std::max_element(b.begin(), b.end()) - 1e-12;
  };
  do {
    std::vector<int> order{rs.base_index()};
    order.insert(order.end(), rest.begin(), rest.end());
    const ReferenceEvaluation e = reference_evaluate(rs, order, options);
    ++out.orders;
    visit(order, e);
    if (e.violations != 0) continue;
    if (out.best.empty() || better(e.f, out.best)) out.best = e.f;
    out.available.push_back(e.f);
  } while (std::next_permutation(rest.begin(), rest.end()));
  for (const auto& a : out.available)
    if (std::none_of(out.available.begin(), out.available.end(), [&](const auto& b) { return dominates(b, a); }) &&
        std::none_of(out.front.begin(), out.front.end(), [&](const auto& f) { return same_objectives(f, a); }))
      out.front.push_back(a);
  return out;
}

}  // namespace asmplan::sequencing::testing
