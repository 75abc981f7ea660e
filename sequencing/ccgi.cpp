#include "sequencing/ccgi.hpp"

#include <algorithm>
#include <numeric>

namespace asmplan::sequencing {

namespace {

std::size_t uniform_index(std::size_t size, Rng& rng) {
  return std::uniform_int_distribution<std::size_t>(0, size - 1)(rng);
}

}  // namespace

const char* to_string(Init init) { return init == Init::ccgi ? "ccgi" : "random"; }

Order ccgi_order(const relations::PartGraph& graph, int base, Rng& rng) {
  const auto n = boost::num_vertices(graph);
  std::vector<char> seen(n, 0);  // placed or in the frontier
  Order order;
  order.reserve(n);
  std::vector<int> frontier;
  auto place = [&](int part) {
    order.push_back(part);
    for (auto v : boost::make_iterator_range(boost::adjacent_vertices(static_cast<std::size_t>(part), graph)))
      if (!seen[v]) {
        seen[v] = 1;
        frontier.push_back(static_cast<int>(v));
      }
  };
  seen[static_cast<std::size_t>(base)] = 1;
  place(base);
  while (!frontier.empty()) {
    const std::size_t pick = uniform_index(frontier.size(), rng);
    const int part = frontier[pick];
    frontier[pick] = frontier.back();
    frontier.pop_back();
    place(part);
  }
  std::vector<int> rest;
  for (std::size_t v = 0; v < n; ++v)
    if (!seen[v]) rest.push_back(static_cast<int>(v));
  std::shuffle(rest.begin(), rest.end(), rng);
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

Order random_order(int parts, int base, Rng& rng) {
  Order order(static_cast<std::size_t>(parts));
  std::iota(order.begin(), order.end(), 0);
  std::swap(order[0], order[static_cast<std::size_t>(base)]);
  std::shuffle(order.begin() + 1, order.end(), rng);
  return order;
}

std::vector<int> unreachable_parts(const relations::PartGraph& graph, int base) {
  const auto n = boost::num_vertices(graph);
  std::vector<char> reached(n, 0);
  std::vector<std::size_t> stack{static_cast<std::size_t>(base)};
  reached[static_cast<std::size_t>(base)] = 1;
  while (!stack.empty()) {
    const auto v = stack.back();
    stack.pop_back();
    for (auto w : boost::make_iterator_range(boost::adjacent_vertices(v, graph)))
      if (!reached[w]) {
        reached[w] = 1;
        stack.push_back(w);
      }
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < n; ++v)
    if (!reached[v]) out.push_back(static_cast<int>(v));
  return out;
}

std::vector<Order> initial_population(const relations::PartGraph& graph, int base, Init init, std::size_t size, Rng& rng) {
  std::vector<Order> population;
  population.reserve(size);
  for (std::size_t i = 0; i < size; ++i)
    population.push_back(init == Init::ccgi ? ccgi_order(graph, base, rng)
                                            : random_order(static_cast<int>(boost::num_vertices(graph)), base, rng));
  return population;
}

}  // namespace asmplan::sequencing
