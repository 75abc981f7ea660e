#pragma once
/// The constraints of SPEC 4.1 as tests on the set of parts placed before a step: sequence
/// feasibility (eq. 1, strict or pairwise), motion feasibility (eq. 2) and connection (eq. 3).
/// All three depend only on which parts are already there, not on their order, which is what makes
/// the availability analysis over part sets (availability.hpp) exact.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "relations/relation_set.hpp"

namespace asmplan::sequencing {

/// A set of parts of one product: bit i of word i / 64 is part i.
class PartSet {
 public:
  explicit PartSet(int parts = 0) : words_(static_cast<std::size_t>((parts + 63) / 64), 0) {}
  /// The parts of a product with at most 64 parts given as one bitmask.
  PartSet(int parts, std::uint64_t bits) : PartSet(parts) { words_[0] = bits; }
  void insert(int part) { words_[static_cast<std::size_t>(part) / 64] |= std::uint64_t{1} << (part % 64); }
  void erase(int part) { words_[static_cast<std::size_t>(part) / 64] &= ~(std::uint64_t{1} << (part % 64)); }
  [[nodiscard]] bool contains(int part) const {
    return (words_[static_cast<std::size_t>(part) / 64] >> (part % 64)) & 1U;
  }
  /// True when this set shares a part with `mask` (same word count).
  [[nodiscard]] bool intersects(std::span<const std::uint64_t> mask) const {
    for (std::size_t w = 0; w < words_.size(); ++w)
      if ((words_[w] & mask[w]) != 0) return true;
    return false;
  }
  [[nodiscard]] std::span<const std::uint64_t> words() const { return words_; }
  bool operator==(const PartSet&) const = default;

 private:
  std::vector<std::uint64_t> words_;
};

enum class Feasibility { strict, pairwise };
const char* to_string(Feasibility feasibility);

/// For every part, a list of options (removal directions, motion sets), each with the set of parts
/// that block it. A part can be placed after the set E when some option has no blocker in E.
/// Options whose blockers include another option's are dropped (they can never help), so the
/// strict test of hundreds of removal directions shrinks to a handful of word operations.
class BlockerSets {
 public:
  BlockerSets() = default;
  explicit BlockerSets(int parts) : parts_(parts), words_(static_cast<std::size_t>((parts + 63) / 64)), begin_(static_cast<std::size_t>(parts) + 1, 0) {}
  /// Adds the options of part k (k must be the next part in index order); each mask has words() words.
  void add_part(const std::vector<std::vector<std::uint64_t>>& option_blockers);
  [[nodiscard]] bool satisfied(int part, const PartSet& earlier) const;
  /// The same for products of at most 64 parts, the earlier parts as one word.
  [[nodiscard]] bool satisfied(int part, std::uint64_t earlier) const {
    for (std::size_t o = begin_[static_cast<std::size_t>(part)]; o < begin_[static_cast<std::size_t>(part) + 1]; ++o)
      if ((masks_[o] & earlier) == 0) return true;
    return false;
  }
  [[nodiscard]] std::size_t options(int part) const { return begin_[static_cast<std::size_t>(part) + 1] - begin_[static_cast<std::size_t>(part)]; }
  [[nodiscard]] std::span<const std::uint64_t> blockers(int part, std::size_t option) const;

 private:
  int parts_ = 0;
  int added_ = 0;
  std::size_t words_ = 0;
  std::vector<std::size_t> begin_;      // options of part k are [begin_[k], begin_[k+1])
  std::vector<std::uint64_t> masks_;    // option o occupies masks_[o * words_ .. (o+1) * words_)
};

/// Which constraints one step violates.
struct StepViolations {
  bool sequence = false;
  bool connection = false;
  bool motion = false;
  [[nodiscard]] int count() const { return int{sequence} + int{connection} + int{motion}; }
};

/// SPEC 4.1 for one product. `feasibility` applies to both eq. 1 and eq. 2; strict needs removal
/// masks (motion set masks), otherwise it falls back to pairwise and says so in warnings().
class Constraints {
 public:
  Constraints(const relations::RelationSet& relations, Feasibility feasibility);

  /// The constraints `part` violates when placed after exactly the parts in `earlier`.
  [[nodiscard]] StepViolations check(int part, const PartSet& earlier) const {
    return {!sequence_.satisfied(part, earlier), !earlier.intersects(contact_mask(part)),
            has_motion_ && !motion_.satisfied(part, earlier)};
  }
  /// Sum over steps k >= 2 of the constraints step k violates (0 = the order is available).
  [[nodiscard]] int violations(std::span<const int> order) const;

  [[nodiscard]] Feasibility sequence_feasibility() const { return sequence_feasibility_; }
  [[nodiscard]] bool has_motion() const { return has_motion_; }
  [[nodiscard]] Feasibility motion_feasibility() const { return motion_feasibility_; }
  [[nodiscard]] std::span<const std::uint64_t> contact_mask(int part) const {
    return std::span(contact_).subspan(static_cast<std::size_t>(part) * words_, words_);
  }
  [[nodiscard]] const BlockerSets& sequence() const { return sequence_; }
  [[nodiscard]] const BlockerSets& motion() const { return motion_; }
  [[nodiscard]] int parts() const { return parts_; }
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  int parts_;
  std::size_t words_;
  Feasibility sequence_feasibility_;
  Feasibility motion_feasibility_ = Feasibility::pairwise;
  bool has_motion_ = false;
  BlockerSets sequence_;
  BlockerSets motion_;
  std::vector<std::uint64_t> contact_;  // part k's contact neighbours at [k * words_, (k+1) * words_)
  std::vector<std::string> warnings_;
};

}  // namespace asmplan::sequencing
