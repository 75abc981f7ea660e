#include "relations/mesh_topology.hpp"

#include <bit>
#include <cstdint>
#include <cstring>

namespace asmplan::relations {

namespace {

/// Bits of a coordinate with -0 read as +0 (equal positions hash alike; NaN never equals itself,
/// so a NaN vertex keeps its own id whatever its bits).
std::uint64_t coordinate_bits(double x) {
  const double canonical = x + 0.0;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &canonical, sizeof bits);
  return bits;
}

std::uint64_t position_hash(const Eigen::Vector3d& p) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < 3; ++i) {
    h ^= coordinate_bits(p[i]) + 0x9e3779b97f4a7c15ULL + (h << 6U) + (h >> 2U);
    h *= 0xff51afd7ed558ccdULL;
  }
  return h ^ (h >> 33U);
}

}  // namespace

// Open addressing over vertex indices (linear probing, at most half full): one flat array instead
// of a node per vertex, so a 1M-triangle part welds without half a million allocations (issue 12).
std::vector<int> welded_ids(const geometry::Mesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  const std::size_t capacity = std::bit_ceil(2 * n + 1);
  const std::size_t mask = capacity - 1;
  std::vector<int> slot(capacity, -1);  // index of the first vertex at a position, or -1
  std::vector<int> id(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3d& p = mesh.vertices[v];
    std::size_t s = position_hash(p) & mask;
    while (slot[s] >= 0 && mesh.vertices[static_cast<std::size_t>(slot[s])] != p) s = (s + 1) & mask;
    if (slot[s] < 0) slot[s] = static_cast<int>(v);
    id[v] = slot[s];
  }
  return id;
}

}  // namespace asmplan::relations
