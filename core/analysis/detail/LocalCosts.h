// The criterion's local costs of a reference segment R (rows i) against a
// target range T (columns j), as align(), searchMotion() and identification
// feed them to the DTW: computed a row (or a piece of one) at a time into the
// DTW's own buffers, never an N x M matrix.
#pragma once

#include "features/Criterion.h"
#include "features/LocalCost.h"
#include "features/SegmentFeatures.h"
#include "match/CostSource.h"

#include <functional>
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

// The whole N x M matrix of localCostRows(), for callers that ask for it
// explicitly (prefer costView: no N x M buffer): handed to `use` as row-major
// memory (stride M) that lives only for the call. `poll` is called every few
// rows (it may throw to cancel), `afterMarker` once per attention marker as
// the rows progress (progress).
void withLocalCosts(const features::SegmentFeatures& R, const features::SegmentFeatures& T,
                    const features::CriterionOptions& opts, const std::string& targetFile,
                    const std::function<void()>& poll, const std::function<void()>& afterMarker,
                    const std::function<void(const double* data)>& use);

// The features of `s` for the given markers and joints only (indices into s,
// in that order): what a whole take's alignment keeps while the other take's
// features are computed.
features::SegmentFeatures subsetFeatures(const features::SegmentFeatures& s,
                                         const std::vector<int>& markers,
                                         const std::vector<int>& joints);

}  // namespace md::analysis::detail
