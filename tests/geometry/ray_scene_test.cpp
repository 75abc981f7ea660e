#include "geometry/ray_scene.hpp"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

#include "geometry/closest_point.hpp"

namespace asmplan::geometry {
namespace {

using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// Fixtures: closed, outward-wound meshes.

Mesh box_mesh(const Vector3d& lo, const Vector3d& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// Icosahedron subdivided `levels` times and projected on the sphere: 20 * 4^levels triangles.
Mesh icosphere(const Vector3d& centre, double radius, int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vector3d> v = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                             {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoints.try_emplace(key, static_cast<int>(v.size()));
      if (inserted) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c] : f) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(finer);
  }
  Mesh m;
  for (const auto& p : v) m.vertices.push_back(centre + radius * p);
  m.triangles = std::move(f);
  return m;
}

// ---------------------------------------------------------------------------------------------
// Brute force in double precision.

// Two-sided Moller-Trumbore; t in multiples of |d|.
std::optional<double> moller_trumbore(const Vector3d& o, const Vector3d& d, const Vector3d& a,
                                      const Vector3d& b, const Vector3d& c) {
  const Vector3d e1 = b - a, e2 = c - a;
  const Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0) return std::nullopt;
  const Vector3d s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  return e2.dot(q) / det;
}

struct Reference {
  bool hit = false;
  double t = kInf;
  int geometry = -1;
  int triangle = -1;
  Vector3d normal = Vector3d::Zero();
  // Inside the band the scene's header excludes from its guarantee (see RayScene): the ray
  // passes within eps of an edge, starts or ends within eps of a surface, or crosses two
  // triangles at nearly the same place. There float rounding may legitimately flip the answer.
  bool ambiguous = false;
};

class BruteForce {
 public:
  explicit BruteForce(const std::vector<const Mesh*>& meshes) : meshes_(meshes) {
    Eigen::AlignedBox3d box;
    for (const Mesh* m : meshes_) {
      box.extend(bounding_box(*m));
      std::set<std::pair<int, int>> unique;
      for (const auto& tri : m->triangles) {
        for (int k = 0; k < 3; ++k) unique.insert(std::minmax(tri[k], tri[(k + 1) % 3]));
      }
      for (const auto& [i, j] : unique) edges_.emplace_back(m->vertices[i], m->vertices[j]);
    }
    centre_ = box.center();
    radius_ = 0.5 * box.diagonal().norm();
  }

  Reference trace(const Ray& ray, double eps) const {
    const Vector3d& o = ray.origin;
    const Vector3d& d = ray.direction;
    const double length = d.norm();
    Reference first;
    double second_t = kInf, first_cos = 0.0, second_cos = 0.0;
    for (std::size_t g = 0; g < meshes_.size(); ++g) {
      const Mesh& m = *meshes_[g];
      for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto hit = moller_trumbore(o, d, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2));
        if (!hit || *hit < ray.t_near || *hit > ray.t_far) continue;
        const Vector3d normal = triangle_normal_scaled(m, t).normalized();
        const double cos = std::abs(normal.dot(d)) / length;
        if (*hit < first.t) {
          second_t = first.t;
          second_cos = first_cos;
          first = {true, *hit, static_cast<int>(g), static_cast<int>(t), normal, false};
          first_cos = cos;
        } else if (*hit < second_t) {
          second_t = *hit;
          second_cos = cos;
        }
      }
    }
    if (first.hit && second_t < kInf) {
      first.ambiguous = (second_t - first.t) * length * std::min(first_cos, second_cos) <= eps;
    }
    // Beyond this t the ray is outside the scene's bounding sphere for good.
    const double reach = ((o - centre_).norm() + radius_) / length;
    const Vector3d start = o + ray.t_near * d;
    const Vector3d end = o + std::max(ray.t_near, std::min(ray.t_far, reach)) * d;
    first.ambiguous = first.ambiguous || near_surface(start, eps) ||
                      (std::isfinite(ray.t_far) && near_surface(o + ray.t_far * d, eps));
    for (const auto& [a, b] : edges_) {
      if (first.ambiguous) break;
      first.ambiguous = closest_segment_segment(start, end, a, b).distance <= eps;
    }
    return first;
  }

  // Nearest point; equal distances go to the lowest (geometry, triangle), as in RayScene.
  ClosestPoint closest(const Vector3d& p) const {
    ClosestPoint best;
    double best_squared = kInf;
    for (std::size_t g = 0; g < meshes_.size(); ++g) {
      const Mesh& m = *meshes_[g];
      for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const Vector3d q = closest_point_on_triangle(p, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2));
        const double squared = (q - p).squaredNorm();  // compared squared, as RayScene does
        if (squared < best_squared) {
          best_squared = squared;
          best = {q, std::sqrt(squared), static_cast<int>(g), static_cast<int>(t)};
        }
      }
    }
    return best;
  }

 private:
  bool near_surface(const Vector3d& p, double eps) const { return closest(p).distance <= eps; }

  std::vector<const Mesh*> meshes_;
  std::vector<std::pair<Vector3d, Vector3d>> edges_;
  Vector3d centre_;
  double radius_ = 0.0;
};

