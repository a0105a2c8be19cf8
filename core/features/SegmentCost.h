// The local-cost matrix a reference/target segment pair gets under the
// CriterionOptions, including the combined criterion: a weighted sum of
// criteria, each divided by a scale that makes them commensurable (mm, mm/s,
// mm/s^2 and degrees differ by orders of magnitude). The scales come from the
// reference segments alone (median local cost among pairs of reference
// segments), never from target labels, so combining cannot leak the answer.
#pragma once

#include "features/Criterion.h"
#include "features/SegmentFeatures.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace md::features {

struct CriterionScales {
  int markers = 0;  // the attention size n they were estimated with
  std::array<double, 6> scale = {1, 1, 1, 1, 1, 1};  // in kBaseCriteria order
  double of(Criterion c) const;
  void set(Criterion c, double s);
};

struct ScaleOptions {
  int max_pairs = 40;         // reference pairs sampled (deterministically, evenly)
  int cells_per_pair = 4096;  // cells sampled (strided) from each pair's cost matrix
};

// For each criterion of options.combined: the median of sampled local costs
// d(i, j) between distinct reference segments (attention from the first of each
// pair, as in matching). One segment: compared with itself. A scale that is
// not a positive finite number becomes 1. Throws std::invalid_argument for no
// references.
CriterionScales estimateScales(const std::vector<SegmentFeatures>& references,
                               const CriterionOptions& options, const ScaleOptions& so = {});
// The same from features held elsewhere (no copies: a whole take's are large).
CriterionScales estimateScales(const std::vector<const SegmentFeatures*>& references,
                               const CriterionOptions& options, const ScaleOptions& so = {});

// N x M local costs of R (reference, whose ranking picks the attention) against T.
// Combined needs `scales` (std::invalid_argument otherwise, or when they were
// estimated for another n while the attention comes from the ranking).
Eigen::MatrixXd segmentCost(const SegmentFeatures& R, const SegmentFeatures& T,
                            const CriterionOptions& options,
                            const CriterionScales* scales = nullptr);

}  // namespace md::features
