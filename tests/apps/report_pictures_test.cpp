// The report's pictures and plots on a hand-made two-box assembly with one known plane contact.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "apps/report/grasps.hpp"
#include "apps/report/page.hpp"
#include "apps/report/pictures.hpp"
#include "apps/report/plots.hpp"
#include "apps/report/tool_paths.hpp"
#include "geometry/errors.hpp"

namespace asmplan::report {
namespace {

using geometry::Rgb;

geometry::Mesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  geometry::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {1, 3, 7}, {1, 7, 5}, {3, 2, 6}, {3, 6, 7}, {2, 0, 4}, {2, 4, 6}};
  return m;
}

/// A 40 x 40 x 10 plate (base) and a 12 x 12 x 8 block standing on its middle: one plane contact,
/// patch = the block's foot [14, 26]^2 at z = 10; the block leaves along +z.
struct TwoBoxes {
  geometry::Assembly assembly;
  relations::RelationSet relations;
  nlohmann::json plan;
  TwoBoxes() {
    const char* names[] = {"plate", "block"};
    const geometry::Mesh meshes[] = {box({0, 0, 0}, {40, 40, 10}), box({14, 14, 10}, {26, 26, 18})};
    for (int p = 0; p < 2; ++p) {
      geometry::Part part;
      part.name = names[p];
      part.label = p == 0 ? geometry::TaskLabel::plate : geometry::TaskLabel::graspable;
      part.is_base = p == 0;
      part.mesh = meshes[p];
      assembly.parts.push_back(part);
      relations::PartInfo info;
      info.index = p;
      info.name = names[p];
      info.label = p == 0 ? "plate" : "graspable";
      info.base = p == 0;
      info.centroid = p == 0 ? Eigen::Vector3d(20, 20, 5) : Eigen::Vector3d(20, 20, 14);
      relations.parts.push_back(info);
    }
    relations.contact = relations.free = relations.doc = relations::IntMatrix::Zero(2, 2);
    relations.contact(0, 1) = relations.contact(1, 0) = 1;
    relations.free(0, 1) = 1;
    relations.doc(0, 1) = relations.doc(1, 0) = 5;
    relations::Contact contact;
    contact.reference = 0;
    contact.moving = 1;
    contact.category = relations::Category::plane;
    relations::Patch patch;
    patch.points = {{14, 14, 10}, {26, 14, 10}, {26, 26, 10}, {14, 26, 10}};
    patch.normal = Eigen::Vector3d::UnitZ();
    patch.area = 144;
    contact.patches.push_back(patch);
    relations.contacts.push_back(contact);
    plan = {{"format", "asmplan.plan"},
            {"order", {"plate", "block"}},
            {"steps", {{{"part", "plate"}, {"insertion", nullptr}}, {{"part", "block"}, {"insertion", {0.0, 0.0, -1.0}}}}}};
  }
};

/// Pixels whose colour is `base` shaded by some light factor in [kAmbient, 1] (within rounding).
std::size_t pixels_of(const geometry::Image& image, Rgb base) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      const double f = c.b / static_cast<double>(base.b);
      if (f >= geometry::kAmbient - 0.02 && f <= 1.0 && std::abs(c.r - base.r * f) <= 1.0 && std::abs(c.g - base.g * f) <= 1.0)
        ++n;
    }
  return n;
}

const Picture& find(const std::vector<Picture>& pictures, const std::string& id) {
  const auto it = std::find_if(pictures.begin(), pictures.end(), [&](const Picture& p) { return p.id == id; });
  EXPECT_NE(it, pictures.end()) << id;
  return *it;
}

