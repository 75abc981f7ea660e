#include "motion/cell.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geometry/primitives.hpp"
#include "motion/algorithm2.hpp"
#include "motion/grasps.hpp"
#include "motion/placements.hpp"
#include "motion/scenes.hpp"

namespace asmplan::motion {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

// Default cell (SPEC 5.1 leaves the numbers to us; docs/formats.md).
/// Fixture top above the table: room under the product for fingers closing on its lower part.
constexpr double kFixtureHeight = 60.0;
/// Fixture footprint: half the base part's smaller side, within these bounds.
constexpr double kFixtureMin = 30.0, kFixtureMax = 150.0;
/// Pocket clearance around a part taken by the screwdriver: it comes down along the fastener's
/// axis, nothing of it beside the part; 15 mm leaves room to lift the part out by hand.
constexpr double kPocketClearance = 15.0;
/// Spare room beyond the open finger's outer face (finger_room).
constexpr double kFingerSpare = 5.0;

/**
 * Pocket clearance around a part taken by the gripper: the open finger, open_clearance off the
 * part and finger_thickness thick, beside it with kFingerSpare to spare (25 mm by default), on
 * every side and between the parts of a group. Why for every gripped part: whether a grasp's
 * pads end below the rim depends on where its contact axis lies, not on how high the part rises
 * (a ring standing in its tray, step/fixture's shaft collar, rises 12.6 mm above the rim and its
 * only top-down contact axis, a horizontal diameter, is 3.6 mm above it; a round nut rising 8 mm
 * above the rim, realcad/cosmetic_thread, has its contact axes within 8 mm of the rim), and a cell
 * designer gives every gripped part's pocket room for the fingers rather than guess which grasp
 * the planner will use.
 */
double finger_room(const GripperSpec& gripper) {
  return GraspOptions{}.open_clearance + gripper.finger_thickness + kFingerSpare;
}
/// Pocket depth: this fraction of the part's height, within these bounds.
constexpr double kPocketDepthFraction = 0.3, kPocketDepthMin = 5.0, kPocketDepthMax = 20.0;
constexpr double kTrayWall = 5.0, kTrayFloor = 5.0;
/// Gap between the product's farthest point and the trays' inner edge, and between trays.
constexpr double kRingClearance = 60.0, kTrayGap = 30.0;
/// The arm's base stands this far behind the middle tray's outer corner.
constexpr double kArmSetback = 120.0;
/// Table margin beyond everything on it.
constexpr double kTableMargin = 100.0, kTableThickness = 40.0;

Isometry3d translation(const Vector3d& t) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = t;
  return T;
}

/// A closed box with a rectangular pocket open at the top, in the tray frame (pocket floor
/// centre at the origin): 16 vertices, outward normals.
geometry::Mesh tray_mesh(const Tray& tray) {
  const double ix = 0.5 * tray.pocket.x(), iy = 0.5 * tray.pocket.y();
  const double ox = ix + tray.wall, oy = iy + tray.wall;
  const double bottom = -tray.floor, top = tray.pocket.z();
  const std::array<std::array<double, 2>, 4> corner = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};  // counter-clockwise
  geometry::Mesh m;
  const auto ring = [&](double hx, double hy, double z) {
    for (const auto& c : corner) m.vertices.emplace_back(c[0] * hx, c[1] * hy, z);
  };
  ring(ox, oy, bottom);  // 0..3 outer bottom
  ring(ox, oy, top);     // 4..7 outer top
  ring(ix, iy, top);     // 8..11 inner top
  ring(ix, iy, 0.0);     // 12..15 pocket floor
  const auto quad = [&](int a, int b, int c, int d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  quad(0, 3, 2, 1);     // bottom, facing down
  quad(12, 13, 14, 15);  // pocket floor, facing up
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    quad(i, j, 4 + j, 4 + i);         // outer side
    quad(4 + i, 4 + j, 8 + j, 8 + i);  // rim
    quad(8 + i, 8 + j, 12 + j, 12 + i);  // pocket wall, facing the pocket
  }
  return m;
}

