#include "relations/mesh_topology.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/primitives.hpp"

namespace asmplan::relations {
namespace {

// The id of a vertex is the index of the first vertex at exactly its position: -0 and +0 are one
// position, a NaN vertex matches nothing (not even itself), a position differing in the last bit
// is another.
TEST(WeldedIds, FirstVertexAtExactlyTheSamePosition) {
  geometry::Mesh mesh;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mesh.vertices = {{1, 2, 3}, {0.0, 0, 0}, {1, 2, 3}, {-0.0, 0, -0.0}, {nan, 0, 0},
                   {nan, 0, 0}, {1, 2, std::nextafter(3.0, 4.0)}, {1, 2, 3}};
  EXPECT_EQ(welded_ids(mesh), (std::vector<int>{0, 1, 0, 1, 4, 5, 6, 0}));
  EXPECT_TRUE(welded_ids(geometry::Mesh{}).empty());
}

// A UV sphere repeats no vertex: every id is its own index; merged with itself, the second copy's
// vertices weld to the first's.
TEST(WeldedIds, MergedCopiesWeldToTheFirst) {
  const geometry::Mesh sphere = geometry::sphere({0, 0, 0}, 10.0, 40, 80);
  const geometry::Mesh twice = geometry::merged({sphere, sphere});
  const std::vector<int> id = welded_ids(twice);
  const std::size_t n = sphere.vertices.size();
  ASSERT_EQ(id.size(), 2 * n);
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_EQ(id[v], static_cast<int>(v));
    EXPECT_EQ(id[n + v], static_cast<int>(v));
  }
}

}  // namespace
}  // namespace asmplan::relations
