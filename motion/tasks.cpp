#include "motion/tasks.hpp"

#include <stdexcept>

#include "motion/scenes.hpp"

namespace asmplan::motion {

namespace {

/// The clearance the part needs from the subassembly before its pre-insertion pose: the reach of
/// the initial belief (SPEC 5.5: noise truncated at 2 sigma_0 in position, and 2 sigma_0 in angle
/// at the part's radius rho) plus eps_c, so that no start particle touches and the pose is out of
/// the part's fit (a part in a bore with 1 mm of play is not out of it when it stops touching).
double start_slack(const NoiseModel& noise, double rho, double eps_c) {
  return 2.0 * noise.sigma_position + 2.0 * noise.sigma_angle * rho + eps_c;
}

/// How far the part moves against the insertion u from its assembled pose until it is out of its
/// fit (clearance >= slack): the first multiple of 0.5 mm that is; the first one at which the
/// straight way out collides, when it does before and the assembled pose does not (the approach
/// is blocked: the start collides, blocked_start); at most the widths of the part and of the
/// subassembly's box along u together (past which nothing can touch).
double engagement(const CollisionWorld& world, const MovingBody& body, const geometry::Part& part,
                  const Eigen::AlignedBox3d& subassembly, const Eigen::Vector3d& u, double slack) {
  const double width = (part.bbox.sizes() + subassembly.sizes()).cwiseProduct(u.cwiseAbs()).sum() + slack;
  constexpr double kStep = 0.5;
  const bool tight = world.colliding(body, Eigen::Isometry3d::Identity());  // interference fit: no exit test
  for (double d = 0.0; d < width; d += kStep) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = -u * d;
    if (world.clearance(body, T, slack).distance >= slack || (!tight && world.colliding(body, T))) return d;
  }
  return width;
}

}  // namespace

PlanningProblem assembly_task(const geometry::Assembly& assembly, int part, const std::vector<bool>& present,
                              const AssemblyTaskOptions& options, TaskWorld& world) {
  if (part < 0 || static_cast<std::size_t>(part) >= assembly.parts.size() || present.size() != assembly.parts.size() ||
      present[static_cast<std::size_t>(part)])
    throw std::invalid_argument("assembly_task: bad part index or the part is already present");
  const geometry::Part& moving = assembly.parts[static_cast<std::size_t>(part)];
  world.shapes = part_shapes(assembly);
  std::vector<StaticBody> bodies;
  Eigen::AlignedBox3d box = moving.bbox;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    if (!present[i]) continue;
    bodies.push_back({world.shapes[i], Eigen::Isometry3d::Identity()});
    box.extend(assembly.parts[i].bbox);
  }
  world.world = std::make_unique<CollisionWorld>(std::move(bodies), default_eps_c(moving));

  PlanningProblem p;
  p.world = world.world.get();
  p.body = MovingBody{{Link{world.shapes[static_cast<std::size_t>(part)], Eigen::Isometry3d::Identity()}}};
  const Eigen::Vector3d u = options.insertion.normalized();
  p.goal = Eigen::Isometry3d::Identity();
  p.start = Eigen::Isometry3d::Identity();
  p.rho = 0.5 * moving.bbox.sizes().norm();
  const double slack = start_slack(p.noise, p.rho, p.world->eps_c());
  p.start.translation() = -u * (engagement(*p.world, p.body, moving, box, u, slack) + options.clearance);
  // The workspace bounds the body frame's origin: around both poses and the subassembly.
  Eigen::AlignedBox3d workspace(p.start.translation(), p.start.translation());
  workspace.extend(Eigen::Vector3d::Zero());
  workspace.extend(box.min() - moving.bbox.center());
  workspace.extend(box.max() - moving.bbox.center());
  p.workspace = Eigen::AlignedBox3d(workspace.min().array() - options.margin, workspace.max().array() + options.margin);
  p.goal_contact = p.world->contact_state(p.body, p.goal);
  p.gamma = options.gamma;
  return p;
}

bool blocked_start(const PlanningProblem& problem) { return problem.world->colliding(problem.body, problem.start); }

}  // namespace asmplan::motion
