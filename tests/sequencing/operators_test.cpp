// CCGI, random initialisation, the permutation operators and random keys (SPEC 4.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "relations/part_graph.hpp"
#include "sequencing/ccgi.hpp"
#include "sequencing/permutation_operators.hpp"
#include "sequencing/random_keys.hpp"
#include "seq_fixtures.hpp"

namespace asmplan::sequencing {
namespace {

std::string part_name(int i) {
  std::string name = "p";  // (not "p" + ...: GCC 12 -Wrestrict false positive at -O3)
  name += std::to_string(i);
  return name;
}

/// A product of n parts with random contacts (each pair with probability p) and base `base`.
relations::RelationSet random_graph_product(int n, double p, int base, Rng& rng) {
  relations::RelationSet rs;
  for (int i = 0; i < n; ++i) rs.parts.push_back({i, part_name(i), "graspable", i == base, {}, 1.0});
  rs.contact = relations::IntMatrix::Zero(n, n);
  std::bernoulli_distribution edge(p);
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k)
      if (edge(rng)) rs.contact(i, k) = rs.contact(k, i) = 1;
  rs.free = relations::IntMatrix::Ones(n, n);
  rs.doc = rs.contact;
  return rs;
}

bool is_permutation_with_base_first(const Order& order, int n, int base) {
  if (static_cast<int>(order.size()) != n || order.front() != base) return false;
  Order sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i)
    if (sorted[static_cast<std::size_t>(i)] != i) return false;
  return true;
}

TEST(Ccgi, EveryOrderIsConnectedWhenTheGraphIs) {
  Rng rng(7);
  int connected_products = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 10, base = trial % n;
    const auto rs = random_graph_product(n, 0.35, base, rng);
    const auto graph = relations::build_part_graph(rs);
    const auto unreachable = unreachable_parts(graph, base);
    const Constraints constraints(rs, Feasibility::pairwise);
    for (int draw = 0; draw < 10; ++draw) {
      const Order order = ccgi_order(graph, base, rng);
      ASSERT_TRUE(is_permutation_with_base_first(order, n, base));
      // Every part reachable from the base comes before every unreachable one and touches an
      // earlier part; each unreachable part then adds at most one violation.
      const int violations = constraints.violations(order);
      if (unreachable.empty()) {
        EXPECT_EQ(violations, 0);
        ++connected_products;
      } else {
        EXPECT_GE(violations, 1);
        EXPECT_LE(violations, static_cast<int>(unreachable.size()));
        const std::set<int> tail(order.end() - static_cast<std::ptrdiff_t>(unreachable.size()), order.end());
        EXPECT_EQ(tail, std::set<int>(unreachable.begin(), unreachable.end()));
      }
    }
  }
  EXPECT_GT(connected_products, 200);  // the test did see connected products
}

TEST(Ccgi, ReachesEveryConnectedOrderOfAStar) {
  // Base 0 touching 1, 2, 3: all 3! orders are connected and CCGI must produce each.
  auto rs = sequencing::testing::small_product();
  rs.contact.setZero();
  for (int k = 1; k < 4; ++k) rs.contact(0, k) = rs.contact(k, 0) = 1;
  rs.contact(3, 4) = rs.contact(4, 3) = 1;
  const auto graph = relations::build_part_graph(rs);
  Rng rng(3);
  std::set<Order> seen;
  for (int i = 0; i < 500; ++i) seen.insert(ccgi_order(graph, 0, rng));
  // 4 can only follow 3; orders: 1,2,3 permuted with 4 anywhere after 3.
  EXPECT_EQ(seen.size(), 12U);
  for (const auto& o : seen) EXPECT_LT(std::find(o.begin(), o.end(), 3), std::find(o.begin(), o.end(), 4));
}

TEST(Ccgi, RandomInitKeepsTheBaseFirst) {
  Rng rng(11);
  std::set<Order> seen;
  for (int i = 0; i < 300; ++i) {
    const Order o = random_order(4, 2, rng);
    ASSERT_TRUE(is_permutation_with_base_first(o, 4, 2));
    seen.insert(o);
  }
  EXPECT_EQ(seen.size(), 6U);
}

class OperatorTest : public ::testing::TestWithParam<int> {};

