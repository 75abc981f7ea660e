// Algorithm 2 (motion/algorithm2.hpp) on a product with a known answer: a block P standing 18 mm
// deep in a pocket of the base plate B, under a cap C that floats 10 mm above P. With B in place P
// comes clear of the pocket only 18 mm up, so its pre-insertion pose (5 mm beyond that, motion/
// tasks.cpp) reaches into C: P can only be assembled before C, and the motion sets must forbid
// every order that places C first. Without B (C alone) P starts 5 mm up, below C.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "datasets/csg.hpp"
#include "geometry/load.hpp"
#include "geometry/mass_properties.hpp"
#include "motion/algorithm2.hpp"
#include "relations/analyze.hpp"
#include "relations/relations_io.hpp"
#include "relations/part_graph.hpp"
#include "sequencing/availability.hpp"
#include "sequencing/plan.hpp"
#include "algorithm2_fixtures.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

struct CappedBlock {
  geometry::Assembly assembly;
  relations::RelationSet relations;
  CappedBlock() {
    geometry::Part base = testing::box_part("B", {-50, -50, -20}, {50, 50, 0});
    // The pocket: 1 mm of clearance around P, its cutter overshooting B's top face (csg.hpp).
    base.mesh = datasets::difference(base.mesh, {geometry::box({-11, -11, -18}, {11, 11, 1})});
    base.mass = geometry::mass_properties(base.mesh);
    assembly.parts = {base, testing::box_part("P", {-10, -10, -18}, {10, 10, 22}),
                      testing::box_part("C", {-30, -30, 32}, {30, 30, 72})};
    assembly.parts[0].is_base = true;
    for (int i = 0; i < 3; ++i)
      relations.parts.push_back({i, assembly.parts[static_cast<std::size_t>(i)].name, "graspable", i == 0, {}, 0.0});
    relations.contact = relations::IntMatrix::Zero(3, 3);
    relations.contact(0, 1) = relations.contact(1, 0) = 1;  // P stands on B's pocket floor; C touches nothing
    relations.free = relations::IntMatrix::Ones(3, 3);  // straight removal is not what is tested here
    relations.doc = relations::IntMatrix::Zero(3, 3);
  }
};

constexpr int B = 0, P = 1, C = 2;

const PlannedSubassembly& plan_of(const Algorithm2Result& r, int part, const std::vector<int>& with) {
  for (const PlannedSubassembly& p : r.plans)
    if (p.part == part && p.with == with) return p;
  throw std::logic_error("no such plan");
}

