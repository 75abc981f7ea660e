// Ray throughput of RayScene (Embree 3) against CGAL's AABB_tree on the same rays and mesh:
// the removal-direction sweep's workload (SPEC 3.3) and random rays. Results and the machine
// are recorded in docs/performance.md (rays).
//
// Mesh: a bumpy sphere of radius ~50 mm with 99,904 triangles. Ray sets (100,100 rays each):
//   sweep:  from every vertex of a 2,002-vertex sphere (radius 15 mm, 0.5 mm off the reference)
//           along 50 Fibonacci-sphere directions, t in [1e-3, 150] mm: the sweep's segments;
//   random: origins uniform in 1.5x the reference's box, uniform directions, t in [0, inf).
// Embree answers through RayScene (batched = ray streams, single = one call per ray); CGAL
// (Epick) through AABB_tree<AABB_triangle_primitive> over a triangle soup: do_intersect with a
// Segment_3 or Ray_3 for any-hit, first_intersection(Ray_3) for the closest hit.
//
// chainsaw: the real removal-sweep rays of the generated 14-part chainsaw
// (${ASMPLAN_BINARY_DIR}/datasets/chainsaw/assembly.json). For every ordered pair (reference i,
// moving k != i) and each of 64 directions (the 6 axes + 58 Fibonacci-sphere directions) whose
// swept box of k reaches i's box (the removal code's test, without tolerance), one ray per vertex of
// k along d, t in [1e-3, L] mm with L the travel that clears i's box. Per reference part one
// RayScene and one AABB_tree (built once, untimed) answer exactly that part's rays.
//
// The program checks what docs/performance.md claims and exits 1 when a check fails: both libraries
// give the same hit counts on the sphere's sets (any hit, closest hit), the chainsaw counts differ
// only by grazing rays, and Embree's batched queries are at least kMinSpeedup times CGAL's rate.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <random>
#include <variant>
#include <vector>

#include "bench_run.hpp"
#include "geometry/assembly.hpp"
#include "geometry/box_sweep.hpp"
#include "geometry/load.hpp"
#include "geometry/mesh.hpp"
#include "geometry/ray_scene.hpp"

namespace {

using asmplan::geometry::Mesh;
using asmplan::geometry::Ray;
using asmplan::geometry::RayHit;
using asmplan::geometry::RayScene;
using asmplan::geometry::clearing_length;
using asmplan::geometry::sweep_misses_box;
using Eigen::Vector3d;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// Closed UV sphere with poles, outward winding; radius modulated by a bump field.
Mesh uv_sphere(const Vector3d& centre, double radius, int rings, int segments, double bump) {
  Mesh m;
  const auto point = [&](double theta, double phi) -> Vector3d {
    const double r = radius * (1.0 + bump * std::sin(5.0 * theta) * std::cos(7.0 * phi));
    return centre +
           r * Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  m.vertices.push_back(point(0.0, 0.0));
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      m.vertices.push_back(point(std::numbers::pi * i / rings, 2.0 * std::numbers::pi * j / segments));
    }
  }
  m.vertices.push_back(point(std::numbers::pi, 0.0));
  const int south = static_cast<int>(m.vertices.size()) - 1;
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    m.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  return m;
}

std::vector<Vector3d> fibonacci_directions(int count) {
  std::vector<Vector3d> directions;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return directions;
}

// One ray set with the same rays prepared for CGAL (computed once, outside the timings).
struct RaySet {
  std::vector<Ray> rays;
  std::vector<std::variant<K::Segment_3, K::Ray_3>> cgal_any;  // [t_near, t_far]
  std::vector<K::Ray_3> cgal_first;                            // from t_near on
};

struct Fixture {
  Mesh reference = uv_sphere(Vector3d::Zero(), 50.0, 224, 224, 0.1);
  Mesh moving = uv_sphere(Vector3d(50.0 * 1.1 + 15.0 + 0.5, 0.0, 0.0), 15.0, 41, 50, 0.0);
  Triangles soup;
  RaySet sweep, random;
  RayScene scene{reference};
  Tree tree;

