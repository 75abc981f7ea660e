// The generated datasets (datasets/README.md): closed meshes with the drawn volumes, parts that touch
// without interpenetrating, and ground truth (removal directions, precedence witnesses) that holds
// for the geometry, checked here by brute-force ray sweeps independent of relations/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "datasets/chainsaw.hpp"
#include "datasets/csg.hpp"
#include "datasets/primitive_cases.hpp"
#include "datasets/shapes.hpp"
#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "geometry/primitives.hpp"
#include "tests/geometry/mesh_measures.hpp"

namespace asmplan::datasets {
namespace {

using geometry::Mesh;
using Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------
// Mesh measures of the tests' own, independent of the library's (tests/geometry/mesh_measures.hpp).
using geometry::testing::closed_and_oriented;
using geometry::testing::divergence_volume;
using geometry::testing::ngon_area;

// ---------------------------------------------------------------------------------------------
// Rays: Moeller-Trumbore; parity for inside tests; first hit for sweeps.

/// Distance t > 0 along d to triangle t of m, or infinity.
double ray_hit(const Mesh& m, std::size_t t, const Vector3d& origin, const Vector3d& d) {
  const Vector3d a = m.corner(t, 0), e1 = m.corner(t, 1) - a, e2 = m.corner(t, 2) - a;
  const Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14 * e1.norm() * e2.norm()) return INFINITY;  // parallel
  const Vector3d s = origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return INFINITY;
  const Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return INFINITY;
  const double dist = e2.dot(q) / det;
  return dist > 0 ? dist : INFINITY;
}

bool odd_crossings(const Mesh& m, const Vector3d& p, const Vector3d& d) {
  int crossings = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) crossings += std::isfinite(ray_hit(m, t, p, d)) ? 1 : 0;
  return crossings % 2 == 1;
}

/// Point in closed mesh by ray parity, majority of three generic directions (edge hits are rare
/// and cannot fool two of them at once).
bool inside(const Mesh& m, const Eigen::AlignedBox3d& box, const Vector3d& p) {
  if (!box.contains(p)) return false;
  static const std::array<Vector3d, 3> dirs{Vector3d(0.5773, 0.5812, 0.5736).normalized(),
                                            Vector3d(-0.6124, 0.3317, 0.7177).normalized(),
                                            Vector3d(0.2113, -0.8701, 0.4451).normalized()};
  if (!odd_crossings(m, p, dirs[0])) return odd_crossings(m, p, dirs[1]) && odd_crossings(m, p, dirs[2]);
  return odd_crossings(m, p, dirs[1]) || odd_crossings(m, p, dirs[2]);
}

struct Solid {
  std::string name;
  Mesh mesh;  // mm, assembled
  Eigen::AlignedBox3d box;
};

Solid solid(const Dataset& d, const std::string& name) {
  Solid s{name, assembled_mesh_mm(d, part_named(d, name)), {}};
  s.box = geometry::bounding_box(s.mesh);
  return s;
}

std::vector<Solid> solids(const Dataset& d) {
  std::vector<Solid> out;
  for (const auto& p : d.parts) out.push_back(solid(d, p.name));
  return out;
}

/// Four points per triangle (centroid, and halfway to each corner) moved `offset` along the
/// outward normal: offset < 0 gives points just inside the solid, > 0 just outside.
std::vector<Vector3d> surface_samples(const Mesh& m, double offset) {
  std::vector<Vector3d> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vector3d n = geometry::triangle_normal_scaled(m, t).normalized();
    const Vector3d a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2), g = (a + b + c) / 3;
    for (const Vector3d& p : std::array<Vector3d, 4>{g, (g + a) / 2, (g + b) / 2, (g + c) / 2}) out.push_back(p + offset * n);
  }
  return out;
}

/// Points on a grid of about `spacing` inside every triangle, moved `offset` along its normal:
/// dense enough to find a narrow contact strip on a large face.
std::vector<Vector3d> dense_samples(const Mesh& m, double offset, double spacing) {
  std::vector<Vector3d> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vector3d n = geometry::triangle_normal_scaled(m, t).normalized();
    const Vector3d a = m.corner(t, 0), e1 = m.corner(t, 1) - a, e2 = m.corner(t, 2) - a;
    const int k = std::max(1, static_cast<int>(std::ceil(std::max({e1.norm(), e2.norm(), (e2 - e1).norm()}) / spacing)));
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j) out.push_back(a + (e1 * (i + 1.0 / 3) + e2 * (j + 1.0 / 3)) / k + offset * n);
  }
  return out;
}