TEST_P(OperatorTest, KeepsTheBaseFirstAndAPermutation) {
  const int n = GetParam();
  Rng rng(static_cast<std::uint64_t>(n));
  std::vector<void (*)(Order&, Rng&)> mutations = {swap_mutation, insertion_mutation, cut_and_paste_mutation,
                                                   break_and_join_mutation};
  for (int draw = 0; draw < 300; ++draw) {
    const int base = draw % n;
    const Order a = random_order(n, base, rng), b = random_order(n, base, rng);
    const Order child = order_crossover(a, b, rng);
    ASSERT_TRUE(is_permutation_with_base_first(child, n, base));
    for (auto mutate : mutations) {
      Order x = a;
      mutate(x, rng);
      ASSERT_TRUE(is_permutation_with_base_first(x, n, base));
      if (n >= 4) {
        EXPECT_NE(x, a);  // every operator changes an order it can change
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, OperatorTest, ::testing::Values(1, 2, 3, 4, 5, 9, 14));

/// Whether `c` is OX(a, b) for some slice [lo, hi] of the tail: c keeps a's slice in place and the
/// other positions, read cyclically from hi + 1, hold the remaining parts in the order b has them
/// read cyclically from hi + 1.
bool is_order_crossover(const Order& a, const Order& b, const Order& c) {
  const std::size_t n = a.size(), tail = n - 1;
  for (std::size_t lo = 1; lo < n; ++lo)
    for (std::size_t hi = lo; hi < n; ++hi) {
      if (!std::equal(a.begin() + static_cast<std::ptrdiff_t>(lo), a.begin() + static_cast<std::ptrdiff_t>(hi + 1),
                      c.begin() + static_cast<std::ptrdiff_t>(lo)))
        continue;
      const std::set<int> slice(a.begin() + static_cast<std::ptrdiff_t>(lo), a.begin() + static_cast<std::ptrdiff_t>(hi + 1));
      std::vector<int> from_b, in_c;
      for (std::size_t s = 0; s < tail; ++s) {
        const std::size_t p = (hi + s) % tail + 1;
        if (!slice.contains(b[p])) from_b.push_back(b[p]);
        if (p < lo || p > hi) in_c.push_back(c[p]);
      }
      if (from_b == in_c) return true;
    }
  return false;
}

TEST(Operators, OrderCrossoverKeepsASliceOfTheFirstParentInPlace) {
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const Order a = random_order(8, 0, rng), b = random_order(8, 0, rng);
    EXPECT_TRUE(is_order_crossover(a, b, order_crossover(a, b, rng)));
  }
  // A child that keeps no slice of a in place is not an OX child.
  EXPECT_FALSE(is_order_crossover(Order{0, 1, 2, 3}, Order{0, 3, 2, 1}, Order{0, 2, 3, 1}));
}

TEST(Operators, BreakAndJoinSwapsTheTwoPiecesOfTheTail) {
  Rng rng(9);
  const Order a{3, 0, 1, 2, 4, 5};
  std::set<Order> seen;
  for (int i = 0; i < 200; ++i) {
    Order x = a;
    break_and_join_mutation(x, rng);
    seen.insert(x);
  }
  const std::set<Order> expected = {{3, 1, 2, 4, 5, 0}, {3, 2, 4, 5, 0, 1}, {3, 4, 5, 0, 1, 2}, {3, 5, 0, 1, 2, 4}};
  EXPECT_EQ(seen, expected);
}

TEST(Operators, CutAndPasteMovesOneContiguousBlock) {
  Rng rng(13);
  const Order a{0, 1, 2, 3, 4, 5, 6};
  for (int i = 0; i < 200; ++i) {
    Order x = a;
    cut_and_paste_mutation(x, rng);
    // Some block [s, s + len) of a appears contiguously in x, and removing it from both leaves the
    // same sequence.
    bool explained = false;
    for (std::size_t s = 1; s < a.size() && !explained; ++s)
      for (std::size_t len = 1; s + len <= a.size() && !explained; ++len) {
        const Order block(a.begin() + static_cast<std::ptrdiff_t>(s), a.begin() + static_cast<std::ptrdiff_t>(s + len));
        const auto at = std::search(x.begin(), x.end(), block.begin(), block.end());
        if (at == x.end()) continue;
        Order x_rest(x.begin(), at), a_rest(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(s));
        x_rest.insert(x_rest.end(), at + static_cast<std::ptrdiff_t>(len), x.end());
        a_rest.insert(a_rest.end(), a.begin() + static_cast<std::ptrdiff_t>(s + len), a.end());
        explained = x_rest == a_rest;
      }
    EXPECT_TRUE(explained);
  }
}

TEST(Operators, VariationAppliesItsRates) {
  PermutationRates none{1.0, 0.0, 0.0, 0.0, 0.0};
  const PermutationVariation quiet(none);
  Rng rng(1);
  Order x{0, 1, 2, 3, 4};
  for (int i = 0; i < 50; ++i) quiet.mutate(x, rng);
  EXPECT_EQ(x, (Order{0, 1, 2, 3, 4}));
  const PermutationVariation swaps(PermutationRates{1.0, 1.0, 0.0, 0.0, 0.0});
  swaps.mutate(x, rng);
  int moved = 0;
  for (int i = 0; i < 5; ++i) moved += x[static_cast<std::size_t>(i)] != i ? 1 : 0;
  EXPECT_EQ(moved, 2);
}

TEST(RandomKeys, DecodeSortsNonBasePartsByKey) {
  EXPECT_EQ(decode_keys({0.9, 0.1, 0.5}, 4, 2), (Order{2, 1, 3, 0}));  // keys of parts 0, 1, 3
  EXPECT_EQ(decode_keys({0.5, 0.5, 0.1}, 4, 0), (Order{0, 3, 1, 2}));  // ties by index
  Rng rng(4);
  for (int i = 0; i < 100; ++i) {
    const Order order = random_order(9, i % 9, rng);
    const auto keys = encode_keys(order, i % 9, rng);
    ASSERT_EQ(keys.size(), 8U);
    for (double k : keys) EXPECT_TRUE(k >= 0.0 && k < 1.0);
    EXPECT_EQ(decode_keys(keys, 9, i % 9), order);
  }
}

}  // namespace
}  // namespace asmplan::sequencing