// A point uniformly on a random triangle of the meshes.
Vector3d random_surface_point(const std::vector<const Mesh*>& meshes, std::mt19937_64& rng) {
  const Mesh* m = nullptr;
  while (m == nullptr || m->empty()) {
    m = meshes[std::uniform_int_distribution<std::size_t>(0, meshes.size() - 1)(rng)];
  }
  const auto t = std::uniform_int_distribution<std::size_t>(0, m->triangles.size() - 1)(rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double u = unit(rng), v = unit(rng);
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  return m->corner(t, 0) + u * (m->corner(t, 1) - m->corner(t, 0)) + v * (m->corner(t, 2) - m->corner(t, 0));
}

// Half the rays aim at a surface point (so that many hit), half go anywhere; directions of
// random length (t is in multiples of it), t_near zero or positive, t_far infinite or finite.
std::vector<Ray> random_rays(const std::vector<const Mesh*>& meshes, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::AlignedBox3d box;
  for (const Mesh* m : meshes) box.extend(bounding_box(*m));
  const Vector3d c = box.center();
  const double r = 0.5 * box.diagonal().norm();
  std::uniform_real_distribution<double> around(-1.5 * r, 1.5 * r);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Ray> rays(count);
  for (std::size_t i = 0; i < count; ++i) {
    Ray& ray = rays[i];
    ray.origin = c + Vector3d(around(rng), around(rng), around(rng));
    const Vector3d aim = i % 2 == 0 ? Vector3d(random_surface_point(meshes, rng) - ray.origin)
                                    : Vector3d(normal(rng), normal(rng), normal(rng));
    ray.direction = aim.normalized() * (0.25 + 3.75 * unit(rng));
    const double length = ray.direction.norm();
    ray.t_near = i % 3 == 0 ? 0.0 : 0.5 * r * unit(rng) / length;
    ray.t_far = i % 4 < 2 ? kInf : ray.t_near + 3.0 * r * unit(rng) / length;
  }
  return rays;
}

// ---------------------------------------------------------------------------------------------
// Random scenes: a sphere, an empty mesh (geometry 1), an axis box overlapping the sphere and a
// tilted box, all shifted by the test parameter (CAD coordinates far from the origin).

class RandomScene : public ::testing::TestWithParam<double> {
 protected:
  RandomScene() {
    const Vector3d shift = GetParam() * Vector3d(1.0, -0.7, 0.4);
    Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
    tilt.translate(shift + Vector3d(-15, 5, 0))
        .rotate(Eigen::AngleAxisd(0.5, Vector3d(1, 1, 0).normalized()));
    sphere_ = icosphere(shift, 10.0, 3);
    axis_box_ = box_mesh(shift + Vector3d(5, -4, -6), shift + Vector3d(25, 4, 6));
    tilted_box_ = transformed(box_mesh({-4, -4, -4}, {4, 4, 4}), tilt);
    meshes_ = {&sphere_, &empty_, &axis_box_, &tilted_box_};
  }
  Mesh sphere_, empty_, axis_box_, tilted_box_;
  std::vector<const Mesh*> meshes_;
};

INSTANTIATE_TEST_SUITE_P(Offsets, RandomScene, ::testing::Values(0.0, 1e4, 1e5),
                         [](const ::testing::TestParamInfo<double>& param_info) {
                           return "shift_" + std::to_string(static_cast<long>(param_info.param));
                         });

TEST_P(RandomScene, ClosestAndAnyHitMatchBruteForceOutsideTheFloatBand) {
  const RayScene scene(meshes_);
  const BruteForce brute(meshes_);
  const auto rays = random_rays(meshes_, 4000, 7);
  std::size_t excluded = 0, hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& ray = rays[i];
    const double eps = scene.accuracy(ray.origin);
    const Reference expected = brute.trace(ray, eps);
    if (expected.ambiguous) {
      ++excluded;
      continue;
    }
    const RayHit actual = scene.closest_hit(ray);
    ASSERT_EQ(actual.hit, expected.hit) << "ray " << i;
    EXPECT_EQ(scene.any_hit(ray), expected.hit) << "ray " << i;
    if (!expected.hit) continue;
    ++hits;
    EXPECT_EQ(actual.geometry, expected.geometry) << "ray " << i;
    EXPECT_EQ(actual.triangle, expected.triangle) << "ray " << i;
    // Refined in double: far below the float accuracy of the scene.
    const double scale = scene.radius() + (ray.origin - scene.bounds().center()).norm();
    EXPECT_LE(std::abs(actual.t - expected.t) * ray.direction.norm(), 1e-9 * scale) << "ray " << i;
    EXPECT_LE((actual.normal - expected.normal).norm(), 1e-12) << "ray " << i;
  }
  RecordProperty("excluded_rays", static_cast<int>(excluded));
  RecordProperty("hits", static_cast<int>(hits));
  // The band is narrow: ~0.2 % of these rays, mostly the aimed ones that land near an edge.
  EXPECT_LE(excluded, rays.size() / 100);
  EXPECT_GE(hits, rays.size() / 3);
}