TEST(Algorithm2, ACapOverTheBlockForbidsPlacingTheCapFirst) {
  const CappedBlock product;
  const Cell cell = default_cell(product.assembly);
  const Algorithm2Result r = run_algorithm2(product.assembly, product.relations, cell, testing::quick_options(2));
  // Contexts (no removal data: every part leaves along +z). P's corridor (its box swept 40 + 5 mm
  // up, z -18..67, grown by 5 mm) meets C; its neighbour B touches it. C's corridor (z 27..62 with
  // the margin) stays 5 mm above P's top. B's corridor (z -20..25, grown to 30) stays below C.
  EXPECT_EQ(r.contexts[P], (std::vector<int>{B, C}));
  EXPECT_EQ(r.contexts[C], (std::vector<int>{}));
  EXPECT_EQ(r.contexts[B], (std::vector<int>{P}));
  // Every order starts with the base B, so B goes in alone and P only into subsets holding B:
  // 1 + 2 + 1 plans, none of P into {} or {C}.
  EXPECT_EQ(r.plans.size(), 1u + 2u + 1u);
  EXPECT_THROW(plan_of(r, P, {C}), std::logic_error);
  EXPECT_THROW(plan_of(r, B, {P}), std::logic_error);
  EXPECT_TRUE(plan_of(r, P, {B}).solved);
  EXPECT_FALSE(plan_of(r, P, {B, C}).solved);   // the start pose (P 23.5 mm up) is inside the cap
  EXPECT_TRUE(plan_of(r, C, {}).solved);

  EXPECT_TRUE(testing::placeable(r.motion, P, {B}));
  EXPECT_FALSE(testing::placeable(r.motion, P, {B, C}));  // X^mf (strict eq. 2) forbids B, C, P
  EXPECT_TRUE(testing::placeable(r.motion, C, {B, P}));
  // Every grasp of P that also fits its tray hits the cap at the assembled pose (SPEC 5.2: the
  // tray check drops the rest), so not even pairwise may C precede P.
  ASSERT_FALSE(r.grasps[P].empty());
  for (const GraspClass& g : r.grasps[P]) EXPECT_TRUE(g.blockers[0] >> C & 1U);
  EXPECT_EQ(r.motion.feasible(C, P), 0);
  EXPECT_EQ(r.motion.feasible(B, P), 1);
  // Picking and transport (SPEC 5.8) planned per grasp class: RRT-Connect solves them in the
  // open cell; every part has a set, so no reasons.
  for (int k : {P, C}) {
    ASSERT_EQ(r.picks[static_cast<std::size_t>(k)].size(), r.grasps[static_cast<std::size_t>(k)].size());
    EXPECT_TRUE(r.picks[static_cast<std::size_t>(k)].front().solved) << r.picks[static_cast<std::size_t>(k)].front().why;
    EXPECT_EQ(r.motion.reasons[static_cast<std::size_t>(k)], "");
  }
  // Each class is represented by a grasp approaching from above in the tray (SPEC 5.8: the pick
  // starts above the tray): a 20 mm block and a 60 mm cap have such grasps, within 30 deg of straight down.
  for (int k : {P, C}) {
    Eigen::Isometry3d T_TA;
    const int tray = cell.tray_of(product.assembly.parts[static_cast<std::size_t>(k)].name, &T_TA);
    ASSERT_GE(tray, 0);
    for (const GraspClass& g : r.grasps[static_cast<std::size_t>(k)]) {
      const Eigen::Vector3d approach = (cell.trays[static_cast<std::size_t>(tray)].T_WT * T_TA).linear() * g.grasp.T_AG.linear().col(2);
      EXPECT_LE(approach.z(), -std::cos(30.0 * std::numbers::pi / 180.0)) << k;
    }
  }
  EXPECT_TRUE(plan_of(r, P, {B}).transports.front().solved) << plan_of(r, P, {B}).transports.front().why;
  EXPECT_TRUE(plan_of(r, C, {}).transports.front().solved) << plan_of(r, C, {}).transports.front().why;
  // RRT-family plans score 1 (SPEC 5.7) in every task; P into {B} has a transport score.
  EXPECT_DOUBLE_EQ(r.motion.uncertainty[P].pick, 1.0);
  EXPECT_DOUBLE_EQ(r.motion.uncertainty[P].transport, 1.0);
  // Uncertainty entries: one per solved plan in subset order, RRT-family plans score US = 1
  // (SPEC 5.7). P: {B}; {B, C} failed.
  ASSERT_EQ(r.motion.uncertainty[P].assembly.size(), 1u);
  EXPECT_EQ(r.motion.uncertainty[P].assembly[0].transport, std::optional<double>(1.0));
  EXPECT_EQ(r.motion.uncertainty[P].assembly[0].with, (relations::PartMask{1u << B}));
  EXPECT_DOUBLE_EQ(r.motion.uncertainty[P].assembly[0].score, 1.0);
}

TEST(Algorithm2, ThePlanSaysWhichMotionSetEachStepUsesAndWhatBlocksOne) {
  const CappedBlock product;
  Algorithm2Options options = testing::quick_options(2);
  options.keep_policies = true;
  relations::RelationSet rs = product.relations;
  rs.motion = run_algorithm2(product.assembly, product.relations, default_cell(product.assembly), options).motion;
  // The section's set details survive relations.json (write, read).
  rs = relations::relations_from_json(relations::to_json(rs), "relations.json");
  const sequencing::AssemblyProblem problem(rs, {sequencing::Feasibility::strict, {sequencing::ObjectiveKind::difficulty}});

  // B, P, C: P uses a set planned with B present, so its policy is P's plan into {B}; C's plan
  // had an empty context. Both are taken by the gripper at a placement of the 2 computed.
  const nlohmann::json good = sequencing::plan_steps_json(problem, {B, P, C});
  EXPECT_TRUE(good[0]["motion"].is_null());  // the base
  for (int step : {1, 2}) {
    const nlohmann::json& m = good[step]["motion"];
    EXPECT_TRUE(m["set"].is_number()) << m;
    EXPECT_EQ(m["tool"], "gripper");
    EXPECT_GE(m["placement"].get<int>(), 0);
    EXPECT_LT(m["placement"].get<int>(), 2);
    const Eigen::Vector4d q(m["grasp"]["quaternion"][0].get<double>(), m["grasp"]["quaternion"][1].get<double>(),
                            m["grasp"]["quaternion"][2].get<double>(), m["grasp"]["quaternion"][3].get<double>());
    EXPECT_NEAR(q.norm(), 1.0, 1e-9);
  }
  EXPECT_TRUE(good[1]["violates"].empty());
  EXPECT_EQ(good[2]["violates"], nlohmann::json::array({"connection"}));  // C touches nothing (eq. 3); motion is fine
  EXPECT_EQ(good[1]["motion"]["policy"], "P_1.json");  // P planned with B (bit 0)
  EXPECT_EQ(good[2]["motion"]["policy"], "C_0.json");
  // P's grasp is one the open gripper fits at B's top: its TCP above B's top face (z = 0).
  EXPECT_GT(good[1]["motion"]["grasp"]["translation"][2].get<double>(), 0.0);

  // B, C, P: no set of P is feasible with both; the nearest one lacks only C, the culprit.
  const nlohmann::json bad = sequencing::plan_steps_json(problem, {B, C, P});
  EXPECT_EQ(bad[2]["violates"], nlohmann::json::array({"motion"}));
  EXPECT_TRUE(bad[2]["motion"]["set"].is_null());
  EXPECT_EQ(bad[2]["motion"]["blocked_by"], nlohmann::json::array({"C"}));
}

