#include "motion/policy_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace asmplan::motion {

namespace {

using nlohmann::json;

/// A pose as {"translation": [x, y, z] mm, "quaternion": [w, x, y, z]}.
json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"translation", {T.translation().x(), T.translation().y(), T.translation().z()}},
          {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

const char* surface_kind_name(SurfaceId::Kind kind) {
  switch (kind) {
    case SurfaceId::Kind::facet: return "facet";
    case SurfaceId::Kind::cylinder: return "cylinder";
    case SurfaceId::Kind::cone: return "cone";
  }
  return "facet";
}

json feature_json(const Feature& f) {
  return {{"body", f.body}, {"surface", surface_kind_name(f.surface.kind)}, {"index", f.surface.index}};
}

json contact_json(const ContactState& state) {
  json pairs = json::array();
  for (const auto& [moving, fixed] : state.pairs) pairs.push_back({{"moving", feature_json(moving)}, {"fixed", feature_json(fixed)}});
  return pairs;
}

json belief_json(const PolicyVertex& v, int index) {
  json particles = json::array();
  for (const Particle& p : v.belief.particles) {
    json e = pose_json(p.T_WB);
    e["contact"] = contact_json(p.contact);
    particles.push_back(std::move(e));
  }
  return {{"id", index},
          {"parent", v.parent},
          {"tree", v.tree},
          {"action", to_string(v.action.kind)},
          {"target", pose_json(v.action.target)},
          {"split", v.split},
          {"reachability", v.reachability},
          {"mean", pose_json(mean_pose(v.belief))},
          {"spread", position_spread(v.belief)},
          {"particles", std::move(particles)}};
}

/// JSON has no infinity: an unsolved policy's US is null.
json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

std::string policy_json(const PolicyHeader& header, const Policy& policy, const PolicyScore& score) {
  json beliefs = json::array();
  for (std::size_t i = 0; i < policy.vertices.size(); ++i) beliefs.push_back(belief_json(policy.vertices[i], static_cast<int>(i)));
  json branches = json::array();
  for (const PolicyBranch& b : policy.branches)
    branches.push_back({{"tree", b.tree}, {"path", b.path}, {"reaches_goal", b.reaches_goal}, {"joins", b.joins},
                        {"reachability", b.reachability}});
  json path = json::array();
  if (!policy.branches.empty())
    for (int v : policy.branches.front().path) path.push_back(pose_json(mean_pose(policy.vertices[static_cast<std::size_t>(v)].belief)));
  const json doc = {{"format", "asmplan.policy"},
                    {"version", 1},
                    {"input", header.input},
                    {"part", header.part},
                    {"task", header.task},
                    {"placement", header.placement},
                    {"planner", policy.planner},
                    {"gamma", header.gamma},
                    {"particles", header.particles},
                    {"seed", header.seed},
                    {"solved", policy.solved},
                    {"planning_time", policy.planning_time},
                    {"iterations", policy.iterations},
                    {"score",
                     {{"us", number_or_null(score.us)},
                      {"contact_share", score.contact_share},
                      {"beliefs", score.beliefs},
                      {"final_spread", score.final_spread},
                      {"reachability", score.reachability}}},
                    {"mean_path", std::move(path)},
                    {"branches", std::move(branches)},
                    {"beliefs", std::move(beliefs)}};
  return doc.dump(1) + "\n";
}

}  // namespace asmplan::motion