TEST_P(RandomScene, AnyHitIsClosestHitWithinTheSegment) {
  const RayScene scene(meshes_);
  for (const Ray& ray : random_rays(meshes_, 3000, 11)) {
    const RayHit hit = scene.closest_hit(ray);
    ASSERT_EQ(scene.any_hit(ray), hit.hit);
    if (hit.hit) {
      const double slack = scene.accuracy(ray.origin) / ray.direction.norm();
      EXPECT_GE(hit.t, ray.t_near - slack);
      EXPECT_LE(hit.t, ray.t_far + slack);
    }
  }
}

TEST_P(RandomScene, BatchedQueriesEqualSingleOnes) {
  const RayScene scene(meshes_);
  const auto rays = random_rays(meshes_, 1003, 13);  // not a multiple of the stream size
  std::vector<RayHit> hits(rays.size());
  std::vector<std::uint8_t> any(rays.size());
  scene.closest_hits(rays, hits);
  scene.any_hits(rays, any);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit single = scene.closest_hit(rays[i]);
    ASSERT_EQ(hits[i].hit, single.hit) << "ray " << i;
    EXPECT_EQ(hits[i].geometry, single.geometry) << "ray " << i;
    EXPECT_EQ(hits[i].triangle, single.triangle) << "ray " << i;
    EXPECT_EQ(hits[i].t, single.t) << "ray " << i;
    EXPECT_EQ(hits[i].normal, single.normal) << "ray " << i;
    EXPECT_EQ(any[i] != 0, scene.any_hit(rays[i])) << "ray " << i;
  }
}

TEST_P(RandomScene, ClosestPointMatchesBruteForce) {
  const RayScene scene(meshes_);
  const BruteForce brute(meshes_);
  std::mt19937_64 rng(17);
  const Vector3d c = scene.bounds().center();
  const double r = scene.radius();
  std::uniform_real_distribution<double> around(-2.0 * r, 2.0 * r);
  std::uniform_real_distribution<double> offset(-1e-3, 1e-3);
  for (int i = 0; i < 1500; ++i) {
    // Anywhere around the scene, or just off a surface (the contact case).
    const Vector3d p =
        i % 2 == 0
            ? Vector3d(c + Vector3d(around(rng), around(rng), around(rng)))
            : Vector3d(random_surface_point(meshes_, rng) + Vector3d(offset(rng), offset(rng), offset(rng)));
    const ClosestPoint expected = brute.closest(p);
    const ClosestPoint actual = scene.closest_point(p);
    // The same double computation picks the same triangle: results are identical.
    ASSERT_TRUE(actual.found());
    EXPECT_EQ(actual.distance, expected.distance) << "point " << i;
    EXPECT_EQ(actual.geometry, expected.geometry) << "point " << i;
    EXPECT_EQ(actual.triangle, expected.triangle) << "point " << i;
    EXPECT_EQ(actual.point, expected.point) << "point " << i;
    if (i % 5 == 0) {
      EXPECT_FALSE(scene.closest_point(p, expected.distance * (1.0 - 1e-9)).found());
      EXPECT_EQ(scene.closest_point(p, expected.distance).triangle, expected.triangle);  // inclusive
      EXPECT_EQ(scene.closest_point(p, 1.5 * expected.distance).distance, expected.distance);
    }
  }
}