  Fixture() {
    for (std::size_t t = 0; t < reference.triangles.size(); ++t) {
      const auto p = [&](int c) {
        const Vector3d v = reference.corner(t, c);
        return K::Point_3(v.x(), v.y(), v.z());
      };
      soup.emplace_back(p(0), p(1), p(2));
    }
    tree.insert(soup.begin(), soup.end());
    tree.build();

    for (const Vector3d& d : fibonacci_directions(50)) {
      for (const Vector3d& v : moving.vertices) sweep.rays.push_back({v, d, 1e-3, 150.0});
    }
    std::mt19937_64 rng(42);
    const Eigen::AlignedBox3d box = asmplan::geometry::bounding_box(reference);
    std::uniform_real_distribution<double> unit(-0.75, 0.75);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (std::size_t i = 0; i < sweep.rays.size(); ++i) {
      const Vector3d o = box.center() + box.sizes().cwiseProduct(Vector3d(unit(rng), unit(rng), unit(rng)));
      random.rays.push_back({o, Vector3d(normal(rng), normal(rng), normal(rng)).normalized()});
    }
    for (RaySet* set : {&sweep, &random}) {
      for (const Ray& r : set->rays) {
        const Vector3d s = r.origin + r.t_near * r.direction;
        const K::Point_3 start(s.x(), s.y(), s.z());
        const K::Vector_3 direction(r.direction.x(), r.direction.y(), r.direction.z());
        set->cgal_first.emplace_back(start, direction);
        if (std::isfinite(r.t_far)) {
          const Vector3d e = r.origin + r.t_far * r.direction;
          set->cgal_any.emplace_back(K::Segment_3(start, K::Point_3(e.x(), e.y(), e.z())));
        } else {
          set->cgal_any.emplace_back(K::Ray_3(start, direction));
        }
      }
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

enum class Set { sweep, random };
const RaySet& rays_of(Set set) { return set == Set::sweep ? fixture().sweep : fixture().random; }

void report(benchmark::State& state, std::size_t rays, std::size_t hits) {
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["hits"] = static_cast<double>(hits);
}

/// Times passes over `queries`, one query at a time; the sum of `count(query)` (a hit: 1) over a pass.
template <typename Queries, typename Count>
std::size_t timed_sum(benchmark::State& state, const Queries& queries, Count count) {
  std::size_t total = 0;
  for (auto _ : state) {
    total = 0;
    for (const auto& query : queries) total += count(query);
    benchmark::DoNotOptimize(total);
  }
  return total;
}

// ---- Embree through RayScene ------------------------------------------------------------------

void embree_any_hits_batched(benchmark::State& state, Set set) {
  const auto& rays = rays_of(set).rays;
  std::vector<std::uint8_t> out(rays.size());
  for (auto _ : state) {
    fixture().scene.any_hits(rays, out);
    benchmark::DoNotOptimize(out.data());
  }
  report(state, rays.size(), static_cast<std::size_t>(std::count(out.begin(), out.end(), 1)));
}

void embree_any_hit_single(benchmark::State& state, Set set) {
  const auto& rays = rays_of(set).rays;
  report(state, rays.size(), timed_sum(state, rays, [](const Ray& r) { return fixture().scene.any_hit(r); }));
}

void embree_closest_hits_batched(benchmark::State& state, Set set) {
  const auto& rays = rays_of(set).rays;
  std::vector<RayHit> out(rays.size());
  for (auto _ : state) {
    fixture().scene.closest_hits(rays, out);
    benchmark::DoNotOptimize(out.data());
  }
  report(
      state, rays.size(),
      static_cast<std::size_t>(std::count_if(out.begin(), out.end(), [](const RayHit& h) { return h.hit; })));
}

void embree_closest_hit_single(benchmark::State& state, Set set) {
  const auto& rays = rays_of(set).rays;
  report(state, rays.size(), timed_sum(state, rays, [](const Ray& r) { return fixture().scene.closest_hit(r).hit; }));
}

// Batched any-hit over both cores (TBB), chunks of 1024 rays.
void embree_any_hits_parallel(benchmark::State& state, Set set) {
  const auto& rays = rays_of(set).rays;
  std::vector<std::uint8_t> out(rays.size());
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024), [&](const auto& range) {
      const auto count = range.end() - range.begin();
      fixture().scene.any_hits(std::span(rays).subspan(range.begin(), count),
                               std::span(out).subspan(range.begin(), count));
    });
    benchmark::DoNotOptimize(out.data());
  }
  report(state, rays.size(), static_cast<std::size_t>(std::count(out.begin(), out.end(), 1)));
}

