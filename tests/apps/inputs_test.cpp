// apps/inputs.hpp: what rank 0 reads reaches every rank as the same data. Here in one process the
// bytes go through the same encoding and decoding as under mpirun, so a field the encoding drops
// or garbles shows as a difference from the direct readers: a STEP product (with B-rep surfaces,
// per-triangle surface indices, findings), a cell with a DH arm, and relations.json.
#include "apps/inputs.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "geometry/load.hpp"
#include "motion/arm.hpp"
#include "motion/cell.hpp"
#include "relations/relations_io.hpp"
#include "tests/apps/cli_harness.hpp"

namespace {

namespace fs = std::filesystem;
using namespace asmplan;

/// Bit for bit: a decoded double must be the one loaded, not merely close.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class Dense>
bool same_dense(const Dense& a, const Dense& b) {
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (!same_bits(a.data()[k], b.data()[k])) return false;
  return true;
}

void expect_same_part(const geometry::Part& a, const geometry::Part& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.label, b.label) << a.name;
  EXPECT_EQ(a.label_reason, b.label_reason) << a.name;
  EXPECT_EQ(a.is_base, b.is_base) << a.name;
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size()) << a.name;
  for (std::size_t v = 0; v < a.mesh.vertices.size(); ++v) ASSERT_TRUE(same_dense(a.mesh.vertices[v], b.mesh.vertices[v])) << a.name;
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles) << a.name;
  EXPECT_TRUE(same_bits(a.mass.volume, b.mass.volume)) << a.name;
  EXPECT_TRUE(same_dense(a.mass.center_of_mass, b.mass.center_of_mass)) << a.name;
  EXPECT_TRUE(same_dense(a.mass.inertia, b.mass.inertia)) << a.name;
  EXPECT_TRUE(same_dense(a.bbox.min(), b.bbox.min()) && same_dense(a.bbox.max(), b.bbox.max())) << a.name;
  EXPECT_EQ(a.source, b.source) << a.name;
  ASSERT_EQ(a.surfaces.size(), b.surfaces.size()) << a.name;
  for (std::size_t s = 0; s < a.surfaces.size(); ++s) {
    const geometry::AnalyticSurface &x = a.surfaces[s], &y = b.surfaces[s];
    EXPECT_TRUE(x.type == y.type && same_dense(x.point, y.point) && same_dense(x.direction, y.direction) &&
                same_bits(x.radius, y.radius) && same_bits(x.half_angle, y.half_angle) && x.convex == y.convex && x.face == y.face)
        << a.name << " surface " << s;
  }
  EXPECT_EQ(a.triangle_surface, b.triangle_surface) << a.name;
}

TEST(RootInputs, AStepProductArrivesAsLoaded) {
  const fs::path step = cli_testing::kDatasets / "step" / "rod_brackets_bspline" / "rod_brackets_bspline.step";
  const geometry::Assembly direct = geometry::load_assembly(step);
  const geometry::Assembly broadcast = cli::load_assembly_on_root(step, {});
  ASSERT_EQ(broadcast.parts.size(), direct.parts.size());
  std::size_t surfaces = 0;
  for (std::size_t i = 0; i < direct.parts.size(); ++i) {
    expect_same_part(broadcast.parts[i], direct.parts[i]);
    surfaces += direct.parts[i].surfaces.size();
  }
  EXPECT_GT(surfaces, 0U);  // the B-rep surfaces are part of what travels
  EXPECT_EQ(broadcast.source_unit, direct.source_unit);
  EXPECT_EQ(broadcast.source, direct.source);
  ASSERT_EQ(broadcast.findings.size(), direct.findings.size());
  for (std::size_t f = 0; f < direct.findings.size(); ++f) {
    EXPECT_EQ(broadcast.findings[f].part, direct.findings[f].part);
    EXPECT_EQ(broadcast.findings[f].kind, direct.findings[f].kind);
    EXPECT_EQ(broadcast.findings[f].message, direct.findings[f].message);
  }
}

