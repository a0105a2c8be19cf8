// Marker-swap detection: the tracker sometimes exchanges the labels of two
// nearby markers (a left/right pair, two markers of one rigid group) mid-take.
// The data then jump: each marker's track continues along the other's path.
// For each candidate pair the detector walks the frames with a constant-velocity
// prediction from the two previous (already corrected) samples and asks which
// assignment explains the new samples: if keeping the labels leaves a residual
// above the jump threshold and exchanging them explains the samples far better
// (residual below `ratio` of it), the pair's identity toggles there. A toggle
// back ends the range. Smooth crossings of two tracks do not trigger (the
// straight residual stays small), nor does a single marker's spike (exchanging
// does not explain it). Swaps hidden inside a gap are not seen (the prediction
// restarts after every gap).
#pragma once

#include "body/BodyModel.h"
#include "io/Take.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace md::body {

struct SwapOptions {
  double min_jump_mm = 20.0;  // residual a swap must at least explain
  double robust_k = 8.0;      // ... and at least robust_k x the pair's median residual
  double ratio = 0.35;        // exchanged residual must be below ratio x kept residual
  bool lr_pairs = true;       // test the set's left/right pairs
  bool rigid_groups = true;   // test every pair inside a rigid group
};

struct MarkerSwap {
  int a = -1, b = -1;           // take marker indices, a < b
  int64_t first = 0, last = 0;  // stored frames (0-based, inclusive) with exchanged identity
  double jump_mm = 0.0;         // residual of keeping the labels at `first`
};

// The candidate pairs of a model (deduplicated, a < b).
std::vector<std::pair<int, int>> swapCandidates(const BodyModel& model,
                                                const SwapOptions& options = {});

std::vector<MarkerSwap> detectSwaps(const Take& take, const std::vector<std::pair<int, int>>& pairs,
                                    const SwapOptions& options = {});
std::vector<MarkerSwap> detectSwaps(const Take& take, const BodyModel& model,
                                    const SwapOptions& options = {});

// Exchanges the two markers' data (positions and validity) back over each range.
void undoSwaps(Take& take, const std::vector<MarkerSwap>& swaps);

}  // namespace md::body