TEST_P(RandomScene, TrianglesNearAreExactlyThoseWithinTheRadius) {
  const RayScene scene(meshes_);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> offset(-0.2, 0.2), radius(0.0, 0.6);
  std::vector<TriangleRef> near;
  for (int i = 0; i < 300; ++i) {
    const Vector3d p = random_surface_point(meshes_, rng) + Vector3d(offset(rng), offset(rng), offset(rng));
    const double r = radius(rng);
    near.clear();
    scene.triangles_near(p, r, near);
    std::set<std::pair<int, int>> actual, expected;
    for (const TriangleRef& t : near) EXPECT_TRUE(actual.emplace(t.geometry, t.triangle).second) << "reported twice";
    for (std::size_t g = 0; g < meshes_.size(); ++g)
      for (std::size_t t = 0; t < meshes_[g]->triangles.size(); ++t) {
        const Mesh& m = *meshes_[g];
        if ((closest_point_on_triangle(p, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)) - p).norm() <= r)
          expected.emplace(static_cast<int>(g), static_cast<int>(t));
      }
    EXPECT_EQ(actual, expected) << "point " << i;
  }
}

TEST_P(RandomScene, ParallelQueriesGiveTheSerialAnswers) {
  const RayScene scene(meshes_);
  const auto rays = random_rays(meshes_, 20000, 19);
  std::vector<RayHit> serial_hits(rays.size()), parallel_hits(rays.size());
  std::vector<std::uint8_t> serial_any(rays.size()), parallel_any(rays.size());
  std::vector<ClosestPoint> serial_points(rays.size()), parallel_points(rays.size());
  const auto query = [&](std::size_t i, std::vector<RayHit>& hits, std::vector<std::uint8_t>& any,
                         std::vector<ClosestPoint>& points) {
    hits[i] = scene.closest_hit(rays[i]);
    any[i] = scene.any_hit(rays[i]) ? 1 : 0;
    points[i] = scene.closest_point(rays[i].origin);
  };
  for (std::size_t i = 0; i < rays.size(); ++i) query(i, serial_hits, serial_any, serial_points);

  // More threads than cores, so queries really interleave; small grains mix the batched calls in.
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 8);
  tbb::task_arena arena(8);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 64), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i)
        query(i, parallel_hits, parallel_any, parallel_points);
      const auto count = range.end() - range.begin();
      std::vector<RayHit> batch(count);
      scene.closest_hits(std::span(rays).subspan(range.begin(), count), batch);
      for (std::size_t k = 0; k < count; ++k) EXPECT_EQ(batch[k].t, serial_hits[range.begin() + k].t);
    });
  });
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(parallel_hits[i].hit, serial_hits[i].hit) << "ray " << i;
    EXPECT_EQ(parallel_hits[i].triangle, serial_hits[i].triangle) << "ray " << i;
    EXPECT_EQ(parallel_hits[i].t, serial_hits[i].t) << "ray " << i;
    EXPECT_EQ(parallel_any[i], serial_any[i]) << "ray " << i;
    EXPECT_EQ(parallel_points[i].triangle, serial_points[i].triangle) << "ray " << i;
    EXPECT_EQ(parallel_points[i].distance, serial_points[i].distance) << "ray " << i;
  }
}

