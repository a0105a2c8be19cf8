// Checks shared by the writers: a Take whose arrays disagree with its labels
// cannot be written meaningfully.
#pragma once

#include "io/Take.h"

namespace md::io::detail {

// Throws std::invalid_argument when positions, validity and labels disagree.
void requireConsistentShape(const Take& take, const char* what);

// Seconds of frame `index` on the file's own time base (frame 1 at t = 0),
// the base Event::time_s uses; 0 when the rate is unknown.
double frameTime(const Take& take, int64_t index);

}  // namespace md::io::detail
