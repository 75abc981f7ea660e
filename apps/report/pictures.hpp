#pragma once
/// The report's ray-traced pictures (issue 11) over geometry/render.hpp: the assembly with its
/// contact patches coloured by SPEC 3.2 category, the exploded view along the removal directions,
/// and one picture per plan step (earlier parts grey, the new part coloured, its insertion
/// direction as an arrow).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"
#include "geometry/render.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::report {

/// One picture of the page: an id for the page and the self-test, a caption, PNG bytes.
struct Picture {
  std::string id, caption;
  int width = 0, height = 0;
  std::string png;
};

/// Picture sizes in pixels: overview pictures (assembly, exploded) and per-step pictures.
struct PictureSizes {
  int overview_width = 720, overview_height = 480;
  int step_width = 360, step_height = 270;
};

/// The direction (from the target towards the eye) every picture and plot of the report is seen from.
Eigen::Vector3d view_direction();

/// Colour of each SPEC 3.2 contact category in pictures, plots and the legend.
geometry::Rgb category_colour(relations::Category category);
/// Colour of each SPEC 2 task label (part colour in pictures, node colour in the part graph).
geometry::Rgb label_colour(const std::string& label);
/// "#rrggbb".
std::string hex(geometry::Rgb colour);

/** The removal direction drawn for each part of `relations` (index order): the plan step's
 *  insertion negated when `plan` gives one, else the part's first removal direction free with
 *  respect to every other part, else away from the assembly's centre of mass; zero for the base. */
std::vector<Eigen::Vector3d> removal_directions(const relations::RelationSet& relations, const nlohmann::json* plan);

/** All pictures for the assembly (parts matched to `relations` by name): `assembly` and
 *  `exploded` with patches coloured by category; with a plan, `step-1` ... `step-N` in plan order.
 *  @pre every part of relations is in the assembly (read_report_inputs checks it). */
std::vector<Picture> render_pictures(const geometry::Assembly& assembly, const relations::RelationSet& relations,
                                     const nlohmann::json* plan, const PictureSizes& sizes = {});

}  // namespace asmplan::report