// ---- CGAL AABB_tree ---------------------------------------------------------------------------

bool cgal_any(const std::variant<K::Segment_3, K::Ray_3>& query) {
  return std::visit([](const auto& q) { return fixture().tree.do_intersect(q); }, query);
}

void cgal_do_intersect(benchmark::State& state, Set set) {
  const auto& queries = rays_of(set).cgal_any;
  report(state, queries.size(), timed_sum(state, queries, cgal_any));
}

// first_intersection takes rays only; a hit beyond t_far is a miss for the segment.
void cgal_first_intersection(benchmark::State& state, Set set) {
  const RaySet& s = rays_of(set);
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (std::size_t i = 0; i < s.rays.size(); ++i) {
      const auto hit = fixture().tree.first_intersection(s.cgal_first[i]);
      if (!hit) continue;
      const auto* point = boost::get<K::Point_3>(&hit->first);
      const double reach = (s.rays[i].t_far - s.rays[i].t_near) * s.rays[i].direction.norm();
      if (point == nullptr || std::sqrt(CGAL::squared_distance(*point, s.cgal_first[i].source())) <= reach)
        ++hits;
    }
    benchmark::DoNotOptimize(hits);
  }
  report(state, s.rays.size(), hits);
}

void cgal_do_intersect_parallel(benchmark::State& state, Set set) {
  const auto& queries = rays_of(set).cgal_any;
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, queries.size(), 1024), std::size_t{0},
        [&](const auto& range, std::size_t count) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) count += cgal_any(queries[i]) ? 1 : 0;
          return count;
        },
        std::plus<>());
    benchmark::DoNotOptimize(hits);
  }
  report(state, queries.size(), hits);
}

// ---- Acceleration structure build -------------------------------------------------------------

