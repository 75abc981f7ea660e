#include "motion/cell.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <unistd.h>
#include <map>
#include <numbers>
#include <random>
#include <nlohmann/json.hpp>

#include "geometry/load.hpp"
#include "motion/placements.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using namespace testing;
using nlohmann::json;

const geometry::Assembly& chainsaw() {
  static const geometry::Assembly assembly =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json");
  return assembly;
}

const geometry::Part& part(const std::string& name) {
  for (const geometry::Part& p : chainsaw().parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

Eigen::AlignedBox2d footprint(const Tray& t) {
  const Eigen::Vector2d half(0.5 * t.pocket.x() + t.wall, 0.5 * t.pocket.y() + t.wall);
  const Eigen::Vector2d c = t.T_WT.translation().head<2>();
  return {c - half, c + half};
}

TEST(DefaultCell, ChainsawPartsRestInTraysOnARingThatClearsTheProduct) {
  const Cell cell = default_cell(chainsaw());
  // One tray per distinct shape: P1, P2, P3, the five bolts through P3 (26 mm shanks), the five
  // through P14 (24 mm), P14.
  ASSERT_EQ(cell.trays.size(), 6u);
  std::map<std::string, int> held;
  for (const Tray& t : cell.trays)
    for (const TrayPart& p : t.parts) ++held[p.part];
  ASSERT_EQ(held.size(), chainsaw().parts.size());
  for (const auto& [name, count] : held) EXPECT_EQ(count, 1) << name;
  EXPECT_EQ(cell.tray_of("P4"), cell.tray_of("P8"));
  EXPECT_EQ(cell.tray_of("P9"), cell.tray_of("P13"));
  EXPECT_NE(cell.tray_of("P4"), cell.tray_of("P9"));

  // The product on the fixture: the base's underside on the fixture top, nothing below the table.
  const Isometry3d T_WA = cell.fixture.T_WX * placements(part("P1"), 1).front().T_X_A;
  double product_radius = 0.0;
  for (const geometry::Part& p : chainsaw().parts)
    for (const Vector3d& v : p.mesh.vertices) product_radius = std::max(product_radius, (T_WA * v).head<2>().norm());
  EXPECT_NEAR((T_WA * part("P1").bbox.min()).z(), cell.fixture.T_WX.translation().z(), 1e-9);

  // Trays: centres on one ring, inner corners beyond the product, footprints disjoint, on the table.
  const double ring = cell.trays[0].T_WT.translation().head<2>().norm();
  const Eigen::AlignedBox2d table(cell.table.centre - 0.5 * cell.table.size.head<2>(), cell.table.centre + 0.5 * cell.table.size.head<2>());
  for (std::size_t i = 0; i < cell.trays.size(); ++i) {
    const Tray& t = cell.trays[i];
    EXPECT_NEAR(t.T_WT.translation().head<2>().norm(), ring, 1e-9);
    const double inner = ring - footprint(t).diagonal().norm() / 2;
    EXPECT_GT(inner, product_radius) << t.name;
    EXPECT_TRUE(table.contains(footprint(t))) << t.name;
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(footprint(t).intersects(footprint(cell.trays[j]))) << t.name;
  }

  // Each part rests on its pocket floor: touching it, not penetrating its tray.
  const std::vector<StaticBody> bodies = cell_bodies(cell);
  for (const geometry::Part& p : chainsaw().parts) {
    Isometry3d T_TA;
    const int t = cell.tray_of(p.name, &T_TA);
    ASSERT_GE(t, 0);
    const Isometry3d T_WP = cell.trays[static_cast<std::size_t>(t)].T_WT * T_TA;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vector3d& v : p.mesh.vertices) lowest = std::min(lowest, (T_WP * v).z());
    EXPECT_NEAR(lowest, 0.0, 1e-9) << p.name;
    const CollisionWorld tray({bodies[static_cast<std::size_t>(2 + t)]}, 0.1);
    const MovingBody held_part = body_of(make_shape(p.name, p.mesh));
    EXPECT_FALSE(tray.colliding(held_part, T_WP)) << p.name;
    EXPECT_FALSE(tray.contact_state(held_part, T_WP).empty()) << p.name;
  }
  // The arm stands off the ring, facing the fixture.
  EXPECT_GT(cell.arm.T_W_B.translation().norm(), ring);
  EXPECT_NEAR((cell.arm.T_W_B.linear() * Vector3d::UnitX()).dot(-cell.arm.T_W_B.translation().normalized()), 1.0, 1e-12);
}

TEST(DefaultCell, GrippedPartsHaveRoomForAnOpenFingerOnEverySideAndBetweenThem) {
  // Two 20 x 20 x 40 blocks of one shape on a base: one tray, side by side, and a bolt. The
  // blocks rise 28 mm above their 12 mm deep pocket, yet a grasp low on them ends its pads below
  // the rim, so the walls stand as far off as a neighbour: the open finger, 10 mm off the part
  // and 10 mm thick, and 5 mm to spare: 25 mm. The screwdriver comes down along the bolt's axis,
  // so its pocket keeps 15 mm.
  geometry::Assembly a;
  a.parts = {box_part("base", {-100, -100, -20}, {100, 100, 0}), box_part("block", {-50, -10, 0}, {-30, 10, 40}),
             box_part("block_2", {30, -10, 0}, {50, 10, 40}), box_part("bolt", {-3, -3, 0}, {3, 3, 30})};
  a.parts[0].is_base = true;
  a.parts[3].label = geometry::TaskLabel::bolt;
  const Cell cell = default_cell(a);
  const int t = cell.tray_of("block");
  ASSERT_GE(t, 0);
  ASSERT_EQ(t, cell.tray_of("block_2"));
  const Tray& tray = cell.trays[static_cast<std::size_t>(t)];
  EXPECT_NEAR(tray.pocket.z(), 12.0, 1e-9);
  EXPECT_NEAR(tray.pocket.x(), 25 + 20 + 25 + 20 + 25, 1e-9);
  EXPECT_NEAR(tray.pocket.y(), 25 + 20 + 25, 1e-9);
  EXPECT_NEAR(std::abs(tray.parts[1].T_TA.translation().x() - tray.parts[0].T_TA.translation().x() + 80.0), 45.0, 1e-9);
  const Tray& bolts = cell.trays[static_cast<std::size_t>(cell.tray_of("bolt"))];
  EXPECT_NEAR(bolts.pocket.x(), 15 + 6 + 15, 1e-9);
  EXPECT_NEAR(bolts.pocket.y(), 15 + 6 + 15, 1e-9);
}

TEST(DefaultCell, TrayMeshIsAClosedSolidWithItsPocketOpen) {
  const Cell cell = default_cell(chainsaw());
  const std::vector<StaticBody> bodies = cell_bodies(cell);
  const Tray& t = cell.trays[0];
  const geometry::Mesh& mesh = bodies[2].shape->mesh();
  const Isometry3d T_TW = t.T_WT.inverse();
  // Winding numbers: 1 inside a wall and the floor, 0 in the pocket and outside.
  EXPECT_NEAR(winding_number(mesh, Vector3d(0, 0, t.pocket.z() / 2)), 0.0, 1e-9);
  EXPECT_NEAR(winding_number(mesh, Vector3d(0, 0, -t.floor / 2)), 1.0, 1e-9);
  EXPECT_NEAR(winding_number(mesh, Vector3d(t.pocket.x() / 2 + t.wall / 2, 0, t.pocket.z() / 2)), 1.0, 1e-9);
  EXPECT_NEAR(winding_number(mesh, Vector3d(0, 0, t.pocket.z() + 1)), 0.0, 1e-9);
  EXPECT_TRUE((T_TW * bodies[2].T_WS).isApprox(Isometry3d::Identity()));
}

class CellFile : public ::testing::Test {
 protected:
  std::filesystem::path dir_ = std::filesystem::temp_directory_path() / ("asmplan_cell_test_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& text, const std::string& name = "cell.json") {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  /// The default cell's JSON with `edit` applied.
  std::filesystem::path edited(const std::function<void(json&)>& edit) {
    json j = json::parse(cell_json(default_cell(chainsaw())));
    edit(j);
    return write(j.dump(2));
  }
  static std::string error_of(const std::filesystem::path& file) {
    try {
      (void)read_cell(file, chainsaw());
    } catch (const CellError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(CellFile, DefaultCellRoundTrips) {
  const Cell a = default_cell(chainsaw());
  const Cell b = read_cell(write(cell_json(a)), chainsaw());
  ASSERT_EQ(a.trays.size(), b.trays.size());
  for (std::size_t i = 0; i < a.trays.size(); ++i) {
    EXPECT_EQ(a.trays[i].name, b.trays[i].name);
    EXPECT_TRUE(a.trays[i].T_WT.isApprox(b.trays[i].T_WT, 1e-12));
    EXPECT_EQ(a.trays[i].pocket, b.trays[i].pocket);
    ASSERT_EQ(a.trays[i].parts.size(), b.trays[i].parts.size());
    for (std::size_t k = 0; k < a.trays[i].parts.size(); ++k)
      EXPECT_TRUE(a.trays[i].parts[k].T_TA.isApprox(b.trays[i].parts[k].T_TA, 1e-12));
  }
  EXPECT_TRUE(a.fixture.T_WX.isApprox(b.fixture.T_WX, 1e-12));
  EXPECT_TRUE(a.arm.T_W_B.isApprox(b.arm.T_W_B, 1e-12));
  EXPECT_EQ(a.gripper.stroke, b.gripper.stroke);
  EXPECT_EQ(a.table.size, b.table.size);
}

TEST_F(CellFile, UnitsScaleEveryLengthAndRotationOnlyPosesArePlacedOnTheFloor) {
  const auto file = edited([](json& j) {
    j["unit"] = "cm";
    j["fixture"]["size"] = {8, 8, 6};
    j["trays"][1]["parts"][0]["pose"] = {{"rpy", {3.14159265358979323846 / 2, 0, 0}}};  // the motor on its side
  });
  const Cell cell = read_cell(file, chainsaw());
  EXPECT_EQ(cell.fixture.size, Vector3d(80, 80, 60));
  Isometry3d T_TA;
  ASSERT_EQ(cell.tray_of("P2", &T_TA), 1);
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : part("P2").mesh.vertices) box.extend(T_TA * v);
  lowest = box.min().z();
  EXPECT_NEAR(lowest, 0.0, 1e-9);
  EXPECT_NEAR(box.center().x(), 0.0, 1e-9);
  EXPECT_NEAR(box.center().y(), 0.0, 1e-9);
  EXPECT_NEAR(box.sizes().z(), 64.0, 1e-6);  // lying down: the flange's diameter is its height
}

TEST_F(CellFile, ADhArmInCentimetresIsThePandaItDescribes) {
  // SPEC 5.9's table written into the cell in cm (a, d, flange_d scale; angles do not).
  const SerialChain panda = panda_chain();
  const auto file = edited([&](json& j) {
    j["unit"] = "cm";
    j["fixture"]["size"] = {8, 8, 6};
    json rows = json::array();
    const double a[7] = {0, 0, 0, 8.25, -8.25, 0, 8.8}, d[7] = {33.3, 0, 31.6, 0, 38.4, 0, 0};
    const double alpha[7] = {0, -std::numbers::pi / 2, std::numbers::pi / 2, std::numbers::pi / 2, -std::numbers::pi / 2,
                             std::numbers::pi / 2, std::numbers::pi / 2};
    for (int i = 0; i < 7; ++i)
      rows.push_back({{"a", a[i]}, {"alpha", alpha[i]}, {"d", d[i]}, {"lower", panda.lower()[i]}, {"upper", panda.upper()[i]}});
    j["arm"] = {{"model", "dh"}, {"dh", rows}, {"flange_d", 10.7}, {"base_pose", {{"translation", {10, -50, 0}}}}};
  });
  const Cell cell = read_cell(file, chainsaw());
  ASSERT_EQ(cell.arm.model, ArmDescription::Model::dh);
  EXPECT_EQ(cell.arm.T_W_B.translation(), Vector3d(100, -500, 0));
  const Arm arm = make_arm(cell.arm);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = panda.random_configuration(rng);
    EXPECT_TRUE(arm.chain.flange_pose(q).isApprox(panda.flange_pose(q), 1e-9));
  }
  // And it writes back as it was read.
  const Cell again = read_cell(write(cell_json(cell), "again.json"), chainsaw());
  ASSERT_EQ(again.arm.dh.size(), 7U);
  EXPECT_DOUBLE_EQ(again.arm.dh[3].a, 82.5);
  EXPECT_DOUBLE_EQ(again.arm.flange_d, 107.0);
}

TEST_F(CellFile, BadCellsNameTheField) {
  const auto expect_error = [&](const std::function<void(json&)>& edit, const std::string& expected) {
    const std::string message = error_of(edited(edit));
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  };
  expect_error([](json& j) { j["trays"][2]["pose"]["rpy"] = {1, 2}; }, "cell.json: trays[2].pose.rpy: expected an array of 3 numbers");
  expect_error([](json& j) { j["trays"][0]["colour"] = "red"; }, "trays[0].colour: unknown field");
  expect_error([](json& j) { j["tabel"] = json::object(); }, "tabel: unknown field");
  expect_error([](json& j) { j["trays"][0]["parts"][0]["part"] = "P99"; }, "trays[0].parts[0].part: no part named 'P99'");
  expect_error([](json& j) { j["trays"][1]["parts"].push_back({{"part", "P1"}}); }, "trays[1].parts[1].part: part 'P1' is already in trays[0]");
  expect_error([](json& j) { j["trays"].erase(5); }, "trays: no tray holds part 'P14'");
  expect_error([](json& j) { j["fixture"]["size"][2] = -3; }, "fixture.size[2]: expected a positive length");
  expect_error([](json& j) { j.erase("arm"); }, "arm: missing");
  expect_error([](json& j) { j["arm"]["model"] = "ur5"; }, "arm.model: unknown model 'ur5'");
  expect_error([](json& j) { j["arm"]["model"] = "urdf"; j["arm"]["urdf"] = "nowhere.urdf"; }, "arm.urdf: no such file");
  expect_error([](json& j) { j["arm"]["urdf"] = "panda.urdf"; }, "arm.urdf: not a field of model panda");
  const json row = {{"d", 300}, {"lower", -1}, {"upper", 1}};
  expect_error([&](json& j) { j["arm"]["model"] = "dh"; j["arm"]["dh"] = {row, {{"type", "ball"}, {"lower", 0}, {"upper", 1}}}; },
               "arm.dh[1].type: unknown joint type 'ball'");
  expect_error([&](json& j) { j["arm"]["model"] = "dh"; j["arm"]["dh"] = {{{"lower", 1}, {"upper", -1}}}; },
               "arm.dh[0]: lower limit above upper limit");
  expect_error([&](json& j) { j["arm"]["model"] = "dh"; j["arm"]["dh"] = {{{"upper", 1}}}; }, "arm.dh[0].lower: missing");
  expect_error([](json& j) { j["unit"] = "furlong"; }, "unit: unknown unit 'furlong'");
  expect_error([](json& j) { j["version"] = 2; }, "version: unsupported version 2");
  expect_error([](json& j) { j["gripper"]["palm"][1] = 100; }, "gripper.palm[1]: narrower than the fingers at full stroke");
  expect_error([](json& j) { j["screwdriver"]["bit_length"] = "long"; }, "screwdriver.bit_length: expected a number");
  EXPECT_NE(error_of(write("{ not json")).find("cell.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(dir_ / "missing.json").find("missing.json: no such file"), std::string::npos);
}

}  // namespace
}  // namespace asmplan::motion
