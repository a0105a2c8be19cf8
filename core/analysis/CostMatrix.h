// The local cost matrix of an aligned pair, small enough to draw: the
// criterion's d(i, j) (exactly what the DTW of align() accumulated) for every
// reference frame i x target frame j of the two aligned ranges, reduced to at
// most `max_side` cells per axis by averaging blocks of frames. Computed one
// reference row at a time, so a whole take's N x M matrix is never held; above
// `exact_cells` cells, each block averages an evenly spread grid of at most
// samples x samples of its cells (two whole takes would otherwise take minutes).
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "features/Criterion.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace md::analysis {

struct ReducedCostMatrix {
  int rows = 0, cols = 0;                  // cells per axis (<= max_side)
  int64_t ref_frames = 0, tgt_frames = 0;  // N, M: frames of the aligned ranges
  // rows x cols, row-major: the mean of the finite costs of each block; NaN
  // for a block without one (a marker with no data).
  std::vector<float> cells;
  float min = 0.0f, max = 0.0f;  // over the finite cells (0, 0 when none)

  bool empty() const { return cells.empty(); }
  float at(int r, int c) const {
    return cells[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)];
  }
  // The cell holding reference frame i / target frame j (segment frames, 0-based).
  // Blocks are floor(i * rows / N): sizes differ by at most one frame.
  int rowOf(int64_t i) const { return static_cast<int>(i * rows / ref_frames); }
  int colOf(int64_t j) const { return static_cast<int>(j * cols / tgt_frames); }
};

struct CostMatrixOptions {
  int max_side = 512;                         // cells per axis at most (>= 1)
  const std::atomic<bool>* cancel = nullptr;  // polled per reference row
  double exact_cells = 1 << 26;               // N x M up to this: every cell (about 0.1-0.3 s)
  int64_t samples = 8;                        // frames per block and axis beyond it
};

// From features already computed: R's ranking picks the attention, as in
// features::segmentCost. Combined needs `scales` (std::invalid_argument
// otherwise). Throws match::Cancelled when options.cancel is raised.
ReducedCostMatrix reducedCostMatrix(const features::SegmentFeatures& R,
                                    const features::SegmentFeatures& T,
                                    const features::CriterionOptions& criterion,
                                    const CostMatrixOptions& options = {},
                                    const features::CriterionScales* scales = nullptr);

// The ranges as align() computes them (same features, attention and, for
// combined, scales). Throws std::invalid_argument for ranges outside the takes
// or max_side < 1, match::Cancelled when options.cancel is raised.
ReducedCostMatrix reducedCostMatrix(const PreparedTake& reference, const Segment& referenceRange,
                                    const PreparedTake& target, const Segment& targetRange,
                                    const MatchSettings& settings,
                                    const CostMatrixOptions& options = {});

}  // namespace md::analysis
