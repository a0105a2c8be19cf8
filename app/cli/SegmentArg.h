// A motion named on the command line: `S..E` (0-based stored frames, end
// inclusive, as in the segment files), a label of the take's segment file
// (its first segment with that label; LABEL#2 the second), or nothing (the
// whole take).
#pragma once

#include "analysis/PreparedTake.h"
#include "segment/Segment.h"

#include <string>

namespace md::cli {

// Throws ArgError naming the take when the label is not in its segments.
Segment resolveSegment(const analysis::PreparedTake& take, const std::string& spec);

}  // namespace md::cli
