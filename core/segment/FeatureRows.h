// A time slice of per-segment features, optionally thinned to every step-th
// frame: segmentation searches at a coarse rate (the cleaned motion holds
// nothing above the low-pass cutoff) and refines at the full rate, without
// computing features twice.
#pragma once

#include "features/SegmentFeatures.h"

namespace md::segment {

// Rows first, first + step, ... <= last (indices into f's frames, inclusive)
// of every per-frame matrix; first/last/rate_hz describe the result (first and
// last as stored frames). Throws std::out_of_range for a bad range or step < 1.
features::SegmentFeatures featureRows(const features::SegmentFeatures& f, int first, int last,
                                      int step = 1);

// The thinning step that brings `rate_hz` down to no less than `targetHz`
// (at least 1).
int decimationStep(double rate_hz, double targetHz);

}  // namespace md::segment
