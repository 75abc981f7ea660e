#include "motion/tasks.hpp"

#include <stdexcept>

#include "motion/belief.hpp"
#include "motion/placements.hpp"
#include "motion/scenes.hpp"
#include "motion/tools.hpp"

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
/// straight way out collides beyond `thread_length` (which a thread leaves turning), when it does
/// before and the assembled pose does not (the approach is blocked: the start collides,
/// blocked_start); at most the widths of the part and of the
/// subassembly's box along u together (past which nothing can touch).
double engagement(const CollisionWorld& world, const MovingBody& body, const geometry::Part& part,
                  const Eigen::AlignedBox3d& subassembly, const Eigen::Vector3d& u, double slack, double thread_length) {
  const double width = (part.bbox.sizes() + subassembly.sizes()).cwiseProduct(u.cwiseAbs()).sum() + slack;
  constexpr double kStep = 0.5;
  const bool tight = world.colliding(body, Eigen::Isometry3d::Identity());  // interference fit: no exit test
  for (double d = 0.0; d < width; d += kStep) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = -u * d;
    // Along a thread the part leaves turning, not straight: no exit test there either.
    const bool exit_test = !tight && d > thread_length;
    if (world.clearance(body, T, slack).distance >= slack || (exit_test && world.colliding(body, T))) return d;
  }
  return width;
}

/// Whether the straight translation from `start` to `end` passes through a collision (sampled
/// every 1/64 of the way, both ends included).
bool straight_way_collides(const CollisionWorld& world, const MovingBody& body, const Eigen::Isometry3d& start,
                           const Eigen::Isometry3d& end) {
  constexpr int kSamples = 64;
  for (int i = 0; i <= kSamples; ++i)
    if (world.colliding(body, interpolate(start, end, static_cast<double>(i) / kSamples))) return true;
  return false;
}

/// The assembly task's goal: the assembled pose (identity), except for a threaded part that
/// interferes with the subassembly there or on the straight way in: cosmetic threads (SPEC 3: a
/// bolt at its major diameter in a nut's or a tapped hole's bore at the minor one) overlap by the
/// thread's depth, which no straight motion ends in, and modelled helical threads meet flank on
/// flank half a pitch before home. The part is then placed where its thread engages, the first
/// contact of the straight insertion from `start` (Sweep::t_stop), and the tool turns it home
/// from there along its axis, the way the relations free it (removal.hpp).
Eigen::Isometry3d thread_engagement(const CollisionWorld& world, const MovingBody& body, const geometry::Part& part,
                                    const Eigen::Isometry3d& start, bool screws_in) {
  const Eigen::Isometry3d assembled = Eigen::Isometry3d::Identity();
  const bool interferes = geometry::is_threaded(part.label) && world.colliding(body, assembled);
  if (!interferes && !(screws_in && straight_way_collides(world, body, start, assembled))) return assembled;
  const Sweep sweep = world.first_contact(body, start, assembled.translation() - start.translation());
  Eigen::Isometry3d goal = start;
  goal.translation() += sweep.t_stop * (assembled.translation() - start.translation());
  return goal;
}

/// The box of `box` moved by T (its eight corners).
Eigen::AlignedBox3d posed_box(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& T) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) out.extend(T * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return out;
}

Eigen::AlignedBox3d grown(const Eigen::AlignedBox3d& box, double margin) {
  return Eigen::AlignedBox3d(box.min().array() - margin, box.max().array() + margin);
}

/// The part's tray and its resting pose T_WA there. @throws std::invalid_argument without one.
const Tray& tray_pose(const Cell& cell, const geometry::Part& part, Eigen::Isometry3d& T_WA) {
  Eigen::Isometry3d T_TA;
  const int tray = cell.tray_of(part.name, &T_TA);
  if (tray < 0) throw std::invalid_argument("tool task: part '" + part.name + "' is in no tray of the cell");
  const Tray& t = cell.trays[static_cast<std::size_t>(tray)];
  T_WA = t.T_WT * T_TA;
  return t;
}

