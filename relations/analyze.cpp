#include "relations/analyze.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "geometry/errors.hpp"
#include "geometry/json_fields.hpp"
#include "relations/classification.hpp"
#include "relations/contacts.hpp"
#include "relations/kinematics.hpp"
#include "relations/removal.hpp"

namespace asmplan::relations {

namespace {

using geometry::shortest;

// SPEC 3.3: the uniform part of the removal candidates has at least 200 directions.
constexpr std::size_t kMinSphereDirections = 200;

void validate(const geometry::Assembly& assembly, const AnalysisOptions& options) {
  if (options.tolerance && !(std::isfinite(*options.tolerance) && *options.tolerance > 0.0))
    throw InputError("tolerance must be a positive number of mm, not " + shortest(*options.tolerance));
  if (options.sphere_directions < kMinSphereDirections)
    throw InputError("sphere_directions must be at least " + std::to_string(kMinSphereDirections) + " (SPEC 3.3), not " +
                     std::to_string(options.sphere_directions));
  if (assembly.parts.empty()) throw InputError(assembly.source + ": the assembly has no parts");
}

/// Wall-clock time of a stage, reported through the progress callback.
class StageClock {
 public:
  explicit StageClock(const ProgressFn& progress) : progress_(progress) {}
  void done(std::string_view stage, const std::string& summary) {
    const auto now = std::chrono::steady_clock::now();
    if (progress_) progress_(stage, summary, std::chrono::duration<double>(now - start_).count());
    start_ = now;
  }

 private:
  const ProgressFn& progress_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::vector<PartInfo> part_infos(const geometry::Assembly& assembly) {
  std::vector<PartInfo> parts;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    const geometry::Part& p = assembly.parts[i];
    parts.push_back({static_cast<int>(i), p.name, geometry::to_string(p.label), p.is_base, p.mass.center_of_mass,
                     p.mass.volume});
  }
  return parts;
}

/// One direction of a pair's contact: category, frame, the 12-motion test and both DoCs.
Contact analyse_contact(const geometry::Assembly& assembly, const PairContact& pair, const AnalysisOptions& options,
                        double parallel_angle_deg) {
  const geometry::Part& reference = assembly.parts[static_cast<std::size_t>(pair.reference)];
  const geometry::Part& moving = assembly.parts[static_cast<std::size_t>(pair.moving)];
  Contact c;
  c.reference = pair.reference;
  c.moving = pair.moving;
  c.category = classify(pair, geometry::is_threaded(reference.label) || geometry::is_threaded(moving.label),
                        parallel_angle_deg);
  // An interfering pair without touching faces (SPEC 3: it stays in the contact graph): nothing the
  // table names, so `other` with the kinematic DoC of no patches, 0.
  if (c.category == Category::none) c.category = Category::other;
  c.interference_depth = pair.interference_depth;
  c.frame = options.world_frame ? world_frame(moving.mass.center_of_mass) : contact_frame(pair, parallel_angle_deg);
  c.free_motion = free_elementary_motions(pair.patches, c.frame);
  c.doc_kinematic = kinematic_doc(c.free_motion);
  c.doc_table = table_doc_of(pair, c.category, c.free_motion);
  for (const Patch& p : pair.patches) c.area += p.area;
  c.patches = pair.patches;
  return c;
}

/// The one eps of the assembly (SPEC 3) and how it was set.
ToleranceDerivation tolerance_of(const geometry::Assembly& assembly, const AnalysisOptions& options, double& eps) {
  if (options.tolerance) {
    eps = *options.tolerance;
    return {"option", 0.0, 0.0};
  }
  eps = default_tolerance(assembly);
  return {"default", kDefaultToleranceFraction, assembly_bounds(assembly).diagonal().norm()};
}

void fill_contact_matrices(RelationSet& rs) {
  const auto n = static_cast<Eigen::Index>(rs.parts.size());
  rs.contact = IntMatrix::Zero(n, n);
  rs.doc_table = IntMatrix::Zero(n, n);
  rs.doc_kinematic = IntMatrix::Zero(n, n);
  for (IntMatrix& m : rs.free_motion) m = IntMatrix::Ones(n, n);
  for (const Contact& c : rs.contacts) {
    rs.contact(c.reference, c.moving) = 1;
    rs.doc_table(c.reference, c.moving) = c.doc_table;
    rs.doc_kinematic(c.reference, c.moving) = c.doc_kinematic;
    for (std::size_t j = 0; j < 12; ++j) rs.free_motion[j](c.reference, c.moving) = c.free_motion[j] ? 1 : 0;
  }
  rs.doc = rs.method == DocMethod::table ? rs.doc_table : rs.doc_kinematic;
}

void add_part_findings(RelationSet& rs) {
  const std::size_t n = rs.parts.size();
  if (n == 1) {
    rs.findings.push_back({"single_part", "the assembly has one part ('" + rs.parts[0].name +
                                              "'): no contacts, nothing to constrain or sequence"});
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (rs.contact.row(static_cast<Eigen::Index>(i)).any()) continue;
    rs.findings.push_back({"isolated", "part '" + rs.parts[i].name + "' touches no other part (within tolerance)"});
  }
}

std::string count_text(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

}  // namespace

RelationSet analyze(const geometry::Assembly& assembly, const AnalysisOptions& options, const ProgressFn& progress) {
  validate(assembly, options);
  StageClock clock(progress);
  RelationSet rs;
  rs.unit = "mm";
  rs.method = options.method;
  rs.frame = options.world_frame ? "world" : "contact";
  rs.parts = part_infos(assembly);

  rs.tolerance_derivation = tolerance_of(assembly, options, rs.tolerance);
  ContactOptions contact_options;
  contact_options.tolerance = rs.tolerance;
  ContactResult found = find_contacts(assembly, contact_options);
  rs.findings = found.findings;
  clock.done("contacts", count_text(found.pairs.size(), "pair") + " in contact, " +
                             count_text(found.findings.size(), "finding"));

  // Both directions of every pair: (i, k) as found and (k, i) reversed (SPEC 3.1 indexing).
  std::vector<PairContact> ordered;
  ordered.reserve(2 * found.pairs.size());
  for (const PairContact& p : found.pairs) {
    ordered.push_back(p);
    ordered.push_back(reversed(p));
  }
  rs.contacts.resize(ordered.size());
  tbb::parallel_for(std::size_t{0}, ordered.size(), [&](std::size_t j) {
    rs.contacts[j] = analyse_contact(assembly, ordered[j], options, contact_options.parallel_angle_deg);
  });
  std::sort(rs.contacts.begin(), rs.contacts.end(), [](const Contact& a, const Contact& b) {
    return std::tie(a.reference, a.moving) < std::tie(b.reference, b.moving);
  });
  fill_contact_matrices(rs);
  clock.done("classification", count_text(rs.contacts.size(), "ordered contact") + " classified, frames and 12-motion test");

  RemovalOptions removal_options;
  removal_options.tolerance = rs.tolerance;
  removal_options.sphere_directions = options.sphere_directions;
  rs.removal = removal_directions(assembly, rs.contacts, removal_options);
  rs.free = free_matrix(rs.removal);
  std::size_t directions = 0;
  for (const Removal& r : rs.removal) directions += r.directions.size();
  const auto blocked = static_cast<std::size_t>(rs.free.size() - rs.free.sum());
  clock.done("removal", count_text(directions, "candidate direction") + " over " +
                            count_text(rs.removal.size(), "part") + ", " + count_text(blocked, "ordered pair") +
                            " with X^cf = 0");

  add_part_findings(rs);
  return rs;
}

}  // namespace asmplan::relations
