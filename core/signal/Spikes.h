// Spike removal: samples a marker could not have reached at the speed limit
// become gaps. A single bad sample makes two fast steps (in and out); the sample
// between them is the outlier, not its neighbours, so fast steps are judged
// against a trusted track rather than sample by sample (see removeSpikes).
#pragma once

#include "io/Take.h"
#include "signal/Options.h"
#include "signal/Ranges.h"

#include <cstdint>
#include <vector>

namespace md::signal {

struct SpikeReport {
  std::vector<MarkerRange> removed;         // consecutive removed rows, per marker
  std::vector<int64_t> removed_per_marker;  // samples removed, one entry per marker
  int64_t total() const;
};

// For each marker: the valid samples, in order, are split into segments at every step
// faster than max_speed_mm_s (distance / time between consecutive valid samples, so gaps
// count as time). The longest segment is trusted; walking outwards from it, a sample is kept
// when it is within max_speed * elapsed time of the last kept sample, otherwise it becomes a
// gap (NaN, invalid). A single-sample spike thus loses only itself and a several-sample
// excursion the whole excursion. A jump that never returns loses, on the side away from the
// longest steady stretch, the samples until the new track could have been reached at the
// limit; the gap that leaves is then reported, filled or not, like any other.
SpikeReport removeSpikes(Positions& positions, Validity& valid, double rate_hz,
                         const SpikeOptions& options = {});
SpikeReport removeSpikes(Take& take, const SpikeOptions& options = {});

}  // namespace md::signal
