// The collision shapes' stable feature ids (SPEC 5.4: "a planar face group or a cylinder of the
// relations analysis"; issue 9: a cone is one feature too). The chainsaw's countersinks were 16
// "cylinder" ids and 2 facet ids over their 48 facets, so a part landing in one arrived at up to
// 18 features (docs/performance.md, "The chainsaw with lead-ins ...").
#include "motion/shape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "datasets/chainsaw.hpp"

namespace asmplan::motion {
namespace {

TEST(Shape, EachChainsawCountersinkIsOneConeFeature) {
  // P1's countersink at the motor bore and P3's at its opening, both about the motor's axis
  // x = 70, y = 50, at 35 degrees from their faces: every triangle whose normal leans 35 degrees
  // from the axis within 30 mm of it.
  const datasets::Dataset chainsaw = datasets::chainsaw();
  for (const char* name : {"P1", "P3"}) {
    const auto part = std::find_if(chainsaw.parts.begin(), chainsaw.parts.end(),
                                   [&](const datasets::DatasetPart& p) { return p.name == name; });
    ASSERT_NE(part, chainsaw.parts.end());
    const ShapePtr shape = make_shape(name, part->mesh);
    std::set<SurfaceId> ids;
    std::size_t triangles = 0;
    for (std::size_t t = 0; t < part->mesh.triangles.size(); ++t) {
      const Eigen::Vector3d& n = shape->normal(static_cast<int>(t));
      const Eigen::Vector3d c = (part->mesh.corner(t, 0) + part->mesh.corner(t, 1) + part->mesh.corner(t, 2)) / 3.0;
      if (std::abs(std::abs(n.z()) - std::cos(35.0 * EIGEN_PI / 180.0)) > 1e-3 || (c.head<2>() - Eigen::Vector2d(70, 50)).norm() > 30.0)
        continue;
      ids.insert(shape->surface(static_cast<int>(t)));
      ++triangles;
    }
    EXPECT_GE(triangles, 96U) << name;  // 48 facets, two triangles or more each
    ASSERT_EQ(ids.size(), 1U) << name;
    EXPECT_EQ(ids.begin()->kind, SurfaceId::Kind::cone) << name;
  }
}

}  // namespace
}  // namespace asmplan::motion
