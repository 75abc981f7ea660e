#include "geometry/mesh_reader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

#include "geometry/errors.hpp"

namespace asmplan::geometry {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw MeshError(file.string() + ": " + what);
}

/// Checks what assimp would only report vaguely: existence, type, size, permission.
void check_readable(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(file, "no such file");
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "not a regular file");
  if (std::filesystem::file_size(file, ec) == 0) fail(file, "empty file");
  if (!std::ifstream(file, std::ios::binary)) fail(file, "cannot open for reading");
}

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return Eigen::Affine3d(out);
}

/// glTF ids assimp uses for unnamed glTF nodes and meshes: "nodes[3]", "meshes[0]".
bool is_gltf_id(const std::string& name) {
  for (const std::string prefix : {"nodes[", "meshes["}) {
    if (!name.starts_with(prefix) || !name.ends_with("]") || name.size() == prefix.size() + 1) continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 1);
    if (std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) return true;
  }
  return false;
}

/// Assimp invents these when the file has no name for a node or mesh.
bool is_placeholder_name(const std::string& name, const std::filesystem::path& file) {
  return name.empty() || name == "defaultobject" || name.front() == '<' || name.front() == '$' ||
         name == file.filename().string() || is_gltf_id(name);
}

/// Appends the triangles of `mesh`, mapped by `pose`, to `out`.
void append_triangles(const aiMesh& mesh, const Eigen::Affine3d& pose, Mesh& out) {
  const int offset = static_cast<int>(out.vertices.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    out.vertices.push_back(pose * Eigen::Vector3d(p.x, p.y, p.z));
  }
  const bool mirrored = pose.linear().determinant() < 0.0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    const int a = offset + static_cast<int>(face.mIndices[0]);
    const int b = offset + static_cast<int>(face.mIndices[1]);
    const int c = offset + static_cast<int>(face.mIndices[2]);
    out.triangles.push_back(mirrored ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
  }
}

void collect_nodes(const aiScene& scene, const aiNode& node, const Eigen::Affine3d& parent,
                   const std::filesystem::path& file, std::vector<NodeMesh>& out) {
  const Eigen::Affine3d global = parent * to_eigen(node.mTransformation);
  NodeMesh entry;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) append_triangles(*scene.mMeshes[node.mMeshes[i]], global, entry.mesh);
  if (!entry.mesh.triangles.empty()) {
    entry.name = node.mName.C_Str();
    if (is_placeholder_name(entry.name, file)) entry.name = scene.mMeshes[node.mMeshes[0]]->mName.C_Str();
    if (is_placeholder_name(entry.name, file)) entry.name.clear();
    out.push_back(std::move(entry));
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect_nodes(scene, *node.mChildren[i], global, file, out);
}

}  // namespace

std::vector<NodeMesh> read_node_meshes(const std::filesystem::path& file) {
  check_readable(file);
  Assimp::Importer importer;
  // CAD axes are the product's axes (removal directions are reported in them): keep Z-up files Z-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (scene == nullptr) fail(file, std::string("assimp cannot read it: ") + importer.GetErrorString());
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
    fail(file, "assimp read an incomplete scene (truncated or unsupported file?)");
  std::vector<NodeMesh> nodes;
  collect_nodes(*scene, *scene->mRootNode, Eigen::Affine3d::Identity(), file, nodes);
  if (nodes.empty()) fail(file, "no triangles");
  return nodes;
}

Mesh read_merged_mesh(const std::filesystem::path& file) {
  Mesh merged;
  for (const NodeMesh& node : read_node_meshes(file)) {
    const int offset = static_cast<int>(merged.vertices.size());
    merged.vertices.insert(merged.vertices.end(), node.mesh.vertices.begin(), node.mesh.vertices.end());
    for (const auto& t : node.mesh.triangles) merged.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return merged;
}

bool is_mesh_file(const std::filesystem::path& file) {
  return Assimp::Importer().IsExtensionSupported(file.extension().string());
}

}  // namespace asmplan::geometry
