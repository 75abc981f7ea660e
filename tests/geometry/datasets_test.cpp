// The public datasets load with the right units, part counts, base and plausible geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/load.hpp"

namespace asmplan::geometry {
namespace {

const std::filesystem::path kDatasets = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "datasets";

const Part& part_named(const Assembly& assembly, const std::string& name) {
  for (const Part& part : assembly.parts)
    if (part.name == name) return part;
  throw std::runtime_error("no part " + name);
}

/// Generalised winding number of `mesh` at p (Van Oosterom & Strackee solid angles): 1 inside, 0 outside, 1/2 on the surface.
double winding_number(const Mesh& mesh, const Eigen::Vector3d& p) {
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0) - p, b = mesh.corner(t, 1) - p, c = mesh.corner(t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * std::numbers::pi);
}

struct PairContact {
  std::size_t touching = 0;  ///< samples whose point `depth` outside k is inside i: i lies right across k's surface
  std::size_t inside = 0;    ///< samples whose point `depth` inside k is also inside i: interpenetration
  std::size_t samples = 0;
};

/// Samples k's triangle centroids (every `stride`-th), `depth` mm outside and inside k, against part i.
/// (Coincident faces are off by rounding of the poses, ~1e-3 mm, so the centroid itself says nothing.)
PairContact contact_between(const Part& i, const Part& k, std::size_t stride, double depth) {
  PairContact out;
  for (std::size_t t = 0; t < k.mesh.triangles.size(); t += stride) {
    const Eigen::Vector3d centroid = (k.mesh.corner(t, 0) + k.mesh.corner(t, 1) + k.mesh.corner(t, 2)) / 3.0;
    const Eigen::Vector3d normal = triangle_normal_scaled(k.mesh, t).normalized();
    if (i.bbox.exteriorDistance(centroid) > 0.0) continue;  // far from i: neither
    ++out.samples;
    if (winding_number(i.mesh, centroid + depth * normal) > 0.5) ++out.touching;
    if (winding_number(i.mesh, centroid - depth * normal) > 0.5) ++out.inside;
  }
  return out;
}

TEST(Datasets, AsapBeamLoadsInCentimetresWithPartSixAsBase) {
  const Assembly a = load_assembly(kDatasets / "asap_beam" / "assembly.json");
  ASSERT_EQ(a.parts.size(), 5u);
  EXPECT_EQ(a.source_unit, "cm");
  EXPECT_EQ(a.parts[a.base_index()].name, "6");
  EXPECT_TRUE(a.findings.empty());
  // 3 in (76.2 mm) posts standing on the bottom beam, whose underside is the table (z = 0).
  const Part& post = part_named(a, "2");
  EXPECT_NEAR(post.bbox.sizes().z(), 76.2, 0.01);
  EXPECT_NEAR(post.bbox.min().z(), 0.0, 0.01);
  EXPECT_NEAR(part_named(a, "6").bbox.min().z(), 0.0, 0.01);
  // The two top beams are the same part at two places.
  EXPECT_NEAR(part_named(a, "0").mass.volume, part_named(a, "1").mass.volume, 1e-3 * part_named(a, "1").mass.volume);
}

TEST(Datasets, AsapBeamsTouchWhereTheyMeetWithoutInterpenetrating) {
  const Assembly a = load_assembly(kDatasets / "asap_beam" / "assembly.json");
  // posts 2, 3 stand in the bottom beam 6; top beams 0, 1 sit on posts 2, 3.
  const std::vector<std::pair<std::string, std::string>> joints{{"6", "2"}, {"6", "3"}, {"2", "0"}, {"3", "1"}};
  for (const auto& [base, other] : joints) {
    for (const auto& [i, k] : {std::pair{base, other}, std::pair{other, base}}) {
      const PairContact c = contact_between(part_named(a, i), part_named(a, k), 3, 0.05);
      EXPECT_GT(c.touching, 10u) << k << " does not touch " << i;
      EXPECT_EQ(c.inside, 0u) << k << " penetrates " << i << " (" << c.inside << " of " << c.samples << ")";
    }
  }
  const PairContact apart = contact_between(part_named(a, "0"), part_named(a, "1"), 1, 0.05);
  EXPECT_EQ(apart.samples, 0u);  // the top beams are far apart
}

TEST(Datasets, FactoryPegsInMetresWithTheHoleAsBase) {
  for (const std::string manifest : {"round_peg.json", "rectangular_peg.json"}) {
    const Assembly a = load_assembly(kDatasets / "factory_insertion" / manifest);
    ASSERT_EQ(a.parts.size(), 2u);
    EXPECT_EQ(a.source_unit, "m");
    const Part& hole = part_named(a, "hole");
    const Part& peg = part_named(a, "peg");
    EXPECT_TRUE(hole.is_base);
    EXPECT_EQ(hole.label, TaskLabel::plate);
    // A 25 mm square plate 9 mm thick, a 50 mm peg of ~8 mm section (README of the dataset).
    EXPECT_NEAR(hole.bbox.sizes().x(), 25.0, 0.01);
    EXPECT_NEAR(hole.bbox.sizes().z(), 9.0, 0.01);
    EXPECT_NEAR(peg.bbox.sizes().z(), 50.0, 0.01);
    EXPECT_NEAR(peg.bbox.sizes().x(), 7.98, 0.02);
    for (const Finding& f : a.findings) EXPECT_NE(f.kind, "open") << manifest << ": " << f.message;
    // The hole's patches meet with T-junctions; stitched, the plate is closed, and its bore is a
    // loose fit around the peg: bore section (plate minus part, per mm of thickness) a few % above the peg's.
    const double bore_section = (hole.bbox.sizes().prod() - hole.mass.volume) / hole.bbox.sizes().z();
    const double peg_section = peg.mass.volume / peg.bbox.sizes().z();
    EXPECT_GT(bore_section, peg_section) << manifest;
    EXPECT_LT(bore_section, 1.1 * peg_section) << manifest;
  }
  const Part& round = part_named(load_assembly(kDatasets / "factory_insertion" / "round_peg.json"), "peg");
  const double r = round.bbox.sizes().x() / 2, length = round.bbox.sizes().z();
  const double cylinder = std::numbers::pi * r * r * length;
  EXPECT_GT(round.mass.volume, 0.99 * cylinder);  // facetted (and chamfered): a little under the smooth cylinder
  EXPECT_LT(round.mass.volume, cylinder);
  EXPECT_LT((round.mass.center_of_mass - Eigen::Vector3d(0, 0, length / 2)).norm(), 0.05);
}

}  // namespace
}  // namespace asmplan::geometry