/// Whether two meshes are the same up to a translation (repeated parts: bolts, nuts).
bool same_shape(const geometry::Part& a, const geometry::Part& b) {
  if (a.mesh.vertices.size() != b.mesh.vertices.size() || a.mesh.triangles != b.mesh.triangles) return false;
  const Vector3d shift = b.bbox.min() - a.bbox.min();
  const double tolerance = 1e-6 * std::max(1.0, a.bbox.diagonal().norm());
  for (std::size_t v = 0; v < a.mesh.vertices.size(); ++v)
    if ((b.mesh.vertices[v] - a.mesh.vertices[v] - shift).cwiseAbs().maxCoeff() > tolerance) return false;
  return true;
}

/// The screwdriver pose a fastener is driven from in the complete product: the first of its poses
/// (a nut's two faces, SPEC 5.2) whose tool meets no other part at the assembled pose, else the
/// first. A nut under a plate is driven from its lower face.
const Grasp& drive_pose(const geometry::Assembly& assembly, std::size_t part, const std::vector<Grasp>& poses) {
  const bool one_face = std::all_of(poses.begin(), poses.end(), [&](const Grasp& g) {
    return g.T_AG.linear().col(2).isApprox(poses.front().T_AG.linear().col(2));
  });
  if (one_face) return poses.front();
  const std::vector<ShapePtr> shapes = part_shapes(assembly);
  std::vector<StaticBody> others;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (i != part) others.push_back({shapes[i], Isometry3d::Identity()});
  const CollisionWorld product(std::move(others), default_eps_c(assembly.parts[part]));
  const Screwdriver tool;
  for (const Grasp& g : poses)
    if (!product.colliding(tool.body(g.socket_radius), g.T_AG)) return g;
  return poses.front();
}

/// The direction part k moves in on its way into the complete product (A): against the first of
/// its removal directions free from every other part (removal_direction); -z without removal data.
Vector3d insertion_direction(const geometry::Assembly& assembly, const relations::RelationSet& relations, std::size_t part) {
  std::vector<int> others;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    if (i != part) others.push_back(static_cast<int>(i));
  return -removal_direction(relations, static_cast<int>(part), others).normalized();
}

/**
 * How a part the gripper takes lies in its tray: as assembled, unless one of its stable resting
 * poses (resting_poses, SPEC 5.3's faces of the convex hull) has its down direction closer to
 * the part's insertion direction than the assembled down, -z; then on the closest such pose (the
 * most stable of equally close ones). Picked from above and put in moving along its insertion
 * direction, it is then taken from the side it is pushed from, so a grasp free in the tray is
 * free at the assembled pose too: a round nut screwed up onto a stud from below lies upside down
 * (its grasps from above in the tray come from below in A, where the stud's head is not in the
 * way); a shaft collar, slid sideways onto its shaft, lies on the face that goes against the
 * shoulder, held across its rim with the fingertips short of that face, not across the faces the
 * shaft passes through. A part put in from above, as most are, lies as assembled.
 */
Eigen::Matrix3d gripped_rotation(const geometry::Part& part, const Vector3d& insertion) {
  const Vector3d assembled_down = -Vector3d::UnitZ();
  constexpr double kTie = 1e-9;  // a pose must be closer than this to count as closer
  Vector3d down = assembled_down;
  for (const RestingPose& p : resting_poses(part.mesh, part.mass.center_of_mass))
    if (p.down_A.dot(insertion) > down.dot(insertion) + kTie) down = p.down_A;
  if (down == assembled_down) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(down, assembled_down).toRotationMatrix();
}

/**
 * The orientation a part lies in its tray, as a rotation of its assembled frame A (SPEC 5.1 leaves
 * the resting pose to the cell). Fasteners stand with the face they are driven from up, their
 * screwdriver approach (SPEC 5.2) pointing down, as a fastener tray holds them whatever way the
 * CAD model points: a bolt lying on its side in a pocket cannot be taken along its axis (the
 * screwdriver would meet the tray wall and the table), and a product exported with y or x up has
 * every bolt lying. Other parts lie as gripped_rotation says.
 */
