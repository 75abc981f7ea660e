#pragma once
/// The work cell (SPEC 5.1): table, fixture, part trays, tools and the arm, read from an
/// `asmplan.cell` manifest (docs/formats.md) or built around any product when none is given.
///
/// Frames (mm, z up): W the cell; the table's top is the plane z = 0. X the fixture frame: the
/// centre of the fixture's top face; a subassembly stands on it with its base part's lowest point
/// on z = 0 and the base's centre of mass on the z axis (placements, SPEC 5.3). T a tray frame:
/// the centre of its pocket's floor. A the product's assembled frame, in which every part's mesh
/// is given; a part resting in a tray is at T_W_T * T_TA.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "geometry/errors.hpp"
#include "motion/arm.hpp"
#include "motion/collision_world.hpp"
#include "motion/tools.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::motion {

/// A bad cell manifest: "<file>: <field path>: <problem>".
class CellError : public InputError {
 public:
  using InputError::InputError;
};

/// A box whose top face is the plane z = 0 of the world, centred on `centre` (x, y).
struct Table {
  Eigen::Vector3d size = Eigen::Vector3d(1200.0, 900.0, 40.0);  ///< x, y, thickness
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
};

/// A box below its frame X: x and y centred on it, from z = -size.z() to 0 in X.
struct Fixture {
  Eigen::Vector3d size = Eigen::Vector3d(80.0, 80.0, 60.0);
  Eigen::Isometry3d T_WX = Eigen::Isometry3d::Identity();
};

/// A part resting in a tray: its assembled-frame mesh placed by T_TA in the tray frame.
struct TrayPart {
  std::string part;
  Eigen::Isometry3d T_TA = Eigen::Isometry3d::Identity();
};

/// A box with a rectangular pocket open at the top; the frame T is the pocket floor's centre.
struct Tray {
  std::string name;
  Eigen::Isometry3d T_WT = Eigen::Isometry3d::Identity();
  Eigen::Vector3d pocket = Eigen::Vector3d(100.0, 100.0, 15.0);  ///< inner x, y and depth
  double wall = 5.0;                                             ///< wall thickness
  double floor = 5.0;                                            ///< floor thickness
  std::vector<TrayPart> parts;
};

struct Cell {
  Table table;
  Fixture fixture;
  std::vector<Tray> trays;
  GripperSpec gripper;
  ScrewdriverSpec screwdriver;
  /// The arm (SPEC 5.9) and its base pose T_W_B; a URDF path resolved against the cell file's
  /// folder. T_F_T stays the identity here: each tool sets its own TCP (motion/reach.hpp).
  ArmDescription arm;

  /// The tray index holding `part` and its resting pose there; -1 when no tray holds it.
  [[nodiscard]] int tray_of(const std::string& part, Eigen::Isometry3d* T_TA = nullptr) const;
};

/**
 * Reads and validates an asmplan.cell manifest for `assembly` (docs/formats.md): every part in
 * exactly one tray, tray parts named in the assembly, lengths positive, unknown fields rejected.
 * A tray part's pose without a translation is placed automatically: its rotation applied, then
 * centred on the pocket floor with its lowest point on it.
 * @throws CellError "<file>: <field path>: <problem>", e.g. "cell.json: trays[2].pose.rpy:
 * expected an array of 3 numbers"; InputError (from the tools) for inconsistent tool sizes.
 */
Cell read_cell(const std::filesystem::path& file, const geometry::Assembly& assembly);

/**
 * The default cell of a product (SPEC 5.1): the fixture at the origin (its top 60 mm above the
 * table, its footprint half the base part's, 30..150 mm), one tray per part or per group of
 * identical parts (same mesh up to a translation, laid out in a grid), each pocket wider than
 * its parts on every side and between them by room for the gripper's open finger (25 mm by
 * default) when the gripper takes them, else by 15 mm, and 30 % of their height deep (5..20 mm), fasteners
 * with their screwdriver approach down, other parts as below; the trays on an arc of a ring about the fixture whose radius clears the
 * product by 60 mm, centred on the arm's side; the arm (the Panda) beside the fixture behind the
 * ring's middle tray, facing the fixture; a table under all of it. Deterministic. A part the
 * gripper takes lies as assembled, or on the stable resting pose whose down direction is closest
 * to the way it is inserted into the complete product (`relations`' removal directions; without
 * them, -z) when that is closer than the assembled -z (docs/formats.md).
 */
Cell default_cell(const geometry::Assembly& assembly, const relations::RelationSet& relations);
/// The default cell without removal data: every part taken as inserted along -z.
Cell default_cell(const geometry::Assembly& assembly);

/// The cell as asmplan.cell JSON text (every field explicit), so that a default cell can be
/// written out, edited and read back. read_cell(write) gives the same cell.
std::string cell_json(const Cell& cell);

/// The static cell objects as world bodies, named "table", "fixture" and by tray name; one shape
/// each (built here, shared by every world that uses them).
std::vector<StaticBody> cell_bodies(const Cell& cell);

}  // namespace asmplan::motion
