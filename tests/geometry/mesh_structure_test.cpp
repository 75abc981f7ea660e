// PLY/OFF declared-count checks (geometry/mesh_structure.hpp, issue 12), byte by byte.
#include "geometry/mesh_structure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

namespace asmplan::geometry {
namespace {

const char* const kVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* const kFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string ply_header(const std::string& encoding, int vertices, int faces) {
  return "ply\nformat " + encoding + " 1.0\ncomment x\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

/// The tetrahedron as binary PLY; `last_index` replaces the last face's last index.
std::string binary_tetra(bool big, std::int32_t last_index = 3) {
  std::string out = ply_header(big ? "binary_big_endian" : "binary_little_endian", 4, 4);
  const auto put = [&](const void* value, std::size_t size) {
    char bytes[8];
    std::memcpy(bytes, value, size);
    if (big) std::reverse(bytes, bytes + size);  // the host is little-endian (x86-64, aarch64)
    out.append(bytes, size);
  };
  const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& corner : corners)
    for (float c : corner) put(&c, 4);
  const std::int32_t faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, last_index}};
  for (const auto& face : faces) {
    out += '\x03';
    for (std::int32_t i : face) put(&i, 4);
  }
  return out;
}

std::optional<std::string> ply(const std::string& content) { return counted_structure_problem(CountedFormat::ply, content); }
std::optional<std::string> off(const std::string& content) { return counted_structure_problem(CountedFormat::off, content); }

TEST(MeshStructure, WellFormedFilesPass) {
  EXPECT_EQ(ply(ply_header("ascii", 4, 4) + kVertices + kFaces), std::nullopt);
  EXPECT_EQ(ply(binary_tetra(false)), std::nullopt);
  EXPECT_EQ(ply(binary_tetra(true)), std::nullopt);
  EXPECT_EQ(off(std::string("OFF\n# comment\n4 4 6\n") + kVertices + kFaces), std::nullopt);
  EXPECT_EQ(off(std::string("OFF 4 4 0\n") + kVertices + kFaces), std::nullopt);  // counts on the keyword line
  EXPECT_EQ(off(std::string("4 4 0\n") + kVertices + kFaces), std::nullopt);      // no keyword (allowed)
  EXPECT_EQ(off(std::string("nOFF\n3\n4 4 0\n") + kVertices + kFaces), std::nullopt);
  EXPECT_EQ(off("COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n0 1 0 255 0 0 255\n0 0 1 255 0 0 255\n" + std::string(kFaces)),
            std::nullopt);
}

TEST(MeshStructure, MissingElementsAreCountedExactly) {
  // One face short, by one token: the walk counts elements, not bytes.
  EXPECT_EQ(ply(ply_header("ascii", 4, 4) + kVertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2\n"),
            "PLY header declares 4 'face' elements but the file holds only 3");
  std::string cut = binary_tetra(true);
  cut.pop_back();
  EXPECT_EQ(ply(cut), "PLY header declares 4 'face' elements but the file holds only 3");
  EXPECT_EQ(ply(ply_header("binary_little_endian", 1000000000, 0) + std::string(30, '\0')),
            "PLY header declares 1000000000 'vertex' elements but the file holds only 2");
  // A fifth vertex declared: the first face line reads as it, so a face goes missing at the end.
  EXPECT_EQ(off(std::string("OFF\n5 4 0\n") + kVertices + kFaces), "OFF header declares 4 faces but the file holds only 3");
  EXPECT_EQ(off("OFF\n4 1 0\n0 0 0\n1 0\n0 1 0\n0 0 1\n3 0 1 2\n"), "OFF vertex 1 has fewer than 3 coordinates");
  EXPECT_EQ(off(std::string("OFF\n4 5 0\n") + kVertices + kFaces), "OFF header declares 5 faces but the file holds only 4");
  EXPECT_EQ(off(std::string("OFF\n4 1 0\n") + kVertices + "4 0 1 2\n"), "OFF face 0 declares 4 corners but lists 3");
  EXPECT_EQ(off("OFF\n4\n"), "OFF file ends before its vertex, face and edge counts");
}

TEST(MeshStructure, FaceIndicesNameDeclaredVertices) {
  EXPECT_EQ(ply(binary_tetra(false, 4)), "PLY face 3 uses vertex index 4 but only 4 vertices are declared");
  EXPECT_EQ(ply(binary_tetra(true, -2)), "PLY face 3 uses vertex index -2 but only 4 vertices are declared");
  EXPECT_EQ(off(std::string("OFF\n4 1 0\n") + kVertices + "3 0 1 4\n"), "OFF face 0 uses vertex index 4 but only 4 vertices are declared");
  // Text files: the index is named as written when it is out of range or no integer at all.
  EXPECT_EQ(ply(ply_header("ascii", 4, 4) + kVertices + "3 0 2 1\n3 0 1 3\n3 0 3 -1\n3 1 2 3\n"),
            "PLY face 2 uses vertex index -1 but only 4 vertices are declared");
  EXPECT_EQ(ply(ply_header("ascii", 4, 4) + kVertices + "3 0 2 1\n3 0 1 x\n3 0 3 2\n3 1 2 3\n"),
            "PLY face 1: vertex index 'x' is not an integer");
  EXPECT_EQ(off(std::string("OFF\n4 1 0\n") + kVertices + "3 0 1 2.5\n"), "OFF face 0: vertex index '2.5' is not an integer");
}

TEST(MeshStructure, MalformedHeadersAreNamed) {
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 1e9\nend_header\n"),
            "PLY header: element 'vertex' has count '1e9', not a whole number");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"), "PLY header: unknown property type 'quad'");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"), "PLY header has no end_header line");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\nend_header\n1 0\n"),
            "PLY header: list count type 'float' is not an integer type");
  EXPECT_EQ(off("OFF\n4 x 0\n"), "OFF header: 'x' where a count was expected");
  // Found by fuzz_mesh_reader: a mangled `property` line was skipped here but not by assimp, which
  // then read another layout and aborted.
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\npxroperty float y\nend_header\n0\n"),
            "PLY header: unknown line starting 'pxroperty'");
  // Found by fuzz_mesh_structure: an element without properties takes no bytes, so nothing bounded
  // its count and the walk never ended.
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement face 16346852074507701817\nend_header\n"),
            "PLY header: element 'face' declares 16346852074507701817 entries but no properties");
}

TEST(MeshStructure, FormatByExtensionThenBySignature) {
  EXPECT_EQ(counted_format(".PLY", "", false), CountedFormat::ply);
  EXPECT_EQ(counted_format(".off", "", false), CountedFormat::off);
  EXPECT_EQ(counted_format(".stl", "ply\n", false), CountedFormat::none);  // an importer claims .stl
  EXPECT_EQ(counted_format(".xyz", "ply\n", true), CountedFormat::ply);
  EXPECT_EQ(counted_format("", "OFF\n", true), CountedFormat::off);
  EXPECT_EQ(counted_format(".xyz", "solid", true), CountedFormat::none);
}

}  // namespace
}  // namespace asmplan::geometry
