// The criterion's local costs of a reference segment R (rows i) against a
// target range T (columns j), as align(), searchMotion() and identification
// feed them to the DTW: computed a row (or a piece of one) at a time into the
// DTW's own buffers, never an N x M matrix.
#pragma once

#include "features/Criterion.h"
#include "features/LocalCost.h"
#include "features/SegmentFeatures.h"
#include "match/CostSource.h"

#include <string>
#include <vector>

namespace md::analysis::detail {

// Combined estimates its scales from R alone (as features::segmentCost's
// callers do). Throws std::invalid_argument naming `targetFile` when T lacks
// an attention marker.
features::LocalCostRows localCostRows(const features::SegmentFeatures& R,
                                      const features::SegmentFeatures& T,
                                      const features::CriterionOptions& opts,
                                      const std::string& targetFile);

// A row filler over `rows` (which must outlive it); thread-safe.
match::CostView costView(const features::LocalCostRows& rows);

// The features of `s` for the given markers and joints only (indices into s,
// in that order): what a whole take's alignment keeps while the other take's
// features are computed.
features::SegmentFeatures subsetFeatures(const features::SegmentFeatures& s,
                                         const std::vector<int>& markers,
                                         const std::vector<int>& joints);

}  // namespace md::analysis::detail
