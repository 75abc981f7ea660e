#include "motion/product_grasps.hpp"

#include <algorithm>

#include "motion/reach.hpp"
#include "motion/scenes.hpp"
#include "motion/tasks.hpp"
#include "parallel/bytes.hpp"
#include "parallel/jobs.hpp"

namespace asmplan::motion {

int PartGrasps::feasible_count(std::size_t context) const {
  const auto& column = feasibility[context];
  return static_cast<int>(std::count_if(column.begin(), column.end(), [](const Feasibility& f) { return f.feasible(); }));
}

namespace {

// The jobs' results as bytes (parallel/bytes.hpp): doubles by their bits, so a candidate or a
// feasibility decodes to exactly what the rank that computed it had (byte-identical outputs for
// any rank and thread count, issue 13).

std::string encode_candidates(const std::vector<Grasp>& candidates) {
  parallel::ByteWriter out;
  out.u64(candidates.size());
  for (const Grasp& g : candidates) {
    out.u64(static_cast<std::uint64_t>(g.tool));
    out.dense(g.T_AG.matrix());
    out.f64(g.width);
    out.dense(g.contact_positive);
    out.dense(g.contact_negative);
    out.f64(g.com_distance);
    out.f64(g.pad_area);
  }
  return std::move(out).bytes();
}

std::vector<Grasp> decode_candidates(const std::string& bytes) {
  parallel::ByteReader in(bytes);
  std::vector<Grasp> candidates(in.u64());
  for (Grasp& g : candidates) {
    g.tool = static_cast<Tool>(in.u64());
    in.dense(g.T_AG.matrix());
    g.width = in.f64();
    in.dense(g.contact_positive);
    in.dense(g.contact_negative);
    g.com_distance = in.f64();
    g.pad_area = in.f64();
  }
  return candidates;
}

std::string encode_column(const std::vector<Feasibility>& column) {
  parallel::ByteWriter out;
  out.u64(column.size());
  for (const Feasibility& f : column) {
    out.u64(f.obstacles.size());
    for (const std::string& o : f.obstacles) out.text(o);
    out.u64(f.hits_part ? 1 : 0);
    out.u64(f.approach_obstacles.size());
    for (const std::string& o : f.approach_obstacles) out.text(o);
    out.u64(f.unreachable ? 1 : 0);
    out.u64(f.reach ? 1 : 0);
    if (!f.reach) continue;
    out.u64(static_cast<std::uint64_t>(f.reach->status));
    out.f64s(std::vector<double>(f.reach->q.data(), f.reach->q.data() + f.reach->q.size()));
    out.f64(f.reach->position_error_mm);
    out.f64(f.reach->rotation_error_deg);
    out.i64(f.reach->starts);
    out.i64(f.reach->evaluations);
  }
  return std::move(out).bytes();
}

std::vector<Feasibility> decode_column(const std::string& bytes) {
  parallel::ByteReader in(bytes);
  std::vector<Feasibility> column(in.u64());
  for (Feasibility& f : column) {
    f.obstacles.resize(in.u64());
    for (std::string& o : f.obstacles) o = in.text();
    f.hits_part = in.u64() != 0;
    f.approach_obstacles.resize(in.u64());
    for (std::string& o : f.approach_obstacles) o = in.text();
    f.unreachable = in.u64() != 0;
    if (in.u64() == 0) continue;
    IkResult& r = f.reach.emplace();
    r.status = static_cast<IkStatus>(in.u64());
    const std::vector<double> q = in.f64s();
    r.q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
    r.position_error_mm = in.f64();
    r.rotation_error_deg = in.f64();
    r.starts = static_cast<int>(in.i64());
    r.evaluations = static_cast<int>(in.i64());
  }
  return column;
}

}  // namespace

ProductGrasps product_grasps(const geometry::Assembly& assembly, const Cell& cell, const std::vector<std::size_t>& parts,
                             const ProductGraspOptions& options) {
  ProductGrasps result;
  result.placements = placements(assembly.parts[assembly.base_index()], std::max(1, options.placements));
  result.contexts.emplace_back("pick");
  for (std::size_t k = 0; k < result.placements.size(); ++k) result.contexts.push_back("assembled/" + std::to_string(k));

  const Gripper gripper(cell.gripper);
  const Screwdriver screwdriver(cell.screwdriver);
  const Reachability reachability(cell.arm, gripper, screwdriver, options.ik);

  // The scenes, built once: shapes are shared, a world is a list of (shape, pose).
  const std::vector<StaticBody> cell_static = cell_bodies(cell);
  const std::vector<ShapePtr> shapes = part_shapes(assembly);
  std::vector<std::vector<StaticBody>> scenes;
  scenes.push_back(tray_scene(cell, cell_static, assembly, shapes));
  const std::vector<bool> all(assembly.parts.size(), true);
  for (const Placement& p : result.placements)
    scenes.push_back(fixture_scene(cell_static, shapes, all, cell.fixture.T_WX * p.T_X_A));

  result.parts.resize(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    PartGrasps& out = result.parts[i];
    const geometry::Part& part = assembly.parts[parts[i]];
    out.part = parts[i];
    out.tool = tool_for(part.label);
    out.eps_c = options.eps_c > 0.0 ? options.eps_c : default_eps_c(part);
  }
  // Two rounds of parallel::distribute jobs (issue 13: over the ranks of an MPI run and their
  // threads), each merged in index order, so the result is the same for any rank and thread count.
  // Round 1, one job per part: its candidates (cost: its triangles, which the samples and rays meet).
  parallel::Jobs candidates;
  candidates.count = parts.size();
  for (const std::size_t p : parts) candidates.cost.push_back(static_cast<double>(assembly.parts[p].mesh.triangles.size()));
  // The other parts at their assembled poses: a fingertip grasp may end short of a neighbour's face.
  candidates.run = [&](std::size_t i) {
    return encode_candidates(grasp_candidates(assembly.parts[parts[i]], gripper, options.grasp, other_parts(assembly, parts[i])));
  };
  const std::vector<std::string> found = parallel::distribute(candidates);
  for (std::size_t i = 0; i < parts.size(); ++i) result.parts[i].candidates = decode_candidates(found[i]);

  // Round 2, one job per (part, context): the feasibility of each candidate there (cost: the
  // candidates checked).
  parallel::Jobs checks;
  checks.count = parts.size() * scenes.size();
  for (std::size_t task = 0; task < checks.count; ++task)
    checks.cost.push_back(static_cast<double>(result.parts[task / scenes.size()].candidates.size()));
  checks.run = [&](std::size_t task) {
    const PartGrasps& out = result.parts[task / scenes.size()];
    const std::size_t c = task % scenes.size();
    const CollisionWorld world(scenes[c], out.eps_c);
    // In its tray the tool arrives from the picking task's start (SPEC 5.8): a grasp whose start
    // meets the tray's wall or a neighbouring part cannot be picked (chainsaw P2: a side grasp of
    // the motor towards the next tray).
    const double approach = c == 0 ? ToolTaskOptions{}.approach : 0.0;
    const GraspContext context{result.contexts[c], &world, static_cast<int>(cell_static.size() + out.part), approach};
    // IK seeded along the sorted candidates, within this job only: rank- and thread-count independent.
    const ReachCheck reach = reachability.continuing_check();
    std::vector<Feasibility> column;
    column.reserve(out.candidates.size());
    for (const Grasp& g : out.candidates) column.push_back(check_grasp(g, context, gripper, screwdriver, options.grasp, reach));
    return encode_column(column);
  };
  const std::vector<std::string> checked = parallel::distribute(checks);
  for (std::size_t task = 0; task < checks.count; ++task)
    result.parts[task / scenes.size()].feasibility.push_back(decode_column(checked[task]));
  return result;
}

}  // namespace asmplan::motion