Eigen::Matrix3d tray_rotation(const geometry::Assembly& assembly, const relations::RelationSet& relations, std::size_t part) {
  if (tool_for(assembly.parts[part].label) != Tool::screwdriver)
    return gripped_rotation(assembly.parts[part], insertion_direction(assembly, relations, part));
  const std::vector<Grasp> poses = screwdriver_poses(assembly.parts[part]);
  if (poses.empty()) return Eigen::Matrix3d::Identity();
  const Vector3d approach = drive_pose(assembly, part, poses).T_AG.linear().col(2);  // TCP z: into the part
  constexpr double kStanding = 1e-6;  // rad: an axis fitted to a tessellated shank is off vertical by rounding only
  if (approach.dot(-Vector3d::UnitZ()) >= std::cos(kStanding)) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(approach, -Vector3d::UnitZ()).toRotationMatrix();
}

/// The part's box after `R` (its assembled box when R is the identity).
Eigen::AlignedBox3d rotated_box(const geometry::Part& part, const Eigen::Matrix3d& R) {
  if (R.isIdentity(0.0)) return part.bbox;
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : part.mesh.vertices) box.extend(R * v);
  return box;
}

/// A tray for `members` (identical parts) in a grid, each resting as tray_rotation says (the
/// group's collars go in from opposite sides, so each lies on its own face), the pocket's
/// clearance around and between them kPocketClearance or finger_room (`gripper`), its cells as
/// large as the largest member's box.
Tray grid_tray(const geometry::Assembly& assembly, const relations::RelationSet& relations, const std::vector<std::size_t>& members,
               const GripperSpec& gripper) {
  const geometry::Part& first = assembly.parts[members.front()];
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<Eigen::AlignedBox3d> boxes;
  Vector3d size = Vector3d::Zero();
  for (std::size_t member : members) {
    rotations.push_back(tray_rotation(assembly, relations, member));
    boxes.push_back(rotated_box(assembly.parts[member], rotations.back()));
    size = size.cwiseMax(boxes.back().sizes());
  }
  const auto columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(members.size()))));
  const auto rows = static_cast<int>((members.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
  Tray tray;
  tray.name = "tray_" + first.name;
  tray.wall = kTrayWall;
  tray.floor = kTrayFloor;
  const double depth = std::clamp(kPocketDepthFraction * size.z(), kPocketDepthMin, kPocketDepthMax);
  const double clearance = tool_for(first.label) == Tool::gripper ? finger_room(gripper) : kPocketClearance;
  const double pitch_x = size.x() + clearance, pitch_y = size.y() + clearance;
  tray.pocket = Vector3d(columns * pitch_x + clearance, rows * pitch_y + clearance, depth);
  for (std::size_t k = 0; k < members.size(); ++k) {
    const auto column = static_cast<int>(k % static_cast<std::size_t>(columns));
    const auto row = static_cast<int>(k / static_cast<std::size_t>(columns));
    const Vector3d slot(-0.5 * tray.pocket.x() + clearance + column * pitch_x + 0.5 * size.x(),
                        -0.5 * tray.pocket.y() + clearance + row * pitch_y + 0.5 * size.y(), 0.0);
    const Vector3d bottom_centre(boxes[k].center().x(), boxes[k].center().y(), boxes[k].min().z());
    Isometry3d T_TA = translation(slot - bottom_centre);
    T_TA.linear() = rotations[k];
    tray.parts.push_back({assembly.parts[members[k]].name, T_TA});
  }
  return tray;
}

double half_diagonal_xy(const Tray& tray) {
  return std::hypot(0.5 * tray.pocket.x() + tray.wall, 0.5 * tray.pocket.y() + tray.wall);
}

}  // namespace

int Cell::tray_of(const std::string& part, Isometry3d* T_TA) const {
  for (std::size_t t = 0; t < trays.size(); ++t)
    for (const TrayPart& p : trays[t].parts)
      if (p.part == part) {
        if (T_TA != nullptr) *T_TA = p.T_TA;
        return static_cast<int>(t);
      }
  return -1;
}