// Rays aimed exactly at vertices and edge midpoints hit several triangles at the same t; which
// one is reported is decided by the BVH, which must not depend on the threads that built it.
TEST(RayScene, ThreadCountOfTheBuildDoesNotChangeTheAnswers) {
  const Mesh sphere = icosphere({0, 0, 0}, 10.0, 5);  // 20480 triangles: a parallel build
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> around(-20.0, 20.0);
  std::vector<Ray> rays;
  for (std::size_t t = 0; t < sphere.triangles.size(); t += 7) {
    const Vector3d origin(around(rng), around(rng), around(rng));
    const Vector3d target =
        t % 2 == 0 ? sphere.corner(t, 0) : Vector3d(0.5 * (sphere.corner(t, 0) + sphere.corner(t, 1)));
    rays.push_back({origin, target - origin});
  }
  const auto answers = [&](int threads) {
    std::vector<RayHit> hits(rays.size());
    tbb::task_arena(threads).execute([&] {
      const RayScene scene(sphere);
      scene.closest_hits(rays, hits);
    });
    return hits;
  };
  const auto serial = answers(1);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 8);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const auto parallel = answers(8);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(parallel[i].hit, serial[i].hit) << "ray " << i;
      EXPECT_EQ(parallel[i].triangle, serial[i].triangle) << "ray " << i;
      EXPECT_EQ(parallel[i].t, serial[i].t) << "ray " << i;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Semantics on a unit cube.

TEST(RayScene, HitsBothFacesWithWindingNormalsAndCallerUnitsOfT) {
  const Mesh cube = box_mesh({0, 0, 0}, {1, 1, 1});
  const RayScene scene(cube);
  Ray ray{{0.25, 0.5, -1.0}, {0, 0, 2.0}};  // |direction| = 2: t in units of 2 mm
  RayHit hit = scene.closest_hit(ray);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.geometry, 0);
  EXPECT_DOUBLE_EQ(hit.t, 0.5);
  EXPECT_EQ(hit.normal, Vector3d(0, 0, -1));  // bottom face, outward, against the ray
  EXPECT_LT(triangle_normal_scaled(cube, static_cast<std::size_t>(hit.triangle)).z(), 0.0);

  ray.t_near = 0.6;  // past the entry: the exit through the top face, seen from inside
  hit = scene.closest_hit(ray);
  ASSERT_TRUE(hit.hit);
  EXPECT_DOUBLE_EQ(hit.t, 1.0);
  EXPECT_EQ(hit.normal, Vector3d(0, 0, 1));

  ray.t_near = 0.0;
  ray.t_far = 0.49;
  EXPECT_FALSE(scene.closest_hit(ray).hit);
  EXPECT_FALSE(scene.any_hit(ray));
  ray.t_far = 0.51;
  EXPECT_TRUE(scene.any_hit(ray));
}

TEST(RayScene, HitDistanceStaysExactFarFromTheOrigin) {
  // At 1e5 mm a float step is 7.8e-3 mm; the scene-local origin and the double refinement keep
  // the distance exact to double rounding.
  const Vector3d far(1e5, -1e5, 1e5);
  const RayScene scene(box_mesh(far, far + Vector3d(1, 1, 1)));
  const Ray ray{far + Vector3d(0.3, 0.7, -0.123456789), Vector3d(0, 0, 1)};
  const RayHit hit = scene.closest_hit(ray);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.t, 0.123456789, 1e-10);
  EXPECT_LE(scene.accuracy(ray.origin), 1e-5);
}

// The removal sweep (SPEC 3.3): a block resting on a base, rays from the block's vertices.
// Its bottom vertices lie on the base's top face, so the near limit must skip that contact.
TEST(RayScene, SweepFromAPartRestingOnAnotherSkipsTheContactWithANearLimit) {
  const Mesh base = box_mesh({0, 0, 0}, {10, 10, 10});
  const Mesh block = box_mesh({2, 2, 10}, {8, 8, 15});
  const RayScene scene(base);
  const double near = 1e-3;  // a contact tolerance, above scene.accuracy() (~1e-5 here)
  ASSERT_GT(near, scene.accuracy(block.vertices[0]));
  std::vector<Ray> up, down;
  for (const auto& v : block.vertices) {
    up.push_back({v, {0, 0, 1}, near, 100.0});
    down.push_back({v, {0, 0, -1}, near, 100.0});
  }
  std::vector<std::uint8_t> blocked(up.size());
  scene.any_hits(up, blocked);
  EXPECT_EQ(std::count(blocked.begin(), blocked.end(), 1), 0);  // lifting off is free
  scene.any_hits(down, blocked);
  EXPECT_EQ(std::count(blocked.begin(), blocked.end(), 1), 8);  // pushing down is not
  // The top vertices meet the base's top face from above; the bottom ones, which start on it,
  // skip it and meet the bottom face from inside. Normals as the faces wind, outward.
  std::vector<RayHit> hits(down.size());
  scene.closest_hits(down, hits);
  for (std::size_t i = 0; i < down.size(); ++i) {
    ASSERT_TRUE(hits[i].hit);
    const bool bottom_vertex = block.vertices[i].z() == 10.0;
    EXPECT_DOUBLE_EQ(hits[i].t, bottom_vertex ? 10.0 : 5.0);
    EXPECT_EQ(hits[i].normal, Vector3d(0, 0, bottom_vertex ? -1 : 1));
  }
}

