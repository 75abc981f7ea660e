#pragma once
/// The 14-part chainsaw-like product after the report's Fig. 3 (Kiyokawa et al., CASE 2024), in
/// millimetres: P1 base housing, P2 motor in a bore of P1, P3 cover over the motor's flange, P14
/// motor cover in an L-shaped seat of P1, P4-P8 bolts through P3 and P9-P13 bolts through P14 into
/// blind holes of P1. Dimensions, contacts and ground truth: datasets/chainsaw/README.md.
#include "datasets/dataset.hpp"

namespace asmplan::datasets {

/// The product with modest tessellation: bolts and their holes 32 segments, motor and bore 48.
Dataset chainsaw();

/// The same product with every curved surface 10x finer (320 / 480 segments): the benchmark input.
/// Same parts, labels, contacts and ground truth as chainsaw(); volumes within 1 %.
Dataset chainsaw_fine();

}  // namespace asmplan::datasets
