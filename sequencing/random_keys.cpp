#include "sequencing/random_keys.hpp"

#include <algorithm>
#include <numeric>

namespace asmplan::sequencing {

std::vector<int> non_base_parts(int parts, int base) {
  std::vector<int> out;
  for (int i = 0; i < parts; ++i)
    if (i != base) out.push_back(i);
  return out;
}

Order decode_keys(const std::vector<double>& keys, int parts, int base) {
  const std::vector<int> others = non_base_parts(parts, base);
  std::vector<std::size_t> rank(others.size());
  std::iota(rank.begin(), rank.end(), std::size_t{0});
  std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  Order order;
  order.reserve(static_cast<std::size_t>(parts));
  order.push_back(base);
  for (std::size_t j : rank) order.push_back(others[j]);
  return order;
}

std::vector<double> encode_keys(const Order& order, int base, Rng& rng) {
  const int parts = static_cast<int>(order.size());
  std::vector<double> draws(order.size() - 1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (auto& d : draws) d = uniform(rng);
  std::sort(draws.begin(), draws.end());
  // Key of part order[p] is the p-th smallest draw; non-base part i has key slot i (i > base: i - 1).
  std::vector<double> keys(draws.size());
  for (int p = 1; p < parts; ++p) {
    const int part = order[static_cast<std::size_t>(p)];
    keys[static_cast<std::size_t>(part < base ? part : part - 1)] = draws[static_cast<std::size_t>(p - 1)];
  }
  return keys;
}

}  // namespace asmplan::sequencing
