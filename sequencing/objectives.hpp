#pragma once
/// The objectives of SPEC 4.2 for an available order (all minimised, 0 best, 1 worst): difficulty
/// f_d (eqs. 6-7), efficiency f_e (eqs. 9-11) and uncertainty f_u (eq. 5).
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "relations/relation_set.hpp"
#include "sequencing/constraints.hpp"

namespace asmplan::sequencing {

enum class ObjectiveKind { difficulty, efficiency, uncertainty };
const char* to_string(ObjectiveKind kind);
/// Parses a comma-separated list of d|e|u (or difficulty|efficiency|uncertainty) into the
/// canonical order d, e, u. Throws InputError on an empty list, an unknown or a repeated name.
std::vector<ObjectiveKind> parse_objectives(std::string_view text);

/// Precomputed data of the three objectives for one product.
class Objectives {
 public:
  explicit Objectives(const relations::RelationSet& relations);

  /// f_d = H / (12 (N - 1)), H = max_{k>=2} sum_{i<k} X^cs(P_{O_i}, P_{O_k}) (eqs. 6-7).
  [[nodiscard]] double difficulty(std::span<const int> order) const;
  /// H of eq. 6, the largest summed degree of constraint one step meets.
  [[nodiscard]] int max_constraint(std::span<const int> order) const;
  /// f_e = [N^tc / (N - 1) + D / (N D_max)] / 2 (eqs. 9-11), N^tc counting label changes.
  [[nodiscard]] double efficiency(std::span<const int> order) const;
  /// N^tc of eq. 9: steps k >= 2 whose task label differs from step k - 1's.
  [[nodiscard]] int task_changes(std::span<const int> order) const;
  /// D of eq. 10: the path length through consecutive part centres.
  [[nodiscard]] double travel(std::span<const int> order) const;
  [[nodiscard]] double max_distance() const { return max_distance_; }
  /// f_u = sum_k sum_{T in p,t,a} US(pi^T) / US^T_max / (3N) (eq. 5); needs uncertainty data.
  [[nodiscard]] double uncertainty(std::span<const int> order) const;
  [[nodiscard]] bool has_uncertainty() const { return !scores_.empty(); }
  /// US(pi^a) of placing `part` after exactly `earlier`, divided by US^a_max: the entry whose
  /// subassembly equals `earlier` restricted to the parts the part's entries mention; 1 (the
  /// worst) when the motion data has no entry for that subassembly (docs/formats.md).
  [[nodiscard]] double assembly_uncertainty(int part, const PartSet& earlier) const;
  /// US(pi^t) of bringing `part` to its pre-insertion pose after exactly `earlier`, divided by
  /// US^t_max: the matching assembly entry's transport score (SPEC 5.8: the transport ends at
  /// that task's start), else the part's transport score.
  [[nodiscard]] double transport_uncertainty(int part, const PartSet& earlier) const;

 private:
  /// The assembly entry of `part` whose subassembly equals `earlier` within the part's context; null when none.
  [[nodiscard]] const relations::MotionData::AssemblyScore* assembly_entry(int part, const PartSet& earlier) const;
  /// The normalised assembly and transport scores of an entry (null: none matched).
  [[nodiscard]] double assembly_term(const relations::MotionData::AssemblyScore* entry) const;
  [[nodiscard]] double transport_term(int part, const relations::MotionData::AssemblyScore* entry) const;

  int parts_;
  relations::IntMatrix doc_;
  std::vector<int> label_;            // label id per part
  Eigen::MatrixXd distance_;          // centre-to-centre distances
  double max_distance_ = 0.0;
  std::vector<relations::MotionData::Scores> scores_;
  std::vector<relations::PartMask> context_;  // per part: union of its assembly entries' subassemblies
  double pick_max_ = 0.0, transport_max_ = 0.0, assembly_max_ = 0.0;
};

}  // namespace asmplan::sequencing
