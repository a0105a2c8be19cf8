// Zero-phase forward-backward IIR filtering, step for step scipy.signal.filtfilt
// with its defaults (method='pad', padtype='odd', padlen = 3 * max(len(a), len(b))):
// odd extension, steady-state initial conditions (lfilter_zi) scaled by the first
// sample of the extended signal, forward pass, backward pass with zi scaled by the
// last forward output, padding stripped.
#pragma once

#include "signal/Butterworth.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace md::signal {

// scipy.signal.lfilter_zi: the filter state of a unit-step steady state, (I - A^T) zi = B.
Eigen::VectorXd lfilterZi(const FilterCoefficients& c);

// scipy.signal.lfilter (direct form II transposed) on x into y (may alias x), with the
// state z (max(len(a), len(b)) - 1 values) used as initial conditions and left final.
void lfilter(const FilterCoefficients& c, std::span<const double> x, std::span<double> y,
             std::span<double> z);

// A reusable filtfilt: coefficients normalised and zi computed once, and one workspace that
// grows to the longest signal seen, so filtering many runs allocates nothing per run.
class ZeroPhaseFilter {
 public:
  explicit ZeroPhaseFilter(const FilterCoefficients& c);

  // SciPy's default padding, 3 * max(len(a), len(b)).
  int defaultPadlen() const { return 3 * static_cast<int>(taps_); }
  const Eigen::VectorXd& zi() const { return zi_; }
  const FilterCoefficients& coefficients() const { return c_; }

  // Filters x in place. padlen < 0 means the default; SciPy requires x.size() > padlen
  // (std::invalid_argument otherwise). padlen == 0 filters without extension.
  void apply(std::span<double> x, int padlen = -1);

  // Filters `frames` samples of three interleaved channels (x0 y0 z0 x1 y1 z1 ...) in place,
  // each channel exactly as apply() would; the three recursions run side by side.
  void apply3(double* xyz, int64_t frames, int padlen = -1);

 private:
  template <int C>
  void run(double* data, int64_t frames, int padlen);

  FilterCoefficients c_;  // normalised (a[0] == 1), b and a padded to the same length
  size_t taps_ = 0;       // max(len(a), len(b))
  Eigen::VectorXd zi_;
  std::vector<double> work_;
};

// Convenience: filtfilt(b, a, x) as SciPy computes it, into a new vector.
std::vector<double> filtfilt(const FilterCoefficients& c, std::span<const double> x,
                             int padlen = -1);

}  // namespace md::signal
