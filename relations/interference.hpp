#pragma once
/// Penetration depth of one part into another (SPEC 3: "penetration deeper than eps is reported as
/// interference"), on the project's Embree scene (geometry/ray_scene.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "geometry/mesh.hpp"

namespace asmplan::relations {

/// Inside/outside and distance queries against one closed, outward-oriented mesh. Thread-safe for
/// concurrent const queries once constructed.
class SolidQueries {
 public:
  explicit SolidQueries(const geometry::Mesh& mesh);
  ~SolidQueries();
  SolidQueries(SolidQueries&&) noexcept;
  SolidQueries& operator=(SolidQueries&&) noexcept;
  SolidQueries(const SolidQueries&) = delete;
  SolidQueries& operator=(const SolidQueries&) = delete;

  /// Depth of `p` below the surface: its distance to the surface when it is inside and farther than
  /// `threshold`, else 0. Inside: (p - q) . n < 0 for the nearest point q and the angle-weighted
  /// pseudonormal n of the face, edge or vertex q lies on (Baerentzen & Aanaes 2005; exact for a
  /// closed, outward-oriented surface; solids merged face to face may be misjudged next to their
  /// shared faces).
  [[nodiscard]] double depth(const Eigen::Vector3d& p, double threshold) const;

  /**
   * The largest depth (see depth()) of the surface of `other` inside this solid, probed at its
   * vertices in `region` and, on each of its edges that crosses this surface, once between
   * consecutive crossings (so crossing bars are caught although no vertex of either lies inside
   * the other).
   */
  [[nodiscard]] double deepest(const geometry::Mesh& other, const Eigen::AlignedBox3d& region, double threshold) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asmplan::relations