void embree_build(benchmark::State& state) {
  const Mesh& mesh = fixture().reference;
  for (auto _ : state) {
    RayScene scene(mesh);
    benchmark::DoNotOptimize(scene.geometry_count());
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}

void cgal_build(benchmark::State& state) {
  const Triangles& soup = fixture().soup;
  for (auto _ : state) {
    Tree tree(soup.begin(), soup.end());
    tree.build();
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["triangles"] = static_cast<double>(soup.size());
}

// ---- Real sweep rays of the generated chainsaw ------------------------------------------------

// The rays against one reference part, its scene and tree, and both libraries' hit counts
// (computed once untimed; each benchmark checks its own count against the other library's).
struct ReferenceRays {
  std::vector<Ray> rays;
  std::vector<K::Segment_3> segments;
  Triangles soup;
  std::unique_ptr<RayScene> scene;
  std::unique_ptr<Tree> tree;
};

struct Chainsaw {
  std::vector<ReferenceRays> references;
  std::size_t rays = 0, pairs = 0, embree_hits = 0, cgal_hits = 0;
  // Rays the two answer differently: grazing ones (CGAL's answer flips when the segment moves by
  // kGraze) and the rest, which must stay a handful.
  std::size_t differ_grazing = 0, differ_other = 0;
  static constexpr double kGraze = 1e-3;  // mm: t_near, the removal code's contact scale

  Chainsaw() {
    const asmplan::geometry::Assembly assembly =
        asmplan::geometry::load_assembly(std::string(ASMPLAN_BINARY_DIR) + "/datasets/chainsaw/assembly.json");
    std::vector<Vector3d> directions = {Vector3d::UnitX(),  Vector3d::UnitY(),  Vector3d::UnitZ(),
                                        -Vector3d::UnitX(), -Vector3d::UnitY(), -Vector3d::UnitZ()};
    for (const Vector3d& d : fibonacci_directions(58)) directions.push_back(d);
    const auto& parts = assembly.parts;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      ReferenceRays ref;
      const Eigen::AlignedBox3d ref_box = asmplan::geometry::bounding_box(parts[i].mesh);
      for (std::size_t k = 0; k < parts.size(); ++k) {
        if (k == i) continue;
        const Eigen::AlignedBox3d moving_box = asmplan::geometry::bounding_box(parts[k].mesh);
        bool reached = false;
        for (const Vector3d& d : directions) {
          const double length = clearing_length(ref_box, moving_box, d);
          if (length <= 1e-3 || sweep_misses_box(ref_box, moving_box, d, length)) continue;
          reached = true;
          for (const Vector3d& v : parts[k].mesh.vertices) ref.rays.push_back({v, d, 1e-3, length});
        }
        pairs += reached ? 1 : 0;
      }
      if (ref.rays.empty()) continue;
      for (const Ray& r : ref.rays) {
        const Vector3d s = r.origin + r.t_near * r.direction, e = r.origin + r.t_far * r.direction;
        ref.segments.emplace_back(K::Point_3(s.x(), s.y(), s.z()), K::Point_3(e.x(), e.y(), e.z()));
      }
      const asmplan::geometry::Mesh& mesh = parts[i].mesh;
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto p = [&](int c) {
          const Vector3d v = mesh.corner(t, c);
          return K::Point_3(v.x(), v.y(), v.z());
        };
        ref.soup.emplace_back(p(0), p(1), p(2));
      }
      ref.scene = std::make_unique<RayScene>(mesh);
      ref.tree = std::make_unique<Tree>(ref.soup.begin(), ref.soup.end());
      ref.tree->build();
      rays += ref.rays.size();
      references.push_back(std::move(ref));
    }
    embree_hits = count_embree();
    cgal_hits = count_cgal();
    classify_differences();
  }

  // Is CGAL's answer for `r` unstable under moving the segment by kGraze (four sideways offsets,
  // both ends in and out)?  Such a ray grazes a face, an edge or ends on a surface: float and
  // exact predicates may decide it either way (geometry/ray_scene.hpp).
  static bool grazing(const Tree& tree, const Ray& r, bool answer) {
    const Vector3d d = r.direction.normalized();
    const Vector3d u = d.unitOrthogonal(), w = d.cross(u);
    const double len = r.direction.norm();
    const auto hits = [&](const Vector3d& shift, double t0, double t1) {
      const Vector3d s = r.origin + shift + t0 * r.direction, e = r.origin + shift + t1 * r.direction;
      return tree.do_intersect(K::Segment_3(K::Point_3(s.x(), s.y(), s.z()), K::Point_3(e.x(), e.y(), e.z())));
    };
    const double g = kGraze / len;
    for (const Vector3d& shift : std::array<Vector3d, 4>{u, -u, w, -w})
      if (hits(kGraze * shift, r.t_near, r.t_far) != answer) return true;
    return hits(Vector3d::Zero(), r.t_near + g, r.t_far - g) != answer ||
           hits(Vector3d::Zero(), std::max(0.0, r.t_near - g), r.t_far + g) != answer;
  }

  void classify_differences() {
    std::vector<std::uint8_t> out;
    for (const ReferenceRays& ref : references) {
      out.resize(ref.rays.size());
      ref.scene->any_hits(ref.rays, out);
      for (std::size_t j = 0; j < ref.rays.size(); ++j) {
        const bool cgal = ref.tree->do_intersect(ref.segments[j]);
        if (cgal == (out[j] != 0)) continue;
        (grazing(*ref.tree, ref.rays[j], cgal) ? differ_grazing : differ_other) += 1;
      }
    }
  }

  [[nodiscard]] std::size_t count_embree() const {
    std::size_t hits = 0;
    std::vector<std::uint8_t> out;
    for (const ReferenceRays& ref : references) {
      out.resize(ref.rays.size());
      ref.scene->any_hits(ref.rays, out);
      hits += static_cast<std::size_t>(std::count(out.begin(), out.end(), 1));
    }
    return hits;
  }

  [[nodiscard]] std::size_t count_cgal() const {
    std::size_t hits = 0;
    for (const ReferenceRays& ref : references)
      for (const K::Segment_3& q : ref.segments) hits += ref.tree->do_intersect(q) ? 1 : 0;
    return hits;
  }
};

