#pragma once
/// Serial arms from URDF files through urdfdom (SPEC 5.9: "any serial arm from a URDF").
#include <filesystem>
#include <string>

#include "motion/arm.hpp"

namespace asmplan::motion {

/**
 * The chain of joints from `base_link` down to `tip_link` of a URDF file. URDF lengths are metres
 * and are converted to mm (prismatic limits too); frame B is `base_link`'s frame and the flange F
 * is `tip_link`'s frame. Fixed joints are folded into the next movable joint's origin (or into the
 * flange offset after the last one); `continuous` joints get the limits [-pi, pi], which reach
 * every orientation. Only revolute, continuous, prismatic and fixed joints may lie on the chain.
 * urdfdom's own log output is captured, never printed: its first error becomes the message.
 * @throws ArmError (one line naming the file, and the link or joint at fault) when the file cannot
 *         be read or parsed, a link is missing, `tip_link` is not below `base_link`, the chain has
 *         no movable joint, or a joint is floating, planar, mimics another, has a zero axis or
 *         lower > upper.
 */
SerialChain urdf_chain(const std::filesystem::path& file, const std::string& base_link,
                       const std::string& tip_link);

/// urdf_chain of a URDF text already read (from `file`, which the messages name): a cell read on
/// MPI rank 0 carries its arm's URDF text to the other ranks (ArmDescription::urdf_xml).
SerialChain urdf_chain_from_xml(const std::string& xml, const std::filesystem::path& file, const std::string& base_link,
                                const std::string& tip_link);

/// The text of a URDF file. @throws ArmError naming the file when it cannot be read.
std::string read_urdf(const std::filesystem::path& file);

}  // namespace asmplan::motion
