// Timing along an alignment, read from the warping path against a uniform
// stretch: if the novice danced the expert's motion at a constant tempo, the
// path would be the straight line j = s * i, s = (M - 1) / (N - 1). Where the
// path runs above that line the novice reaches the expert's pose later than
// the constant tempo would: the novice is behind. The lag is stated on the
// expert's clock: at reference frame i the novice shows the pose the uniform
// stretch would put at reference frame j(i) / s, so
//   lag(i) = (j(i) / s - i) / reference rate,
// j(i) the mean target frame of the path points of reference frame i.
// The overall tempo ratio compares the durations (novice / expert).
#pragma once

#include "analysis/Alignment.h"

#include <vector>

namespace md::analysis {

struct Timing {
  double reference_duration_s = 0.0;  // N / reference rate
  double target_duration_s = 0.0;     // M / target rate
  double tempo_ratio = 1.0;           // target / reference duration: > 1 the novice is slower
  // Per reference frame i (0..N-1): positive = the novice is behind (late), ms.
  std::vector<double> lag_ms;
};

// Throws std::invalid_argument for an empty path, a path outside the aligned
// ranges or a rate that is not positive.
Timing timing(const Alignment& alignment, double reference_rate_hz, double target_rate_hz);

}  // namespace md::analysis
