#include "relations/mesh_topology.hpp"

#include <functional>
#include <unordered_map>

namespace asmplan::relations {

std::vector<int> welded_ids(const geometry::Mesh& mesh) {
  struct Hash {
    std::size_t operator()(const Eigen::Vector3d& p) const {
      std::size_t h = 0;
      for (int i = 0; i < 3; ++i) h = h * 1000003U ^ std::hash<double>{}(p[i] + 0.0);  // +0.0: -0 hashes as 0
      return h;
    }
  };
  struct Equal {
    bool operator()(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const { return a == b; }
  };
  std::unordered_map<Eigen::Vector3d, int, Hash, Equal> first;
  first.reserve(mesh.vertices.size());
  std::vector<int> id(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    id[v] = first.try_emplace(mesh.vertices[v], static_cast<int>(v)).first->second;
  return id;
}

}  // namespace asmplan::relations
