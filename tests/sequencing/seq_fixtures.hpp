#pragma once
// Small hand-built products shared by the sequencing tests.
#include <cstdint>
#include <string>
#include <vector>

#include "relations/relation_set.hpp"

namespace asmplan::sequencing::testing {

inline relations::PartMask mask_of(std::initializer_list<int> parts) {
  relations::PartMask m(1, 0);
  for (int p : parts) m[0] |= std::uint64_t{1} << p;
  return m;
}

/// Five parts: 0 base (plate), 1 a, 2 b (graspable), 3 s1, 4 s2 (screws), centroids
/// (0,0,0) (10,0,0) (10,10,0) (0,10,0) (0,0,10). Contacts and DoC: 0-1 5, 0-2 5, 1-2 8, 2-3 10,
/// 0-4 10, 3-4 8. Removal candidates d0 = +z, d1 = +x, all free except: b leaves the base only
/// along d0 and a only along d1 (pairwise fine after {0, 1}, strictly not); s2 blocks s1 fully.
/// With `motion`: part a has two motion sets, feasible with {0, 3, 4} and with {2, 3, 4}, everyone
/// else one set feasible with all; uncertainty scores as in problem_test.cpp.
inline relations::RelationSet small_product(bool motion = false) {
  relations::RelationSet rs;
  const std::vector<std::tuple<std::string, std::string, Eigen::Vector3d>> parts = {
      {"base", "plate", {0, 0, 0}}, {"a", "graspable", {10, 0, 0}}, {"b", "graspable", {10, 10, 0}},
      {"s1", "screw", {0, 10, 0}},  {"s2", "screw", {0, 0, 10}}};
  for (std::size_t i = 0; i < parts.size(); ++i)
    rs.parts.push_back({static_cast<int>(i), std::get<0>(parts[i]), std::get<1>(parts[i]), i == 0, std::get<2>(parts[i]), 1.0});
  const int n = 5;
  rs.contact = relations::IntMatrix::Zero(n, n);
  rs.doc = relations::IntMatrix::Zero(n, n);
  for (auto [i, k, doc] : std::vector<std::tuple<int, int, int>>{{0, 1, 5}, {0, 2, 5}, {1, 2, 8}, {2, 3, 10}, {0, 4, 10}, {3, 4, 8}}) {
    rs.contact(i, k) = rs.contact(k, i) = 1;
    rs.doc(i, k) = rs.doc(k, i) = doc;
  }
  rs.doc_table = rs.doc;
  rs.free = relations::IntMatrix::Ones(n, n);
  rs.free.diagonal().setZero();
  rs.free(4, 3) = 0;
  for (int k = 0; k < n; ++k) {
    relations::Removal r;
    r.part = k;
    r.directions = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()};
    r.free_mask.assign(n, {0b11});
    rs.removal.push_back(r);
  }
  rs.removal[2].free_mask[0] = {0b01};
  rs.removal[2].free_mask[1] = {0b10};
  rs.removal[3].free_mask[4] = {0b00};
  if (motion) {
    relations::MotionData m;
    m.set_masks.assign(n, {mask_of({0, 1, 2, 3, 4})});
    m.set_masks[1] = {mask_of({0, 3, 4}), mask_of({2, 3, 4})};
    const double pick[] = {1, 1, 2, 1, 4}, transport[] = {0, 1, 1, 1, 1};
    const std::vector<std::vector<std::pair<relations::PartMask, double>>> assembly = {
        {{mask_of({}), 1.0}},
        {{mask_of({0}), 2.0}, {mask_of({0, 2}), 4.0}},
        {{mask_of({0}), 3.0}, {mask_of({0, 1}), 1.0}},
        {{mask_of({2}), 2.0}},
        {{mask_of({0, 3}), 2.0}, {mask_of({0}), 8.0}}};
    for (int k = 0; k < n; ++k) {
      relations::MotionData::Scores s;
      s.pick = pick[k];
      s.transport = transport[k];
      for (const auto& [with, score] : assembly[static_cast<std::size_t>(k)]) s.assembly.push_back({with, score, std::nullopt});
      m.uncertainty.push_back(s);
    }
    rs.motion = m;
  }
  return rs;
}

}  // namespace asmplan::sequencing::testing
