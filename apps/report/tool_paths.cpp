#include "apps/report/tool_paths.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "apps/report/inputs.hpp"
#include "geometry/errors.hpp"

namespace asmplan::report {

namespace {
using geometry::Rgb;
using nlohmann::json;

/// The pictures' view (pictures.hpp), here orthographic.
const Eigen::Vector3d kFrom = view_direction().normalized();
constexpr double kWidth = 360.0, kHeight = 270.0, kMargin = 12.0;
constexpr Rgb kExplored{0, 0, 0}, kChosen{214, 39, 40}, kStart{44, 160, 44};
constexpr Rgb kScenePart{190, 190, 190}, kBackground{255, 255, 255};

Eigen::Isometry3d pose(const json& value, const std::string& where) {
  if (!value.is_object() || !value.contains("translation")) throw InputError(where + ".translation: missing");
  const json& t = value["translation"];
  if (!t.is_array() || t.size() != 3 || !t[0].is_number() || !t[1].is_number() || !t[2].is_number())
    throw InputError(where + ".translation: expected [x, y, z]");
  if (!value.contains("quaternion")) throw InputError(where + ".quaternion: missing");
  const json& q = value["quaternion"];
  if (!q.is_array() || q.size() != 4 || !q[0].is_number() || !q[1].is_number() || !q[2].is_number() || !q[3].is_number())
    throw InputError(where + ".quaternion: expected [w, x, y, z]");
  const Eigen::Quaterniond rotation(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
  if (!(rotation.norm() > 0.5 && rotation.norm() < 2.0)) throw InputError(where + ".quaternion: expected a unit quaternion");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  return T;
}

const json& array_field(const json& document, const char* key, const std::string& source) {
  if (!document.contains(key) || !document[key].is_array()) throw InputError(source + ": " + key + ": expected an array");
  return document[key];
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

/// The mask of relations::mask_to_hex (one hexadecimal number, bit b = part b) when `text` is
/// one of `parts` bits, else empty.
std::vector<bool> hex_mask(const std::string& text, std::size_t parts) {
  if (text.empty() || text.size() > (parts + 3) / 4) return {};
  std::vector<bool> mask(parts, false);
  for (std::size_t d = 0; d < text.size(); ++d) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[text.size() - 1 - d])));
    const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (digit < 0) return {};
    for (std::size_t bit = 0; bit < 4; ++bit) {
      if ((digit >> bit & 1) == 0) continue;
      if (4 * d + bit >= parts) return {};
      mask[4 * d + bit] = true;
    }
  }
  return mask;
}

/// The camera's distance along its view axis (perspective-correct interpolation uses 1 / depth).
double view_depth(const geometry::Camera& camera, const Eigen::Vector3d& p) {
  return (p - camera.eye).dot((camera.target - camera.eye).normalized());
}

/// Whether the scene hits the ray from the eye to `p` before `p` (a relative margin keeps a point
/// on a surface visible).
bool occluded(const geometry::RayScene& scene, const geometry::Camera& camera, const Eigen::Vector3d& p) {
  if ((p - camera.eye).norm() <= 0.0) return false;
  geometry::Ray ray;
  ray.origin = camera.eye;
  ray.direction = p - camera.eye;
  ray.t_far = 1.0 - 1e-6;
  return scene.any_hit(ray);
}

Rgb mix(Rgb under, Rgb over, double share) {
  auto channel = [share](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround((1.0 - share) * a + share * b));
  };
  return {channel(under.r, over.r), channel(under.g, over.g), channel(under.b, over.b)};
}

/// The file name without its extension.
std::string stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }
}  // namespace

ToolPaths parse_policy(const json& document, const std::string& file, const std::string& source) {
  ToolPaths paths;
  paths.file = file;
  paths.part = document.value("part", "");
  paths.task = document.value("task", "");
  paths.planner = document.value("planner", "");
  paths.solved = document.value("solved", false);
  const json& beliefs = array_field(document, "beliefs", source);
  for (std::size_t b = 0; b < beliefs.size(); ++b) {
    const std::string where = source + ": beliefs[" + std::to_string(b) + "]";
    if (!beliefs[b].is_object() || !beliefs[b].contains("mean")) throw InputError(where + ".mean: missing");
    paths.beliefs.push_back(pose(beliefs[b]["mean"], where + ".mean"));
    const json& parent = beliefs[b].value("parent", json());
    if (!parent.is_number_integer() || parent.get<long>() < -1 || parent.get<long>() >= static_cast<long>(beliefs.size()))
      throw InputError(where + ".parent: expected -1 or a belief id below " + std::to_string(beliefs.size()));
    paths.parent.push_back(parent.get<int>());
  }
  const json& mean_path = array_field(document, "mean_path", source);
  for (std::size_t p = 0; p < mean_path.size(); ++p)
    paths.chosen.push_back(pose(mean_path[p], source + ": mean_path[" + std::to_string(p) + "]"));
  return paths;
}

