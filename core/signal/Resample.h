// Resampling a take to another frame rate, so takes recorded at different rates
// (e.g. 80 Hz and 200 Hz) can be compared frame by frame.
#pragma once

#include "io/Take.h"
#include "signal/Options.h"

namespace md::signal {

// Returns `take` sampled at rate_hz: output frame k lies at time k / rate_hz from the first
// input frame, for every k with k / rate_hz <= (frames - 1) / take.rate_hz. Each valid run of
// each marker is interpolated by a cubic spline through all of its samples (`end` conditions,
// not-a-knot by default; runs of 2 samples are linear). Validity is conservative: an output
// sample is valid only if the input samples on both sides of it were valid (or it falls
// exactly on a valid input sample), so no output sample is invented inside or next to a gap.
// Downsampling does not anti-alias: low-pass first (lowPass) as clean() does.
// Events keep their time; their frame numbers are mapped to the new rate relative to
// first_frame, which stays as it is. Everything else is copied.
Take resample(const Take& take, double rate_hz, SplineEnd end = SplineEnd::NotAKnot);

}  // namespace md::signal
