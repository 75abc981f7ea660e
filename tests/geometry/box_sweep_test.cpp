#include "geometry/box_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace asmplan::geometry {
namespace {

const Eigen::AlignedBox3d kFixed(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
const Eigen::AlignedBox3d kMoving(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(4, 1, 1));  // 2 to the right

TEST(BoxSweep, TowardsTheBoxTouchesOnlyWhenLongEnough) {
  EXPECT_TRUE(sweep_misses_box(kFixed, kMoving, -Eigen::Vector3d::UnitX(), 1.9));
  EXPECT_FALSE(sweep_misses_box(kFixed, kMoving, -Eigen::Vector3d::UnitX(), 2.1));
}

TEST(BoxSweep, AwayOrAlongsideNeverTouches) {
  EXPECT_TRUE(sweep_misses_box(kFixed, kMoving, Eigen::Vector3d::UnitX(), 100.0));
  EXPECT_TRUE(sweep_misses_box(kFixed, kMoving, Eigen::Vector3d::UnitZ(), 100.0));
}

TEST(BoxSweep, DiagonalPassSeparatedOnlyByACrossAxis) {
  // Moving box at (3..4, 3.5..4.5) swept along (-1, -0.5): passes above the fixed box; no face axis
  // separates the swept volume, the cross axis z x d does.
  const Eigen::AlignedBox3d moving(Eigen::Vector3d(3, 3.5, 0), Eigen::Vector3d(4, 4.5, 1));
  EXPECT_TRUE(sweep_misses_box(kFixed, moving, Eigen::Vector3d(-1, -0.5, 0).normalized(), 10.0));
  EXPECT_FALSE(sweep_misses_box(kFixed, moving, Eigen::Vector3d(-1, -1, 0).normalized(), 10.0));
}

TEST(BoxSweep, OverlappingBoxesAlwaysTouch) {
  EXPECT_FALSE(sweep_misses_box(kFixed, kFixed, Eigen::Vector3d::UnitX(), 0.0));
}

TEST(BoxSweep, ClearingLengthTakesTheMovingBoxWhollyBeyond) {
  // kMoving (x in 3..4) leftwards clears kFixed (x in 0..1) when its right face reaches x = 0: 4;
  // rightwards it is beyond already, by its gap of 2.
  EXPECT_DOUBLE_EQ(clearing_length(kFixed, kMoving, -Eigen::Vector3d::UnitX()), 4.0);
  EXPECT_DOUBLE_EQ(clearing_length(kFixed, kMoving, Eigen::Vector3d::UnitX()), -2.0);
  // Diagonally out of a 10 mm cube: the unit cube kFixed, inside it at the origin, travels until its
  // nearest corner (the origin) passes the cube's far corner (10, 10, 10): 30 / sqrt(3).
  const Eigen::AlignedBox3d cube(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(10.0));
  EXPECT_NEAR(clearing_length(cube, kFixed, Eigen::Vector3d::Ones().normalized()), 30.0 / std::sqrt(3.0), 1e-12);
}

TEST(BoxSweep, ClipKeepsThePartOfTheSegmentInsideTheBox) {
  const auto range = clip_to_box({-1, 0.5, 0.5}, {1, 0, 0}, kFixed, 0.0, 10.0);
  ASSERT_TRUE(range);
  EXPECT_DOUBLE_EQ(range->first, 1.0);
  EXPECT_DOUBLE_EQ(range->second, 2.0);
  EXPECT_FALSE(clip_to_box({-1, 0.5, 0.5}, {1, 0, 0}, kFixed, 0.0, 0.5));  // stops short
  EXPECT_FALSE(clip_to_box({-1, 2.0, 0.5}, {1, 0, 0}, kFixed, 0.0, 10.0));  // parallel, outside the slab
}

}  // namespace
}  // namespace asmplan::geometry
