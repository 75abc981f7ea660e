// Beliefs and actions of SPEC 5.5 against hand-derived answers: a guarded move onto a plate, a
// slide off a wall's edge, a 14/6 split, and thread-count independence.
#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "motion/actions.hpp"
#include "motion/belief.hpp"
#include "peg_fixture.hpp"
#include "world_fixtures.hpp"

namespace asmplan::motion {
namespace {

using namespace testing;
using geometry::box;

constexpr double kEps = 0.4;  // eps_c, mm

ShapePtr cube() { return make_shape("cube", box({-10, -10, -10}, {10, 10, 10})); }

/// The lowest (or, with sign -1, the highest) world coordinate `axis` of the body's vertices.
double extreme(const MovingBody& body, const Isometry3d& T, int axis, double sign) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vector3d& v : body.links[0].shape->mesh().vertices) best = std::min(best, sign * (T * v)[axis]);
  return sign * best;
}

ActionContext context_of(const CollisionWorld& world, const MovingBody& body) {
  ActionContext c;
  c.world = &world;
  c.body = &body;
  c.workspace = Eigen::AlignedBox3d(Vector3d(-300, -300, -300), Vector3d(300, 300, 300));
  c.rho = body.radius();
  return c;
}

TEST(Belief, InitialSpreadFollowsSigmaAndIsTruncated) {
  const CollisionWorld world({{make_shape("far", box({500, 500, 500}, {510, 510, 510})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const Belief b = initial_belief(world, body, Isometry3d::Identity(), 400, NoiseModel{}, 7);
  ASSERT_EQ(b.particles.size(), 400u);
  // Truncated at 2 sigma per component; per-axis spread of N(0, 0.5) truncated at 2 sigma is 0.88 sigma.
  double sum = 0.0;
  for (const Particle& p : b.particles) {
    EXPECT_LE(p.T_WB.translation().cwiseAbs().maxCoeff(), 1.0 + 1e-12);
    sum += p.T_WB.translation().squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum / 400 / 3), 0.5 * 0.88, 0.04);
  EXPECT_NEAR(position_spread(b), std::sqrt(sum / 400), 0.05);
}

TEST(Belief, StatisticsOfAKnownSet) {
  const CollisionWorld world({{make_shape("far", box({500, 500, 500}, {510, 510, 510})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  // Two particles +-1 mm along x and rotated +-0.01 rad about z: mean at the origin, identity.
  Belief b;
  for (double s : {-1.0, 1.0})
    b.particles.push_back({pose({s, 0, 0}, Eigen::AngleAxisd(0.01 * s, Vector3d::UnitZ()).toRotationMatrix()), {}});
  const Isometry3d mean = mean_pose(b);
  EXPECT_NEAR(mean.translation().norm(), 0.0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(mean.linear()).angle(), 0.0, 1e-12);
  const double rho = 10.0;
  const Matrix6d c = covariance(b, rho);
  EXPECT_NEAR(c(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(c(5, 5), 0.01, 1e-9);  // (rho * 0.01)^2
  EXPECT_NEAR(c(0, 5), 0.1, 1e-9);
  EXPECT_NEAR(position_spread(b), 1.0, 1e-12);
  EXPECT_NEAR(mean_distance_to_mean(b, rho), std::sqrt(1.01), 1e-9);
  EXPECT_NEAR(pose_distance(b.particles[0].T_WB, b.particles[1].T_WB, rho), 2.0 + 10 * 0.02, 1e-9);
  (void)world;
  (void)body;
}

TEST(Actions, GuardedDownOntoAPlateStopsThereAndCollapsesTheZSpread) {
  const CollisionWorld world({{make_shape("plate", box({-200, -200, -20}, {200, 200, 0})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const ActionContext c = context_of(world, body);
  Belief b = initial_belief(world, body, pose({0, 0, 40}), 20, NoiseModel{}, 3);
  // A free connect 20 mm up first spreads the belief (motion noise).
  ActionResult up = execute(c, b, {ActionKind::connect, pose({0, 0, 60})}, 11);
  ASSERT_TRUE(up.ok()) << to_string(up.status);
  double z_min = 1e9, z_max = -1e9;
  for (const Particle& p : up.belief.particles) {
    EXPECT_TRUE(p.contact.empty());
    z_min = std::min(z_min, p.T_WB.translation().z());
    z_max = std::max(z_max, p.T_WB.translation().z());
  }
  EXPECT_GT(z_max - z_min, 0.5);
  // Commanded to z = 50 only: guarded goes on past the target until the plate.
  const ActionResult down = execute(c, up.belief, {ActionKind::guarded, pose({0, 0, 50})}, 12);
  ASSERT_TRUE(down.ok()) << to_string(down.status);
  double lowest_min = 1e9, lowest_max = -1e9;
  for (const Particle& p : down.belief.particles) {
    const double lowest = extreme(body, p.T_WB, 2, 1.0);  // the cube's lowest corner
    lowest_min = std::min(lowest_min, lowest);
    lowest_max = std::max(lowest_max, lowest);
    ASSERT_FALSE(p.contact.empty());
    for (const auto& pair : p.contact.pairs) EXPECT_EQ(pair.second.body, 0);
  }
  // Every particle stops at the plate: its lowest point within eps_c of z = 0, so the spread of
  // the contact direction (z relative to each particle's resting height) is within eps_c.
  EXPECT_GE(lowest_min, -kEps);
  EXPECT_LE(lowest_max, kEps);
  EXPECT_LE(lowest_max - lowest_min, kEps);
}

TEST(Actions, GuardedWithoutContactInTheWorkspaceFails) {
  const CollisionWorld world({{make_shape("plate", box({-200, -200, -20}, {200, 200, 0})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const ActionContext c = context_of(world, body);
  const Belief b = initial_belief(world, body, pose({0, 0, 40}), 20, NoiseModel{}, 3);
  EXPECT_EQ(execute(c, b, {ActionKind::guarded, pose({0, 0, 60})}, 1).status, ActionStatus::no_contact);
}

TEST(Actions, ConnectStopsAtFirstContact) {
  const CollisionWorld world({{make_shape("plate", box({-200, -200, -20}, {200, 200, 0})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const ActionContext c = context_of(world, body);
  const Belief b = point_belief(world, body, pose({0, 0, 40}), 1);
  // Aimed 30 mm below the table top: stops with the cube's bottom on it (noise only tilts it).
  const ActionResult r = execute(c, b, {ActionKind::connect, pose({0, 0, -20})}, 5);
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  EXPECT_NEAR(extreme(body, r.belief.particles[0].T_WB, 2, 1.0), 0.0, kEps);
  EXPECT_FALSE(r.belief.particles[0].contact.empty());
}

TEST(Actions, SlideAlongAWallEndsAtTheWallsEdge) {
  // A wall x in [-100, 100], y <= 0; the cube pressed against its face y = 0 from +y.
  const CollisionWorld world({{make_shape("wall", box({-100, -20, -50}, {100, 0, 50})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const ActionContext c = context_of(world, body);
  // Position noise only, so the cube's face lies flat on the wall's (translations add no
  // rotation noise): it loses the wall exactly when its trailing face passes the edge.
  NoiseModel flat;
  flat.sigma_angle = 0.0;
  const Belief start = initial_belief(world, body, pose({0, 30, 0}), 20, flat, 9);
  const ActionResult touch = execute(c, start, {ActionKind::guarded, pose({0, 20, 0})}, 1);
  ASSERT_TRUE(touch.ok()) << to_string(touch.status);
  ASSERT_TRUE(touch.belief.in_contact());
  // Slide toward x = 250, far past the wall's end at x = 100: every particle stops where its
  // trailing side leaves the wall, its smallest x at the edge.
  const ActionResult slid = execute(c, touch.belief, {ActionKind::slide, pose({250, 20, 0})}, 2);
  ASSERT_TRUE(slid.ok()) << to_string(slid.status);
  for (const Particle& p : slid.belief.particles) {
    // Its corners on the wall's face plane (y within eps_c): the trailing one is at the edge.
    double touching_x = std::numeric_limits<double>::infinity();
    for (const Vector3d& v : body.links[0].shape->mesh().vertices)
      if ((p.T_WB * v).y() <= kEps) touching_x = std::min(touching_x, (p.T_WB * v).x());
    EXPECT_NEAR(touching_x, 100.0, kEps);
    EXPECT_FALSE(p.contact.empty());
    EXPECT_NEAR(extreme(body, p.T_WB, 1, 1.0), 0.0, kEps);  // still against the face
  }
  // A slide that stays on the wall ends at the projected target (+- the x noise of 2 % of 50 mm).
  const ActionResult short_slide = execute(c, touch.belief, {ActionKind::slide, pose({50, 40, 0})}, 3);
  ASSERT_TRUE(short_slide.ok());
  for (const Particle& p : short_slide.belief.particles) {
    EXPECT_NEAR(p.T_WB.translation().x(), 50.0, 4.0);
    EXPECT_NEAR(extreme(body, p.T_WB, 1, 1.0), 0.0, kEps);  // pressed on the wall, not lifted to y = 40
  }
}

TEST(Actions, SlideFromFreeSpaceIsRejected) {
  const CollisionWorld world({{make_shape("wall", box({-100, -20, -50}, {100, 0, 50})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const Belief b = initial_belief(world, body, pose({0, 40, 0}), 5, NoiseModel{}, 9);
  EXPECT_EQ(execute(context_of(world, body), b, {ActionKind::slide, pose({50, 40, 0})}, 2).status, ActionStatus::no_contact);
}

TEST(Actions, ConnectIntoACornerTouchingTwoNewFeaturesIsRejected) {
  // Floor z <= 0 and a wall x <= 0 meeting in a corner: a diagonal move reaches both at once.
  const CollisionWorld world({{make_shape("floor", box({-100, -100, -20}, {100, 100, 0})), Isometry3d::Identity()},
                              {make_shape("wall", box({-120, -100, -20}, {-100, 100, 100})), Isometry3d::Identity()}},
                             kEps);
  const MovingBody body = body_of(cube());
  // The cube's corner edge is 30 mm from both; noise-free, the diagonal meets both at once.
  const Belief b = point_belief(world, body, pose({-60, 0, 40}), 1);
  ActionContext c = context_of(world, body);
  c.noise.sigma_motion = 0.0;
  const ActionResult r = execute(c, b, {ActionKind::connect, pose({-160, 0, -60})}, 0);
  EXPECT_EQ(r.status, ActionStatus::new_contacts);
}

TEST(Actions, ConnectOntoTwoParallelFacesAtOnceIsOneArrival) {
  // Two plates, both with their top at z = 0 and 20 mm apart (two static bodies, two features):
  // the cube straddling the gap lands on both at once, one contact plane (normal +z), accepted and
  // stopped on them; the corner test above (normals +z and +x) is two.
  const CollisionWorld world({{make_shape("left", box({-100, -100, -20}, {-10, 100, 0})), Isometry3d::Identity()},
                              {make_shape("right", box({10, -100, -20}, {100, 100, 0})), Isometry3d::Identity()}},
                             kEps);
  const MovingBody body = body_of(make_shape("block", box({-30, -10, -10}, {30, 10, 10})));
  const Belief b = point_belief(world, body, pose({0, 0, 40}), 1);
  ActionContext c = context_of(world, body);
  c.noise.sigma_motion = 0.0;
  const ActionResult r = execute(c, b, {ActionKind::connect, pose({0, 0, -40})}, 0);
  ASSERT_EQ(r.status, ActionStatus::ok);
  const Particle& p = r.belief.particles.front();
  EXPECT_NEAR(extreme(body, p.T_WB, 2, 1.0), 0.0, kEps);  // its underside on both tops
  EXPECT_EQ(p.contact.pairs.size(), 2u);                   // two features, one plane
}

TEST(Belief, GoalErrorIsMeasuredAtTheGivenBodyPoint) {
  // A part whose body frame is 86 mm from it (an assembly task's B is the product frame): a 0.8
  // degree turn about its own vertical axis through c = (70, 50, 0) moves B's origin by
  // 2 |c| sin(0.4 deg) = 1.204 mm and the part's centre not at all.
  const Vector3d c(70, 50, 0);
  Isometry3d T = Isometry3d::Identity();
  T.translate(c).rotate(Eigen::AngleAxisd(0.8 * std::numbers::pi / 180.0, Vector3d::UnitZ())).translate(-c);
  Belief b;
  b.particles.push_back({T, {}});
  const PoseError at_origin = max_error(b, Isometry3d::Identity());
  const PoseError at_centre = max_error(b, Isometry3d::Identity(), c);
  EXPECT_NEAR(at_origin.position, 2 * c.norm() * std::sin(0.4 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_NEAR(at_centre.position, 0.0, 1e-9);
  EXPECT_NEAR(at_centre.angle, 0.8 * std::numbers::pi / 180.0, 1e-12);
}

TEST(Belief, SplitOf14And6GivesSiblingsOfReachabilityPoint7AndPoint3) {
  const CollisionWorld world({{make_shape("plate", box({-200, -200, -20}, {200, 200, 0})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  Belief b;
  for (int i = 0; i < 20; ++i) {
    const Isometry3d T = pose({double(i), 0, i < 14 ? 10.0 : 30.0});  // 14 on the plate, 6 above it
    b.particles.push_back({T, world.contact_state(body, T)});
  }
  const std::vector<Sibling> siblings = split_by_contact(b);
  ASSERT_EQ(siblings.size(), 2u);
  EXPECT_DOUBLE_EQ(siblings[0].reachability, 0.7);
  EXPECT_DOUBLE_EQ(siblings[1].reachability, 0.3);
  EXPECT_FALSE(siblings[0].contact.empty());
  EXPECT_TRUE(siblings[1].contact.empty());
  for (const Sibling& s : siblings) {
    ASSERT_EQ(s.belief.particles.size(), 20u);
    for (const Particle& p : s.belief.particles) EXPECT_EQ(p.contact, s.contact);
  }
  EXPECT_NEAR(mean_pose(siblings[0].belief).translation().z(), 10.0, 1e-12);
  EXPECT_NEAR(mean_pose(siblings[1].belief).translation().z(), 30.0, 1e-12);
}

TEST(Actions, SameSeedSameResultWhateverTheThreadCount) {
  const CollisionWorld world({{make_shape("plate", box({-200, -200, -20}, {200, 200, 0})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const ActionContext c = context_of(world, body);
  const Belief b = initial_belief(world, body, pose({0, 0, 40}), 20, NoiseModel{}, 3);
  const auto run = [&] { return execute(c, b, {ActionKind::guarded, pose({30, 10, 20})}, 77); };
  ActionResult one;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = run();
  }
  const ActionResult many = run();
  ASSERT_TRUE(one.ok());
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    EXPECT_TRUE(one.belief.particles[i].T_WB.isApprox(many.belief.particles[i].T_WB, 0.0)) << i;
}


// Compliance (actions.hpp): a face resting within 5 degrees of flat is turned flat; a connect
// yields to an incline steeper than the friction cone (atan 0.5 = 26.6 degrees) and follows it;
// a guarded push inside the cone sticks where it lands, one outside slides (to the plate's edge).

/// The angle between the body's z axis and the world's, rad.
double tilt(const Isometry3d& T) { return std::acos(std::clamp((T.linear() * Vector3d::UnitZ()).z(), -1.0, 1.0)); }

TEST(Compliance, GuardedOntoAPlateLaysATiltedFaceFlat) {
  const CollisionWorld world({{make_shape("plate", box({-200, -200, -20}, {200, 200, 0})), Isometry3d::Identity()}}, kEps);
  const MovingBody body = body_of(cube());
  const ActionContext c = context_of(world, body);
  const Belief b = initial_belief(world, body, pose({0, 0, 40}), 20, NoiseModel{}, 3);
  double tilt_before = 0.0;
  for (const Particle& p : b.particles) tilt_before = std::max(tilt_before, tilt(p.T_WB));
  ASSERT_GT(tilt_before, 0.2 * std::numbers::pi / 180.0);  // sigma_0 = 0.5 deg per component
  const ActionResult down = execute(c, b, {ActionKind::guarded, pose({0, 0, 20})}, 12);
  ASSERT_TRUE(down.ok()) << to_string(down.status);
  const auto yaw = [](const Isometry3d& T) {
    const Vector3d x = T.linear() * Vector3d::UnitX();
    return std::atan2(x.y(), x.x());
  };
  for (std::size_t i = 0; i < b.particles.size(); ++i) {
    const Isometry3d& T = down.belief.particles[i].T_WB;
    EXPECT_LT(tilt(T), 1e-6) << i;  // the bottom face lies flat: no tilt left (acos resolution)
    EXPECT_NEAR(extreme(body, T, 2, 1.0), 0.0, kEps);
    // The turn about the resting corner keeps the rotation about the plate's normal: the yaw
    // between particles stays (the command turns all of them alike, to the target's).
    const double before = yaw(b.particles[i].T_WB) - yaw(b.particles[0].T_WB);
    const double after = yaw(T) - yaw(down.belief.particles[0].T_WB);
    EXPECT_NEAR(after, before, 1e-3) << i;  // second order in the tilt (1.4 deg: 3e-4)
  }
  const Matrix6d cov = covariance(down.belief, c.rho);
  EXPECT_LT(cov(3, 3) + cov(4, 4), 1e-12);  // the tilt components' spread is gone (mm^2)
}

/// The generated peg of peg_fixture.hpp: the plate with the countersunk hole, the peg moving.
struct PegWorld {
  geometry::Assembly assembly = generated_peg_assembly();
  CollisionWorld world{{{make_shape("plate", assembly.parts[0].mesh), Isometry3d::Identity()}},
                       0.005 * assembly.parts[1].bbox.diagonal().norm()};
  MovingBody body = body_of(make_shape("peg", assembly.parts[1].mesh));
  ActionContext context() const {
    ActionContext c = context_of(world, body);
    c.noise.sigma_motion = 0.0;
    return c;
  }
};

TEST(Compliance, ConnectYieldsDownTheCountersinkIntoTheBore) {
  const PegWorld w;
  const double eps = w.world.eps_c();
  // 1.5 mm off the hole's axis, above it; the target is the bottom of the hole, 1.5 mm off too
  // (inside the wall): the peg's tip lands on the countersink, slides down it into the bore and
  // on down the bore to the bottom.
  const Belief b = point_belief(w.world, w.body, pose({1.5, 0, 14}), 1);
  const ActionResult r = execute(w.context(), b, {ActionKind::connect, pose({1.5, 0, 0})}, 1);
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  const Isometry3d& T = r.belief.particles[0].T_WB;
  EXPECT_LE(T.translation().head<2>().norm(), GeneratedPeg::kClearance + eps / 4);  // in the bore
  EXPECT_NEAR(extreme(w.body, T, 2, 1.0), -GeneratedPeg::kDepth, eps);              // tip on its bottom
  EXPECT_LT(tilt(T), 1e-6);
}

TEST(Compliance, AGuardedMoveIntoTheBoreGoesOnPastItsTargetToTheBottom) {
  const PegWorld w;
  const double eps = w.world.eps_c();
  // 0.3 mm off the axis and tilted 0.8 degrees, commanded straight down to a target 3 mm above
  // the hole's bottom (and 0.3 mm inside the bore's wall): the countersink centres it, the bore
  // lays it straight, and the guarded move goes on past the target's depth (what is left of the
  // command there is its offset, pressed into the wall) until the bottom stops it.
  const Belief b = point_belief(w.world, w.body, pose({0.3, 0, 14}, Eigen::AngleAxisd(0.8 * std::numbers::pi / 180.0, Vector3d::UnitY()).toRotationMatrix()), 1);
  const ActionResult r = execute(w.context(), b, {ActionKind::guarded, pose({0.3, 0, 3})}, 1);
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  const Isometry3d& T = r.belief.particles[0].T_WB;
  EXPECT_LE(T.translation().head<2>().norm(), GeneratedPeg::kClearance + eps / 4);  // in the bore
  EXPECT_NEAR(extreme(w.body, T, 2, 1.0), -GeneratedPeg::kDepth, eps);              // tip on its bottom
}

TEST(Compliance, AGuardedPushInsideTheFrictionConeSticksOutsideItSlides) {
  const PegWorld w;
  const double eps = w.world.eps_c();
  // The tip 4 mm above the plate's top at x = 12 (clear of the countersink, radius 6.6).
  const Belief b = point_belief(w.world, w.body, pose({12, 0, 14}), 1);
  const auto push = [&](double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    return execute(w.context(), b, {ActionKind::guarded, pose({12 + std::sin(a), 0, 14 - std::cos(a)})}, 1);
  };
  // 20 degrees from the normal: lands 4 tan 20 = 1.456 mm on and stays there.
  const ActionResult stick = push(20.0);
  ASSERT_TRUE(stick.ok()) << to_string(stick.status);
  EXPECT_NEAR(stick.belief.particles[0].T_WB.translation().x(), 12 + 4 * std::tan(20.0 * std::numbers::pi / 180.0), eps);
  EXPECT_NEAR(extreme(w.body, stick.belief.particles[0].T_WB, 2, 1.0), 0.0, eps);
  // 40 degrees: lands at 12 + 4 tan 40 = 15.4 and slides along the top. A connect to the point
  // 8 mm along that direction (2.1 mm inside the plate) ends above it, at 12 + 8 sin 40 = 17.14,
  // where what is left of its command points into the plate.
  const double a = 40.0 * std::numbers::pi / 180.0;
  const ActionResult slid = execute(w.context(), b, {ActionKind::connect, pose({12 + 8 * std::sin(a), 0, 14 - 8 * std::cos(a)})}, 1);
  ASSERT_TRUE(slid.ok()) << to_string(slid.status);
  const Isometry3d& T = slid.belief.particles[0].T_WB;
  EXPECT_NEAR(T.translation().x(), 12 + 8 * std::sin(a), eps);
  EXPECT_NEAR(extreme(w.body, T, 2, 1.0), 0.0, eps);  // on the top
  // A guarded move that way slides along the top and off the plate's edge (radius 20), where
  // nothing in this world stops it: no contact inside the workspace (SPEC 5.5).
  EXPECT_EQ(push(40.0).status, ActionStatus::no_contact);
}

}  // namespace
}  // namespace asmplan::motion
