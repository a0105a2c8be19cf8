// The two aligned, cleaned motions as one take other tools can play: frame p
// holds the expert at the path's reference frame i_p and the novice at its
// target frame j_p, so both dancers move in step. Labels are prefixed with
// whose marker it is ("expert:LELB", "novice:LELB"); both dancers keep their
// own lab coordinates, and the novice is as recorded (a mirrored
// comparison's reflected copy is reflected back), so every label names the
// dancer's real marker. Saved with io::writeC3d / io::writeTrc.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/PreparedTake.h"
#include "io/Take.h"

namespace md::analysis {

inline constexpr const char* kExpertPrefix = "expert:";
inline constexpr const char* kNovicePrefix = "novice:";

// `target` and `mirrored` as for computeFindings(). The rate is the
// reference's: frame p is at p / rate, a time along the path (not either
// dancer's clock). Throws std::invalid_argument when the alignment does not
// fit the takes.
Take alignedMotions(const PreparedTake& reference, const PreparedTake& target,
                    const Alignment& alignment, bool mirrored);

}  // namespace md::analysis