TEST(Algorithm2, APartWhoseTrayTheArmCannotReachHasNoMotionSetAndThePlanSaysWhy) {
  // P's tray moved 5 m away from the arm: no grasp of P is feasible at pick (SPEC 5.8: the arm
  // reaches the grasp at pick), so P has no motion set whatever is present, the section says
  // why, and so do the plan's step and culprits.
  const CappedBlock product;
  Cell cell = default_cell(product.assembly);
  const int tray = cell.tray_of("P");
  ASSERT_GE(tray, 0);
  ASSERT_NE(tray, cell.tray_of("C"));
  cell.trays[static_cast<std::size_t>(tray)].T_WT.translation().x() += 5000.0;
  const Algorithm2Result r = run_algorithm2(product.assembly, product.relations, cell, testing::quick_options(2));
  EXPECT_TRUE(r.grasps[P].empty());
  EXPECT_TRUE(r.picks[P].empty());
  EXPECT_TRUE(r.motion.set_masks[P].empty());
  EXPECT_EQ(r.motion.feasible.col(P).sum(), 0);
  const std::string& why = r.motion.reasons[P];
  EXPECT_EQ(why.rfind("no grasp usable at a placement is feasible in its tray (of ", 0), 0u) << why;
  EXPECT_EQ(why.find(" 0 out of the arm's reach"), std::string::npos) << why;  // the arm misses some
  EXPECT_FALSE(r.motion.set_masks[C].empty());  // C's tray is where it was
  EXPECT_EQ(r.motion.reasons[C], "");
  EXPECT_NE(std::find(r.warnings.begin(), r.warnings.end(), "part 'P': " + why), r.warnings.end());

  relations::RelationSet rs = product.relations;
  rs.motion = r.motion;
  rs = relations::relations_from_json(relations::to_json(rs), "relations.json");  // the reasons survive the file
  const sequencing::AssemblyProblem problem(rs, {sequencing::Feasibility::strict, {sequencing::ObjectiveKind::difficulty}});
  const nlohmann::json steps = sequencing::plan_steps_json(problem, {B, P, C});
  EXPECT_EQ(steps[1]["violates"], nlohmann::json::array({"motion"}));
  EXPECT_TRUE(steps[1]["motion"]["set"].is_null());
  EXPECT_EQ(steps[1]["motion"]["blocked_by"], nlohmann::json::array({"B"}));
  EXPECT_EQ(steps[1]["motion"]["why"], why);
  const sequencing::AvailabilityReport report = sequencing::analyse_availability(problem, relations::build_part_graph(rs));
  EXPECT_EQ(report.exists, std::optional<bool>(false));
  ASSERT_FALSE(report.culprits.empty());
  EXPECT_EQ(report.culprits.front().part, P);
  EXPECT_EQ(report.culprits.front().reason, "has no motion set (eq. 2): " + why);
}

