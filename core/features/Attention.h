// Attention markers (method.md): the n markers of the reference segment with
// the longest path travelled in the waist frame (for distance, distance
// variance, velocity, acceleration), or the n joints with the largest
// cumulative absolute angle change (for the angle criteria); or an explicit
// list by name. Rankings are complete and ordered, so the top-n lists for
// growing n are nested (the CostAccumulator relies on it).
#pragma once

#include "features/Criterion.h"
#include "features/SegmentFeatures.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace md::features {

// Per marker: sum over frames of |p''(f+1) - p''(f)| (mm; NaN if the marker has no data).
Eigen::VectorXd pathLengths(const SegmentFeatures& R);
// Per joint: sum over frames of |theta(f+1) - theta(f)| (degrees).
Eigen::VectorXd angleChanges(const SegmentFeatures& R);

// Indices sorted by decreasing score; ties keep index order; NaN scores last.
std::vector<int> rankByScore(const Eigen::VectorXd& score);
// The full ranking in the index space of `c` (joints for angle criteria).
// Combined has no single space: std::invalid_argument.
std::vector<int> ranking(const SegmentFeatures& R, Criterion c);
// The first n of the ranking (all when n exceeds the count).
std::vector<int> topN(const std::vector<int>& ranking, int n);

// Indices of the named markers (or joints, for angle criteria) in R. Throws
// std::invalid_argument naming an unknown name and listing the valid ones.
std::vector<int> attentionByName(const SegmentFeatures& R, Criterion c,
                                 const std::vector<std::string>& names);

// What CriterionOptions asks for with base criterion `c` (not Combined): the
// explicit list if given (names the space of `c` lacks are skipped when
// `skip_unknown`; used by combined, whose terms live in two spaces), else the
// top options.markers of the ranking.
std::vector<int> selectAttention(const SegmentFeatures& R, Criterion c,
                                 const CriterionOptions& options, bool skip_unknown = false);

}  // namespace md::features
