#include "motion/urdf_arm.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

namespace asmplan::motion {
namespace {

constexpr double kMetre = 1000.0;  // URDF lengths are metres; SPEC 5 works in mm

/// Keeps urdfdom's log lines (console_bridge) instead of printing them, so that a bad file gives
/// one line from us rather than several from the library.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::filesystem::path& file) {
  // console_bridge's handler is process-wide: one parse at a time.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  CapturedLog captured;
  console_bridge::useOutputHandler(&captured);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string reason = captured.first_error.empty() ? "malformed XML" : captured.first_error;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    throw ArmError(file.string() + ": not a valid URDF: " + reason);
  }
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = kMetre * Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

/// The joints from base_link down to tip_link, base first.
std::vector<urdf::JointConstSharedPtr> joints_between(const urdf::ModelInterface& model,
                                                      const std::filesystem::path& file,
                                                      const std::string& base_link,
                                                      const std::string& tip_link) {
  for (const std::string* name : {&base_link, &tip_link}) {
    if (!model.getLink(*name)) throw ArmError(file.string() + ": no link '" + *name + "'");
  }
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = model.getLink(tip_link); link->name != base_link;) {
    if (!link->parent_joint) {
      throw ArmError(file.string() + ": link '" + tip_link + "' is not below link '" + base_link + "'");
    }
    chain.push_back(link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

ArmJoint movable_joint(const urdf::Joint& joint, const std::filesystem::path& file) {
  const std::string where = file.string() + ": joint '" + joint.name + "'";
  if (joint.mimic) throw ArmError(where + ": mimic joints are not supported in an arm chain");
  ArmJoint result;
  result.name = joint.name;
  result.T_P_J = to_isometry(joint.parent_to_joint_origin_transform);
  result.axis_J = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      result.lower = joint.limits->lower;
      result.upper = joint.limits->upper;
      break;
    case urdf::Joint::CONTINUOUS:
      result.lower = -std::numbers::pi;
      result.upper = std::numbers::pi;
      break;
    case urdf::Joint::PRISMATIC:
      result.type = JointType::prismatic;
      result.lower = kMetre * joint.limits->lower;
      result.upper = kMetre * joint.limits->upper;
      break;
    default:
      throw ArmError(where + ": only revolute, continuous, prismatic and fixed joints can be part of an arm chain");
  }
  return result;
}

}  // namespace

std::string read_urdf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ArmError(file.string() + ": cannot read the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

SerialChain urdf_chain(const std::filesystem::path& file, const std::string& base_link,
                       const std::string& tip_link) {
  return urdf_chain_from_xml(read_urdf(file), file, base_link, tip_link);
}

SerialChain urdf_chain_from_xml(const std::string& xml, const std::filesystem::path& file, const std::string& base_link,
                                const std::string& tip_link) {
  const urdf::ModelInterfaceSharedPtr model = parse(xml, file);
  std::vector<ArmJoint> joints;
  Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();  // fixed joints since the last movable one
  for (const urdf::JointConstSharedPtr& joint : joints_between(*model, file, base_link, tip_link)) {
    if (joint->type == urdf::Joint::FIXED) {
      fixed = fixed * to_isometry(joint->parent_to_joint_origin_transform);
      continue;
    }
    ArmJoint movable = movable_joint(*joint, file);
    movable.T_P_J = fixed * movable.T_P_J;
    fixed = Eigen::Isometry3d::Identity();
    joints.push_back(std::move(movable));
  }
  if (joints.empty()) {
    throw ArmError(file.string() + ": no movable joint between links '" + base_link + "' and '" + tip_link + "'");
  }
  try {
    return SerialChain(std::move(joints), fixed);
  } catch (const ArmError& error) {
    throw ArmError(file.string() + ": " + error.what());
  }
}

}  // namespace asmplan::motion