double diagonal(const Solid& s) { return s.box.diagonal().norm(); }

/// Push distance for samples: beyond tessellation mismatch (0.004 mm on the 40/96 peg), far
/// below any wall thickness.
double offset_for(const Solid& a, const Solid& b) { return 2e-3 * std::min(diagonal(a), diagonal(b)); }

/// How many of `points` lie inside i, counting up to `enough`.
std::size_t count_inside(const std::vector<Vector3d>& points, const Solid& i, std::size_t enough = SIZE_MAX) {
  std::size_t count = 0;
  for (const auto& p : points)
    if (inside(i.mesh, i.box, p) && ++count == enough) break;
  return count;
}

std::size_t samples_of_in(const Solid& k, const Solid& i, double offset) { return count_inside(surface_samples(k.mesh, offset), i); }

/// Samples of k's surface just outside k that lie inside i, plus the same the other way round,
/// up to `enough`: > 0 when the two touch over some area.
std::size_t touching_samples(const Solid& i, const Solid& k, std::size_t enough = SIZE_MAX) {
  const double offset = offset_for(i, k), spacing = std::min(diagonal(i), diagonal(k)) / 40;
  const std::size_t found = count_inside(dense_samples(k.mesh, offset, spacing), i, enough);
  return found == enough ? found : found + count_inside(dense_samples(i.mesh, offset, spacing), k, enough - found);
}

bool boxes_meet(const Solid& a, const Solid& b, double margin) {
  Eigen::AlignedBox3d grown = a.box;
  grown.extend(a.box.min() - Vector3d::Constant(margin)).extend(a.box.max() + Vector3d::Constant(margin));
  return grown.intersects(b.box);
}

/// True when `moving` translates along unit d over `distance` without its inner samples crossing
/// an obstacle's surface and without an obstacle's inner samples crossing its surface.
bool sweep_is_free(const Solid& moving, const std::vector<const Solid*>& obstacles, const Vector3d& d) {
  for (const Solid* o : obstacles) {
    const double offset = offset_for(moving, *o);
    const double distance = diagonal(moving) + diagonal(*o);
    for (const auto& [from, to, sign] : {std::tuple{&moving, o, 1.0}, std::tuple{o, &moving, -1.0}})
      for (const auto& p : surface_samples(from->mesh, -offset)) {
        Eigen::AlignedBox3d path(p);
        path.extend(p + sign * distance * d);
        if (!path.intersects(to->box)) continue;
        for (std::size_t t = 0; t < to->mesh.triangles.size(); ++t)
          if (ray_hit(to->mesh, t, p, sign * d) <= distance) return false;
      }
  }
  return true;
}

/// The 26 directions of the cube's faces, edges and corners, turned by `rotation`: the candidate
/// straight lines for these axis-built assemblies.
std::vector<Vector3d> candidate_directions(const Eigen::Matrix3d& rotation) {
  std::vector<Vector3d> out;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) out.push_back(rotation * Vector3d(x, y, z).normalized());
  return out;
}

const Solid& find(const std::vector<Solid>& all, const std::string& name) {
  for (const auto& s : all)
    if (s.name == name) return s;
  throw std::out_of_range(name);
}

