// A generated bolted joint with cosmetic threads (SPEC 3), the geometry of the STEP product
// plate_bolts (datasets/step_products.cpp) around one of its bolts: a round plate (radius 30 mm,
// z 0..10) with a 3.3 mm clearance hole, an M6 bolt modelled at its major diameter (shank radius
// 3, z -8..10, head radius 5, z 10..14) and a nut under the plate with its bore at the minor
// diameter (radius 2.459, outer radius 5, z -5..0). Assembled, bolt and nut interfere by the
// thread's depth, 0.54 mm radially, over the nut's height; the bolt's tip protrudes 3 mm below
// the nut. All round parts share 24 segments.
#pragma once

#include "geometry/assembly.hpp"
#include "geometry/primitives.hpp"
#include "datasets/shapes.hpp"
#include "tests/geometry/fixtures.hpp"

namespace asmplan::motion::testing {

struct ThreadedJoint {
  static constexpr int kPlate = 0, kBolt = 1, kNut = 2;
  static constexpr double kBoltTip = -8.0, kNutTop = 0.0, kNutBottom = -5.0;
  static constexpr int kSegments = 24;
};

inline geometry::Assembly threaded_joint() {
  using J = ThreadedJoint;
  geometry::Assembly a;
  using geometry::TaskLabel;
  using geometry::testing::make_part;
  a.parts.push_back(make_part("plate", geometry::tube(3.3, 30.0, 0.0, 10.0, J::kSegments), TaskLabel::plate));
  a.parts.push_back(make_part("bolt", datasets::revolved({{3.0, J::kBoltTip}, {3.0, 10.0}, {5.0, 10.0}, {5.0, 14.0}}, J::kSegments),
                              TaskLabel::bolt));
  a.parts.push_back(make_part("nut", geometry::tube(2.459, 5.0, J::kNutBottom, J::kNutTop, J::kSegments), TaskLabel::nut));
  a.parts[J::kPlate].is_base = true;
  return a;
}

}  // namespace asmplan::motion::testing
