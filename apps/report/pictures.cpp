#include "apps/report/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "apps/report/inputs.hpp"
#include "geometry/units.hpp"

namespace asmplan::report {

namespace {
using geometry::Rgb;
using relations::Category;
using relations::Patch;

/// Parts not in focus: earlier parts of a step picture, every part under the patch colours.
constexpr Rgb kGrey{190, 190, 190};
constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kArrow{170, 20, 20};
/// The fixed view (eye direction from the target): front-right-top.
const Eigen::Vector3d kFrontView(1.0, -1.6, 1.1);
/// Exploded offsets: the part at plan position p moves kExplodeSpread * diagonal * p / N along its
/// removal direction, so later-inserted parts stand farther out, as in an assembly drawing.
constexpr double kExplodeSpread = 0.6;
/// Insertion arrows are this share of the assembly's diagonal long.
constexpr double kArrowLength = 0.3;

/// A contact patch, the category of its contact, and a box around it (grown by the band) that
/// rejects most hit points before the exact test: the pictures test every hit against every
/// patch of its part.
struct CategorisedPatch {
  Category category;
  const Patch* patch;
  Eigen::AlignedBox3d box;
};

/// Where a point must lie to count as on a patch: within `band` of its surface.
/// A hit belongs to a patch only where its surface faces like the patch's: |cos| of the angle
/// between the normals above this (20 degrees) for planes, below its sine for cylinder walls, so
/// side faces ending at a patch within the band are not coloured.
constexpr double kFacingCos = 0.94;

bool on_plane_patch(const Patch& patch, const Eigen::Vector3d& p, const Eigen::Vector3d& normal, double band) {
  if (patch.points.size() < 3 || patch.normal.isZero()) return false;
  const Eigen::Vector3d n = patch.normal.normalized();
  if (std::abs(normal.dot(n)) < kFacingCos) return false;
  if (std::abs((p - patch.points[0]).dot(n)) > band) return false;
  // Even-odd test in the plane's coordinates.
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  const Eigen::Vector2d q((p - patch.points[0]).dot(u), (p - patch.points[0]).dot(v));
  bool inside = false;
  for (std::size_t i = 0, j = patch.points.size() - 1; i < patch.points.size(); j = i++) {
    const Eigen::Vector2d a((patch.points[i] - patch.points[0]).dot(u), (patch.points[i] - patch.points[0]).dot(v));
    const Eigen::Vector2d b((patch.points[j] - patch.points[0]).dot(u), (patch.points[j] - patch.points[0]).dot(v));
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

/// The angle of `p` around the cylinder axis in a fixed basis.
double angle_around(const Patch& patch, const Eigen::Vector3d& axis, const Eigen::Vector3d& p) {
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  const Eigen::Vector3d d = p - patch.axis_point;
  return std::atan2(d.dot(v), d.dot(u));
}

bool on_cylinder_patch(const Patch& patch, const Eigen::Vector3d& p, const Eigen::Vector3d& normal, double band) {
  if (patch.axis.isZero()) return false;
  const Eigen::Vector3d axis = patch.axis.normalized();
  if (std::abs(normal.dot(axis)) > std::sqrt(1.0 - kFacingCos * kFacingCos)) return false;
  const Eigen::Vector3d d = p - patch.axis_point;
  const double s = d.dot(axis);
  if (s < patch.axis_min - band || s > patch.axis_max + band) return false;
  if (std::abs((d - s * axis).norm() - patch.radius) > band) return false;
  if (patch.angular_extent >= 2.0 * std::numbers::pi - 1e-6 || patch.points.empty()) return true;
  // A partial ring: on it when the point's angle is near one of the patch's sample points
  // (samples are spread over the contact, so half the mean spacing decides).
  const double a = angle_around(patch, axis, p);
  const double gap = std::max(patch.angular_extent / static_cast<double>(patch.points.size()), 0.05);
  for (const auto& sample : patch.points) {
    const double delta = std::remainder(a - angle_around(patch, axis, sample), 2.0 * std::numbers::pi);
    if (std::abs(delta) <= gap) return true;
  }
  return false;
}

/// patches[part]: every patch of every contact the part takes part in.
std::vector<std::vector<CategorisedPatch>> patches_by_part(const relations::RelationSet& relations, double band) {
  std::vector<std::vector<CategorisedPatch>> patches(relations.parts.size());
  for (const auto& contact : relations.contacts)
    for (const auto& patch : contact.patches) {
      Eigen::AlignedBox3d box;
      double grow = band;
      if (patch.kind == Patch::Kind::plane) {
        for (const auto& q : patch.points) box.extend(q);
      } else {
        const Eigen::Vector3d axis = patch.axis.normalized();
        box.extend(patch.axis_point + patch.axis_min * axis);
        box.extend(patch.axis_point + patch.axis_max * axis);
        grow += patch.radius;
      }
      if (box.isEmpty()) continue;
      box = Eigen::AlignedBox3d(box.min() - Eigen::Vector3d::Constant(grow), box.max() + Eigen::Vector3d::Constant(grow));
      patches[static_cast<std::size_t>(contact.reference)].push_back({contact.category, &patch, box});
      patches[static_cast<std::size_t>(contact.moving)].push_back({contact.category, &patch, box});
    }
  return patches;
}

/// Part meshes in relations index order, each moved by its offset.
std::vector<geometry::Mesh> part_meshes(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                        const std::vector<Eigen::Vector3d>& offsets) {
  std::vector<geometry::Mesh> meshes;
  for (const auto& info : relations.parts) {
    const auto part = std::find_if(assembly.parts.begin(), assembly.parts.end(),
                                   [&](const geometry::Part& p) { return p.name == info.name; });
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = offsets[static_cast<std::size_t>(info.index)];
    meshes.push_back(geometry::transformed(part->mesh, pose));
  }
  return meshes;
}

std::vector<const geometry::Mesh*> pointers(const std::vector<geometry::Mesh>& meshes) {
  std::vector<const geometry::Mesh*> out;
  for (const auto& mesh : meshes) out.push_back(&mesh);
  return out;
}

Eigen::AlignedBox3d bounds(const std::vector<geometry::Mesh>& meshes) {
  Eigen::AlignedBox3d box;
  for (const auto& mesh : meshes)
    if (!mesh.empty()) box.extend(geometry::bounding_box(mesh));
  return box;
}

Picture picture(std::string id, std::string caption, const geometry::Image& image) {
  return {std::move(id), std::move(caption), image.width, image.height, geometry::encode_png(image)};
}

/// Plan order as relations indices, or index order without a plan.
std::vector<int> plan_order(const relations::RelationSet& relations, const nlohmann::json* plan) {
  std::vector<int> order;
  if (plan && plan->contains("order"))
    for (const auto& name : (*plan)["order"]) order.push_back(part_index(relations, name.get<std::string>()));
  if (order.size() != relations.parts.size()) {
    order.clear();
    for (const auto& part : relations.parts) order.push_back(part.index);
  }
  return order;
}

/// The shader of the patch pictures: a hit on part g at p (moved by offsets[g]) takes the colour
/// of the first patch of g containing p - offsets[g], grey otherwise.
geometry::HitColour patch_colour(const std::vector<std::vector<CategorisedPatch>>& patches,
                                 const std::vector<Eigen::Vector3d>& offsets, double band) {
  return [&patches, &offsets, band](const geometry::RayHit& hit, const Eigen::Vector3d& p) -> std::optional<Rgb> {
    const auto g = static_cast<std::size_t>(hit.geometry);
    const Eigen::Vector3d q = p - offsets[g];
    for (const auto& [category, patch, box] : patches[g]) {
      if (!box.contains(q)) continue;
      const bool on = patch->kind == Patch::Kind::plane ? on_plane_patch(*patch, q, hit.normal, band)
                                                        : on_cylinder_patch(*patch, q, hit.normal, band);
      if (on) return category_colour(category);
    }
    return kGrey;
  };
}

/// The band around a patch surface: the contact tolerance (the patches were found within it),
/// at least a micrometre-scale share of the assembly for float-rounded hit points.
double patch_band(const relations::RelationSet& relations, double diagonal) {
  const double mm = geometry::millimetres_per_unit(relations.unit).value_or(1.0);
  return std::max(relations.tolerance * mm, 1e-4 * diagonal);
}

std::vector<Picture> step_pictures(const std::vector<geometry::Mesh>& meshes, const relations::RelationSet& relations,
                                   const nlohmann::json& plan, const std::vector<int>& order,
                                   const PictureSizes& sizes, double diagonal) {
  const Eigen::AlignedBox3d box = bounds(meshes);
  const geometry::Camera camera = geometry::fit_camera(box, kFrontView, sizes.step_width, sizes.step_height);
  const geometry::Mesh nothing;
  std::vector<Picture> pictures;
  for (std::size_t s = 0; s < order.size(); ++s) {
    // Parts not yet assembled are empty meshes, so geometry ids stay relations indices.
    std::vector<const geometry::Mesh*> present(meshes.size(), &nothing);
    for (std::size_t e = 0; e <= s; ++e) present[static_cast<std::size_t>(order[e])] = &meshes[static_cast<std::size_t>(order[e])];
    const geometry::RayScene scene(present);
    const int part = order[s];
    const Rgb colour = label_colour(relations.parts[static_cast<std::size_t>(part)].label);
    geometry::Image image = render(scene, camera, [&](const geometry::RayHit& hit, const Eigen::Vector3d&) {
      return std::optional<Rgb>(hit.geometry == part ? colour : kGrey);
    }, kBackground);
    const auto& step = plan["steps"][s];
    if (step.contains("insertion") && step["insertion"].is_array()) {
      const Eigen::Vector3d d(step["insertion"][0].get<double>(), step["insertion"][1].get<double>(),
                              step["insertion"][2].get<double>());
      const Eigen::Vector3d centre = relations.parts[static_cast<std::size_t>(part)].centroid;
      draw_arrow(image, camera, centre - kArrowLength * diagonal * d, centre, kArrow, 3.0);
    }
    const std::string& name = relations.parts[static_cast<std::size_t>(part)].name;
    pictures.push_back(picture("step-" + std::to_string(s + 1), "Step " + std::to_string(s + 1) + ": " + name, image));
  }
  return pictures;
}
}  // namespace

Eigen::Vector3d view_direction() { return kFrontView; }

geometry::Rgb category_colour(Category category) {
  switch (category) {
    case Category::plane: return {31, 119, 180};
    case Category::two_planes: return {44, 160, 44};
    case Category::three_planes: return {255, 127, 14};
    case Category::four_planes: return {148, 103, 189};
    case Category::five_planes: return {140, 86, 75};
    case Category::cylinder: return {23, 190, 207};
    case Category::screw_hole: return {214, 39, 40};
    case Category::other: return {227, 119, 194};
    case Category::none: break;
  }
  return kGrey;
}

geometry::Rgb label_colour(const std::string& label) {
  // Distinct from the category colours, so a step picture is not read as a contact.
  if (label == "screw") return {184, 134, 11};
  if (label == "bolt") return {139, 69, 19};
  if (label == "nut") return {85, 107, 47};
  if (label == "plate") return {70, 130, 180};
  return {106, 90, 205};  // graspable
}

std::string hex(Rgb colour) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", colour.r, colour.g, colour.b);
  return text;
}

std::vector<Eigen::Vector3d> removal_directions(const relations::RelationSet& relations, const nlohmann::json* plan) {
  const std::size_t n = relations.parts.size();
  std::vector<Eigen::Vector3d> directions(n, Eigen::Vector3d::Zero());
  std::vector<bool> known(n, false);
  if (plan && plan->contains("steps"))
    for (const auto& step : (*plan)["steps"]) {
      const int part = part_index(relations, step.value("part", ""));
      if (part < 0 || !step.contains("insertion") || !step["insertion"].is_array()) continue;
      const auto p = static_cast<std::size_t>(part);
      directions[p] = -Eigen::Vector3d(step["insertion"][0].get<double>(), step["insertion"][1].get<double>(),
                                       step["insertion"][2].get<double>());
      known[p] = true;
    }
  for (const auto& removal : relations.removal) {
    const auto p = static_cast<std::size_t>(removal.part);
    for (std::size_t d = 0; d < removal.directions.size() && !known[p]; ++d) {
      bool free_of_all = true;
      for (int i = 0; i < relations.size(); ++i) free_of_all = free_of_all && removal.free(i, d);
      if (free_of_all) directions[p] = removal.directions[d], known[p] = true;
    }
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& part : relations.parts) centre += part.centroid / static_cast<double>(n);
  for (std::size_t p = 0; p < n; ++p) {
    if (relations.parts[p].base) directions[p].setZero();
    else if (!known[p] && (relations.parts[p].centroid - centre).norm() > 0.0)
      directions[p] = (relations.parts[p].centroid - centre).normalized();
  }
  return directions;
}

std::vector<Picture> render_pictures(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                     const nlohmann::json* plan, const PictureSizes& sizes) {
  const std::size_t n = relations.parts.size();
  const std::vector<Eigen::Vector3d> none(n, Eigen::Vector3d::Zero());
  const std::vector<geometry::Mesh> assembled = part_meshes(assembly, relations, none);
  const double diagonal = bounds(assembled).diagonal().norm();
  const double band = patch_band(relations, diagonal);
  const auto patches = patches_by_part(relations, band);
  std::vector<Picture> pictures;

  const geometry::RayScene scene(pointers(assembled));
  const auto camera = geometry::fit_camera(bounds(assembled), kFrontView, sizes.overview_width, sizes.overview_height);
  pictures.push_back(picture("assembly", "The assembly, contact patches coloured by category",
                             render(scene, camera, patch_colour(patches, none, band), kBackground)));

  const std::vector<int> order = plan_order(relations, plan);
  const std::vector<Eigen::Vector3d> directions = removal_directions(relations, plan);
  std::vector<Eigen::Vector3d> offsets(n, Eigen::Vector3d::Zero());
  for (std::size_t s = 0; s < order.size(); ++s) {
    const auto p = static_cast<std::size_t>(order[s]);
    offsets[p] = directions[p] * kExplodeSpread * diagonal * static_cast<double>(s) / static_cast<double>(n);
  }
  const std::vector<geometry::Mesh> exploded = part_meshes(assembly, relations, offsets);
  const geometry::RayScene exploded_scene(pointers(exploded));
  const auto exploded_camera = geometry::fit_camera(bounds(exploded), kFrontView, sizes.overview_width, sizes.overview_height);
  pictures.push_back(picture("exploded", "Exploded along the removal directions, contact patches coloured by category",
                             render(exploded_scene, exploded_camera, patch_colour(patches, offsets, band), kBackground)));

  if (plan && plan->contains("steps") && (*plan)["steps"].size() == n) {
    auto steps = step_pictures(assembled, relations, *plan, order, sizes, diagonal);
    pictures.insert(pictures.end(), std::make_move_iterator(steps.begin()), std::make_move_iterator(steps.end()));
  }
  return pictures;
}

}  // namespace asmplan::report
