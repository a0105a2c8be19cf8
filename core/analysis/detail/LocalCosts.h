// The criterion's local costs of a reference segment R (rows i) against a
// target range T (columns j), as align() and searchMotion() feed them to the
// DTW: handed to `use` as N x M row-major memory (stride M) that lives only
// for the call.
#pragma once

#include "features/Criterion.h"
#include "features/SegmentFeatures.h"

#include <functional>
#include <string>

namespace md::analysis::detail {

// `poll` is called between steps (it may throw to cancel); `afterMarker` after
// each attention marker's costs are added (progress). Throws
// std::invalid_argument naming `targetFile` when T lacks an attention marker.
void withLocalCosts(const features::SegmentFeatures& R, const features::SegmentFeatures& T,
                    const features::CriterionOptions& opts, const std::string& targetFile,
                    const std::function<void()>& poll, const std::function<void()>& afterMarker,
                    const std::function<void(const double* data)>& use);

}  // namespace md::analysis::detail
