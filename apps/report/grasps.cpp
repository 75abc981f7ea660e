#include "apps/report/grasps.hpp"

#include <algorithm>

#include "apps/report/inputs.hpp"
#include "geometry/errors.hpp"

namespace asmplan::report {

namespace {
using nlohmann::json;
using geometry::Rgb;

constexpr Rgb kFeasible{20, 160, 40}, kInfeasible{210, 30, 30}, kNeighbour{200, 200, 200};
constexpr Rgb kBackground{255, 255, 255};

const json& field(const json& object, const char* key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) throw InputError(where + "." + key + ": missing");
  return object[key];
}

Eigen::Vector3d point(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() || !value[2].is_number())
    throw InputError(where + ": expected [x, y, z]");
  return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}

GraspMarks parse_grasp(const json& grasp, std::size_t contexts, const std::string& where) {
  GraspMarks marks;
  if (grasp.contains("contacts")) {
    const json& contacts = grasp["contacts"];
    if (!contacts.is_array()) throw InputError(where + ".contacts: expected an array");
    for (std::size_t c = 0; c < contacts.size(); ++c)
      marks.contacts.push_back(point(contacts[c], where + ".contacts[" + std::to_string(c) + "]"));
  } else {
    marks.contacts.push_back(point(field(grasp, "contact", where), where + ".contact"));
  }
  const json& feasibility = field(grasp, "feasibility", where);
  if (!feasibility.is_array() || feasibility.size() != contexts)
    throw InputError(where + ".feasibility: expected one entry per context (" + std::to_string(contexts) + ")");
  for (std::size_t c = 0; c < contexts; ++c) {
    const json& f = field(feasibility[c], "feasible", where + ".feasibility[" + std::to_string(c) + "]");
    if (!f.is_boolean()) throw InputError(where + ".feasibility[" + std::to_string(c) + "].feasible: expected true or false");
    marks.feasible.push_back(f.get<bool>());
  }
  return marks;
}

/// The box of the vertices of `mesh`, grown by `share` of its diagonal on every side.
Eigen::AlignedBox3d grown_box(const geometry::Mesh& mesh, double share) {
  Eigen::AlignedBox3d box = geometry::bounding_box(mesh);
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(share * box.diagonal().norm());
  return {box.min() - pad, box.max() + pad};
}

const geometry::Part& part_named(const geometry::Assembly& assembly, const std::string& name) {
  return *std::find_if(assembly.parts.begin(), assembly.parts.end(), [&](const geometry::Part& p) { return p.name == name; });
}

void draw_grasps(geometry::Image& image, const geometry::Camera& camera, const PartGrasps& part, std::size_t context) {
  // Infeasible first, so the feasible ones stay visible where they overlap.
  for (const bool feasible : {false, true})
    for (const auto& grasp : part.grasps) {
      if (grasp.feasible[context] != feasible) continue;
      const Rgb colour = feasible ? kFeasible : kInfeasible;
      std::vector<Eigen::Vector2d> pixels;
      for (const auto& c : grasp.contacts)
        if (const auto p = camera.project(c)) pixels.push_back(*p);
      for (std::size_t i = 1; i < pixels.size(); ++i) geometry::draw_line(image, pixels[i - 1], pixels[i], colour, 1.5);
      for (const auto& p : pixels) geometry::draw_line(image, p, p, colour, 6.0);
    }
}

Picture grasp_picture(const std::vector<const geometry::Mesh*>& meshes, int focus, const Rgb focus_colour,
                      const geometry::Mesh& focus_mesh, const PartGrasps& part, std::size_t context,
                      const std::string& context_name, int width, int height) {
  const geometry::RayScene scene(meshes);
  const geometry::Camera camera = geometry::fit_camera(grown_box(focus_mesh, 0.1), view_direction(), width, height);
  geometry::Image image = geometry::render(scene, camera, [&](const geometry::RayHit& hit, const Eigen::Vector3d&) {
    return std::optional<Rgb>(hit.geometry == focus ? focus_colour : kNeighbour);
  }, kBackground);
  draw_grasps(image, camera, part, context);
  std::size_t feasible = 0;
  for (const auto& g : part.grasps) feasible += g.feasible[context] ? 1 : 0;
  const std::string caption = part.part + " in " + context_name + ": " + std::to_string(feasible) + " of " +
                              std::to_string(part.grasps.size()) + " grasps feasible (" + part.tool + ")";
  return {"grasps-" + part.part + "-" + std::to_string(context), caption, image.width, image.height,
          geometry::encode_png(image)};
}
}  // namespace

GraspSet parse_grasps(const json& document, const std::string& source) {
  GraspSet set;
  const json& contexts = field(document, "contexts", source);
  if (!contexts.is_array() || contexts.empty()) throw InputError(source + ".contexts: expected a non-empty array");
  for (std::size_t c = 0; c < contexts.size(); ++c) {
    const json& name = field(contexts[c], "name", source + ".contexts[" + std::to_string(c) + "]");
    if (!name.is_string()) throw InputError(source + ".contexts[" + std::to_string(c) + "].name: expected a string");
    set.contexts.push_back(name.get<std::string>());
  }
  const json& parts = field(document, "parts", source);
  if (!parts.is_array()) throw InputError(source + ".parts: expected an array");
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::string where = source + ".parts[" + std::to_string(p) + "]";
    PartGrasps part;
    const json& name = field(parts[p], "name", where);
    if (!name.is_string()) throw InputError(where + ".name: expected a string");
    part.part = name.get<std::string>();
    part.tool = parts[p].value("tool", "");
    const json& grasps = field(parts[p], "grasps", where);
    if (!grasps.is_array()) throw InputError(where + ".grasps: expected an array");
    for (std::size_t g = 0; g < grasps.size(); ++g)
      part.grasps.push_back(parse_grasp(grasps[g], set.contexts.size(), where + ".grasps[" + std::to_string(g) + "]"));
    set.parts.push_back(std::move(part));
  }
  return set;
}

std::vector<Picture> grasp_pictures(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                    const GraspSet& grasps, int width, int height) {
  std::vector<Picture> pictures;
  const geometry::Mesh nothing;
  // The pick context and the first assembled one (index 1), when the file has it.
  const std::size_t drawn = std::min<std::size_t>(grasps.contexts.size(), 2);
  for (const auto& part : grasps.parts) {
    const int k = part_index(relations, part.part);
    if (k < 0) continue;
    const geometry::Mesh& mesh = part_named(assembly, part.part).mesh;
    const Rgb colour = label_colour(relations.parts[static_cast<std::size_t>(k)].label);
    for (std::size_t c = 0; c < drawn; ++c) {
      std::vector<const geometry::Mesh*> meshes(relations.parts.size(), &nothing);
      meshes[static_cast<std::size_t>(k)] = &mesh;
      if (c > 0)  // assembled: the parts it touches around it
        for (int i = 0; i < relations.size(); ++i)
          if (relations.contact(i, k) != 0)
            meshes[static_cast<std::size_t>(i)] = &part_named(assembly, relations.parts[static_cast<std::size_t>(i)].name).mesh;
      pictures.push_back(grasp_picture(meshes, k, colour, mesh, part, c, grasps.contexts[c], width, height));
    }
  }
  return pictures;
}

}  // namespace asmplan::report