Cell default_cell(const geometry::Assembly& assembly, const relations::RelationSet& relations) {
  Cell cell;
  const geometry::Part& base = assembly.parts[assembly.base_index()];
  const double side = std::clamp(0.5 * std::min(base.bbox.sizes().x(), base.bbox.sizes().y()), kFixtureMin, kFixtureMax);
  cell.fixture.size = Vector3d(side, side, kFixtureHeight);
  cell.fixture.T_WX = translation(Vector3d(0.0, 0.0, kFixtureHeight));

  // The product's reach about the fixture axis, in its assembled placement.
  const Isometry3d T_WA = cell.fixture.T_WX * placements(base, 1).front().T_X_A;
  double product_radius = 0.5 * std::hypot(side, side);
  for (const geometry::Part& part : assembly.parts)
    for (const Vector3d& v : part.mesh.vertices) product_radius = std::max(product_radius, (T_WA * v).head<2>().norm());

  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t p = 0; p < assembly.parts.size(); ++p) {
    const auto group = std::find_if(groups.begin(), groups.end(),
                                    [&](const auto& g) { return same_shape(assembly.parts[g.front()], assembly.parts[p]); });
    if (group == groups.end()) groups.push_back({p});
    else group->push_back(p);
  }
  for (const auto& g : groups) cell.trays.push_back(grid_tray(assembly, relations, g, cell.gripper));

  // An arc of the ring centred on -y (the arm's side); the ring grows when the arc would close.
  double widest = 0.0, arc = 0.0;
  for (const Tray& t : cell.trays) {
    widest = std::max(widest, half_diagonal_xy(t));
    arc += 2.0 * half_diagonal_xy(t) + kTrayGap;
  }
  const double ring = std::max(product_radius + kRingClearance + widest, arc / (2.0 * std::numbers::pi) * 1.05);
  double angle = -0.5 * std::numbers::pi - 0.5 * arc / ring;
  for (Tray& t : cell.trays) {
    const double width = (2.0 * half_diagonal_xy(t) + kTrayGap) / ring;
    t.T_WT = translation(Vector3d(ring * std::cos(angle + 0.5 * width), ring * std::sin(angle + 0.5 * width), 0.0));
    angle += width;
  }
  cell.arm.T_W_B = translation(Vector3d(0.0, -(ring + widest + kArmSetback), 0.0));
  cell.arm.T_W_B.rotate(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vector3d::UnitZ()));

  Eigen::AlignedBox3d footprint(Vector3d(-product_radius, -product_radius, 0.0), Vector3d(product_radius, product_radius, 0.0));
  for (const Tray& t : cell.trays) {
    const double h = half_diagonal_xy(t);
    footprint.extend(t.T_WT.translation() + Vector3d(h, h, 0.0));
    footprint.extend(t.T_WT.translation() - Vector3d(h, h, 0.0));
  }
  footprint.extend(cell.arm.T_W_B.translation());
  cell.table.centre = footprint.center().head<2>();
  cell.table.size = Vector3d(footprint.sizes().x() + 2.0 * kTableMargin, footprint.sizes().y() + 2.0 * kTableMargin,
                             kTableThickness);
  return cell;
}

Cell default_cell(const geometry::Assembly& assembly) {
  static const relations::RelationSet no_removal_data;
  return default_cell(assembly, no_removal_data);
}

std::vector<StaticBody> cell_bodies(const Cell& cell) {
  std::vector<StaticBody> bodies;
  const Vector3d half = 0.5 * cell.table.size;
  bodies.push_back({make_shape("table", geometry::box(Vector3d(cell.table.centre.x() - half.x(), cell.table.centre.y() - half.y(),
                                                               -cell.table.size.z()),
                                                      Vector3d(cell.table.centre.x() + half.x(), cell.table.centre.y() + half.y(), 0.0))),
                    Isometry3d::Identity()});
  const Vector3d f = cell.fixture.size;
  bodies.push_back({make_shape("fixture", geometry::box(Vector3d(-0.5 * f.x(), -0.5 * f.y(), -f.z()),
                                                        Vector3d(0.5 * f.x(), 0.5 * f.y(), 0.0))),
                    cell.fixture.T_WX});
  for (const Tray& t : cell.trays) bodies.push_back({make_shape(t.name, tray_mesh(t)), t.T_WT});
  return bodies;
}

}  // namespace asmplan::motion