Chainsaw& chainsaw() {
  static Chainsaw c;
  return c;
}

// Grazing rays may be decided differently in float (Embree) and double (CGAL); more than this
// many other differences means the two are not answering the same queries.
constexpr std::size_t kHitTolerance = 16;

bool chainsaw_check(benchmark::State& state, std::size_t measured_hits) {
  const Chainsaw& c = chainsaw();
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(c.rays), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rays"] = static_cast<double>(c.rays);
  state.counters["pairs"] = static_cast<double>(c.pairs);
  state.counters["hits_embree"] = static_cast<double>(c.embree_hits);
  state.counters["hits_cgal"] = static_cast<double>(c.cgal_hits);
  state.counters["hits"] = static_cast<double>(measured_hits);
  state.counters["differ_grazing"] = static_cast<double>(c.differ_grazing);
  state.counters["differ_other"] = static_cast<double>(c.differ_other);
  const auto diff = [](std::size_t a, std::size_t b) { return a > b ? a - b : b - a; };
  // The counts may differ by the grazing rays (either way) plus a handful.
  const std::size_t allowed = c.differ_grazing + kHitTolerance;
  if (c.differ_other > kHitTolerance || diff(c.embree_hits, c.cgal_hits) > allowed ||
      std::min(diff(measured_hits, c.embree_hits), diff(measured_hits, c.cgal_hits)) != 0) {
    state.SkipWithError(("hit counts differ: Embree " + std::to_string(c.embree_hits) + ", CGAL " +
                         std::to_string(c.cgal_hits) + ", this run " + std::to_string(measured_hits) +
                         ", differing non-grazing rays " + std::to_string(c.differ_other))
                            .c_str());
    return false;
  }
  return true;
}

void embree_any_hits_batched_chainsaw(benchmark::State& state) {
  const Chainsaw& c = chainsaw();
  std::vector<std::vector<std::uint8_t>> out;
  for (const ReferenceRays& ref : c.references) out.emplace_back(ref.rays.size());
  for (auto _ : state) {
    for (std::size_t r = 0; r < c.references.size(); ++r) {
      c.references[r].scene->any_hits(c.references[r].rays, out[r]);
      benchmark::DoNotOptimize(out[r].data());
    }
  }
  std::size_t hits = 0;
  for (const auto& o : out) hits += static_cast<std::size_t>(std::count(o.begin(), o.end(), 1));
  chainsaw_check(state, hits);
}

void embree_any_hit_single_chainsaw(benchmark::State& state) {
  chainsaw_check(state, timed_sum(state, chainsaw().references, [](const ReferenceRays& ref) {
    return static_cast<std::size_t>(std::count_if(ref.rays.begin(), ref.rays.end(), [&ref](const Ray& r) { return ref.scene->any_hit(r); }));
  }));
}

void cgal_do_intersect_chainsaw(benchmark::State& state) {
  chainsaw_check(state, timed_sum(state, chainsaw().references, [](const ReferenceRays& ref) {
    return static_cast<std::size_t>(std::count_if(ref.segments.begin(), ref.segments.end(),
                                                  [&ref](const K::Segment_3& q) { return ref.tree->do_intersect(q); }));
  }));
}