/// Checks every removal entry of `d` by sweeps along the candidate directions.
void expect_removal_holds(const Dataset& d, const Eigen::Matrix3d& rotation) {
  const auto all = solids(d);
  for (const auto& r : d.expected.removal) {
    const Solid& part = find(all, r.part);
    const std::vector<const Solid*> obstacle{&find(all, r.reference)};
    const std::string what = d.name + ": " + r.part + " leaving " + r.reference;
    for (const auto& dir : r.directions) {
      EXPECT_TRUE(sweep_is_free(part, obstacle, dir)) << what << " along " << dir.transpose();
    }
    std::size_t free = 0;
    for (const auto& dir : candidate_directions(rotation)) {
      const bool listed = std::any_of(r.directions.begin(), r.directions.end(), [&](const Vector3d& l) { return l.dot(dir) > 1 - 1e-9; });
      if (listed) continue;
      const bool escapes = sweep_is_free(part, obstacle, dir);
      if (!r.directions.empty() || !r.free) {
        EXPECT_FALSE(escapes) << what << " escapes along unlisted " << dir.transpose();
      }
      if (!r.cone.empty()) {
        // The candidates inside the cone or on its boundary (sliding along a contact face) escape, the rest not.
        const bool in_cone = std::all_of(r.cone.begin(), r.cone.end(), [&](const Vector3d& h) { return h.dot(dir) >= -1e-9; });
        EXPECT_EQ(escapes, in_cone) << what << " along " << dir.transpose() << (in_cone ? ", inside" : ", outside") << " the cone";
      }
      free += escapes ? 1 : 0;
      if (r.free && r.directions.empty() && r.cone.empty() && free > 0) break;
    }
    if (r.free && r.directions.empty()) {
      EXPECT_GT(free, 0u) << what << ": no candidate direction is free";
    }
  }
}

// ---------------------------------------------------------------------------------------------

/// "P<i>", built by appending: GCC 12 reports a false -Wrestrict on "P" + std::to_string(i).
std::string part_id(int i) {
  std::string id = "P";
  id += std::to_string(i);
  return id;
}

const Dataset& coarse() {
  static const Dataset d = chainsaw();
  return d;
}
const Dataset& fine() {
  static const Dataset d = chainsaw_fine();
  return d;
}
const std::vector<Dataset>& suite() {
  static const std::vector<Dataset> s = primitives_suite();
  return s;
}

TEST(ChainsawDataset, FourteenPartsWithLabelsAndBase) {
  const Dataset& d = coarse();
  ASSERT_EQ(d.parts.size(), 14u);
  EXPECT_EQ(d.base, "P1");
  EXPECT_EQ(d.unit, "mm");
  std::set<std::string> names;
  for (const auto& p : d.parts) {
    names.insert(p.name);
    const int number = std::stoi(p.name.substr(1));
    const auto expected = (number >= 4 && number <= 13) ? geometry::TaskLabel::bolt
                          : number == 3                  ? geometry::TaskLabel::plate
                                                         : geometry::TaskLabel::graspable;
    EXPECT_EQ(p.label, expected) << p.name;
  }
  for (int i = 1; i <= 14; ++i) EXPECT_TRUE(names.contains(part_id(i))) << i;
}

TEST(ChainsawDataset, EveryPartIsClosedOrientedAndNotSelfIntersecting) {
  for (const Dataset* d : {&coarse(), &fine()})
    for (const auto& p : d->parts) {
      EXPECT_TRUE(closed_and_oriented(p.mesh)) << d->name << " " << p.name;
      EXPECT_GT(divergence_volume(p.mesh), 0.0) << d->name << " " << p.name;
      EXPECT_FALSE(self_intersects(p.mesh)) << d->name << " " << p.name;
    }
}

TEST(ChainsawDataset, VolumesAreThoseOfTheDrawing) {
  // datasets/chainsaw/README.md: prisms of the tessellated circles (32 bolt, 48 motor segments).
  // The motor's fits have 0.2 mm radial play (bore r 20.2, opening r 26.2); their lead-in
  // countersinks are frustums of similar 48-gons, 2.5 mm radial over h = 2.5 tan 35 deg:
  // V = h/3 (A1 + A2 + sqrt(A1 A2)); the locating rib adds a 35 x 6 x 8 box to P1.
  const double bolt_hole = ngon_area(3, 32);
  const double h = 2.5 * std::tan(35.0 * M_PI / 180.0);
  const auto frustum = [h](double r1, double r2) {
    const double a1 = ngon_area(r1, 48), a2 = ngon_area(r2, 48);
    return h / 3 * (a1 + a2 + std::sqrt(a1 * a2));
  };
  const double rib = 35.0 * 6 * 8;
  const double p1 =
      200.0 * 100 * 50 - 60.0 * 100 * 20 + rib - ngon_area(20.2, 48) * (25 - h) - frustum(20.2, 22.7) - 10 * bolt_hole * 15;
  const double p2 = ngon_area(20, 48) * 20 + ngon_area(32, 48) * 6 + ngon_area(26, 48) * 44;
  const double p3 =
      140.0 * 100 * 14 - ngon_area(34, 48) * 6 - frustum(28.7, 26.2) - ngon_area(26.2, 48) * (8 - h) - 5 * bolt_hole * 14;
  const double p14 = (60.0 * 12 + 20.0 * 58 + 120.0 * 10) * 60 - 5 * bolt_hole * 12;
  const double cover_bolt = bolt_hole * 26 + ngon_area(5.5, 32) * 4, foot_bolt = bolt_hole * 24 + ngon_area(5.5, 32) * 4;
  const Dataset& d = coarse();
  const std::map<std::string, double> expected{{"P1", p1}, {"P2", p2}, {"P3", p3}, {"P14", p14}};
  for (const auto& [name, v] : expected) EXPECT_NEAR(divergence_volume(part_named(d, name).mesh), v, 1e-9 * v) << name;
  for (int i = 4; i <= 13; ++i) {
    const double v = i <= 8 ? cover_bolt : foot_bolt;
    EXPECT_NEAR(divergence_volume(assembled_mesh_mm(d, part_named(d, part_id(i)))), v, 1e-9 * v) << i;
  }
}