/// A 30 mm block P on a 100 mm plate B: P's assembly task starts `engagement + 5` mm up, the
/// engagement the first multiple of 0.5 mm at which P's gap to B's top (the lift itself) reaches
/// the slack 2 sigma_0 + 2 sigma_0,angle rho + eps_c (motion/tasks.cpp).
struct BlockOnPlate {
  geometry::Assembly assembly;
  relations::RelationSet relations;
  BlockOnPlate() {
    assembly.parts = {testing::box_part("B", {-50, -50, -10}, {50, 50, 0}), testing::box_part("P", {-15, -15, 0}, {15, 15, 30})};
    assembly.parts[0].is_base = true;
    for (int i = 0; i < 2; ++i)
      relations.parts.push_back({i, assembly.parts[static_cast<std::size_t>(i)].name, "graspable", i == 0, {}, 0.0});
    relations.contact = relations::IntMatrix::Ones(2, 2);
    relations.free = relations::IntMatrix::Ones(2, 2);
    relations.doc = relations::IntMatrix::Zero(2, 2);
  }
};

/// The z of the first pose of P's assembly plan into {B} (its start), from the kept policy file.
double assembly_start_z(const Algorithm2Result& r) {
  for (const PlannedSubassembly& p : r.plans)
    if (p.part == 1 && p.with == std::vector<int>{0})
      return nlohmann::json::parse(p.policy)["mean_path"].front()["translation"][2].get<double>();
  throw std::logic_error("no plan of P into {B}");
}

TEST(Algorithm2, ABoltOfAYUpExportIsTransportedAtAPlacementWhereTheScrewdriverClearsTheTable) {
  // The chainsaw's base, cover and first bolt (P4, 12 mm from P1's side) as a CAD system
  // exporting with y up gives them: every mesh turned 90 degrees about x. At placement 0 (the
  // orientation as exported) the product lies on its side and the bolt's axis is horizontal, 12 mm
  // above P1's underside on the fixture: the screwdriver (body radius 22 mm) at the pre-insertion
  // pose reaches into the fixture and the table. The bolt's grasp is also feasible at a resting
  // placement standing the product up, where the transport succeeds.
  geometry::Assembly a;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (geometry::Part p : geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "chainsaw" / "assembly.json").parts) {
    if (p.name != "P1" && p.name != "P3" && p.name != "P4") continue;
    for (Eigen::Vector3d& v : p.mesh.vertices) v = R * v;
    p.mass = geometry::mass_properties(p.mesh);
    p.bbox = geometry::bounding_box(p.mesh);
    a.parts.push_back(std::move(p));
  }
  const relations::RelationSet relations = relations::analyze(a, {});
  const Algorithm2Result r = run_algorithm2(a, relations, default_cell(a), testing::quick_options(4));
  constexpr int bolt = 2;
  ASSERT_EQ(a.parts[bolt].name, "P4");
  ASSERT_FALSE(r.motion.set_details[bolt].empty()) << r.motion.reasons[bolt];
  for (const relations::MotionData::SetDetail& d : r.motion.set_details[bolt]) EXPECT_NE(d.placement, 0);
  EXPECT_TRUE(testing::placeable(r.motion, bolt, {0, 1}));
}

TEST(Algorithm2, AShaftFreeBothWaysThroughItsHubComesFromTheSideItsGripperHolds) {
  // realcad/cross_holes: a shaft through a hub, free along +z and -z. The relations list -z first,
  // but the gripper's only grasps at the assembled pose hold the shaft's upper end (the hub hides
  // the rest), so pushed up from below the fingers would pass through the hub: every transport
  // to that pre-insertion pose collides, and the plan from above is the one that works.
  const geometry::Assembly a =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "realcad" / "cross_holes" / "assembly.json");
  const relations::RelationSet relations = relations::analyze(a, {});
  ASSERT_LT(removal_direction(relations, 1, {0}).z(), -0.999);
  ASSERT_TRUE(free_along(relations, 1, {0}, Eigen::Vector3d::UnitZ()));
  const Algorithm2Result r = run_algorithm2(a, relations, default_cell(a), testing::quick_options(2));
  EXPECT_TRUE(testing::placeable(r.motion, 1, {0})) << r.motion.reasons[1];
  // The sets say the way the shaft came in (down), which plan.json's steps report.
  ASSERT_FALSE(r.motion.set_details[1].empty());
  for (const relations::MotionData::SetDetail& d : r.motion.set_details[1]) {
    ASSERT_TRUE(d.insertion);
    EXPECT_LT(d.insertion->z(), -0.999);
  }
}