BENCHMARK_CAPTURE(embree_any_hits_batched, sweep, Set::sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_any_hit_single, sweep, Set::sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_do_intersect, sweep, Set::sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_closest_hits_batched, sweep, Set::sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_closest_hit_single, sweep, Set::sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_first_intersection, sweep, Set::sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_any_hits_batched, random, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_any_hit_single, random, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_do_intersect, random, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_closest_hits_batched, random, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_closest_hit_single, random, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_first_intersection, random, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embree_any_hits_parallel, sweep, Set::sweep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(cgal_do_intersect_parallel, sweep, Set::sweep)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(embree_build)->Unit(benchmark::kMillisecond);
BENCHMARK(cgal_build)->Unit(benchmark::kMillisecond);
BENCHMARK(embree_any_hits_batched_chainsaw)->Unit(benchmark::kMillisecond);
BENCHMARK(embree_any_hit_single_chainsaw)->Unit(benchmark::kMillisecond);
BENCHMARK(cgal_do_intersect_chainsaw)->Unit(benchmark::kMillisecond);

// ---- Checks of the claims, after every benchmark ---------------------------------------------

// Embree's batched queries against CGAL on the same rays: docs/performance.md measures 5-13x, so
// a rate below 2x means something regressed (and is no noise, both running on the same core).
constexpr double kMinSpeedup = 2.0;

/// The console output plus what the checks need: per benchmark its counters and whether it failed.
class CheckingReporter : public benchmark::ConsoleReporter {
 public:
  CheckingReporter() : benchmark::ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& run : reports) {
      if (run.run_type != Run::RT_Iteration) continue;
      if (run.error_occurred) failures_.push_back(run.benchmark_name() + ": " + run.error_message);
      counters_[run.benchmark_name()] = run.counters;
    }
    benchmark::ConsoleReporter::ReportRuns(reports);
  }

  /// counter of benchmark `name`, or NaN when it did not run (filtered out).
  [[nodiscard]] double counter(const std::string& name, const std::string& key) const {
    const auto it = counters_.find(name);
    if (it == counters_.end() || !it->second.contains(key)) return std::numeric_limits<double>::quiet_NaN();
    return it->second.at(key).value;
  }

  /// Every benchmark of `names` that ran reports the same "hits".
  void expect_same_hits(const std::vector<std::string>& names) {
    double first = std::numeric_limits<double>::quiet_NaN();
    for (const auto& name : names) {
      const double hits = counter(name, "hits");
      if (std::isnan(hits)) continue;
      if (std::isnan(first)) first = hits;
      else if (hits != first) failures_.push_back(name + ": " + std::to_string(hits) + " hits, " + names.front() + " family " + std::to_string(first));
    }
  }

  /// rays_per_s of `fast` >= kMinSpeedup x that of `slow`, when both ran.
  void expect_speedup(const std::string& fast, const std::string& slow) {
    const double a = counter(fast, "rays_per_s"), b = counter(slow, "rays_per_s");
    if (std::isnan(a) || std::isnan(b)) return;
    std::printf("%s / %s: %.1fx (check >= %.0fx)\n", fast.c_str(), slow.c_str(), a / b, kMinSpeedup);
    if (a < kMinSpeedup * b) failures_.push_back(fast + " is only " + std::to_string(a / b) + "x " + slow);
  }

  [[nodiscard]] const std::vector<std::string>& failures() const { return failures_; }

 private:
  std::map<std::string, benchmark::UserCounters> counters_;
  std::vector<std::string> failures_;
};

}  // namespace

int main(int argc, char** argv) {
  CheckingReporter reporter;
  if (!asmplan::bench::run_benchmarks(argc, argv, &reporter)) return 1;
  for (const char* set : {"sweep", "random"}) {
    const std::string s = set;
    reporter.expect_same_hits({"embree_any_hits_batched/" + s, "embree_any_hit_single/" + s, "cgal_do_intersect/" + s,
                               "embree_any_hits_parallel/" + s, "cgal_do_intersect_parallel/" + s});
    reporter.expect_same_hits({"embree_closest_hits_batched/" + s, "embree_closest_hit_single/" + s, "cgal_first_intersection/" + s});
    reporter.expect_speedup("embree_any_hits_batched/" + s, "cgal_do_intersect/" + s);
    reporter.expect_speedup("embree_closest_hits_batched/" + s, "cgal_first_intersection/" + s);
  }
  reporter.expect_speedup("embree_any_hits_batched_chainsaw", "cgal_do_intersect_chainsaw");
  for (const auto& failure : reporter.failures()) std::fprintf(stderr, "bench_rays: check failed: %s\n", failure.c_str());
  return reporter.failures().empty() ? 0 : 1;
}