/// The open tool of a grasp (SPEC 5.2: the gripper's pads opened as for the grasp check).
MovingBody open_tool(const Cell& cell, const Grasp& grasp, double open_clearance) {
  if (grasp.tool == Tool::screwdriver) return Screwdriver(cell.screwdriver).body(grasp.socket_radius);
  const Gripper gripper(cell.gripper);
  return gripper.body(std::min(gripper.spec().stroke, grasp.width + 2.0 * open_clearance));
}

/// The tool closed on the part it holds, the part attached at T_GP = T_AG^-1 (SPEC 5.4).
MovingBody holding_tool(const Cell& cell, const Grasp& grasp, const ShapePtr& part) {
  if (grasp.tool == Tool::screwdriver) return Screwdriver(cell.screwdriver).body(grasp.socket_radius, part, grasp.T_AG.inverse());
  return Gripper(cell.gripper).body(grasp.width, part, grasp.T_AG.inverse());
}

double task_eps_c(double eps_c, const geometry::Part& moving) { return eps_c > 0.0 ? eps_c : default_eps_c(moving); }

void check_part(const geometry::Assembly& assembly, int part) {
  if (part < 0 || static_cast<std::size_t>(part) >= assembly.parts.size())
    throw std::invalid_argument("tool task: bad part index");
}

}  // namespace

PlanningProblem pick_task(const geometry::Assembly& assembly, const Cell& cell, int part, const Grasp& grasp,
                          const ToolTaskOptions& options, TaskWorld& world) {
  check_part(assembly, part);
  const geometry::Part& moving = assembly.parts[static_cast<std::size_t>(part)];
  Eigen::Isometry3d T_WA;
  const Tray& tray = tray_pose(cell, moving, T_WA);
  world.shapes = part_shapes(assembly);
  const std::vector<StaticBody> cell_static = cell_bodies(cell);
  world.world = std::make_unique<CollisionWorld>(tray_scene(cell, cell_static, assembly, world.shapes),
                                               task_eps_c(options.eps_c, moving));

  PlanningProblem p;
  p.world = world.world.get();
  p.body = open_tool(cell, grasp, options.open_clearance);
  p.goal = T_WA * grasp.T_AG;
  p.start = p.goal;
  p.start.translation() -= options.approach * p.goal.linear().col(2);
  const Eigen::AlignedBox3d tray_box(
      Eigen::Vector3d(-0.5 * tray.pocket.x() - tray.wall, -0.5 * tray.pocket.y() - tray.wall, -tray.floor),
      Eigen::Vector3d(0.5 * tray.pocket.x() + tray.wall, 0.5 * tray.pocket.y() + tray.wall, tray.pocket.z()));
  Eigen::AlignedBox3d box = posed_box(moving.bbox, T_WA).extend(posed_box(tray_box, tray.T_WT));
  box.extend(p.start.translation());
  box.extend(p.goal.translation());
  p.workspace = grown(box, options.margin);
  p.goal_contact = p.world->contact_state(p.body, p.goal);
  p.rho = 0.5 * moving.bbox.sizes().norm();
  p.gamma = options.gamma_pick;
  return p;
}

PlanningProblem transport_task(const geometry::Assembly& assembly, const Cell& cell, int part, const Grasp& grasp,
                               const std::vector<bool>& present, int placement, const AssemblyTaskOptions& assembly_options,
                               const ToolTaskOptions& options, TaskWorld& world) {
  check_part(assembly, part);
  // The pre-insertion pose of the part in A: the assembly task's start (same subassembly, same rule).
  TaskWorld assembly_world;
  const Eigen::Isometry3d pre_insertion = assembly_task(assembly, part, present, assembly_options, assembly_world).start;
  return transport_task_to(assembly, cell, part, grasp, present, placement, pre_insertion, options, world);
}

