#pragma once
/// Welding by position: the connectivity that the surface analysis and the inside test need from
/// meshes whose triangles may repeat vertices (triangle soups, merged primitives).
#include <vector>

#include "geometry/mesh.hpp"

namespace asmplan::relations {

/// Canonical vertex id per mesh vertex: the index of the first vertex at exactly the same position.
std::vector<int> welded_ids(const geometry::Mesh& mesh);

}  // namespace asmplan::relations
