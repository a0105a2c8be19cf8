// Zero-phase low-pass of a whole take: each marker's coordinates are filtered
// over each valid run separately, since filtering across a gap would smear the
// NaNs (or whatever stands in for them) into the measured samples.
#pragma once

#include "io/Take.h"
#include "signal/Butterworth.h"
#include "signal/Options.h"
#include "signal/Ranges.h"

#include <cstdint>
#include <vector>

namespace md::signal {

struct FilterReport {
  double cutoff_used_hz = 0.0;      // per pass, after the optional correction
  FilterCoefficients coefficients;  // the per-pass design actually used
  int64_t runs_filtered = 0;
  std::vector<MarkerRange> reduced_padding;  // runs filtered with padlen = length - 1
  std::vector<MarkerRange> unfiltered;       // runs shorter than min_run_samples, left as is
};

// filtfilt (SciPy defaults) of x, y and z of every valid run of every marker. A run of
// length L <= 3 * (order + 1) cannot take SciPy's default padding; it is filtered with the
// longest padding SciPy would accept, padlen = L - 1, and listed in reduced_padding. Runs
// shorter than options.min_run_samples are left unchanged and listed in unfiltered.
// Allocates one workspace per call, never per run or sample.
FilterReport lowPass(Positions& positions, const Validity& valid, double rate_hz,
                     const FilterOptions& options = {});
FilterReport lowPass(Take& take, const FilterOptions& options = {});

}  // namespace md::signal