TEST(ChainsawDataset, FineVariantHasTenTimesTheTrianglesAndTheSameVolumes) {
  std::size_t coarse_triangles = 0, fine_triangles = 0;
  ASSERT_EQ(fine().parts.size(), coarse().parts.size());
  for (std::size_t i = 0; i < coarse().parts.size(); ++i) {
    const auto& c = coarse().parts[i];
    const auto& f = fine().parts[i];
    EXPECT_EQ(c.name, f.name);
    EXPECT_EQ(c.label, f.label);
    coarse_triangles += c.mesh.triangles.size();
    fine_triangles += f.mesh.triangles.size();
    EXPECT_NEAR(divergence_volume(f.mesh), divergence_volume(c.mesh), 0.01 * divergence_volume(c.mesh)) << c.name;
    // Finer circles enclose more: solids of revolution grow, parts with holes shrink.
    if (c.name == "P2" || c.label == geometry::TaskLabel::bolt) {
      EXPECT_GT(divergence_volume(f.mesh), divergence_volume(c.mesh)) << c.name;
    } else {
      EXPECT_LT(divergence_volume(f.mesh), divergence_volume(c.mesh)) << c.name;
    }
  }
  const double ratio = static_cast<double>(fine_triangles) / static_cast<double>(coarse_triangles);
  EXPECT_GT(ratio, 8.0);
  EXPECT_LT(ratio, 12.0);
  EXPECT_LT(coarse_triangles, 15000u);  // modest: the 2 s relations target is for this one
}

/// Parts of `d` neither interpenetrate (inner samples of one inside another) nor, where a
/// contact is expected, fail to touch (outer samples of the moving part inside the reference).
void expect_touching_without_interpenetration(const Dataset& d) {
  const auto all = solids(d);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (i == k || !boxes_meet(all[i], all[k], 1e-6)) continue;
      EXPECT_EQ(samples_of_in(all[k], all[i], -offset_for(all[i], all[k])), 0u)
          << d.name << ": " << all[k].name << " penetrates " << all[i].name;
    }
  std::set<std::pair<std::string, std::string>> touching;
  for (const auto& c : d.expected.contacts) {
    touching.insert({c.reference, c.moving});
    touching.insert({c.moving, c.reference});
    const Solid& i = find(all, c.reference);
    const Solid& k = find(all, c.moving);
    EXPECT_GT(touching_samples(i, k, 4), 3u) << d.name << ": " << c.moving << " does not touch " << c.reference;
  }
  // Pairs not listed as contacts do not touch (touching_samples looks both ways).
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t k = i + 1; k < all.size(); ++k)
      if (!touching.contains({all[i].name, all[k].name}) && boxes_meet(all[i], all[k], 1.0)) {
        EXPECT_EQ(touching_samples(all[i], all[k], 1), 0u)
            << d.name << ": " << all[k].name << " touches " << all[i].name << " but no contact is expected";
      }
}

TEST(ChainsawDataset, PartsTouchWithoutInterpenetrating) { expect_touching_without_interpenetration(coarse()); }

TEST(ChainsawDataset, RemovalGroundTruthHoldsBySweeps) { expect_removal_holds(coarse(), Eigen::Matrix3d::Identity()); }

