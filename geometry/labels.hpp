#pragma once
/// Task labels and the base role from part names (SPEC 2).
#include <optional>
#include <string>
#include <vector>

#include "geometry/assembly.hpp"

namespace asmplan::geometry {

/**
 * Lower-case words of a part name: split at every non-alphanumeric character, at a lower-to-upper
 * case change ("BasePlate") and between letters and digits ("bolt3"). "M3_Screw-02" -> m, 3, screw, 02.
 */
std::vector<std::string> name_words(const std::string& name);

/// The label the first label word of the name gives (screw, bolt, nut, plate, washer -> plate), else graspable.
TaskLabel label_from_name(const std::string& name);

/// True when the name has the word "base".
bool name_says_base(const std::string& name);

/**
 * Index of the base (SPEC 2): the part named `named` when given; else the largest-volume part among
 * those whose name has the word "base"; else the largest-volume part. Ties go to the lower index.
 * A choice among several "base" names adds an assembly-level Finding `base`.
 * @pre parts non-empty; `named`, when given, is the name of one of them.
 */
std::size_t choose_base(const std::vector<Part>& parts, const std::optional<std::string>& named,
                        std::vector<Finding>& findings);

}  // namespace asmplan::geometry
