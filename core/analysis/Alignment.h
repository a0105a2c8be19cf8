// Aligning two motions: one reference segment and one target segment (or
// whole takes) under a criterion, with the DTW warping path and, per
// attention marker, its difference along the path: what the coach looks at.
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "match/PathMethod.h"
#include "match/WarpingPath.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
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

// For long alignments (whole takes): cancellation, progress, whether to
// compute per_marker (along the path only: O(path x markers)), threads, and
// the largest alignment to attempt.
struct AlignControl {
  const std::atomic<bool>* cancel = nullptr;  // polled inside the DTW, every few rows
  bool per_marker = true;
  // Progress: called once per attention marker (n times, evenly over the
  // DTW's first pass), from its worker threads but never concurrently.
  std::function<void()> step;
  // Workers of the DTW (parallel strips): 0 = all cores, 1 = the calling thread.
  unsigned threads = 0;
  // Alignments visiting more DTW cells than this (N x M, or the band's area)
  // are refused: 1e10 cells is about half a minute on two cores (two
  // 100,000-frame takes without a band; two 20-minute 200 Hz takes with a
  // 10 % band). 0: no limit.
  double max_cells = 1e10;
};

// How much an alignment costs before it runs: DTW cells (the band's area),
// the path recovery's method and bytes, the local costs' bytes, and the time
// at a nominal rate.
struct AlignEstimate {
  double cells = 0;
  std::size_t path_bytes = 0, cost_bytes = 0;
  match::PathMethod path_method = match::PathMethod::DirectionMatrix;
  double seconds = 0;  // at kNominalCellsPerSecond per worker
};
inline constexpr double kNominalCellsPerSecond = 2e8;
// The path is kept as directions while they need at most this (or
// settings.dtw.path_memory_limit if smaller), else divide and conquer: the
// directions of a whole take would otherwise outweigh the takes themselves.
inline constexpr std::size_t kAlignPathBudget = std::size_t{256} << 20;
// align() computes both takes' features at once (two cores) when together
// they need at most this; longer takes one after the other, so two 10-minute
// 200 Hz takes align within 1 GB and two 30-minute ones within 2 GB.
inline constexpr double kAlignFeatureBudget = 512.0 * (1 << 20);
AlignEstimate estimateAlignment(int64_t referenceFrames, int64_t targetFrames,
                                const MatchSettings& settings, const AlignControl& control = {});

// Throws std::invalid_argument for ranges outside the takes or an alignment
// over more than control.max_cells cells (the message names the frames, the
// band, the cells, the memory and the time it would need), match::Cancelled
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
