// The findings of a comparison: what the GUI's Findings panel and
// `motiondiff-cli report` both compute from one analysis::compare result, so
// they cannot differ. The alignment is judged on the takes as compare() saw
// them: the target's mirrored copy when the comparison is mirrored, both
// restricted to their common landmarks when their marker sets differ; the
// expert's repeats of the motion (segments with its label) give the corridor.
#pragma once

#include "analysis/Comparison.h"
#include "analysis/Findings.h"
#include "analysis/PreparedTake.h"
#include "segment/Segment.h"

#include <vector>

namespace md::analysis {

// `compared` is the take the comparison aligned: the novice's take, or
// mirroredCopy() of it when c.mirrored. `reference_segments` are the expert's
// motions as the coach has them (the request's); the repeats of the compared
// motion among them are aligned with `settings` (those of the request; with
// criterion auto, the criterion c used) for the expert corridor. Whole takes have no repeats.
// Throws std::invalid_argument when the comparison does not fit the takes.
Findings comparisonFindings(const PreparedTake& reference, const PreparedTake& compared,
                            const Comparison& c, const MatchSettings& settings,
                            const std::vector<Segment>& reference_segments,
                            const FindingsOptions& options = {});

// The take markers a finding is about, to highlight them: for a marker its
// own, for a joint the markers of its three points; the expert's in the
// reference take, the novice's in the novice's take as recorded (a mirrored
// comparison's other side). Empty for timing and tempo.
struct FindingMarkers {
  std::vector<int> reference, novice;
};
FindingMarkers findingMarkers(const Findings& findings, const Finding& finding,
                              const PreparedTake& reference, const PreparedTake& compared);

}  // namespace md::analysis