PlanningProblem transport_task_to(const geometry::Assembly& assembly, const Cell& cell, int part, const Grasp& grasp,
                                  const std::vector<bool>& present, int placement, const Eigen::Isometry3d& pre_insertion,
                                  const ToolTaskOptions& options, TaskWorld& world) {
  check_part(assembly, part);
  if (present.size() != assembly.parts.size() || present[static_cast<std::size_t>(part)])
    throw std::invalid_argument("transport_task: `present` must flag every part and not the moving one");
  const geometry::Part& moving = assembly.parts[static_cast<std::size_t>(part)];
  const std::vector<Placement> fixture = placements(assembly.parts[assembly.base_index()], placement + 1);
  if (placement < 0 || static_cast<std::size_t>(placement) >= fixture.size())
    throw std::invalid_argument("transport_task: the base part has no placement " + std::to_string(placement));
  const Eigen::Isometry3d T_WA = cell.fixture.T_WX * fixture[static_cast<std::size_t>(placement)].T_X_A;

  Eigen::Isometry3d T_WA_tray;
  const Tray& tray = tray_pose(cell, moving, T_WA_tray);
  world.shapes = part_shapes(assembly);
  const std::vector<StaticBody> cell_static = cell_bodies(cell);
  std::vector<StaticBody> bodies = tray_scene(cell, cell_static, assembly, world.shapes);
  bodies.erase(bodies.begin() + static_cast<std::ptrdiff_t>(cell_static.size()) + part);  // the part is in the tool
  const std::vector<StaticBody> on_fixture = fixture_scene(cell_static, world.shapes, present, T_WA);
  bodies.insert(bodies.end(), on_fixture.begin() + static_cast<std::ptrdiff_t>(cell_static.size()), on_fixture.end());
  world.world = std::make_unique<CollisionWorld>(std::move(bodies), task_eps_c(options.eps_c, moving));

  PlanningProblem p;
  p.world = world.world.get();
  p.body = holding_tool(cell, grasp, world.shapes[static_cast<std::size_t>(part)]);
  const Eigen::AlignedBox3d in_tray = posed_box(moving.bbox, T_WA_tray);
  const double rim = (tray.T_WT * Eigen::Vector3d(0.0, 0.0, tray.pocket.z())).z();
  p.start = T_WA_tray * grasp.T_AG;
  p.start.translation().z() += std::max(0.0, rim + options.lift - in_tray.min().z());
  p.goal = T_WA * pre_insertion * grasp.T_AG;
  Eigen::AlignedBox3d box(p.start.translation(), p.start.translation());
  box.extend(p.goal.translation());
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    if (present[i]) box.extend(posed_box(assembly.parts[i].bbox, T_WA));
  p.workspace = grown(box, options.margin);
  p.rho = 0.5 * moving.bbox.sizes().norm();
  p.gamma = options.gamma_transport;
  return p;
}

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
  world.world = std::make_unique<CollisionWorld>(std::move(bodies), task_eps_c(options.eps_c, moving));

  PlanningProblem p;
  p.world = world.world.get();
  p.body = MovingBody{{Link{world.shapes[static_cast<std::size_t>(part)], Eigen::Isometry3d::Identity()}}};
  const Eigen::Vector3d u = options.insertion.normalized();
  p.goal = Eigen::Isometry3d::Identity();
  p.start = Eigen::Isometry3d::Identity();
  p.rho = 0.5 * moving.bbox.sizes().norm();
  p.centre = moving.bbox.center();  // B = A here: goal errors at the part, not at A's origin
  const double slack = start_slack(p.noise, p.rho, p.world->eps_c());
  p.start.translation() = -u * (engagement(*p.world, p.body, moving, box, u, slack, options.thread_length) + options.clearance);
  p.goal = thread_engagement(*p.world, p.body, moving, p.start, options.thread_length > 0.0);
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

std::string colliding_end(const PlanningProblem& problem) {
  if (blocked_start(problem)) return "start";
  return problem.world->colliding(problem.body, problem.goal) ? "goal" : "";
}

}  // namespace asmplan::motion