TEST(ReportPictures, PatchHiddenWhenAssembledVisibleWhenExploded) {
  const TwoBoxes t;
  PictureSizes sizes;
  sizes.overview_width = 160;
  sizes.overview_height = 120;
  sizes.step_width = 80;
  sizes.step_height = 60;
  const auto pictures = render_pictures(t.assembly, t.relations, &t.plan, sizes);
  ASSERT_EQ(pictures.size(), 4U);  // assembly, exploded, step-1, step-2
  const geometry::Image assembled = geometry::decode_png(find(pictures, "assembly").png);
  const geometry::Image exploded = geometry::decode_png(find(pictures, "exploded").png);
  EXPECT_EQ(assembled.width, 160);
  EXPECT_EQ(assembled.height, 120);
  const Rgb plane = category_colour(relations::Category::plane);
  // Assembled, the foot is covered by the block and the block's walls face sideways: no patch
  // colour. Exploded, the block moved up by 0.6 * diagonal / 2 and the plate's patch shows: the
  // 12 x 12 square is 9 % of the plate's top, which fills a good part of the picture.
  EXPECT_EQ(pixels_of(assembled, plane), 0U);
  EXPECT_GT(pixels_of(exploded, plane), 100U);
  // Step 2: the plate grey, the block in the graspable colour, the arrow drawn.
  const geometry::Image step2 = geometry::decode_png(find(pictures, "step-2").png);
  EXPECT_EQ(step2.width, 80);
  EXPECT_GT(pixels_of(step2, label_colour("graspable")), 20U);
  EXPECT_GT(pixels_of(step2, Rgb{190, 190, 190}), 100U);
  EXPECT_GT(pixels_of(step2, Rgb{170, 20, 20}), 5U);
  // Step 1: only the plate, no block colour.
  const geometry::Image step1 = geometry::decode_png(find(pictures, "step-1").png);
  EXPECT_EQ(pixels_of(step1, label_colour("graspable")), 0U);
}

TEST(ReportPictures, SameBytesWhateverTheThreadCount) {
  const TwoBoxes t;
  const auto all = render_pictures(t.assembly, t.relations, &t.plan);
  std::vector<Picture> one;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = render_pictures(t.assembly, t.relations, &t.plan);
  }
  ASSERT_EQ(all.size(), one.size());
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].png, one[i].png) << all[i].id;
}

TEST(ReportPictures, RemovalDirectionsFromThePlanThenRemovalThenCentres) {
  TwoBoxes t;
  auto directions = removal_directions(t.relations, &t.plan);
  EXPECT_TRUE(directions[0].isZero());                         // the base
  EXPECT_TRUE(directions[1].isApprox(Eigen::Vector3d::UnitZ()));  // insertion (0, 0, -1) negated
  // Without a plan: the first removal direction free w.r.t. every part.
  relations::Removal removal;
  removal.part = 1;
  removal.directions = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  removal.free_mask = {{0b10}, {0b11}};
  t.relations.removal.push_back(removal);
  directions = removal_directions(t.relations, nullptr);
  EXPECT_TRUE(directions[1].isApprox(Eigen::Vector3d::UnitY()));
  // Neither: away from the centre of the parts' centroids, (20, 20, 9.5) -> up.
  t.relations.removal.clear();
  directions = removal_directions(t.relations, nullptr);
  EXPECT_TRUE(directions[1].isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(ReportGrasps, GreenWhereFeasibleRedWhereNot) {
  const TwoBoxes t;
  // Two gripper grasps across the block (x = 14 and x = 26 faces, at y = 17 and y = 23), both
  // feasible at pick, the second infeasible assembled.
  const auto document = nlohmann::json::parse(R"({"format": "asmplan.grasps",
    "contexts": [{"name": "pick", "kind": "pick"}, {"name": "assembled/0", "kind": "assembled"}],
    "parts": [{"name": "block", "tool": "gripper", "grasps": [
      {"contacts": [[26, 17, 14], [14, 17, 14]], "feasibility": [{"feasible": true}, {"feasible": true}]},
      {"contacts": [[26, 23, 14], [14, 23, 14]], "feasibility": [{"feasible": true}, {"feasible": false, "reason": "hits plate"}]}]}]})");
  const GraspSet set = parse_grasps(document, "grasps.json");
  ASSERT_EQ(set.contexts.size(), 2U);
  ASSERT_EQ(set.parts[0].grasps.size(), 2U);
  EXPECT_FALSE(set.parts[0].grasps[1].feasible[1]);
  const auto pictures = grasp_pictures(t.assembly, t.relations, set, 160, 120);
  ASSERT_EQ(pictures.size(), 2U);
  EXPECT_EQ(pictures[0].id, "grasps-block-0");
  EXPECT_THAT(pictures[1].caption, ::testing::HasSubstr("1 of 2 grasps feasible"));
  auto count = [](const geometry::Image& image, Rgb colour) {
    std::size_t n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) n += image.at(x, y) == colour ? 1 : 0;
    return n;
  };
  const Rgb green{20, 160, 40}, red{210, 30, 30};
  const geometry::Image pick = geometry::decode_png(pictures[0].png);
  const geometry::Image assembled = geometry::decode_png(pictures[1].png);
  EXPECT_GT(count(pick, green), 40U);
  EXPECT_EQ(count(pick, red), 0U);
  EXPECT_GT(count(assembled, green), 40U);
  EXPECT_GT(count(assembled, red), 40U);
  // Assembled, the plate (the block's neighbour) is drawn grey around it.
  std::size_t grey = 0;
  for (int y = 0; y < assembled.height; ++y)
    for (int x = 0; x < assembled.width; ++x) {
      const Rgb c = assembled.at(x, y);
      grey += c.r == c.g && c.g == c.b && c.r < 255 ? 1 : 0;
    }
  EXPECT_GT(grey, 100U);
  EXPECT_THROW(parse_grasps(nlohmann::json::parse(R"({"contexts": [{"name": "pick"}], "parts": [{"name": "b",
    "grasps": [{"contacts": [[0, 0]], "feasibility": [{"feasible": true}]}]}]})"), "g.json"), InputError);
}

