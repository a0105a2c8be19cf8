// Body-size normalisation (future work of the paper): dancers of different
// size make different waist-frame distances for the same figure. The measure is
// taken from the take itself: for each frame, the mean length of the marker
// set's size chains (dance41: waist front -> knee -> ankle on each leg, the leg
// length); the measure is the median over frames where every chain is tracked,
// robust to gaps and to bent knees in a few frames. Positions are scaled by
// standard / measure, so every body looks like the standard body
// (MarkerSet::standard_size_mm).
#pragma once

#include "body/BodyModel.h"
#include "io/Take.h"

#include <cstdint>

namespace md::body {

// The measure in mm over stored frames [first, last] (last < 0: to the end);
// NaN when the model has no size chain or no frame tracks them all.
double bodySize(const Take& take, const BodyModel& model, int64_t first = 0, int64_t last = -1);

// standard / measure; 1 when either is not a positive finite number.
double sizeScale(double measure_mm, double standard_mm);

}  // namespace md::body
