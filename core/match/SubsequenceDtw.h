// Subsequence DTW: the query (a reference segment, N frames, rows i) may start
// and end anywhere in the long target (M frames, columns j). The cost of a
// match [s, e] is the closed DTW of the query against target[s..e] with the
// same step pattern, normalised by N.
#pragma once

#include "match/CostSource.h"
#include "match/DtwOptions.h"
#include "match/WarpingPath.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace md::match {

struct SubsequenceOptions {
  // Asymmetric by default: its weight sum is exactly N whatever the span, so
  // "normalised by N" compares spans fairly; Symmetric2's weight sum N + span
  // favours short spans (docs/dtw.md). band_percent is ignored here.
  DtwOptions dtw{.step = StepPattern::Asymmetric};
  std::size_t k = 1;       // number of best non-overlapping matches wanted
  bool with_paths = true;  // also recover each match's warping path
};

struct SubsequenceMatch {
  Index start = 0, end = 0;  // target frames, inclusive
  double cost = 0;           // raw accumulated cost
  double normalized = 0;     // cost / N
  WarpingPath path;          // (0,start) ... (N-1,end), target indices absolute
};

// Per end frame e: the best raw cost of a match ending at e and its start.
struct SubsequenceProfile {
  Eigen::VectorXd cost;
  std::vector<Index> start;
};

SubsequenceProfile subsequenceProfile(const CostView& d, const SubsequenceOptions& opts = {});

// Up to k matches, best first; each later one does not overlap (share a
// target frame with) any earlier one. Fewer when no more fit or none is
// feasible. Linear memory in M for the search; paths via dtwPath on the span.
std::vector<SubsequenceMatch> subsequenceDtw(const CostView& d,
                                             const SubsequenceOptions& opts = {});
std::vector<SubsequenceMatch> subsequenceDtw(const CostRef& d, const SubsequenceOptions& opts = {});

}  // namespace md::match
