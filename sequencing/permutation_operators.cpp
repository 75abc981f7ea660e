#include "sequencing/permutation_operators.hpp"

#include <algorithm>

namespace asmplan::sequencing {

namespace {

/// Uniform position in [first, last].
std::size_t position(std::size_t first, std::size_t last, Rng& rng) {
  return std::uniform_int_distribution<std::size_t>(first, last)(rng);
}

bool chance(double p, Rng& rng) { return p > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }

}  // namespace

Order order_crossover(const Order& a, const Order& b, Rng& rng) {
  const std::size_t n = a.size();
  if (n < 3) return a;
  std::size_t lo = position(1, n - 1, rng), hi = position(1, n - 1, rng);
  if (lo > hi) std::swap(lo, hi);
  Order child(n, -1);
  std::vector<char> used(n, 0);
  child[0] = a[0];
  used[static_cast<std::size_t>(a[0])] = 1;
  for (std::size_t p = lo; p <= hi; ++p) {
    child[p] = a[p];
    used[static_cast<std::size_t>(a[p])] = 1;
  }
  // Fill from b, reading and writing the tail cyclically from just after the slice.
  const std::size_t tail = n - 1;
  std::size_t write = hi % tail + 1;
  for (std::size_t step = 0; step < tail; ++step) {
    const int part = b[(hi + step) % tail + 1];
    if (used[static_cast<std::size_t>(part)]) continue;
    child[write] = part;
    used[static_cast<std::size_t>(part)] = 1;
    write = write % tail + 1;
  }
  return child;
}

void swap_mutation(Order& order, Rng& rng) {
  const std::size_t n = order.size();
  if (n < 3) return;
  const std::size_t i = position(1, n - 1, rng);
  std::size_t j = position(1, n - 2, rng);
  if (j >= i) ++j;
  std::swap(order[i], order[j]);
}

void insertion_mutation(Order& order, Rng& rng) {
  const std::size_t n = order.size();
  if (n < 3) return;
  const std::size_t from = position(1, n - 1, rng);
  std::size_t to = position(1, n - 2, rng);
  if (to >= from) ++to;
  const auto first = order.begin();
  if (from < to) std::rotate(first + static_cast<std::ptrdiff_t>(from), first + static_cast<std::ptrdiff_t>(from) + 1,
                             first + static_cast<std::ptrdiff_t>(to) + 1);
  else std::rotate(first + static_cast<std::ptrdiff_t>(to), first + static_cast<std::ptrdiff_t>(from),
                   first + static_cast<std::ptrdiff_t>(from) + 1);
}

void cut_and_paste_mutation(Order& order, Rng& rng) {
  const std::size_t n = order.size();
  if (n < 4) return;  // a block shorter than the tail and somewhere else to put it
  const std::size_t tail = n - 1;
  const std::size_t length = position(1, tail - 1, rng);
  const std::size_t from = position(1, n - length, rng);
  Order block(order.begin() + static_cast<std::ptrdiff_t>(from), order.begin() + static_cast<std::ptrdiff_t>(from + length));
  order.erase(order.begin() + static_cast<std::ptrdiff_t>(from), order.begin() + static_cast<std::ptrdiff_t>(from + length));
  // n - length + 1 - 1 insertion points after the base, minus the one that restores the order.
  std::size_t to = position(1, n - length - 1, rng);
  if (to >= from) ++to;
  order.insert(order.begin() + static_cast<std::ptrdiff_t>(to), block.begin(), block.end());
}

void break_and_join_mutation(Order& order, Rng& rng) {
  const std::size_t n = order.size();
  if (n < 3) return;
  const std::size_t cut = position(2, n - 1, rng);  // first element of the second piece
  std::rotate(order.begin() + 1, order.begin() + static_cast<std::ptrdiff_t>(cut), order.end());
}

std::pair<Order, Order> PermutationVariation::crossover(const Order& a, const Order& b, Rng& rng) const {
  return {order_crossover(a, b, rng), order_crossover(b, a, rng)};
}

void PermutationVariation::mutate(Order& order, Rng& rng) const {
  if (chance(rates_.swap, rng)) swap_mutation(order, rng);
  if (chance(rates_.insertion, rng)) insertion_mutation(order, rng);
  if (chance(rates_.cut_and_paste, rng)) cut_and_paste_mutation(order, rng);
  if (chance(rates_.break_and_join, rng)) break_and_join_mutation(order, rng);
}

}  // namespace asmplan::sequencing
