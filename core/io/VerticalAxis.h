// The lab's vertical axis: read from the file when it says so, otherwise
// detected from the markers; and the proper rotation that brings a y-up take
// into MotionDiff's z-up convention.
#pragma once

#include "io/Take.h"

#include <optional>
#include <string>

namespace md::io {

// Parses a C3D screen-axis string such as "+Z", "-Y" or "Z" (nullopt if not one).
std::optional<Axis> parseScreenAxis(const std::string& s);

// Heuristic, in order:
//  1. head markers (names with HEAD/FHD/BHD) above foot markers (TOE/HEE/ANK/FOOT/MT5):
//     the axis of the largest head-minus-feet mean difference, if it exceeds 300 mm;
//  2. the point cloud: the axis with the largest median per-frame extent across
//     markers (people are taller than they are wide, whatever they walk along),
//     accepted only when it beats the runner-up by 20 %;
//  3. otherwise Z (the C3D convention).
// `why`, when given, receives a short sentence saying which rule decided.
Axis detectVerticalAxis(const Take& take, std::string* why = nullptr);

// Rotates a y-up take by +90 degrees about X, (x, y, z) -> (x, -z, y), so the old
// +Y points along +Z. A proper rotation (det +1): handedness is kept, which an
// axis swap would break. Gaps stay NaN. Sets take.vertical to Z. No-op if the
// take is not y-up.
void rotateYUpToZUp(Take& take);

}  // namespace md::io
