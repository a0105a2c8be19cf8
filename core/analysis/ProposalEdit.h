// The coach's corrections of proposed segments before accepting them: two
// proposals merged into one, one split in two. Kept with the proposals
// (SegmentProposal.h) so that the GUI's timeline edits one data type; what
// a corrected proposal's score means is stated here, once.
#pragma once

#include "analysis/SegmentProposal.h"

#include <cstdint>
#include <utility>

namespace md::analysis {

// One proposal from the start of the earlier (by start frame) to the later
// end of the two; label, figure, mirroring and extra columns of the earlier.
// Its score is the lower of the two (the merged span is no surer than its
// weaker part), its cost the length-weighted mean.
Proposal mergeProposals(const Proposal& a, const Proposal& b);

// [start, at - 1] and [at, end]; each keeps everything else of `p` (a half
// is not re-scored: the coach decides). Throws std::invalid_argument unless
// start < at <= end.
std::pair<Proposal, Proposal> splitProposal(const Proposal& p, int64_t at);

}  // namespace md::analysis
