// The only translation unit of asmplan_datasets that sees CGAL (it compiles slowly: keep it alone).
#include "datasets/csg.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

#include "geometry/primitives.hpp"

namespace asmplan::datasets {

namespace {

// Epick: exact predicates decide the corefinement; the intersection points of the axis-aligned
// cutters used here are exactly representable, so inexact constructions lose nothing.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

/// Edges shorter than this fraction of the body's diagonal are rounding residue (collapse_short_edges);
/// the shortest real edges here (a 320-gon of radius 3 mm in a 180 mm part) are ~3e-4 of it.
constexpr double kNeedleEdge = 1e-6;
/// Thinnest triangle altitude accepted in a result, as a fraction of the body's diagonal.
constexpr double kThinnestAltitude = 1e-6;

SurfaceMesh to_surface_mesh(const geometry::Mesh& mesh, const char* what) {
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) vertices.push_back(out.add_vertex(Kernel::Point_3(v.x(), v.y(), v.z())));
  for (const auto& t : mesh.triangles) {
    const auto face = out.add_face(vertices[static_cast<std::size_t>(t[0])], vertices[static_cast<std::size_t>(t[1])],
                                   vertices[static_cast<std::size_t>(t[2])]);
    if (face == SurfaceMesh::null_face())
      throw std::runtime_error(std::string("csg: ") + what + " is not an oriented 2-manifold (CGAL rejected a face)");
  }
  return out;
}

/// Vertices in lexicographic order, each triangle rotated to start at its smallest index (keeping
/// its orientation), triangles sorted. PMP's box intersection breaks ties by box addresses, so the
/// raw output order changes from call to call; the written datasets must not.
geometry::Mesh canonical_order(const geometry::Mesh& mesh) {
  std::vector<int> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&](int v) {
    const auto& p = mesh.vertices[static_cast<std::size_t>(v)];
    return std::array<double, 3>{p.x(), p.y(), p.z()};
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> rank(order.size());
  geometry::Mesh out;
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
    out.vertices.push_back(mesh.vertices[static_cast<std::size_t>(order[i])]);
  }
  for (const auto& t : mesh.triangles) {
    std::array<int, 3> r{rank[static_cast<std::size_t>(t[0])], rank[static_cast<std::size_t>(t[1])],
                         rank[static_cast<std::size_t>(t[2])]};
    std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    out.triangles.push_back(r);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

using PointKey = std::array<double, 3>;
PointKey key_of(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

/**
 * Collapses edges shorter than `length`. Where an edge of the body's own triangulation crosses a
 * cutter facet right beside a cutter vertex, corefinement leaves a new vertex 1e-15..1e-5 from it
 * and needle triangles that rounding (a rotation, float32 STL) could flip. The surviving vertex
 * keeps an input point when one of the two is one, so rims stay on the cutter's exact rings.
 */
void collapse_short_edges(SurfaceMesh& mesh, double length, const std::set<PointKey>& input_points) {
  std::vector<SurfaceMesh::Edge_index> short_edges;
  const auto edge_length = [&](SurfaceMesh::Edge_index e) {
    const auto h = mesh.halfedge(e);
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)))));
  };
  for (const auto e : mesh.edges())
    if (edge_length(e) < length) short_edges.push_back(e);
  for (const auto e : short_edges) {
    if (mesh.is_removed(e) || edge_length(e) >= length || !CGAL::Euler::does_satisfy_link_condition(e, mesh)) continue;
    const auto h = mesh.halfedge(e);
    const Kernel::Point_3 source = mesh.point(mesh.source(h)), target = mesh.point(mesh.target(h));
    const auto kept = CGAL::Euler::collapse_edge(e, mesh);
    mesh.point(kept) = input_points.contains(key_of(target)) || !input_points.contains(key_of(source)) ? target : source;
  }
  mesh.collect_garbage();
}

/// Smallest altitude of any triangle (its double area over its longest edge).
double smallest_altitude(const geometry::Mesh& mesh) {
  double smallest = INFINITY;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    smallest = std::min(smallest, geometry::triangle_normal_scaled(mesh, t).norm() / longest);
  }
  return smallest;
}

geometry::Mesh to_mesh(const SurfaceMesh& mesh) {
  geometry::Mesh out;
  std::vector<int> index(mesh.num_vertices() + mesh.number_of_removed_vertices(), -1);
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    index[v.idx()] = static_cast<int>(out.vertices.size());
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (const auto f : mesh.faces()) {
    std::array<int, 3> triangle{};
    std::size_t corner = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (corner == 3) throw std::runtime_error("csg: CGAL returned a face that is not a triangle");
      triangle[corner++] = index[v.idx()];
    }
    out.triangles.push_back(triangle);
  }
  return out;
}

}  // namespace

geometry::Mesh difference(const geometry::Mesh& body, const std::vector<geometry::Mesh>& cutters) {
  if (cutters.empty()) return body;
  SurfaceMesh solid = to_surface_mesh(body, "the body");
  const geometry::Mesh merged_cutters = geometry::merged(cutters);
  SurfaceMesh tools = to_surface_mesh(merged_cutters, "a cutter");
  SurfaceMesh result;
  bool manifold = false;
  try {
    manifold = PMP::corefine_and_compute_difference(solid, tools, result, CGAL::parameters::throw_on_self_intersection(true));
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    throw std::runtime_error("csg: the body or the cutters self-intersect (overlapping cutters?)");
  }
  if (!manifold) throw std::runtime_error("csg: the difference is not a 2-manifold (a cutter touches a face?)");
  std::set<PointKey> input_points;
  for (const auto* input : {&body, &merged_cutters})
    for (const auto& v : input->vertices) input_points.insert({v.x(), v.y(), v.z()});
  const double size = geometry::bounding_box(body).diagonal().norm();
  collapse_short_edges(result, kNeedleEdge * size, input_points);
  geometry::Mesh out = canonical_order(to_mesh(result));
  // Far above float32 rounding of the coordinates (6e-8 relative): no triangle flips when written.
  if (smallest_altitude(out) < kThinnestAltitude * size)
    throw std::runtime_error("csg: the difference has a sliver triangle (move a cutter off the body's face diagonals)");
  return out;
}

bool self_intersects(const geometry::Mesh& mesh) {
  return PMP::does_self_intersect(to_surface_mesh(mesh, "the mesh"));
}

}  // namespace asmplan::datasets
