// A stretch of a take as a take of its own, optionally thinned: the
// segmentation's coarse search reads a whole take at a few tens of hertz, and
// its refinement reads short windows at the full rate, so neither computes
// features for more frames than it uses.
#pragma once

#include "io/Take.h"

#include <cstdint>

namespace md::segment {

// Stored frames first..last (inclusive) of `take`; with step > 1 each output
// frame is the mean of `step` consecutive frames (the last ones: those up to
// `last`), at rate / step: a box low-pass before thinning. A sample is valid
// when every frame it averages is. Names, labels and units are kept; events
// are dropped. Throws std::out_of_range for a bad range or step < 1.
Take takeRows(const Take& take, int64_t first, int64_t last, int step = 1);

}  // namespace md::segment
