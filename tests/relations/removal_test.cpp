// Removal directions (SPEC 3.3) on primitives whose free directions are known by construction.
#include "relations/removal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "geometry/load.hpp"
#include "geometry/primitives.hpp"

namespace asmplan::relations {
namespace {

using Eigen::Vector3d;
using geometry::Mesh;

geometry::Part make_part(const std::string& name, Mesh mesh) {
  geometry::Part p;
  p.name = name;
  p.bbox = geometry::bounding_box(mesh);
  p.mesh = std::move(mesh);
  return p;
}

geometry::Assembly make_assembly(std::vector<std::pair<std::string, Mesh>> meshes) {
  geometry::Assembly a;
  for (auto& [name, mesh] : meshes) a.parts.push_back(make_part(name, std::move(mesh)));
  a.parts.front().is_base = true;
  return a;
}

const std::array<Vector3d, 6> kAxes = {Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                                       -Vector3d::UnitY(), Vector3d::UnitZ(),  -Vector3d::UnitZ()};

/// Which of +x -x +y -y +z -z `moving` may leave `reference` along, according to the masks.
std::array<bool, 6> axis_freedom(const std::vector<Removal>& removal, int reference, int moving) {
  std::array<bool, 6> out{};
  const Removal& r = removal[static_cast<std::size_t>(moving)];
  for (std::size_t a = 0; a < 6; ++a) {
    const auto j = find_direction(r, kAxes[a]);
    EXPECT_TRUE(j.has_value()) << "world axis " << a << " missing from D_" << moving;
    out[a] = j && r.free(reference, *j);
  }
  return out;
}

std::size_t free_count(const Removal& r, int reference) {
  std::size_t count = 0;
  for (std::size_t j = 0; j < r.directions.size(); ++j) count += r.free(reference, j) ? 1 : 0;
  return count;
}

// A 100 x 100 x 5 plate under a 20 x 20 x 10 block resting on it.
geometry::Assembly block_on_plate() {
  return make_assembly({{"plate", geometry::box({-50, -50, -5}, {50, 50, 0})},
                        {"block", geometry::box({-10, -10, 0}, {10, 10, 10})}});
}

TEST(SphereDirections, HemisphereAndAntipodesUniform) {
  const auto d = sphere_directions(256);
  ASSERT_EQ(d.size(), 256U);
  Vector3d sum = Vector3d::Zero();
  int octant_pp = 0;
  for (std::size_t j = 0; j < d.size(); ++j) {
    EXPECT_NEAR(d[j].norm(), 1.0, 1e-12);
    sum += d[j];
    if (d[j].x() > 0 && d[j].y() > 0 && d[j].z() > 0) ++octant_pp;
  }
  for (std::size_t j = 0; j < 128; ++j) EXPECT_TRUE(d[j + 128].isApprox(-d[j]));
  EXPECT_LT(sum.norm(), 1e-9);
  // A uniform sample puts an eighth (32) in each octant; Fibonacci lattices are within a few.
  EXPECT_NEAR(octant_pp, 32, 4);
  // Odd counts round up so the set stays closed under negation.
  EXPECT_EQ(sphere_directions(201).size(), 202U);
}

TEST(FreeConeEdges, SquareTubeLeavesOnlyTheAxis) {
  const auto edges = free_cone_edges({Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitY()});
  ASSERT_FALSE(edges.empty());
  for (const Vector3d& e : edges) EXPECT_NEAR(std::abs(e.z()), 1.0, 1e-12);
  bool up = false, down = false;
  for (const Vector3d& e : edges) (e.z() > 0 ? up : down) = true;
  EXPECT_TRUE(up && down);
}

TEST(FreeConeEdges, OctantHasItsThreeEdges) {
  const auto edges = free_cone_edges({Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()});
  ASSERT_EQ(edges.size(), 3U);
  for (const Vector3d& axis : {Vector3d(Vector3d::UnitX()), Vector3d(Vector3d::UnitY()), Vector3d(Vector3d::UnitZ())}) {
    EXPECT_TRUE(std::any_of(edges.begin(), edges.end(), [&](const Vector3d& e) { return e.isApprox(axis); }));
  }
}

TEST(FreeConeEdges, HalfSpaceAndClosedConeHaveNone) {
  EXPECT_TRUE(free_cone_edges({Vector3d::UnitZ()}).empty());
  // Six faces of a box pocket: nothing is free.
  EXPECT_TRUE(free_cone_edges({Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitY(),
                               Vector3d::UnitZ(), -Vector3d::UnitZ()})
                  .empty());
}

TEST(ContactDirections, NormalsAxesAndConeEdges) {
  Contact groove;  // a bar in a U-groove: floor +z, walls +-x
  groove.reference = 0;
  groove.moving = 1;
  for (const Vector3d& n : {Vector3d(Vector3d::UnitZ()), Vector3d(Vector3d::UnitX()), Vector3d(-Vector3d::UnitX())}) {
    Patch p;
    p.normal = n;
    groove.patches.push_back(p);
  }
  const auto d = contact_directions({groove}, 1);
  auto has = [&](const Vector3d& v) {
    return std::any_of(d.begin(), d.end(), [&](const Vector3d& e) { return e.isApprox(v, 1e-9); });
  };
  EXPECT_TRUE(has(Vector3d::UnitZ()));
  EXPECT_TRUE(has(Vector3d::UnitY()));   // sliding out along the groove: a cone edge
  EXPECT_TRUE(has(-Vector3d::UnitY()));
  EXPECT_FALSE(has(-Vector3d::UnitZ()));  // into the floor satisfies no constraint set
  EXPECT_TRUE(contact_directions({groove}, 0).empty());  // part 0 is not the moving part here
}

TEST(TranslationFree, BlockOnPlate) {
  const Mesh plate = geometry::box({-50, -50, -5}, {50, 50, 0});
  const Mesh block = geometry::box({-10, -10, 0}, {10, 10, 10});
  const double eps = 0.1;
  EXPECT_TRUE(translation_free(plate, block, Vector3d::UnitZ(), eps));
  EXPECT_FALSE(translation_free(plate, block, -Vector3d::UnitZ(), eps));
  // Sliding along the contact plane never grazes it.
  EXPECT_TRUE(translation_free(plate, block, Vector3d::UnitX(), eps));
  EXPECT_TRUE(translation_free(plate, block, Vector3d(1, 1, 0), eps));
  // Slightly into the plate while sliding: blocked.
  EXPECT_FALSE(translation_free(plate, block, Vector3d(1, 0, -0.01), eps));
  // The relative motion is the same with the roles swapped and the direction reversed.
  EXPECT_TRUE(translation_free(block, plate, -Vector3d::UnitZ(), eps));
  EXPECT_FALSE(translation_free(block, plate, Vector3d::UnitZ(), eps));
}

TEST(TranslationFree, MismatchedTessellationsOfATightPeg) {
  // 40-gon peg of circumradius 4.99 in a 96-gon 5 mm hole through a 10 mm plate.
  const Mesh plate = geometry::tube(5.0, 20.0, 0.0, 10.0, 96);
  const Mesh peg = geometry::cylinder(4.99, -5.0, 15.0, 40, 0.1);
  const double eps = 0.05;
  EXPECT_TRUE(translation_free(plate, peg, Vector3d::UnitZ(), eps));
  EXPECT_TRUE(translation_free(plate, peg, -Vector3d::UnitZ(), eps));
  EXPECT_FALSE(translation_free(plate, peg, Vector3d::UnitX(), eps));
  EXPECT_FALSE(translation_free(plate, peg, Vector3d(0.7, 0.7, 0), eps));
  // Five degrees off the axis the peg jams in the 10 mm bore.
  const double tilt = 5.0 * std::numbers::pi / 180.0;
  EXPECT_FALSE(translation_free(plate, peg, Vector3d(std::sin(tilt), 0, std::cos(tilt)), eps));
}

TEST(TranslationFree, EdgeCrossingOfThinBarsIsFound) {
  // Two bars crossing like an X, one above the other: no vertex of either comes near the other's
  // faces, only their edges cross when the upper bar comes down.
  const Mesh lower = geometry::box({-50, -1, 0}, {50, 1, 2});
  const Mesh upper = geometry::box({-1, -50, 3}, {1, 50, 5});
  EXPECT_FALSE(translation_free(lower, upper, -Vector3d::UnitZ(), 0.05));
  EXPECT_TRUE(translation_free(lower, upper, Vector3d::UnitZ(), 0.05));
  EXPECT_TRUE(translation_free(lower, upper, Vector3d::UnitY(), 0.05));
}

TEST(TranslationFree, FarApartPartsAreFree) {
  const Mesh a = geometry::box({0, 0, 0}, {1, 1, 1});
  const Mesh b = geometry::box({10, 0, 0}, {11, 1, 1});
  EXPECT_TRUE(translation_free(a, b, Vector3d::UnitX(), 0.01));
  EXPECT_TRUE(translation_free(a, b, Vector3d::UnitY(), 0.01));
  EXPECT_FALSE(translation_free(a, b, -Vector3d::UnitX(), 0.01));  // straight through a
}

TEST(RemovalDirections, BlockOnPlate) {
  const auto removal = removal_directions(block_on_plate(), {});
  ASSERT_EQ(removal.size(), 2U);
  const auto block = axis_freedom(removal, 0, 1);
  EXPECT_EQ(block, (std::array<bool, 6>{true, true, true, true, true, false}));
  // The plate leaves the block downwards (the same relative motion), not upwards.
  const auto plate = axis_freedom(removal, 1, 0);
  EXPECT_TRUE(plate[5]);
  EXPECT_FALSE(plate[4]);
  // Every sphere direction with a positive z component (half of them) and the four sideways axes
  // are free for the block; none pointing down.
  const Removal& r = removal[1];
  for (std::size_t j = 0; j < r.directions.size(); ++j) {
    if (r.directions[j].z() < -1e-9) {
      EXPECT_FALSE(r.free(0, j)) << r.directions[j].transpose();
    }
    if (r.directions[j].z() > 1e-9) {
      EXPECT_TRUE(r.free(0, j)) << r.directions[j].transpose();
    }
  }
  EXPECT_GE(free_count(r, 0), 128U + 5U);
  EXPECT_TRUE(r.free(1, 0));  // the part itself: all ones
  const IntMatrix free = free_matrix(removal);
  EXPECT_EQ(free(0, 1), 1);
  EXPECT_EQ(free(1, 0), 1);
  EXPECT_EQ(free(0, 0), 1);
}

TEST(RemovalDirections, PegInThroughHoleOnlyAlongTheAxis) {
  const auto removal = removal_directions(
      make_assembly({{"plate", geometry::tube(5.0, 20.0, 0.0, 10.0, 48)}, {"peg", geometry::cylinder(5.0, -10.0, 20.0, 48)}}),
      {});
  EXPECT_EQ(axis_freedom(removal, 0, 1), (std::array<bool, 6>{false, false, false, false, true, true}));
  // Nothing but the axis among all candidates.
  const Removal& r = removal[1];
  for (std::size_t j = 0; j < r.directions.size(); ++j)
    if (r.free(0, j)) {
      EXPECT_GT(std::abs(r.directions[j].z()), 0.999) << r.directions[j].transpose();
    }
}

TEST(RemovalDirections, PegInBlindHoleOnlyOut) {
  const Mesh cup = geometry::merged({geometry::tube(5.0, 20.0, 0.0, 10.0, 48), geometry::cylinder(20.0, -5.0, 0.0, 48)});
  const auto removal = removal_directions(make_assembly({{"cup", cup}, {"peg", geometry::cylinder(5.0, 0.0, 20.0, 48)}}), {});
  EXPECT_EQ(axis_freedom(removal, 0, 1), (std::array<bool, 6>{false, false, false, false, true, false}));
}

TEST(RemovalDirections, CapturedRingIsNotRemovable) {
  // A ring on the bar of a dumbbell whose end discs are wider than the ring.
  const Mesh dumbbell = geometry::merged({geometry::cylinder(3.0, -20.0, 20.0, 48), geometry::cylinder(10.0, 20.0, 25.0, 48),
                                          geometry::cylinder(10.0, -25.0, -20.0, 48)});
  const Mesh ring = geometry::tube(3.0, 8.0, -2.0, 2.0, 48);
  const auto removal = removal_directions(make_assembly({{"dumbbell", dumbbell}, {"ring", ring}}), {});
  EXPECT_EQ(free_count(removal[1], 0), 0U);
  EXPECT_EQ(free_count(removal[0], 1), 0U);
  EXPECT_EQ(free_matrix(removal)(0, 1), 0);
  EXPECT_EQ(free_matrix(removal)(1, 0), 0);
}

TEST(RemovalDirections, ThreadedScrewIsFreeAlongItsAxisOutwards) {
  // A screw whose shank (radius 4.2) overlaps the 4 mm hole like modelled threads, head on top.
  const Mesh plate = geometry::tube(4.0, 20.0, 0.0, 10.0, 48);
  const Mesh screw = geometry::merged({geometry::cylinder(4.2, -2.0, 10.0, 48), geometry::cylinder(7.0, 10.0, 14.0, 48)});
  geometry::Assembly assembly = make_assembly({{"plate", plate}, {"screw", screw}});
  assembly.parts[1].label = geometry::TaskLabel::screw;
  Contact contact;
  contact.reference = 0;
  contact.moving = 1;
  contact.category = Category::screw_hole;
  Patch p;
  p.kind = Patch::Kind::cylinder;
  p.axis = Vector3d::UnitZ();
  p.radius = 4.0;
  p.axis_min = 0.0;
  p.axis_max = 10.0;
  contact.patches.push_back(p);
  Contact reversed = contact;
  std::swap(reversed.reference, reversed.moving);
  reversed.patches[0].moving_is_shaft = false;

  const RemovalOptions options{0.05, 256};
  const auto without_zone = removal_directions(assembly, {}, options);
  EXPECT_EQ(axis_freedom(without_zone, 0, 1), (std::array<bool, 6>{}));  // threads jam everything
  const auto with_zone = removal_directions(assembly, {contact, reversed}, options);
  EXPECT_EQ(axis_freedom(with_zone, 0, 1), (std::array<bool, 6>{false, false, false, false, true, false}));
  EXPECT_EQ(axis_freedom(with_zone, 1, 0), (std::array<bool, 6>{false, false, false, false, false, true}));
}

TEST(RemovalDirections, SinglePartAndDeterministicOrder) {
  geometry::Assembly one = make_assembly({{"only", geometry::box({0, 0, 0}, {1, 1, 1})}});
  const auto removal = removal_directions(one, {});
  ASSERT_EQ(removal.size(), 1U);
  EXPECT_EQ(removal[0].free_mask.size(), 1U);
  EXPECT_EQ(free_matrix(removal), IntMatrix::Ones(1, 1));
  const auto again = removal_directions(block_on_plate(), {});
  const auto first = removal_directions(block_on_plate(), {});
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(again[k].directions, first[k].directions);
    EXPECT_EQ(again[k].free_mask, first[k].free_mask);
  }
}

}  // namespace
}  // namespace asmplan::relations

namespace asmplan::relations {
namespace {

std::filesystem::path source_path(const std::string& relative) { return std::filesystem::path(ASMPLAN_SOURCE_DIR) / relative; }

class FactoryPegs : public ::testing::TestWithParam<const char*> {};

// The NVIDIA Factory pairs: a loose peg through a hole in a 9 mm plate, flush with its bottom.
TEST_P(FactoryPegs, RemovableAlongTheHoleAxisOnly) {
  const auto assembly = geometry::load_assembly(source_path(std::string("datasets/factory_insertion/") + GetParam()));
  ASSERT_EQ(assembly.parts.size(), 2U);
  const auto removal = removal_directions(assembly, {});
  EXPECT_EQ(axis_freedom(removal, 0, 1), (std::array<bool, 6>{false, false, false, false, true, true}));
  EXPECT_EQ(axis_freedom(removal, 1, 0), (std::array<bool, 6>{false, false, false, false, true, true}));
}

INSTANTIATE_TEST_SUITE_P(Datasets, FactoryPegs, ::testing::Values("round_peg.json", "rectangular_peg.json"));

}  // namespace
}  // namespace asmplan::relations