TEST(RayScene, ReportsItsGeometryAndBounds) {
  const Mesh a = box_mesh({0, 0, 0}, {1, 2, 3});
  const Mesh b = box_mesh({-4, 0, 0}, {-3, 1, 1});
  const Mesh empty;
  const RayScene scene({&a, &empty, &b});
  EXPECT_EQ(scene.geometry_count(), 3u);
  EXPECT_EQ(scene.bounds().min(), Vector3d(-4, 0, 0));
  EXPECT_EQ(scene.bounds().max(), Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(scene.radius(), 0.5 * std::sqrt(25.0 + 4.0 + 9.0));
  EXPECT_DOUBLE_EQ(scene.accuracy(scene.bounds().center()), RayScene::kRelativeAccuracy * scene.radius());
  EXPECT_EQ(scene.closest_hit({{-3.5, 0.5, -1}, {0, 0, 1}}).geometry, 2);
  EXPECT_EQ(scene.closest_point({0.5, 1, 10}).geometry, 0);
  EXPECT_DOUBLE_EQ(scene.closest_point({0.5, 1, 10}).distance, 7.0);
}

TEST(RayScene, EmptySceneNeverHits) {
  const RayScene scene(std::vector<const Mesh*>{});
  EXPECT_EQ(scene.geometry_count(), 0u);
  EXPECT_TRUE(scene.bounds().isEmpty());
  EXPECT_FALSE(scene.closest_hit({{0, 0, 0}, {1, 0, 0}}).hit);
  EXPECT_FALSE(scene.any_hit({{0, 0, 0}, {1, 0, 0}}));
  const ClosestPoint none = scene.closest_point({0, 0, 0});
  EXPECT_FALSE(none.found());
  EXPECT_EQ(none.distance, kInf);
}

TEST(RayScene, MovedSceneKeepsAnswering) {
  RayScene first(box_mesh({0, 0, 0}, {1, 1, 1}));
  RayScene second(std::move(first));
  EXPECT_DOUBLE_EQ(second.closest_hit({{0.5, 0.5, -1}, {0, 0, 1}}).t, 1.0);
  RayScene third(box_mesh({5, 5, 5}, {6, 6, 6}));
  third = std::move(second);
  EXPECT_DOUBLE_EQ(third.closest_hit({{0.5, 0.5, -1}, {0, 0, 1}}).t, 1.0);
}

TEST(RayScene, RejectsInvalidInput) {
  Mesh bad_index = box_mesh({0, 0, 0}, {1, 1, 1});
  bad_index.triangles[3][1] = 8;
  EXPECT_THROW(RayScene{bad_index}, std::invalid_argument);
  Mesh bad_vertex = box_mesh({0, 0, 0}, {1, 1, 1});
  bad_vertex.vertices[2].y() = std::nan("");
  EXPECT_THROW(RayScene{bad_vertex}, std::invalid_argument);
  EXPECT_THROW(RayScene(std::vector<const Mesh*>{nullptr}), std::invalid_argument);

  const RayScene scene(box_mesh({0, 0, 0}, {1, 1, 1}));
  EXPECT_THROW((void)scene.closest_hit({{0, 0, 0}, {0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW((void)scene.any_hit({{0, 0, 0}, {1, 0, 0}, 2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW((void)scene.any_hit({{0, 0, 0}, {1, 0, 0}, -1.0}), std::invalid_argument);
  EXPECT_THROW((void)scene.closest_hit({{kInf, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW((void)scene.closest_point({0, 0, 0}, -1.0), std::invalid_argument);
  const std::vector<Ray> rays(3);
  std::vector<RayHit> two(2);
  std::vector<std::uint8_t> four(4);
  EXPECT_THROW(scene.closest_hits(rays, two), std::invalid_argument);
  EXPECT_THROW(scene.any_hits(rays, four), std::invalid_argument);
}

}  // namespace
}  // namespace asmplan::geometry
