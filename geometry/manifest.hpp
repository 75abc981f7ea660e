#pragma once
/// The asmplan.assembly manifest, version 1 (docs/formats.md).
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"

namespace asmplan::geometry {

struct ManifestPart {
  std::string name;
  std::filesystem::path mesh;      ///< resolved against the manifest's folder; exists (checked)
  std::optional<TaskLabel> label;  ///< nullopt: from the name (SPEC 2)
  /// Assembled pose: mesh point p (in the manifest unit) goes to pose * p; translation in the manifest unit.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct Manifest {
  std::string unit;                 ///< one of m, cm, mm, in
  std::optional<std::string> base;  ///< name of one of `parts`
  std::vector<ManifestPart> parts;  ///< non-empty, unique names
};

/**
 * Reads and validates a manifest: required `format` ("asmplan.assembly"), `version` (1), `unit`,
 * `parts` (non-empty; each with `name`, `mesh`, optional `label`, `pose`); optional `base`; unknown
 * fields are errors (a misspelt `pose` must not silently become the identity).
 * Pose: {"translation": [x,y,z], "rpy": [r,p,y]} (each optional, radians, R = Rz(y) Ry(p) Rx(r), the
 * mesh is rotated about its own origin, then translated), or {"matrix": 4x4 row-major, rigid}.
 * @throws ManifestError "<file>: <field path>: <problem>", e.g. "a.json: parts[2].pose.rpy: expected 3 numbers".
 */
Manifest read_manifest(const std::filesystem::path& file);

}  // namespace asmplan::geometry
