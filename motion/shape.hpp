#pragma once
/// The collision geometry of one rigid body in its own frame (SPEC 5.4): built once per part or
/// tool link and shared by every CollisionWorld and MovingBody that places it, so a world is
/// cheap to build per task (a list of shapes and poses).
///
/// What a shape holds besides its mesh and Embree scene:
///  - a surface id per triangle: the cylinder or cone of relations::analyse_surface it belongs to,
///    else its flat facet (planar face group); these are the stable feature ids of contact states;
///  - the skeleton: the feature edges (edges whose two faces meet at more than kFlatEdgeAngle, or
///    with other than two faces) and their end vertices, each vertex with its inward offset
///    direction o (|o| = 1 / min cos between the angle-weighted pseudonormal and the faces at the
///    vertex, capped at kMaxOffsetScale), so that v + r o lies r behind every face at v;
///  - clusters of at most 32 skeleton vertices, skeleton edges and triangles (kd-tree leaves)
///    with their boxes, which the queries cull before casting rays.
/// Two closed polyhedra whose interiors overlap have a feature edge of one crossing the other's
/// surface, or a feature vertex of one inside the other (flat-face diagonals only continue an
/// intersection curve inside one face), which is why the skeleton is all the queries probe.
#include <Eigen/Geometry>
#include <compare>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/ray_scene.hpp"

namespace asmplan::motion {

/// A stable surface id within one body: a cylinder or a cone of relations::analyse_surface (index
/// into its `cylinders` or `cones`), or else the flat facet a triangle lies in (index into its facet
/// numbering). A tessellated cone (a countersink, a chamfer) is one feature, as a cylinder's facets
/// are one, so a part landing in a countersink arrives at one feature, not one per facet.
struct SurfaceId {
  enum class Kind : std::uint8_t { facet, cylinder, cone };
  Kind kind = Kind::facet;
  int index = -1;
  auto operator<=>(const SurfaceId&) const = default;
};

class Shape {
 public:
  /// Edges whose faces meet within this angle of flat are no feature (triangulation diagonals).
  static constexpr double kFlatEdgeAngle = 0.5 * 3.14159265358979323846 / 180.0;
  /// Cap on |o|: a vertex sharper than 60 degrees is offset less than r behind some face.
  static constexpr double kMaxOffsetScale = 2.0;

  struct SkeletonVertex {
    Eigen::Vector3d p;       ///< body frame, mm
    Eigen::Vector3d offset;  ///< inward offset direction o; the probe at depth r is p + r o
  };
  struct SkeletonEdge {
    int a = 0, b = 0;  ///< indices into skeleton_vertices()
  };
  /// A run [begin, end) of one of the reordered lists and the box of what it holds.
  struct Cluster {
    int begin = 0, end = 0;
    Eigen::AlignedBox3d box;
  };

  /** @param name reported in collisions and contacts ("P2", "finger_left").
   *  @param mesh closed, outward-oriented, body frame, mm. Empty meshes are allowed (never hit).
   *  @pre features thicker than twice the largest probe depth the world uses (eps_c); thinner
   *  walls let probes leave the body on the far side. @throws std::invalid_argument for a
   *  non-finite vertex or a bad index (RayScene). */
  Shape(std::string name, geometry::Mesh mesh);
  ~Shape();
  Shape(const Shape&) = delete;
  Shape& operator=(const Shape&) = delete;

  [[nodiscard]] const std::string& name() const;
  [[nodiscard]] const geometry::Mesh& mesh() const;
  [[nodiscard]] const geometry::RayScene& scene() const;
  [[nodiscard]] const Eigen::AlignedBox3d& bounds() const;
  /// Largest distance of a vertex from the body-frame origin (the lever arm of rotations), mm.
  [[nodiscard]] double radius_about_origin() const;
  [[nodiscard]] SurfaceId surface(int triangle) const;
  /// Unit outward normal of a triangle, body frame; zero for degenerate triangles.
  [[nodiscard]] const Eigen::Vector3d& normal(int triangle) const;

  [[nodiscard]] const std::vector<SkeletonVertex>& skeleton_vertices() const;
  [[nodiscard]] const std::vector<SkeletonEdge>& skeleton_edges() const;
  /// Clusters over skeleton_vertices(), skeleton_edges() (box of both ends) and the triangles in
  /// the order of triangle_order() (box of the corners).
  [[nodiscard]] const std::vector<Cluster>& vertex_clusters() const;
  [[nodiscard]] const std::vector<Cluster>& edge_clusters() const;
  [[nodiscard]] const std::vector<Cluster>& triangle_clusters() const;
  [[nodiscard]] const std::vector<int>& triangle_order() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

using ShapePtr = std::shared_ptr<const Shape>;

/// A shared shape of `mesh` (body frame) named `name`.
ShapePtr make_shape(std::string name, geometry::Mesh mesh);

}  // namespace asmplan::motion
