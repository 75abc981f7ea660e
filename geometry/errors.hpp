#pragma once
/// Failure families shared by every module (DESIGN: conventions).
/// Messages are one line and name the file, part or field at fault; the CLIs
/// map InputError to exit code 2 and anything else to exit code 1.
#include <stdexcept>
#include <string>

namespace asmplan {

/// Bad input: a file, field, mesh or option the user can fix.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace geometry {
/// A mesh file that is missing, unreadable, empty or geometrically unusable.
class MeshError : public InputError {
 public:
  using InputError::InputError;
};
/// An assembly manifest with a wrong field, unit or reference.
class ManifestError : public InputError {
 public:
  using InputError::InputError;
};
}  // namespace geometry

}  // namespace asmplan
