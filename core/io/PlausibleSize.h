// Whether a take is the size of a person in the unit it was read in. BVH
// stores no unit and some C3D files leave POINT:UNITS out, so a wrong unit
// shows only as a figure 10 or 100 times too small or too large; every
// distance to another take is then off by that factor.
#pragma once

#include "io/Take.h"

#include <optional>
#include <string>

namespace md::io {

// A take's size at its median frame (frames with two valid markers or more),
// in mm: the largest side of the markers' box, and their span along the
// take's vertical axis. Medians, so a ghost marker or a few bad frames do not
// make a person a giant. Zero without such a frame.
struct TakeSize {
  double largest_side_mm = 0;
  double height_mm = 0;
};
TakeSize medianFrameSize(const Take& take);

// A warning when a take of ten markers or more is of no person's size: no
// side reaches 0.5 m (a person lying down still spans more) or it is over
// 3 m tall (two people side by side are not taller than one). It names the
// size, the unit the take was read in and, for BVH, that the user may give
// the file's unit; nullopt otherwise.
std::optional<std::string> implausibleSizeWarning(const Take& take);

}  // namespace md::io
