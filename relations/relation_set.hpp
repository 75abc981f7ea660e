#pragma once
/// RelationSet: the matrices and contacts that `relations.json` holds (DESIGN: the contract between
/// the geometric half and the optimiser). Light: Eigen only, no CGAL, no mesh types.
/// Indexing everywhere is [i][k] = reference part i, moving part k (SPEC 3.1).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace asmplan::relations {

/// The 12 elementary motions of Yoshikawa et al. (SPEC 3.1), in the order of `motions` in the file.
inline constexpr std::array<std::string_view, 12> kMotionNames = {
    "+Tx", "-Tx", "+Ty", "-Ty", "+Tz", "-Tz", "+Rx", "-Rx", "+Ry", "-Ry", "+Rz", "-Rz"};

/// SPEC 3.2 contact categories; `none` only for pairs without contact.
enum class Category { none, plane, two_planes, three_planes, four_planes, five_planes, cylinder, screw_hole, other };
const char* to_string(Category category);
std::optional<Category> parse_category(std::string_view text);
/// The report's Fig. 4 table; nullopt for `other` (its DoC comes from the kinematics) and `none`.
std::optional<int> table_doc(Category category);

/// Which degree-of-constraint method fills the main `doc` matrix (SPEC 3.2).
enum class DocMethod { table, kinematic };

using IntMatrix = Eigen::MatrixXi;  ///< N x N, [i][k] = reference i, moving k

struct PartInfo {
  int index = 0;
  std::string name;
  std::string label;  ///< task label, SPEC 2
  bool base = false;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< centre of mass, mm
  double volume = 0.0;                                 ///< mm^3
};

/// Contact frame C (SPEC 3.1): origin and axes (columns x, y, z) in world coordinates.
struct Frame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

/// One patch of a contact region; normal points from reference into moving part (SPEC 3).
struct Patch {
  enum class Kind { plane, cylinder };
  Kind kind = Kind::plane;
  std::vector<Eigen::Vector3d> points;  ///< plane: overlap polygon vertices; cylinder: sample points
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< plane normal (unused for cylinders)
  double area = 0.0;
  // Cylinder only: axis through `axis_point` along unit `axis`, radius, extent along the axis
  // [axis_min, axis_max] measured from axis_point; `moving_is_shaft` true when the moving part is
  // inside (peg) and the reference part outside (hole).
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double radius = 0.0, axis_min = 0.0, axis_max = 0.0;
  bool moving_is_shaft = true;
  double angular_extent = 0.0;  ///< radians of the circumference in contact (2 pi: full ring)
  /// A threaded engagement (SPEC 3: cosmetic or modelled helical threads): the cylinder is the
  /// thread's pitch cylinder and the pair is `screw_hole`; [thread_min, thread_max] (along `axis`
  /// from `axis_point`, like axis_min/max) spans both parts' threaded surfaces, the way a nut
  /// unscrews along the rest of its bolt.
  bool thread = false;
  double thread_min = 0.0, thread_max = 0.0;
};

/// Contact between reference and moving part (one entry per ordered pair with contact).
struct Contact {
  int reference = 0, moving = 0;
  Category category = Category::none;
  int doc_table = 0;      ///< SPEC 3.2 table value (kinematic value for `other`)
  int doc_kinematic = 0;  ///< 12 - number of free elementary motions, all patches together
  double area = 0.0;
  Frame frame;
  std::array<bool, 12> free_motion{};  ///< kinematic result per elementary motion (kMotionNames order)
  std::vector<Patch> patches;
  /// mm; > 0 when the two parts interpenetrate deeper than the tolerance (SPEC 3: reported as
  /// interference and kept in the contact graph; `patches` may then be empty)
  double interference_depth = 0.0;
};

/// Straight-line removal candidates of one moving part (SPEC 3.3).
struct Removal {
  int part = 0;
  std::vector<Eigen::Vector3d> directions;  ///< unit vectors, world frame
  /// free_mask[i][w]: bit b of word w set when directions[64 w + b] is free w.r.t. part i.
  /// free_mask[part] (the part itself) is all ones.
  std::vector<std::vector<std::uint64_t>> free_mask;

  [[nodiscard]] bool free(int reference, std::size_t direction) const {
    return (free_mask[static_cast<std::size_t>(reference)][direction / 64] >> (direction % 64)) & 1U;
  }
  /// Whether `direction` is free with respect to every part of `present`.
  [[nodiscard]] bool free_from(std::span<const int> present, std::size_t direction) const {
    return std::all_of(present.begin(), present.end(), [&](int i) { return free(i, direction); });
  }
};