std::vector<bool> planned_with(const ToolPaths& paths, const relations::RelationSet& relations) {
  const int moving = part_index(relations, paths.part);
  const std::string name = stem(paths.file), prefix = paths.part + "_";
  if (name.rfind(prefix, 0) == 0) {
    std::vector<bool> mask = hex_mask(name.substr(prefix.size()), relations.parts.size());
    if (!mask.empty() && !mask[static_cast<std::size_t>(moving)]) return mask;
  }
  std::vector<bool> present(relations.parts.size(), true);
  present[static_cast<std::size_t>(moving)] = false;
  return present;
}

void draw_segment_over_scene(geometry::Image& image, const geometry::Image& base, const geometry::Camera& camera,
                             const geometry::RayScene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             Rgb colour, double thickness) {
  const auto pa = camera.project(a), pb = camera.project(b);
  if (!pa || !pb) return;
  const double za = view_depth(camera, a), zb = view_depth(camera, b);
  // Every pixel whose centre lies within thickness / 2 of the projected segment (as draw_line).
  const double r = thickness / 2.0;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(pa->x(), pb->x()) - r)));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::ceil(std::max(pa->x(), pb->x()) + r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(pa->y(), pb->y()) - r)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(std::max(pa->y(), pb->y()) + r)));
  const Eigen::Vector2d ab = *pb - *pa;
  const double length2 = ab.squaredNorm();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d pixel(x + 0.5, y + 0.5);
      const double s = length2 > 0.0 ? std::clamp((pixel - *pa).dot(ab) / length2, 0.0, 1.0) : 0.0;
      if ((*pa + s * ab - pixel).norm() > r) continue;
      // Screen parameter s to segment parameter t: 1 / depth is linear across the screen.
      const double t = s / zb / ((1.0 - s) / za + s / zb);
      const bool hidden = occluded(scene, camera, a + t * (b - a));
      image.set(x, y, hidden ? mix(base.at(x, y), colour, kOccludedShare) : colour);
    }
}

Picture tool_paths_picture(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                           const ToolPaths& paths, int width, int height) {
  const std::vector<bool> present = planned_with(paths, relations);
  const geometry::Mesh nothing;
  std::vector<const geometry::Mesh*> meshes(relations.parts.size(), &nothing);
  Eigen::AlignedBox3d box;
  for (const auto& info : relations.parts) {
    if (!present[static_cast<std::size_t>(info.index)]) continue;
    const auto part = std::find_if(assembly.parts.begin(), assembly.parts.end(),
                                   [&](const geometry::Part& p) { return p.name == info.name; });
    meshes[static_cast<std::size_t>(info.index)] = &part->mesh;
    if (!part->mesh.empty()) box.extend(geometry::bounding_box(part->mesh));
  }
  const Eigen::Vector3d centroid = relations.parts[static_cast<std::size_t>(part_index(relations, paths.part))].centroid;
  std::vector<Eigen::Vector3d> explored, chosen;
  for (const auto& T : paths.beliefs) explored.push_back(T * centroid), box.extend(explored.back());
  for (const auto& T : paths.chosen) chosen.push_back(T * centroid), box.extend(chosen.back());
  if (box.isEmpty()) box.extend(centroid);
  if (box.diagonal().norm() <= 0.0) box = Eigen::AlignedBox3d(box.min() - Eigen::Vector3d::Ones(), box.max() + Eigen::Vector3d::Ones());

  const geometry::RayScene scene(meshes);
  const geometry::Camera camera = geometry::fit_camera(box, view_direction(), width, height);
  const geometry::Image base = geometry::render(scene, camera, [](const geometry::RayHit&, const Eigen::Vector3d&) {
    return std::optional<Rgb>(kScenePart);
  }, kBackground);
  geometry::Image image = base;
  for (std::size_t b = 0; b < explored.size(); ++b)
    if (paths.parent[b] >= 0)
      draw_segment_over_scene(image, base, camera, scene, explored[static_cast<std::size_t>(paths.parent[b])], explored[b],
                              kExplored, 1.0);
  for (std::size_t p = 1; p < chosen.size(); ++p)
    draw_segment_over_scene(image, base, camera, scene, chosen[p - 1], chosen[p], kChosen, 3.0);
  if (!chosen.empty())
    if (const auto start = camera.project(chosen.front()))
      for (int step = 0; step < 48; ++step) {  // a ring of radius 6 px, on top: where the path begins
        const double angle = 2.0 * std::numbers::pi * step / 48.0, next = 2.0 * std::numbers::pi * (step + 1) / 48.0;
        geometry::draw_line(image, *start + 6.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle)),
                            *start + 6.0 * Eigen::Vector2d(std::cos(next), std::sin(next)), kStart, 2.0);
      }
  std::size_t parts = 0;
  for (const bool p : present) parts += p ? 1 : 0;
  const std::string caption = paths.part + ", " + paths.task + " (" + paths.planner + ", " +
                              (paths.solved ? "solved" : "not solved") + ", " + std::to_string(paths.beliefs.size()) +
                              " beliefs) among " + std::to_string(parts) + " parts";
  return {"tool-paths-" + stem(paths.file), caption, image.width, image.height, geometry::encode_png(image)};
}

