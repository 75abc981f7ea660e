#include "motion/urdf_arm.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "tests/geometry/fixtures.hpp"

namespace asmplan::motion {
namespace {

using geometry::testing::TempDir;
using geometry::testing::write_text;

const std::filesystem::path kPandaUrdf = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "tests/motion/data/panda_dh.urdf";

std::string panda_urdf_text() {
  std::ifstream in(kPandaUrdf);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(UrdfChain, PandaFromItsDhValuesMatchesTheDhModel) {
  const SerialChain urdf = urdf_chain(kPandaUrdf, "panda_link0", "panda_link8");
  const SerialChain dh = panda_chain();
  ASSERT_EQ(urdf.dof(), 7);
  EXPECT_EQ(urdf.joints()[3].name, "panda_joint4");
  EXPECT_TRUE(urdf.lower().isApprox(dh.lower()));
  EXPECT_TRUE(urdf.upper().isApprox(dh.upper()));
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = dh.random_configuration(rng);
    const Eigen::Isometry3d a = urdf.flange_pose(q), b = dh.flange_pose(q);
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9);
    EXPECT_LT(rotation_angle(a.linear(), b.linear()), 1e-12);
  }
}

// world -> link0 is a fixed 0.5 m shift, the hand turns -45 degrees about the flange's z, and the
// left finger slides along the hand's y, 58.4 mm below it: metres become mm, fixed joints fold in.
TEST(UrdfChain, FixedJointsFoldInAndPrismaticLimitsBecomeMillimetres) {
  const SerialChain finger = urdf_chain(kPandaUrdf, "world", "panda_leftfinger");
  ASSERT_EQ(finger.dof(), 8);
  EXPECT_EQ(finger.joints()[7].type, JointType::prismatic);
  EXPECT_DOUBLE_EQ(finger.upper()[7], 40.0);
  const SerialChain dh = panda_chain();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = finger.random_configuration(rng);
    Eigen::Isometry3d expected = Eigen::Translation3d(500.0, 0.0, 0.0) * dh.flange_pose(q.head(7));
    expected = expected * Eigen::AngleAxisd(-std::numbers::pi / 4, Eigen::Vector3d::UnitZ()) *
               Eigen::Translation3d(0.0, q[7], 58.4);
    const Eigen::Isometry3d actual = finger.flange_pose(q);
    EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-9);
    EXPECT_LT(rotation_angle(actual.linear(), expected.linear()), 1e-12);
  }
}

TEST(UrdfChain, ArmDescriptionBuildsTheUrdfArm) {
  ArmDescription description;
  description.model = ArmDescription::Model::urdf;
  description.urdf = kPandaUrdf;
  description.urdf_xml = read_urdf(kPandaUrdf);
  description.base_link = "panda_link0";
  description.tip_link = "panda_link8";
  description.T_F_T.translation() = Eigen::Vector3d(0.0, 0.0, 100.0);
  const Arm arm = make_arm(description);
  // The Panda's zero pose: flange (88, 0, 926) facing down, TCP 100 mm further down.
  EXPECT_LT((arm.tool_pose(Eigen::VectorXd::Zero(7)).translation() - Eigen::Vector3d(88.0, 0.0, 826.0)).norm(), 1e-9);
}

class BadUrdf : public ::testing::Test {
 protected:
  /// The one-line message urdf_chain gives for `text` with the given links.
  std::string error_for(const std::string& text, const std::string& base = "panda_link0",
                        const std::string& tip = "panda_link8") {
    const std::filesystem::path file = dir_ / "arm.urdf";
    write_text(file, text);
    return error_for_file(file, base, tip);
  }
  static std::string error_for_file(const std::filesystem::path& file, const std::string& base, const std::string& tip) {
    try {
      urdf_chain(file, base, tip);
    } catch (const InputError& error) {  // ArmError is one of the InputError family
      const std::string message = error.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
      return message.substr(file.string().size() + 2);
    }
    ADD_FAILURE() << "accepted " << file;
    return {};
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  TempDir dir_;
  const std::string good_ = panda_urdf_text();
};

TEST_F(BadUrdf, MissingFile) {
  EXPECT_EQ(error_for_file(dir_ / "none.urdf", "panda_link0", "panda_link8"), "cannot read the URDF file");
}

TEST_F(BadUrdf, TruncatedXml) {
  EXPECT_EQ(error_for(good_.substr(0, good_.size() / 2)).rfind("not a valid URDF: ", 0), 0u);
}

TEST_F(BadUrdf, RevoluteJointWithoutLimits) {
  const std::string text = replaced(good_, R"(<limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>)", "");
  const std::string message = error_for(text);
  EXPECT_EQ(message.rfind("not a valid URDF: ", 0), 0u) << message;
  EXPECT_NE(message.find("panda_joint2"), std::string::npos) << message;
}

TEST_F(BadUrdf, MissingLinkAndWrongDirection) {
  EXPECT_EQ(error_for(good_, "panda_link0", "panda_link9"), "no link 'panda_link9'");
  EXPECT_EQ(error_for(good_, "panda_link8", "panda_link0"), "link 'panda_link0' is not below link 'panda_link8'");
  EXPECT_EQ(error_for(good_, "panda_leftfinger", "panda_rightfinger"),
            "link 'panda_rightfinger' is not below link 'panda_leftfinger'");
  EXPECT_EQ(error_for(good_, "panda_link8", "panda_hand"), "no movable joint between links 'panda_link8' and 'panda_hand'");
}

TEST_F(BadUrdf, UnsupportedJoints) {
  EXPECT_EQ(error_for(replaced(good_, R"(<joint name="panda_joint4" type="revolute">)",
                               R"(<joint name="panda_joint4" type="floating">)")),
            "joint 'panda_joint4': only revolute, continuous, prismatic and fixed joints can be part of an arm chain");
  EXPECT_EQ(error_for(replaced(good_, R"(<parent link="panda_link1"/><child link="panda_link2"/>)",
                               R"(<parent link="panda_link1"/><child link="panda_link2"/><mimic joint="panda_joint1"/>)")),
            "joint 'panda_joint2': mimic joints are not supported in an arm chain");
}

TEST_F(BadUrdf, InvertedLimitsAndZeroAxis) {
  EXPECT_EQ(error_for(replaced(good_, R"(lower="-3.0718" upper="-0.0698")", R"(lower="-0.0698" upper="-3.0718")")),
            "arm joint 4 'panda_joint4': lower limit -0.069800 above upper limit -3.071800");
  const std::string zero_axis = replaced(good_, R"(<origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>)",
                                         R"(<origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 0"/>)");
  EXPECT_EQ(error_for(zero_axis), "arm joint 3 'panda_joint3': zero axis");
}

}  // namespace
}  // namespace asmplan::motion
