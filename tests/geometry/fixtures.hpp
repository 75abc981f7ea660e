#pragma once
/// Test fixtures for the loader tests: a temporary directory and writers for mesh files in the
/// formats assimp reads, written by hand so the loader is checked against files it did not make;
/// and parts built in code for the tests of the later stages.
#include <unistd.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "geometry/assembly.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh.hpp"

namespace asmplan::geometry::testing {

/// A fresh directory under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("asmplan-geom-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A part of `mesh` with its mass properties and bounding box, as the loader would give them.
inline Part make_part(const std::string& name, Mesh mesh, TaskLabel label = TaskLabel::graspable) {
  Part part;
  part.name = name;
  part.label = label;
  part.mesh = std::move(mesh);
  part.mass = mass_properties(part.mesh);
  part.bbox = bounding_box(part.mesh);
  return part;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

/// OBJ with one `o name` object per entry (1-based indices continue across objects).
inline void write_obj(const std::filesystem::path& file, const std::vector<std::pair<std::string, Mesh>>& objects) {
  std::ostringstream out;
  out.precision(17);
  std::size_t offset = 1;
  for (const auto& [name, mesh] : objects) {
    out << "o " << name << "\n";
    for (const auto& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : mesh.triangles)
      out << "f " << t[0] + offset << " " << t[1] + offset << " " << t[2] + offset << "\n";
    offset += mesh.vertices.size();
  }
  write_text(file, out.str());
}

/// ASCII STL: every triangle with its own three corners (a triangle soup, as STL always is).
inline void write_ascii_stl(const std::filesystem::path& file, const Mesh& mesh, const std::string& solid = "part") {
  std::ostringstream out;
  out.precision(17);
  out << "solid " << solid << "\n";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d n = triangle_normal_scaled(mesh, t).normalized();
    out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d p = mesh.corner(t, c);
      out << "vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid " << solid << "\n";
  write_text(file, out.str());
}

/// Binary STL (float32 corners).
inline std::string binary_stl(const Mesh& mesh) {
  std::string bytes(80, '\0');
  auto put = [&bytes](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  put(&count, 4);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3f n = triangle_normal_scaled(mesh, t).normalized().cast<float>();
    put(n.data(), 12);
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3f p = mesh.corner(t, c).cast<float>();
      put(p.data(), 12);
    }
    const std::uint16_t attributes = 0;
    put(&attributes, 2);
  }
  return bytes;
}

/// ASCII PLY, indexed.
inline void write_ply(const std::filesystem::path& file, const Mesh& mesh) {
  std::ostringstream out;
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  write_text(file, out.str());
}

inline std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto n = (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16) |
                   (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                   static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += alphabet[(n >> k) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t n = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2) n |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += rest == 2 ? alphabet[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

/// A glTF node: a name, a local translation and rotation (quaternion), children, and optionally a mesh.
struct GltfNode {
  std::string name;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  std::vector<int> children;
  int mesh = -1;  ///< index into the meshes given to write_gltf
};

/**
 * glTF 2.0 (.gltf, one embedded base64 buffer; float32 positions, uint32 indices). Node 0.. are the
 * given nodes; the scene's roots are the nodes no other node lists as a child.
 */
inline void write_gltf(const std::filesystem::path& file, const std::vector<Mesh>& meshes, const std::vector<GltfNode>& nodes) {
  std::string buffer;
  std::ostringstream views, accessors, mesh_json;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m];
    const std::size_t position_offset = buffer.size();
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (const auto& v : mesh.vertices) {
      const Eigen::Vector3f f = v.cast<float>();
      lo = lo.cwiseMin(f);
      hi = hi.cwiseMax(f);
      buffer.append(reinterpret_cast<const char*>(f.data()), 12);
    }
    const std::size_t index_offset = buffer.size();
    for (const auto& t : mesh.triangles)
      for (int i : t) {
        const auto u = static_cast<std::uint32_t>(i);
        buffer.append(reinterpret_cast<const char*>(&u), 4);
      }
    const std::size_t view = 2 * m;
    views << (m ? "," : "") << "{\"buffer\":0,\"byteOffset\":" << position_offset
          << ",\"byteLength\":" << index_offset - position_offset << "},{\"buffer\":0,\"byteOffset\":" << index_offset
          << ",\"byteLength\":" << buffer.size() - index_offset << "}";
    accessors << (m ? "," : "") << "{\"bufferView\":" << view << ",\"componentType\":5126,\"count\":" << mesh.vertices.size()
              << ",\"type\":\"VEC3\",\"min\":[" << lo.x() << "," << lo.y() << "," << lo.z() << "],\"max\":[" << hi.x() << ","
              << hi.y() << "," << hi.z() << "]},{\"bufferView\":" << view + 1
              << ",\"componentType\":5125,\"count\":" << 3 * mesh.triangles.size() << ",\"type\":\"SCALAR\"}";
    mesh_json << (m ? "," : "") << "{\"primitives\":[{\"attributes\":{\"POSITION\":" << view
              << "},\"indices\":" << view + 1 << ",\"mode\":4}]}";
  }
  std::vector<bool> is_child(nodes.size(), false);
  std::ostringstream node_json;
  node_json.precision(17);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const GltfNode& node = nodes[n];
    node_json << (n ? "," : "") << "{\"name\":\"" << node.name << "\",\"translation\":[" << node.translation.x() << ","
              << node.translation.y() << "," << node.translation.z() << "],\"rotation\":[" << node.rotation.x() << ","
              << node.rotation.y() << "," << node.rotation.z() << "," << node.rotation.w() << "]";
    if (node.mesh >= 0) node_json << ",\"mesh\":" << node.mesh;
    if (!node.children.empty()) {
      node_json << ",\"children\":[";
      for (std::size_t c = 0; c < node.children.size(); ++c) {
        node_json << (c ? "," : "") << node.children[c];
        is_child[static_cast<std::size_t>(node.children[c])] = true;
      }
      node_json << "]";
    }
    node_json << "}";
  }
  std::ostringstream roots;
  bool first = true;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (!is_child[n]) {
      roots << (first ? "" : ",") << n;
      first = false;
    }
  std::ostringstream out;
  out << "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[" << roots.str() << "]}],\"nodes\":["
      << node_json.str() << "],\"meshes\":[" << mesh_json.str() << "],\"accessors\":[" << accessors.str()
      << "],\"bufferViews\":[" << views.str() << "],\"buffers\":[{\"byteLength\":" << buffer.size()
      << ",\"uri\":\"data:application/octet-stream;base64," << base64(buffer) << "\"}]}";
  write_text(file, out.str());
}

