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
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include <cmath>
#include <numbers>
#include <random>
#include <variant>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/ray_scene.hpp"

namespace {

using asmplan::geometry::Mesh;
using asmplan::geometry::Ray;
using asmplan::geometry::RayHit;
using asmplan::geometry::RayScene;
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
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const Ray& r : rays) hits += fixture().scene.any_hit(r) ? 1 : 0;
    benchmark::DoNotOptimize(hits);
  }
  report(state, rays.size(), hits);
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
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const Ray& r : rays) hits += fixture().scene.closest_hit(r).hit ? 1 : 0;
    benchmark::DoNotOptimize(hits);
  }
  report(state, rays.size(), hits);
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
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const auto& q : queries) hits += cgal_any(q) ? 1 : 0;
    benchmark::DoNotOptimize(hits);
  }
  report(state, queries.size(), hits);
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

}  // namespace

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

BENCHMARK_MAIN();