std::string tool_paths_svg(const ToolPaths& paths) {
  const Eigen::Vector3d right = (-kFrom).cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(-kFrom);
  std::vector<Eigen::Vector2d> beliefs, chosen;
  for (const auto& T : paths.beliefs) beliefs.emplace_back(T.translation().dot(right), -T.translation().dot(up));
  for (const auto& T : paths.chosen) chosen.emplace_back(T.translation().dot(right), -T.translation().dot(up));
  Eigen::AlignedBox2d box;
  for (const auto& q : beliefs) box.extend(q);
  for (const auto& q : chosen) box.extend(q);
  const double extent = box.isEmpty() ? 1.0 : std::max(box.sizes().maxCoeff(), 1e-9);
  const double scale = std::min(kWidth, kHeight) / extent * 0.9;
  const Eigen::Vector2d centre = box.isEmpty() ? Eigen::Vector2d(Eigen::Vector2d::Zero()) : Eigen::Vector2d(box.center());
  auto at = [&](const Eigen::Vector2d& q) { return Eigen::Vector2d((q - centre) * scale + Eigen::Vector2d(kWidth / 2.0, kHeight / 2.0)); };
  std::ostringstream svg;
  svg << "<svg class=\"tool-paths\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << -kMargin << ' ' << -kMargin << ' '
      << kWidth + 2 * kMargin << ' ' << kHeight + 2 * kMargin << "\" width=\"" << kWidth + 2 * kMargin << "\" height=\""
      << kHeight + 2 * kMargin << "\" role=\"img\">\n<rect x=\"" << -kMargin << "\" y=\"" << -kMargin << "\" width=\""
      << kWidth + 2 * kMargin << "\" height=\"" << kHeight + 2 * kMargin << "\" fill=\"#fff\" stroke=\"#ddd\"/>\n";
  for (std::size_t b = 0; b < beliefs.size(); ++b) {
    if (paths.parent[b] < 0) continue;
    const Eigen::Vector2d from = at(beliefs[static_cast<std::size_t>(paths.parent[b])]), to = at(beliefs[b]);
    svg << "<line class=\"explored\" x1=\"" << number(from.x()) << "\" y1=\"" << number(from.y()) << "\" x2=\""
        << number(to.x()) << "\" y2=\"" << number(to.y()) << "\" stroke=\"#000\" stroke-width=\"0.7\"/>\n";
  }
  if (chosen.size() >= 2) {
    svg << "<polyline class=\"chosen\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\" points=\"";
    for (std::size_t p = 0; p < chosen.size(); ++p) {
      const Eigen::Vector2d q = at(chosen[p]);
      svg << (p ? " " : "") << number(q.x()) << ',' << number(q.y());
    }
    svg << "\"/>\n";
  }
  if (!chosen.empty()) {
    const Eigen::Vector2d start = at(chosen.front());
    svg << "<circle class=\"start\" cx=\"" << number(start.x()) << "\" cy=\"" << number(start.y())
        << "\" r=\"5\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"><title>start</title></circle>\n";
  }
  svg << "</svg>";
  return svg.str();
}

}  // namespace asmplan::report