/// Something the analysis found (interference, skipped pair, ...).
struct RelationFinding {
  std::string kind;     ///< e.g. "interference", "no_contact", "single_part"
  std::string message;  ///< one line, names the parts
};

/// A set of parts as a bitmask: bit i of word i / 64 is part i (motion data, SPEC 4.1 eq. 2).
using PartMask = std::vector<std::uint64_t>;

/// Motion data of SPEC 4.1 eq. 2 and 4.2 eq. 5; written by asm-motion, read by asm-sequence.
/// Fields are documented in docs/formats.md ("motion" section of relations.json).
struct MotionData {
  /// feasible[i][k] = 1 when some motion set of part k is feasible w.r.t. part i (pairwise, eq. 2).
  /// Empty (0 x 0) when not given.
  IntMatrix feasible;
  /// Per part k, its motion sets (grasp, trajectory, placement); set s is feasible w.r.t. part i
  /// when bit i of set_masks[k][s] is set (strict eq. 2: one set feasible w.r.t. all earlier parts
  /// at once). Empty: pairwise only.
  std::vector<std::vector<PartMask>> set_masks;
  /// Uncertainty score US (eq. 4) of assembling a part into one subassembly: `with` holds the
  /// earlier parts the policy was planned against (the part's neighbourhood present), `score` the
  /// US of the best placement for it.
  struct AssemblyScore {
    PartMask with;
    double score = 1.0;
    /// US(pi^t) of the transport to this assembly task's pre-insertion pose (SPEC 5.8; the best
    /// grasp's); nothing when not given (then Scores::transport stands for it).
    std::optional<double> transport;
  };
  /// Uncertainty scores US (eq. 4) per part: picking, transport, and assembly per subassembly.
  struct Scores {
    double pick = 1.0, transport = 1.0;
    std::vector<AssemblyScore> assembly;
  };
  std::vector<Scores> uncertainty;  ///< empty when no uncertainty data, else one per part
  /// What motion set s of part k is, so that a plan can say how to execute it (plan.json steps):
  /// the fixture placement (SPEC 5.3), the tool, the grasp T_AG (tool TCP in the part frame A,
  /// motion/grasps.hpp) and the asmplan.policy file of the assembly plan it uses ("" when none was
  /// written).
  struct SetDetail {
    int placement = 0;
    std::string tool;
    Eigen::Vector3d grasp_translation = Eigen::Vector3d::Zero();                ///< mm
    Eigen::Vector4d grasp_quaternion = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);    ///< w, x, y, z
    std::string policy;
    std::string pick_policy, transport_policy;  ///< the picking and transport policy files ("" when none)
    /// The unit direction the part moves in along its assembly plan (product frame), when known: a
    /// part free both ways may come in against the relations' first free direction (algorithm2).
    std::optional<Eigen::Vector3d> insertion;
  };
  /// set_details[k][s] describes set_masks[k][s]; empty when not given.
  std::vector<std::vector<SetDetail>> set_details;
  /// Per part, why it has no motion set (one line, "" when it has one); empty when not given.
  std::vector<std::string> reasons;
};

/// How the contact tolerance was set (SPEC 3: one value per assembly, overridable).
struct ToleranceDerivation {
  std::string source;      ///< "default" (derived from the assembly), "option" (given); "" when unknown
  double fraction = 0.0;   ///< "default": tolerance = fraction x diagonal
  double diagonal = 0.0;   ///< "default": the assembly's bounding-box diagonal, in the set's `unit`
};

struct RelationSet {
  std::string unit = "mm";
  double tolerance = 0.0;  ///< eps used, in `unit`
  ToleranceDerivation tolerance_derivation;
  DocMethod method = DocMethod::table;
  std::string frame = "contact";  ///< "contact" | "world"
  std::vector<PartInfo> parts;

  IntMatrix contact;        ///< X^ct, symmetric 0/1
  IntMatrix free;           ///< X^cf, 1 when k can leave i along a straight line
  IntMatrix doc;            ///< X^cs by `method`
  IntMatrix doc_table;      ///< X^cs by the category table
  IntMatrix doc_kinematic;  ///< X^cs by the 12-motion test
  std::array<IntMatrix, 12> free_motion;  ///< X^cf_j, j in kMotionNames order

  std::vector<Contact> contacts;
  std::vector<Removal> removal;  ///< empty when not computed (sequencing falls back to pairwise)
  std::optional<MotionData> motion;
  std::vector<RelationFinding> findings;

  [[nodiscard]] int size() const { return static_cast<int>(parts.size()); }
  [[nodiscard]] int base_index() const;  ///< the single part with base = true
};

}  // namespace asmplan::relations
