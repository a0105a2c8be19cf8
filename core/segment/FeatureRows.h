// A time slice of per-segment features, optionally thinned to every step-th
// frame: segmentation searches at a coarse rate (the cleaned motion holds
// nothing above the low-pass cutoff) and refines at the full rate, without
// computing features twice.
#pragma once

#include "features/SegmentFeatures.h"

namespace md::segment {

// Every per-frame matrix over rows first..last (indices into f's frames,
// inclusive), thinned to one row per `step`: row r is the mean of rows
// first + r*step .. first + r*step + step - 1 (up to last), a box low-pass
// before thinning, so that the phase of the thinning grid matters little.
// first/last/rate_hz describe the result (stored frames of each row's first
// sample). Throws std::out_of_range for a bad range or step < 1.
features::SegmentFeatures featureRows(const features::SegmentFeatures& f, int first, int last,
                                      int step = 1);

// The thinning step that brings `rate_hz` down to no less than `targetHz`
// (at least 1).
int decimationStep(double rate_hz, double targetHz);

}  // namespace md::segment