TEST(ReportToolPaths, ExploredEdgesPerParentAndTheChosenPath) {
  // A root, two children, one grandchild; the main branch root -> child 1 -> grandchild.
  const auto document = nlohmann::json::parse(R"({"format": "asmplan.policy", "part": "P2", "task": "assembly",
    "planner": "concerrt", "solved": true,
    "beliefs": [{"id": 0, "parent": -1, "mean": {"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]}},
                {"id": 1, "parent": 0, "mean": {"translation": [10, 0, 0], "quaternion": [1, 0, 0, 0]}},
                {"id": 2, "parent": 0, "mean": {"translation": [0, 10, 0], "quaternion": [0, 0, 0, 1]}},
                {"id": 3, "parent": 1, "mean": {"translation": [10, 0, -10], "quaternion": [1, 0, 0, 0]}}],
    "mean_path": [{"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]},
                  {"translation": [10, 0, 0], "quaternion": [1, 0, 0, 0]},
                  {"translation": [10, 0, -10], "quaternion": [1, 0, 0, 0]}]})");
  const ToolPaths paths = parse_policy(document, "policy.json", "policy.json");
  // [w, x, y, z] = [0, 0, 0, 1]: half a turn about z.
  EXPECT_TRUE(paths.beliefs[2].linear().isApprox(Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix(), 1e-12));
  EXPECT_TRUE(paths.beliefs[2].translation().isApprox(Eigen::Vector3d(0, 10, 0)));
  EXPECT_EQ(paths.parent, (std::vector<int>{-1, 0, 0, 1}));
  ASSERT_EQ(paths.chosen.size(), 3U);
  const std::string svg = tool_paths_svg(paths);
  auto occurrences = [&svg](const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(occurrences("class=\"explored\""), 3U);
  EXPECT_EQ(occurrences("class=\"chosen\""), 1U);
  // Three points in the polyline: two spaces between them.
  const std::size_t points = svg.find("points=\"");
  ASSERT_NE(points, std::string::npos);
  const std::string list = svg.substr(points + 8, svg.find('"', points + 8) - points - 8);
  EXPECT_EQ(std::count(list.begin(), list.end(), ' '), 2);
  EXPECT_EQ(std::count(list.begin(), list.end(), ','), 3);
  // Bad input names the field.
  auto bad = document;
  bad["beliefs"][2]["parent"] = 7;
  try {
    (void)parse_policy(bad, "policy.json", "policy.json");
    ADD_FAILURE() << "parent 7 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("policy.json: beliefs[2].parent"));
  }
  bad = document;
  bad["mean_path"][1].erase("translation");
  EXPECT_THROW((void)parse_policy(bad, "policy.json", "policy.json"), InputError);
  bad = document;
  bad["beliefs"][1]["mean"]["quaternion"] = {0, 0, 0, 0};
  EXPECT_THROW((void)parse_policy(bad, "policy.json", "policy.json"), InputError);
}

/// A camera at (0, 0, 100) looking down at the origin, y up on the picture, tan(fov / 2) = 1/2,
/// 100 x 100 pixels: world (x, y, z) lands at pixel (50 + 100 x / (100 - z), 50 - 100 y / (100 - z)).
geometry::Camera camera_from_above() {
  geometry::Camera camera;
  camera.eye = Eigen::Vector3d(0, 0, 100);
  camera.target = Eigen::Vector3d::Zero();
  camera.up = Eigen::Vector3d::UnitY();
  camera.fov_y = 2.0 * std::atan(0.5);
  camera.width = camera.height = 100;
  return camera;
}

TEST(ReportToolPaths, SegmentOverTheSceneLandsWhereProjectedAndFadesBehindParts) {
  // A 10 x 10 x 10 cube [-5, 5]^2 x [0, 10]: its top face spans pixels 50 -+ 100 * 5 / 90 = 44.4 .. 55.6.
  const geometry::Mesh cube = box({-5, -5, 0}, {5, 5, 10});
  const geometry::RayScene scene(cube);
  const geometry::Camera camera = camera_from_above();
  const Rgb grey{190, 190, 190}, white{255, 255, 255}, red{214, 39, 40};
  const geometry::Image base =
      geometry::render(scene, camera, [&](const geometry::RayHit&, const Eigen::Vector3d&) { return std::optional<Rgb>(grey); }, white);
  ASSERT_EQ(base.at(50, 46), grey);  // the top face, seen head-on
  geometry::Image image = base;
  // In front of the cube (z = 20): pixel row 50 - 0 = 50, columns 50 + 100 x / 80 for x in [-30, 30]: 12.5 .. 87.5.
  draw_segment_over_scene(image, base, camera, scene, {-30, 0, 20}, {30, 0, 20}, red, 3.0);
  EXPECT_EQ(image.at(50, 50), red);  // over the cube, in front of it
  EXPECT_EQ(image.at(62, 50), red);  // x = 10: 50 + 12.5
  EXPECT_EQ(image.at(13, 50), red);  // x = -29.6 .. -28.8: near the start
  EXPECT_EQ(image.at(10, 50), white);  // centre 10.5: 2 px beyond the end at 12.5
  EXPECT_EQ(image.at(62, 46), white);  // off the line (rows 48.5 .. 51.5)
  // Behind the cube (z = -10, y = 4): row 50 - 400 / 110 = 46.4, columns 50 + 100 x / 110. The cube
  // hides the eye ray where it crosses its top (z = 10) at |x| 90 / 110 <= 5: |x| <= 6.1, columns 44.4 .. 55.6.
  draw_segment_over_scene(image, base, camera, scene, {-30, 4, -10}, {30, 4, -10}, red, 3.0);
  EXPECT_EQ(image.at(75, 46), red);  // centre 75.5: x = 28: beside the cube, seen
  EXPECT_EQ(image.at(30, 46), red);  // x = -22: beside the cube, seen
  const Rgb hidden = image.at(50, 46);  // x = 0: behind the top face
  EXPECT_NE(hidden, red);
  EXPECT_NE(hidden, grey);
  EXPECT_EQ(hidden, (Rgb{static_cast<std::uint8_t>(std::lround(0.7 * 190 + 0.3 * 214)),
                         static_cast<std::uint8_t>(std::lround(0.7 * 190 + 0.3 * 39)),
                         static_cast<std::uint8_t>(std::lround(0.7 * 190 + 0.3 * 40))}));
  // A segment with an end behind the eye is not drawn.
  geometry::Image untouched = base;
  draw_segment_over_scene(untouched, base, camera, scene, {0, 0, 200}, {10, 0, 20}, red, 3.0);
  EXPECT_EQ(untouched.rgb, base.rgb);
}

TEST(ReportToolPaths, PictureOfAPolicyOverThePartsItWasPlannedWith) {
  const TwoBoxes boxes;
  // The block lifted 30 mm and lowered onto the plate: its centroid (20, 20, 14) moves 44 -> 14.
  const auto document = nlohmann::json::parse(R"({"format": "asmplan.policy", "part": "block", "task": "assembly",
    "planner": "rrtconnect", "solved": true,
    "beliefs": [{"id": 0, "parent": -1, "mean": {"translation": [0, 0, 30], "quaternion": [1, 0, 0, 0]}},
                {"id": 1, "parent": 0, "mean": {"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]}}],
    "mean_path": [{"translation": [0, 0, 30], "quaternion": [1, 0, 0, 0]},
                  {"translation": [0, 0, 0], "quaternion": [1, 0, 0, 0]}]})");
  // Algorithm 2's names give the parts present as a hex mask (bit 0 = plate); others: every other part.
  EXPECT_EQ(planned_with(parse_policy(document, "block_1.json", "x"), boxes.relations), (std::vector<bool>{true, false}));
  EXPECT_EQ(planned_with(parse_policy(document, "block_0.json", "x"), boxes.relations), (std::vector<bool>{false, false}));
  EXPECT_EQ(planned_with(parse_policy(document, "block_2.json", "x"), boxes.relations), (std::vector<bool>{true, false}))
      << "a mask holding the moving part is no Algorithm 2 name";
  EXPECT_EQ(planned_with(parse_policy(document, "mine.json", "x"), boxes.relations), (std::vector<bool>{true, false}));
  const ToolPaths paths = parse_policy(document, "block_1.json", "x");
  const Picture picture = tool_paths_picture(boxes.assembly, boxes.relations, paths, 200, 150);
  EXPECT_EQ(picture.id, "tool-paths-block_1");
  EXPECT_EQ(picture.caption, "block, assembly (rrtconnect, solved, 2 beliefs) among 1 parts");
  const geometry::Image image = geometry::decode_png(picture.png);
  ASSERT_EQ(image.width, 200);
  ASSERT_EQ(image.height, 150);
  // The chosen path is drawn (red pixels) and the plate is there (grey shades), the block is not.
  std::size_t red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) red += image.at(x, y) == Rgb{214, 39, 40} ? 1 : 0;
  EXPECT_GT(red, 20U);
  EXPECT_GT(pixels_of(image, Rgb{190, 190, 190}), 1000U);
  EXPECT_EQ(pixels_of(image, label_colour("graspable")), 0U);
}

TEST(ReportPlots, ParetoMarkersPerRowAndPairwiseProjections) {
  ParetoFront front = parse_pareto_csv("order,difficulty,efficiency\n\"a b\",0.1,0.9\nb a,0.2,0.5\n", "p.csv");
  EXPECT_EQ(front.orders[0], "a b");
  auto plots = pareto_svgs(front, std::vector<double>{0.1, 0.9});
  ASSERT_EQ(plots.size(), 1U);
  EXPECT_EQ(std::count(plots[0].begin(), plots[0].end(), '\n') > 0, true);
  auto markers = [](const std::string& svg) {
    std::size_t n = 0;
    for (std::size_t at = svg.find("class=\"marker\""); at != std::string::npos; at = svg.find("class=\"marker\"", at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(markers(plots[0]), 2U);
  EXPECT_THAT(plots[0], ::testing::HasSubstr("class=\"chosen\""));
  // Three objectives: three projections, each with every row.
  front = parse_pareto_csv("order,difficulty,efficiency,uncertainty\nx,1,2,3\ny,3,2,1\nz,2,2,2\n", "p.csv");
  plots = pareto_svgs(front, std::nullopt);
  ASSERT_EQ(plots.size(), 3U);
  for (const auto& plot : plots) EXPECT_EQ(markers(plot), 3U);
  EXPECT_THROW(parse_pareto_csv("difficulty\n", "p.csv"), asmplan::InputError);
  EXPECT_THROW(parse_pareto_csv("order,d\nx,1,2\n", "p.csv"), asmplan::InputError);
}

TEST(ReportPlots, RateBarsOnePerRowHeightByRate) {
  RateComparison comparison;
  comparison.compared = "algorithm";
  comparison.names = {"nsga3", "mopso"};
  comparison.rates = {1.0, 0.25};
  comparison.trials = {20, 20};
  const std::string svg = rate_bars_svg(comparison);
  std::size_t bars = 0;
  for (std::size_t at = svg.find("<rect class=\"bar\""); at != std::string::npos; at = svg.find("<rect class=\"bar\"", at + 1)) ++bars;
  EXPECT_EQ(bars, 2U);
  // The 260-unit axis: 100 % fills it from y = 22, 25 % is 65 units high from y = 22 + 195.
  EXPECT_THAT(svg, ::testing::HasSubstr("y=\"22\" width=\"44\" height=\"260\""));
  EXPECT_THAT(svg, ::testing::HasSubstr("y=\"217\" width=\"44\" height=\"65\""));
  EXPECT_THAT(svg, ::testing::HasSubstr("<title>mopso: 25 % of 20 trials</title>"));
  EXPECT_THROW((void)parse_comparison(nlohmann::json::parse(R"({"rows": [{"name": "a", "available_rate": 0.5}]})"), "c.json"),
               InputError);
}

TEST(ReportPlots, PlannerBarsThreePanelsWithTheUsSpread) {
  PlannerComparison comparison;
  comparison.rows = {{"concerrt", 0.5, 20, 0.25, std::make_pair(0.5, 0.25)},
                     {"rrt", 1.0, 20, 0.0, std::make_pair(1.0, 0.0)},
                     {"cerrt", 0.0, 20, std::nullopt, std::nullopt}};  // nothing solved: no share, no US
  const std::string svg = planner_bars_svg(comparison);
  EXPECT_THAT(svg, ::testing::StartsWith("<svg class=\"planner-plot\""));
  std::size_t bars = 0, errors = 0;
  for (std::size_t at = svg.find("<rect class=\"bar\""); at != std::string::npos; at = svg.find("<rect class=\"bar\"", at + 1)) ++bars;
  for (std::size_t at = svg.find("<line class=\"error-bar\""); at != std::string::npos; at = svg.find("<line class=\"error-bar\"", at + 1))
    ++errors;
  EXPECT_EQ(bars, 3U + 2U + 2U);  // every rate; the two shares and scores there are
  EXPECT_EQ(errors, 1U);          // only concerrt's sd is not 0
  // Panels of 3 bars are 48 + (3 x 66 + 22) + 12 = 280 units wide; the US panel's frame starts at
  // 2 x 280 + 48 = 608, its first bar 22 later. Axis 0..1 (max(1, 0.5 + 0.25)) over 260 units from
  // y = 22: US 0.5 is 130 high from y = 152, its +- 0.25 runs from y = 217 to y = 87 at the bar's middle.
  EXPECT_THAT(svg, ::testing::HasSubstr("x=\"630\" y=\"152\" width=\"44\" height=\"130\""));
  EXPECT_THAT(svg, ::testing::HasSubstr("x1=\"652\" y1=\"217\" x2=\"652\" y2=\"87\""));
  // The contact panel (frame at 280 + 48): concerrt's 25 % is 65 high from y = 217.
  EXPECT_THAT(svg, ::testing::HasSubstr("x=\"350\" y=\"217\" width=\"44\" height=\"65\""));
  // cerrt's US: a dash above the axis at its bar's middle, 2 x 66 further.
  EXPECT_THAT(svg, ::testing::HasSubstr("<text x=\"784\" y=\"278\" font-size=\"11\" text-anchor=\"middle\">-</text>"));
  // A spread above 1 raises the US axis: 1.5 + 0.5 tops it, so 1.5 is three quarters of 260.
  comparison.rows = {{"x", 1.0, 4, 0.5, std::make_pair(1.5, 0.5)}};
  EXPECT_THAT(planner_bars_svg(comparison), ::testing::HasSubstr("y=\"87\" width=\"44\" height=\"195\""));
  const auto bad = nlohmann::json::parse(R"({"rows": [{"planner": "rrt", "available_rate": 1, "trials": 4, "us": {"mean": 1, "std": -1}}]})");
  EXPECT_THROW((void)parse_planner_comparison(bad, "p.json"), InputError);
}

TEST(ReportPlots, PartGraphAndHeatMap) {
  const TwoBoxes t;
  const std::string graph = part_graph_svg(t.relations);
  EXPECT_THAT(graph, ::testing::StartsWith("<svg"));
  EXPECT_THAT(graph, ::testing::HasSubstr("plate"));
  EXPECT_THAT(graph, ::testing::HasSubstr("plane 0/0"));
  EXPECT_THAT(graph, ::testing::HasSubstr(hex(category_colour(relations::Category::plane))));
  const std::string heat = heat_map_svg(t.relations.doc, t.relations.parts, 12, "#d62728");
  std::size_t cells = 0;
  for (std::size_t at = heat.find("<rect"); at != std::string::npos; at = heat.find("<rect", at + 1)) ++cells;
  EXPECT_EQ(cells, 4U);
  EXPECT_THAT(heat, ::testing::HasSubstr("fill-opacity=\"0.417\""));  // 5 / 12
}

TEST(ReportPage, Base64KnownAnswers) {
  // RFC 4648 section 10 test vectors.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace asmplan::report
