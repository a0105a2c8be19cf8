// Butterworth low-pass design, coefficient for coefficient the same as
// scipy.signal.butter(order, Wn) with output='ba', so results can be checked
// against SciPy references.
#pragma once

#include "signal/Options.h"

#include <Eigen/Core>

namespace md::signal {

// Transfer function b(z)/a(z), highest power of z first (SciPy order), a[0] == 1.
struct FilterCoefficients {
  Eigen::VectorXd b;
  Eigen::VectorXd a;
};

// scipy.signal.butter(order, wn): wn is the cutoff as a fraction of Nyquist, 0 < wn < 1.
// Analog prototype poles -exp(i*pi*m/(2N)), m = -N+1, -N+3, ..., N-1; pre-warped cutoff
// 4*tan(pi*wn/2); bilinear transform with fs = 2 (SciPy's normalisation). Throws
// std::invalid_argument for order < 1 or wn outside (0, 1).
FilterCoefficients butter(int order, double wn);

// Low-pass at cutoff_hz for a signal sampled at rate_hz: butter(order, cutoff/(rate/2)).
FilterCoefficients butterworthLowpass(int order, double cutoff_hz, double rate_hz);

// Cutoff of each pass that puts the -3 dB point of `passes` cascaded passes at cutoff_hz
// (Winter's correction). The digital Butterworth has |H|^2 = 1 / (1 + (tan(pi f/fs) /
// tan(pi fc/fs))^(2N)), so solving |H|^(2 passes) = 1/2 at f = cutoff_hz gives exactly
//   tan(pi fc/fs) = tan(pi cutoff/fs) / C,   C = (2^(1/passes) - 1)^(1/(2N)).
// For small cutoff/fs this is Winter's fc = cutoff / C (7.48 Hz for 6 Hz, N = 2, 2 passes);
// applying C in the warped domain keeps it exact at any rate.
double winterCorrectedCutoff(double cutoff_hz, int order, double rate_hz, int passes = 2);

// The per-pass design the options ask for (with the correction for a forward-backward pass).
FilterCoefficients designLowpass(const FilterOptions& options, double rate_hz);

}  // namespace md::signal