class RootInputFiles : public cli_testing::CliHarness {
 protected:
  RootInputFiles() : CliHarness(cli_testing::tool("asm-motion"), "root-inputs") {}
};

TEST_F(RootInputFiles, ACellWithADhArmArrivesAsRead) {
  const geometry::Assembly chainsaw = geometry::load_assembly(cli_testing::kChainsaw);
  nlohmann::json cell = nlohmann::json::parse(motion::cell_json(motion::default_cell(chainsaw)));
  // SPEC 5.9's Panda table as a DH arm, with a base pose off the origin.
  const motion::SerialChain panda = motion::panda_chain();
  nlohmann::json rows = nlohmann::json::array();
  const double a[7] = {0, 0, 0, 82.5, -82.5, 0, 88}, d[7] = {333, 0, 316, 0, 384, 0, 0};
  const double half = std::numbers::pi / 2, alpha[7] = {0, -half, half, half, -half, half, half};
  for (int i = 0; i < 7; ++i)
    rows.push_back({{"a", a[i]}, {"alpha", alpha[i]}, {"d", d[i]}, {"lower", panda.lower()[i]}, {"upper", panda.upper()[i]}});
  cell["arm"] = {{"model", "dh"}, {"dh", rows}, {"flange_d", 107}, {"base_pose", {{"translation", {100, -500, 0}}}}};
  const fs::path file = input("cell.json", cell.dump(1));

  const motion::Cell direct = motion::read_cell(file, chainsaw);
  const relations::RelationSet no_relations;
  const motion::Cell broadcast = cli::cell_on_root(file.string(), chainsaw, no_relations);
  EXPECT_EQ(motion::cell_json(broadcast), motion::cell_json(direct));
  ASSERT_EQ(broadcast.arm.model, motion::ArmDescription::Model::dh);
  ASSERT_EQ(broadcast.arm.dh.size(), 7U);
  for (std::size_t i = 0; i < 7; ++i) {
    const motion::DhRow &x = broadcast.arm.dh[i], &y = direct.arm.dh[i];
    EXPECT_TRUE(same_bits(x.a, y.a) && same_bits(x.alpha, y.alpha) && same_bits(x.d, y.d) && same_bits(x.theta, y.theta) &&
                x.type == y.type && same_bits(x.lower, y.lower) && same_bits(x.upper, y.upper))
        << "row " << i;
  }
  EXPECT_TRUE(same_bits(broadcast.arm.flange_d, 107.0));
  EXPECT_TRUE(same_dense(broadcast.arm.T_W_B.matrix(), direct.arm.T_W_B.matrix()));
  ASSERT_EQ(broadcast.trays.size(), direct.trays.size());
  for (std::size_t t = 0; t < direct.trays.size(); ++t) {
    EXPECT_TRUE(same_dense(broadcast.trays[t].T_WT.matrix(), direct.trays[t].T_WT.matrix())) << t;
    ASSERT_EQ(broadcast.trays[t].parts.size(), direct.trays[t].parts.size()) << t;
    for (std::size_t p = 0; p < direct.trays[t].parts.size(); ++p)
      EXPECT_TRUE(same_dense(broadcast.trays[t].parts[p].T_TA.matrix(), direct.trays[t].parts[p].T_TA.matrix())) << t;
  }
  // No file: the default cell, computed from the product on every rank.
  EXPECT_EQ(motion::cell_json(cli::cell_on_root("", chainsaw, no_relations)), motion::cell_json(motion::default_cell(chainsaw)));
}

TEST(RootInputs, RelationsArriveAsRead) {
  const fs::path file = fs::path(ASMPLAN_SOURCE_DIR) / "tests/data/chainsaw_like_relations.json";
  EXPECT_EQ(relations::to_json(cli::read_relations_on_root(file)).dump(), relations::to_json(relations::read_relations(file)).dump());
}

TEST(RootInputs, ABadFileIsTheReadersOneLineError) {
  EXPECT_THROW(cli::read_relations_on_root("missing.json"), InputError);
  EXPECT_THROW(cli::load_assembly_on_root("missing.obj", {}), InputError);
}

}  // namespace