/**
 * COLLADA 1.4 with one geometry instanced by a parent node (translated by `parent`) and its child
 * (translated by `child` relative to the parent), in a file whose <unit> is `meter_per_unit`.
 */
inline void write_dae(const std::filesystem::path& file, const Mesh& mesh, double meter_per_unit,
                      const Eigen::Vector3d& parent, const Eigen::Vector3d& child) {
  std::ostringstream positions, indices, out;
  positions.precision(17);
  for (const auto& v : mesh.vertices) positions << v.x() << " " << v.y() << " " << v.z() << " ";
  for (const auto& t : mesh.triangles) indices << t[0] << " " << t[1] << " " << t[2] << " ";
  out.precision(17);
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      << "<asset><unit name=\"u\" meter=\"" << meter_per_unit << "\"/><up_axis>Z_UP</up_axis></asset>\n"
      << "<library_geometries><geometry id=\"g\" name=\"g\"><mesh>\n"
      << "<source id=\"g-pos\"><float_array id=\"g-pos-arr\" count=\"" << 3 * mesh.vertices.size() << "\">"
      << positions.str() << "</float_array><technique_common><accessor source=\"#g-pos-arr\" count=\""
      << mesh.vertices.size()
      << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
      << "<vertices id=\"g-vtx\"><input semantic=\"POSITION\" source=\"#g-pos\"/></vertices>\n"
      << "<triangles count=\"" << mesh.triangles.size() << "\"><input semantic=\"VERTEX\" source=\"#g-vtx\" offset=\"0\"/><p>"
      << indices.str() << "</p></triangles>\n"
      << "</mesh></geometry></library_geometries>\n"
      << "<library_visual_scenes><visual_scene id=\"Scene\" name=\"Scene\">\n"
      << "<node id=\"n1\" name=\"carrier\"><translate>" << parent.x() << " " << parent.y() << " " << parent.z()
      << "</translate><instance_geometry url=\"#g\"/>\n"
      << "<node id=\"n2\" name=\"rider\"><translate>" << child.x() << " " << child.y() << " " << child.z()
      << "</translate><instance_geometry url=\"#g\"/></node>\n"
      << "</node></visual_scene></library_visual_scenes>\n"
      << "<scene><instance_visual_scene url=\"#Scene\"/></scene>\n</COLLADA>\n";
  write_text(file, out.str());
}

/// Exact volume of the tessellated torus made by `torus` below: n sin(2pi/n) R (m/2) r^2 sin(2pi/m)
/// (each sector is swept by straight chords; its volume is sin(2pi/n) times the polygon's first moment about the axis).
inline double tessellated_torus_volume(double major, double minor, int n, int m) {
  const double pi = 3.14159265358979323846;
  return n * std::sin(2 * pi / n) * major * 0.5 * m * minor * minor * std::sin(2 * pi / m);
}

/// Torus about the z axis: major radius R, tube radius r, n sectors around z, m around the tube; outward.
inline Mesh torus(double major, double minor, int n, int m) {
  const double pi = 3.14159265358979323846;
  Mesh mesh;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double theta = 2 * pi * i / n, phi = 2 * pi * j / m;
      const double rho = major + minor * std::cos(phi);
      mesh.vertices.emplace_back(rho * std::cos(theta), rho * std::sin(theta), minor * std::sin(phi));
    }
  auto id = [&](int i, int j) { return ((i % n) * m) + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

}  // namespace asmplan::geometry::testing