TEST(ChainsawDataset, PrecedencesAreWitnessedByBlockedParts) {
  const Dataset& d = coarse();
  const auto all = solids(d);
  ASSERT_EQ(d.expected.precedences.size(), d.expected.witnesses.size());
  ASSERT_EQ(d.expected.precedences.size(), 13u);  // P2<P3, P2<P14, P3<P14, 10 plates before their bolts
  for (std::size_t i = 0; i < d.expected.witnesses.size(); ++i) {
    const auto& w = d.expected.witnesses[i];
    const auto& [before, after] = d.expected.precedences[i];
    EXPECT_EQ(w.part, before);
    EXPECT_NE(std::find(w.obstacles.begin(), w.obstacles.end(), after), w.obstacles.end());
    std::vector<const Solid*> obstacles;
    for (const auto& o : w.obstacles) obstacles.push_back(&find(all, o));
    for (const auto& dir : candidate_directions(Eigen::Matrix3d::Identity()))
      EXPECT_FALSE(sweep_is_free(find(all, w.part), obstacles, dir)) << w.part << " escapes along " << dir.transpose();
  }
}

TEST(ChainsawDataset, IntendedOrderCanBeAssembled) {
  // Disassembly of P1 P2 P3 P4..P8 P14 P9..P13 backwards: every part leaves all parts before it
  // along one straight line (the strict check of SPEC 4.1), so the precedences are satisfiable.
  const Dataset& d = coarse();
  const auto all = solids(d);
  const std::vector<std::string> order{"P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "P14", "P9", "P10", "P11", "P12", "P13"};
  for (std::size_t k = 1; k < order.size(); ++k) {
    std::vector<const Solid*> earlier;
    for (std::size_t i = 0; i < k; ++i) earlier.push_back(&find(all, order[i]));
    EXPECT_TRUE(sweep_is_free(find(all, order[k]), earlier, Vector3d::UnitZ())) << order[k] << " cannot go in along -z";
  }
}

TEST(PrimitivesSuite, SuiteHasEveryCaseInEveryPlacement) {
  EXPECT_EQ(suite().size(), all_primitive_cases().size() * primitive_placements().size());
  std::set<std::string> categories;
  for (const auto& d : suite()) {
    ASSERT_EQ(d.parts.size(), 2u) << d.name;
    EXPECT_EQ(d.base, "A");
    ASSERT_EQ(d.expected.contacts.size(), 1u);
    categories.insert(d.expected.contacts[0].category);
  }
  EXPECT_EQ(categories, (std::set<std::string>{"plane", "two_planes", "three_planes", "four_planes", "five_planes", "cylinder",
                                               "screw_hole", "other"}));
}

TEST(PrimitivesSuite, MeshesAreClosedOrientedAndPlacedWithTheirUnit) {
  const auto placements = primitive_placements();
  for (const auto which : all_primitive_cases()) {
    const Dataset reference = primitive(which, placements[0]);
    for (const auto& p : placements) {
      const Dataset d = primitive(which, p);
      EXPECT_EQ(d.unit, p.unit);
      for (const auto& part : d.parts) {
        EXPECT_TRUE(closed_and_oriented(part.mesh)) << d.name << " " << part.name;
        EXPECT_FALSE(self_intersects(part.mesh)) << d.name << " " << part.name;
        EXPECT_EQ(part.pose.has_value(), !p.baked && p.name != "r0_mm" && p.name != "r0_m") << d.name;
        // The canonical solid moved by the placement, whatever the unit and the way it is applied.
        const Mesh mm = assembled_mesh_mm(d, part);
        const Mesh canonical = assembled_mesh_mm(reference, part_named(reference, part.name));
        ASSERT_EQ(mm.vertices.size(), canonical.vertices.size());
        double worst = 0;
        for (std::size_t v = 0; v < mm.vertices.size(); ++v)
          worst = std::max(worst, (mm.vertices[v] - p.transform_mm * canonical.vertices[v]).norm());
        EXPECT_LT(worst, 1e-9) << d.name << " " << part.name;
        EXPECT_NEAR(divergence_volume(mm), divergence_volume(canonical), 1e-9 * divergence_volume(canonical)) << d.name << " " << part.name;
      }
    }
  }
}

TEST(PrimitivesSuite, VolumesAreThoseOfTheDrawings) {
  // datasets/primitives/README.md; canonical placement, mm.
  const std::map<PrimitiveCase, std::pair<double, double>> expected{
      {PrimitiveCase::plane, {80.0 * 60 * 10, 30.0 * 20 * 20}},
      {PrimitiveCase::five_planes, {70.0 * 60 * 25 - 40.0 * 30 * 10, 40.0 * 30 * 20}},
      {PrimitiveCase::four_planes_square_tube, {50.0 * 50 * 40 - 20.0 * 20 * 40, 20.0 * 20 * 60}},
      {PrimitiveCase::cylinder, {60.0 * 60 * 20 - ngon_area(8, 96) * 20, ngon_area(8, 40) * 40}},
      {PrimitiveCase::screw_hole, {50.0 * 50 * 30 - ngon_area(5, 32) * 20, ngon_area(5, 32) * 15 + ngon_area(9, 32) * 6}},
      {PrimitiveCase::captured, {ngon_area(12, 40) * 10 + ngon_area(6, 40) * 40, (ngon_area(11, 96) - ngon_area(6, 96)) * 20}},
      {PrimitiveCase::step_edge, {80.0 * 60 * 20 - (80.0 * 60 - 10.0 * 25) * 10, 40.0 * 30 * 20}},
      {PrimitiveCase::lever, {100.0 * 40 * 25 - (100.0 * 20 - 10.0 * 5 - 25.0 * 10) * 30, 80.0 * 20 * 5}},
      // B: block minus the two notches, then minus the front relief (a 1 mm slab keeping 18 x 10 of its 486 mm^2).
      {PrimitiveCase::tilted_corner, {60.0 * 50 * 40 - 50.0 * 40 * 30, 30.0 * 30 * 20 - 23.0 * 30 * 3 - 3.0 * 30 * 15 - (486.0 - 180.0)}},
  };
  for (const auto& [which, volumes] : expected) {
    const Dataset d = primitive(which, primitive_placements()[0]);
    EXPECT_NEAR(divergence_volume(d.parts[0].mesh), volumes.first, 1e-9 * volumes.first) << d.name << " A";
    EXPECT_NEAR(divergence_volume(d.parts[1].mesh), volumes.second, 1e-9 * volumes.second) << d.name << " B";
  }
}

/// Fig. 4 table (SPEC 3.2); `other` takes the kinematic value.
int table_doc(const std::string& category) {
  static const std::map<std::string, int> table{{"plane", 5},     {"two_planes", 8}, {"three_planes", 9}, {"four_planes", 10},
                                                {"five_planes", 11}, {"cylinder", 8},   {"screw_hole", 10}};
  return table.at(category);
}

TEST(PrimitivesSuite, ExpectedContactsAreConsistent) {
  const auto placements = primitive_placements();
  for (const auto which : all_primitive_cases()) {
    const ExpectedContact canonical = primitive(which, placements[0]).expected.contacts[0];
    for (const auto& p : placements) {
      const Dataset d = primitive(which, p);
      const ExpectedContact& c = d.expected.contacts[0];
      EXPECT_EQ(c.reference, "A");
      EXPECT_EQ(c.moving, "B");
      ASSERT_TRUE(c.doc_kinematic && c.frame) << d.name;
      EXPECT_EQ(*c.doc_kinematic, 12 - static_cast<int>(c.free_motions.size())) << d.name;
      EXPECT_EQ(c.doc_table, c.category == "other" ? *c.doc_kinematic : table_doc(c.category)) << d.name;
      // Names from kMotionNames, in its order (readers compare the lists as they are).
      std::ptrdiff_t previous = -1;
      for (const auto& m : c.free_motions) {
        const auto at = std::find(kMotionNames.begin(), kMotionNames.end(), m) - kMotionNames.begin();
        EXPECT_LT(at, 12) << d.name << ": " << m;
        EXPECT_GT(at, previous) << d.name << ": " << m << " out of order";
        previous = at;
      }
      const Eigen::Matrix3d& axes = c.frame->axes;
      EXPECT_TRUE((axes.transpose() * axes).isIdentity(1e-12)) << d.name;
      EXPECT_NEAR(axes.determinant(), 1.0, 1e-12) << d.name;
      EXPECT_TRUE(axes.isApprox(p.transform_mm.linear() * canonical.frame->axes, 1e-12)) << d.name;
      const Vector3d origin_mm = c.frame->origin * millimetres_per_unit(d);
      EXPECT_LT((origin_mm - p.transform_mm * canonical.frame->origin).norm(), 1e-9) << d.name;
      EXPECT_EQ(c.free_motions, canonical.free_motions);
    }
  }
  EXPECT_EQ(primitive(PrimitiveCase::screw_hole, placements[0]).parts[1].label, geometry::TaskLabel::bolt);
}

/// `mesh` after a small step of elementary motion j (SPEC 3.1 order) in `frame` (mm): 0.5 mm along
/// the axis, or 0.05 rad about the axis through the origin.
Mesh moved_by_motion(const Mesh& mesh, const ContactFrame& frame, int j) {
  const Vector3d axis = (j % 2 == 0 ? 1.0 : -1.0) * frame.axes.col((j % 6) / 2);
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  if (j < 6) {
    step.translation() = 0.5 * axis;
  } else {
    step = Eigen::Translation3d(frame.origin) * Eigen::AngleAxisd(0.05, axis) * Eigen::Translation3d(-frame.origin);
  }
  return geometry::transformed(mesh, step);
}

/// Samples just inside either solid found inside the other (one is enough).
bool interpenetrate(const Solid& a, const Solid& b) {
  const double offset = offset_for(a, b), spacing = std::min(diagonal(a), diagonal(b)) / 20;
  return count_inside(dense_samples(b.mesh, -offset, spacing), a, 1) + count_inside(dense_samples(a.mesh, -offset, spacing), b, 1) > 0;
}

TEST(PrimitivesSuite, FreeMotionsAreThoseOfTheGeometry) {
  // Independent of relations/: a small step of each listed free motion keeps B out of A, a step of
  // every other motion drives B into A. Rotations are about the expected frame's axes through its
  // origin, so a sign error in the derivation of +R against -R shows here (step_edge, lever,
  // tilted_corner differ only in that).
  for (const auto which : all_primitive_cases()) {
    const Dataset d = primitive(which, primitive_placements()[0]);
    const auto all = solids(d);
    const ExpectedContact& c = d.expected.contacts[0];
    ASSERT_TRUE(c.frame) << d.name;
    for (int j = 0; j < 12; ++j) {
      const std::string motion = kMotionNames[static_cast<std::size_t>(j)];
      Solid moved = find(all, "B");
      moved.mesh = moved_by_motion(moved.mesh, *c.frame, j);
      moved.box = geometry::bounding_box(moved.mesh);
      const bool listed = std::find(c.free_motions.begin(), c.free_motions.end(), motion) != c.free_motions.end();
      EXPECT_EQ(interpenetrate(find(all, "A"), moved), !listed) << d.name << " " << motion << (listed ? " listed free" : " listed blocked");
    }
  }
}

TEST(PrimitivesSuite, PartsTouchWithoutInterpenetrating) {
  for (const auto& d : suite()) expect_touching_without_interpenetration(d);
}

TEST(PrimitivesSuite, RemovalGroundTruthHoldsBySweepsInEveryPlacement) {
  const auto placements = primitive_placements();
  for (const auto& p : placements)
    for (const auto which : all_primitive_cases()) expect_removal_holds(primitive(which, p), p.transform_mm.linear());
}

TEST(PrimitivesSuite, CapturedRingCannotLeaveButSlidesOnTheShaft) {
  const Dataset d = primitive(PrimitiveCase::captured, primitive_placements()[0]);
  EXPECT_FALSE(d.expected.removal[0].free);
  EXPECT_FALSE(d.expected.removal[1].free);
  const auto all = solids(d);
  Solid moved = all[1];
  moved.mesh = translated(moved.mesh, Vector3d(0, 0, 9.9));  // 10 mm of play to each cap
  moved.box = geometry::bounding_box(moved.mesh);
  EXPECT_EQ(samples_of_in(moved, all[0], -offset_for(moved, all[0])), 0u);
  moved.mesh = translated(moved.mesh, Vector3d(0, 0, 0.2));
  moved.box = geometry::bounding_box(moved.mesh);
  EXPECT_GT(samples_of_in(moved, all[0], -offset_for(moved, all[0])), 0u);
}

// ---------------------------------------------------------------------------------------------
// Files: what write_dataset and the build's asm-datasets step produce.

std::filesystem::path scratch_directory() {
  std::string name = "asmplan-datasets-test-";
  name += std::to_string(::getpid());
  auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(DatasetFiles, ManifestExpectedAndStlFilesAreWritten) {
  const auto dir = scratch_directory();
  const Dataset d = primitive(PrimitiveCase::screw_hole, primitive_placements()[2]);  // posed, cm
  write_dataset(d, dir);
  const auto manifest = read_json(dir / "assembly.json");
  EXPECT_EQ(manifest["format"], "asmplan.assembly");
  EXPECT_EQ(manifest["version"], 1);
  EXPECT_EQ(manifest["unit"], "cm");
  EXPECT_EQ(manifest["base"], "A");
  ASSERT_EQ(manifest["parts"].size(), 2u);
  EXPECT_EQ(manifest["parts"][1]["label"], "bolt");
  EXPECT_EQ(manifest["parts"][1]["pose"]["rpy"].size(), 3u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto stl = dir / manifest["parts"][i]["mesh"].get<std::string>();
    EXPECT_EQ(std::filesystem::file_size(stl), 84 + 50 * d.parts[i].mesh.triangles.size());
  }
  const auto expected = read_json(dir / "expected.json");
  EXPECT_EQ(expected["format"], "asmplan.expected");
  EXPECT_EQ(expected["version"], 1);
  EXPECT_EQ(expected["contacts"][0]["category"], "screw_hole");
  EXPECT_EQ(expected["contacts"][0]["doc_table"], 10);
  EXPECT_EQ(expected["contacts"][0]["doc_kinematic"], 9);
  EXPECT_EQ(expected["removal"][0]["directions"].size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(DatasetFiles, UnwritableDirectoryIsAnInputError) {
  const auto dir = scratch_directory();
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "file") << "not a directory";
  EXPECT_THROW(write_dataset(primitive(PrimitiveCase::plane, primitive_placements()[0]), dir / "file" / "plane"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(DatasetFiles, LoaderReadsWhatTheGeneratorWrote) {
  const auto dir = scratch_directory();
  const auto placements = primitive_placements();
  std::vector<Dataset> written{primitive(PrimitiveCase::captured, placements[2]), primitive(PrimitiveCase::two_planes, placements[3]),
                               primitive(PrimitiveCase::cylinder, placements[1])};
  for (const auto& d : written) {
    write_dataset(d, dir / d.name);
    const geometry::Assembly a = geometry::load_assembly(dir / d.name / "assembly.json");
    EXPECT_EQ(a.source_unit, d.unit);
    ASSERT_EQ(a.parts.size(), 2u);
    EXPECT_EQ(a.parts[a.base_index()].name, "A");
    for (std::size_t i = 0; i < 2; ++i) {
      const Mesh mm = assembled_mesh_mm(d, d.parts[i]);
      EXPECT_NEAR(a.parts[i].mass.volume, divergence_volume(mm), 1e-4 * divergence_volume(mm)) << d.name << " " << a.parts[i].name;  // float32 STL
      EXPECT_LT((a.parts[i].bbox.center() - geometry::bounding_box(mm).center()).norm(), 1e-3) << d.name;
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(DatasetFiles, BuildTreeChainsawLoadsWithTheGeneratorsVolumes) {
  const auto manifest = std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json";
  ASSERT_TRUE(std::filesystem::exists(manifest)) << manifest << " missing: the build's asmplan_generated_datasets step writes it";
  const geometry::Assembly a = geometry::load_assembly(manifest);
  ASSERT_EQ(a.parts.size(), 14u);
  EXPECT_EQ(a.parts[a.base_index()].name, "P1");
  for (const auto& f : a.findings) ADD_FAILURE() << "finding: " << f.part << " " << f.kind << " " << f.message;
  for (const auto& part : a.parts) {
    const Mesh mm = assembled_mesh_mm(coarse(), part_named(coarse(), part.name));
    EXPECT_NEAR(part.mass.volume, divergence_volume(mm), 1e-4 * divergence_volume(mm)) << part.name;
    EXPECT_EQ(part.label, part_named(coarse(), part.name).label) << part.name;
  }
  const auto expected = read_json(manifest.parent_path() / "expected.json");
  EXPECT_EQ(expected["contacts"].size(), 26u);
  EXPECT_EQ(expected["precedences"].size(), 13u);
}

}  // namespace
}  // namespace asmplan::datasets
