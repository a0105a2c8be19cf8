// Aligning two motions: one reference segment and one target segment (or
// whole takes) under a criterion, with the DTW warping path and, per
// attention marker, its difference along the path: what the coach looks at.
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "match/WarpingPath.h"
#include "segment/Segment.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace md::analysis {

struct Alignment {
  features::Criterion criterion = features::Criterion::Distance;
  Segment reference, target;  // the aligned frame ranges (stored-frame indices)
  double cost = 0.0;          // raw accumulated DTW cost
  double normalized = 0.0;    // cost / the step pattern's normaliser
  match::WarpingPath path;    // (i, j) in segment frames: reference start + i, target start + j
  std::vector<std::string> markers;  // attention markers (joints for angle criteria)
  // per_marker[k][p]: marker k's difference at path point p, in the criterion's
  // unit (mm, mm/s, mm/s^2 or degrees): the per-marker quantity the criterion adds up.
  std::vector<std::vector<double>> per_marker;
};

// For long alignments (whole takes): cancellation, progress, and whether to
// compute per_marker (one N x M matrix per attention marker).
struct AlignControl {
  const std::atomic<bool>* cancel = nullptr;  // polled between markers and inside the DTW
  bool per_marker = true;
  std::function<void()> step;  // called after each attention marker's costs are added
};

// Throws std::invalid_argument for ranges outside the takes, match::Cancelled
// when control.cancel is raised.
Alignment align(const PreparedTake& reference, const Segment& referenceRange,
                const PreparedTake& target, const Segment& targetRange,
                const MatchSettings& settings, const AlignControl& control = {});

// The whole take as one segment.
Segment wholeTake(const PreparedTake& t);

// Throws std::invalid_argument naming the take when `range` is empty or not
// inside it.
void requireInside(const PreparedTake& take, const Segment& range);

}  // namespace md::analysis
