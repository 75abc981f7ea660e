#pragma once
/// A policy's tool paths in the report (issue 11; the report's Fig. 10): from a policy file
/// (asmplan.policy, docs/formats.md) the mean pose of every explored belief with the edge to its
/// parent (black) and the main branch's mean path (red). Poses are the moving body's frame in the
/// world, mm; for the assembly task (motion/tasks.hpp) the world is the assembly's frame and the
/// identity pose is the part assembled. With the assembly's meshes the paths are those of the
/// part's centroid, drawn over the ray-traced scene the policy was planned in, depth-tested;
/// without them an SVG of the pose translations in the pictures' view direction.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/report/pictures.hpp"
#include "geometry/assembly.hpp"
#include "geometry/render.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::report {

struct ToolPaths {
  std::string file, part, task, planner;  ///< `file`: the policy's file name in the folder
  bool solved = false;
  std::vector<Eigen::Isometry3d> beliefs;  ///< mean pose of belief i (its id)
  std::vector<int> parent;                 ///< parent id of belief i, -1 for a root
  std::vector<Eigen::Isometry3d> chosen;   ///< mean_path poses, start first
};

/** The fields of a policy document the report draws; `file` is its name in the folder, `source`
 *  prefixes errors. @throws InputError naming `source` and the field (`beliefs[3].mean.translation`,
 *  `beliefs[3].mean.quaternion`, `beliefs[3].parent`) when missing, mistyped or out of range. */
ToolPaths parse_policy(const nlohmann::json& document, const std::string& file, const std::string& source);

/** The parts present when the policy was planned, by relations index: for Algorithm 2's file name
 *  `<part>_<subassembly mask in hex>.json` (asm-motion data --policies) the mask's parts, else
 *  every part but the moving one (asm-motion plan's default). @pre paths.part is in `relations`. */
std::vector<bool> planned_with(const ToolPaths& paths, const relations::RelationSet& relations);

/// Share of the path colour an occluded path pixel takes over the scene's pixel (drawn faded).
inline constexpr double kOccludedShare = 0.3;

/** Draws the world segment a-b over a rendered picture `base` of `scene` (same camera) into
 *  `image`: every pixel whose centre is within thickness / 2 of the projected segment takes
 *  `colour` where the segment's point under it (perspective-correct) is seen from the eye, and
 *  kOccludedShare of it over `base`'s pixel where the scene hits the eye ray before that point.
 *  Nothing when an end is behind the eye. */
void draw_segment_over_scene(geometry::Image& image, const geometry::Image& base, const geometry::Camera& camera,
                             const geometry::RayScene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             geometry::Rgb colour, double thickness);

/** The tool paths over the scene: the parts planned_with() grey, ray-traced from the pictures'
 *  view, fitted to them and the paths; the moving part's centroid under every belief's mean pose
 *  joined to its parent's in black, under the mean path in red, its start ringed green; all
 *  depth-tested (draw_segment_over_scene). Picture id `tool-paths-<file stem>`.
 *  @pre paths.part is in `relations`, every part of relations in `assembly`. */
Picture tool_paths_picture(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                           const ToolPaths& paths, int width, int height);

/** Without meshes: `<svg class="tool-paths">`, one `<line class="explored">` per belief with a
 *  parent, one `<polyline class="chosen">` through the mean path (when it has two or more poses),
 *  the start ringed; pose translations, orthographic along the pictures' view direction, z up,
 *  fitted to all points. */
std::string tool_paths_svg(const ToolPaths& paths);

}  // namespace asmplan::report