TEST(Algorithm2, ASquareKeyStandingOutOfItsTubeIsPlacedWithItsFingertipsAboveTheTube) {
  // realcad/tilted_key: a 20 x 20 key, z -5 .. 45, in a 50 x 50 x 40 block's square tube. Only the
  // key's 5 mm ends stand out of the block, so at the assembled pose the fingers can hold it only
  // there, their tips 1 mm short of the block's face (the neighbour fingertip depth of
  // gripper_candidates); before that depth every grasp met the block and the key was never placed.
  const geometry::Assembly a =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "realcad" / "tilted_key" / "assembly.json");
  const relations::RelationSet relations = relations::analyze(a, {});
  const Algorithm2Result r = run_algorithm2(a, relations, default_cell(a), testing::quick_options(2));
  EXPECT_TRUE(testing::placeable(r.motion, 1, {0})) << r.motion.reasons[1];
}

TEST(Algorithm2, ANutWithAModelledHelicalThreadIsPlacedWhereItsThreadEngages) {
  // realcad/helical_thread: a round nut (labelled graspable, not nut) on a rod, both with an M16 x 2
  // thread modelled as helical surfaces 0.05 mm apart. Pushed straight, the nut's flanks meet the
  // rod's within half a pitch, both on the way in and on the way out; the relations mark the pair
  // as a thread, so the task ends where the thread engages and the tool turns it home.
  const geometry::Assembly a =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "realcad" / "helical_thread" / "assembly.json");
  const relations::RelationSet relations = relations::analyze(a, {});
  const AssemblyTaskOptions task = subassembly_task_options(relations, 1, {0}, 0.0);
  EXPECT_NEAR(task.thread_length, 20.0, 0.1);  // the threads' span: the rod's, z 0..20, holds the nut's
  const Algorithm2Result r = run_algorithm2(a, relations, default_cell(a), testing::quick_options(2));
  EXPECT_TRUE(testing::placeable(r.motion, 1, {0})) << r.motion.reasons[1];
}

TEST(Algorithm2, ARoundNutScrewedUpOntoAStudLiesUpsideDownInItsTrayAndIsPlaced) {
  // realcad/cosmetic_thread: a round nut (labelled graspable: the gripper takes it), r 6.8..12,
  // z 27..40, screwed up from below against the head (z 40..48) of a stud standing on z = 0. As
  // assembled it rose 8 mm above its 5 mm pocket, its pocket kept 15 mm beside it and every grasp
  // met the tray or the table; lying as assembled, its grasps from above in the tray came down
  // past the head at the assembled pose. Now its pocket leaves the open fingers room (25 mm) and
  // it lies upside down, its insertion direction +z down: the grasps from above in the tray come
  // from below in A, where the stud points up with its head on the fixture (placement 1, turned
  // over), so the one order, stud then nut, is available.
  const geometry::Assembly a =
      geometry::load_assembly(std::filesystem::path(ASMPLAN_BINARY_DIR) / "datasets" / "realcad" / "cosmetic_thread" / "assembly.json");
  relations::RelationSet rs = relations::analyze(a, {});
  constexpr int stud = 0, nut = 1;
  ASSERT_GT(removal_direction(rs, nut, {stud}).dot(-Eigen::Vector3d::UnitZ()), 0.999);
  const Cell cell = default_cell(a, rs);
  Eigen::Isometry3d T_TA;
  const Tray& tray = cell.trays[static_cast<std::size_t>(cell.tray_of("B", &T_TA))];
  EXPECT_NEAR((T_TA.linear() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1e-12);
  EXPECT_NEAR(tray.pocket.x(), 24.0 + 2 * 25.0, 1e-6);  // the nut's 24 mm across its 48 facets' corners
  EXPECT_NEAR(tray.pocket.z(), 5.0, 1e-9);
  const Algorithm2Result r = run_algorithm2(a, rs, cell, testing::quick_options(2));
  ASSERT_FALSE(r.motion.set_details[nut].empty()) << r.motion.reasons[nut];
  for (const relations::MotionData::SetDetail& d : r.motion.set_details[nut]) EXPECT_EQ(d.placement, 1);
  rs.motion = r.motion;
  const sequencing::AssemblyProblem problem(rs, {sequencing::Feasibility::strict, {sequencing::ObjectiveKind::difficulty}});
  EXPECT_LE(problem.evaluate({stud, nut}).violation, 0.0);
}

/// A mesh built along z turned so that its z axis points along +x, then moved by `shift`.
geometry::Mesh along_x(geometry::Mesh mesh, const Eigen::Vector3d& shift) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (Eigen::Vector3d& v : mesh.vertices) v = R * v + shift;
  return mesh;
}

TEST(Algorithm2, ACollarSlidOntoAShaftLiesOnItsShoulderFaceAndCanBePlacedAfterTheShaft) {
  // step/fixture's shaft collar, generated: a block B (x 0..20) with a bore r 5 along x at z 20, a
  // shaft S (r 5, x -40..60) through it, a collar C (r 5..9, 6 wide, x -6..0) on S against B's
  // face x = 0. Lying as assembled, C stood on its rim and the grasps from above in its tray
  // closed across its faces, which S passes through: every one met S once S was in, and C
  // touches S, so no order could place it. C goes in along +x (it leaves along -x): it lies on its
  // face x = 0 with +x down, and is taken across its rim from above, the fingertips short of that
  // face; at the assembled pose the fingers come along S from -x, past S's free end. (Only the
  // collar is asserted: S's own grasp class here is a separate matter, see the report.)
  geometry::Mesh block = datasets::difference(geometry::box({0, -20, 0}, {20, 20, 40}),
                                              {along_x(geometry::cylinder(5, -1, 21, 48), {0, 0, 20})});
  geometry::Assembly a;
  a.parts = {testing::make_part("B", std::move(block)), testing::make_part("S", along_x(geometry::cylinder(5, -40, 60, 48), {0, 0, 20})),
             testing::make_part("C", along_x(geometry::tube(5, 9, -6, 0, 48), {0, 0, 20}))};
  a.parts[0].is_base = true;
  constexpr int block_part = 0, shaft = 1, collar = 2;
  relations::RelationSet rs = relations::analyze(a, {});
  ASSERT_LT(removal_direction(rs, collar, {block_part, shaft}).x(), -0.999);
  const Cell cell = default_cell(a, rs);
  Eigen::Isometry3d T_TA;
  ASSERT_GE(cell.tray_of("C", &T_TA), 0);
  EXPECT_NEAR((T_TA.linear() * Eigen::Vector3d::UnitX()).z(), -1.0, 1e-12);
  const Algorithm2Result r = run_algorithm2(a, rs, cell, testing::quick_options(2));
  EXPECT_TRUE(testing::placeable(r.motion, collar, {block_part, shaft})) << r.motion.reasons[collar];
  // The defect, without removal data (every part taken as put in from above): C stands on its
  // rim, and no motion set of it allows S in place.
  const Cell upright = default_cell(a);
  ASSERT_GE(upright.tray_of("C", &T_TA), 0);
  EXPECT_TRUE(T_TA.linear().isIdentity(0.0));
  EXPECT_FALSE(testing::placeable(run_algorithm2(a, rs, upright, testing::quick_options(2)).motion, collar, {block_part, shaft}));
}

TEST(Algorithm2, TheTasksUseTheGivenContactToleranceAsEpsC) {
  // SPEC 5.4: eps_c defaults to the relations tolerance (asm-motion data passes it). rho = 15
  // sqrt(3) = 25.98 mm, so the slack is 1 + 0.4534 + eps_c. With eps_c = 0.6 mm (a relations
  // tolerance) it is 2.053: clear at 2.5 mm, start 7.5 mm up. With the per-part fallback, 0.5 %
  // of P's diagonal (0.26 mm), it is 1.713: clear at 2.0 mm, start 7.0 mm up.
  const BlockOnPlate product;
  const Cell cell = default_cell(product.assembly);
  Algorithm2Options options = testing::quick_options(2);
  options.keep_policies = true;
  options.eps_c = 0.6;
  EXPECT_NEAR(assembly_start_z(run_algorithm2(product.assembly, product.relations, cell, options)), 7.5, 1e-9);
  options.eps_c = 0.0;
  EXPECT_NEAR(assembly_start_z(run_algorithm2(product.assembly, product.relations, cell, options)), 7.0, 1e-9);
}

TEST(Algorithm2, TheSameSeedGivesTheSameSectionOnOneAndTwoThreads) {
  const CappedBlock product;
  const Cell cell = default_cell(product.assembly);
  Algorithm2Options o = testing::quick_options(2);
  o.planner = "concerrt";
  o.iterations = 150;
  o.particles = 8;
  const auto section = [&](std::size_t threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    relations::RelationSet rs = product.relations;
    rs.motion = run_algorithm2(product.assembly, product.relations, cell, o).motion;
    return relations::to_json(rs).dump();
  };
  const std::string one = section(1);
  EXPECT_EQ(one, section(2));
  EXPECT_NE(one.find("\"sets\""), std::string::npos);
}

}  // namespace
}  // namespace asmplan::motion
