#include "signal/Butterworth.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace md::signal {

namespace {

using cplx = std::complex<double>;

// Coefficients of prod (z - r_i), highest power first, like numpy.poly.
std::vector<cplx> polyFromRoots(const std::vector<cplx>& roots) {
  std::vector<cplx> c{1.0};
  for (const cplx& r : roots) {
    c.push_back(0.0);
    for (size_t i = c.size() - 1; i > 0; --i) c[i] -= r * c[i - 1];
  }
  return c;
}

}  // namespace

FilterCoefficients butter(int order, double wn) {
  if (order < 1)
    throw std::invalid_argument("butter: order must be >= 1, got " + std::to_string(order));
  if (!(wn > 0.0 && wn < 1.0))
    throw std::invalid_argument("butter: normalised cutoff must be in (0, 1), got " +
                                std::to_string(wn));
  const double pi = std::numbers::pi;
  const int n = order;
  // Analog prototype (scipy.signal.buttap): no zeros, poles on the unit circle's left half.
  std::vector<cplx> p;
  for (int m = -n + 1; m < n; m += 2) p.push_back(-std::exp(cplx(0.0, pi * m / (2.0 * n))));
  // Pre-warp so the digital cutoff lands exactly at wn (SciPy uses fs = 2).
  const double fs = 2.0;
  const double warped = 2.0 * fs * std::tan(pi * wn / fs);
  // lp2lp_zpk: scale poles, gain warped^degree.
  double k = std::pow(warped, n);
  for (cplx& pole : p) pole *= warped;
  // bilinear_zpk: poles (fs2 + p)/(fs2 - p), n zeros at z = -1, gain k / prod(fs2 - p).
  const double fs2 = 2.0 * fs;
  cplx denom = 1.0;
  for (cplx& pole : p) {
    denom *= fs2 - pole;
    pole = (fs2 + pole) / (fs2 - pole);
  }
  const double kz = k * (cplx(1.0) / denom).real();
  const std::vector<cplx> zeros(n, cplx(-1.0));
  const std::vector<cplx> bz = polyFromRoots(zeros);
  const std::vector<cplx> az = polyFromRoots(p);

  FilterCoefficients c;
  c.b.resize(n + 1);
  c.a.resize(n + 1);
  // Poles come in conjugate pairs (plus one real pole for odd n): the imaginary parts are
  // rounding noise, which numpy.poly also drops.
  for (int i = 0; i <= n; ++i) {
    c.b[i] = kz * bz[i].real();
    c.a[i] = az[i].real();
  }
  return c;
}

FilterCoefficients butterworthLowpass(int order, double cutoff_hz, double rate_hz) {
  if (!(rate_hz > 0.0))
    throw std::invalid_argument("butterworthLowpass: rate must be positive, got " +
                                std::to_string(rate_hz));
  return butter(order, cutoff_hz / (rate_hz / 2.0));
}

double winterCorrectedCutoff(double cutoff_hz, int order, double rate_hz, int passes) {
  if (order < 1 || passes < 1 || !(rate_hz > 0.0) || !(cutoff_hz > 0.0) ||
      !(cutoff_hz < rate_hz / 2.0))
    throw std::invalid_argument("winterCorrectedCutoff: invalid arguments");
  const double pi = std::numbers::pi;
  const double c = std::pow(std::pow(2.0, 1.0 / passes) - 1.0, 1.0 / (2.0 * order));
  return std::atan(std::tan(pi * cutoff_hz / rate_hz) / c) * rate_hz / pi;
}

FilterCoefficients designLowpass(const FilterOptions& options, double rate_hz) {
  double fc = options.cutoff_hz;
  if (options.winter_correction) fc = winterCorrectedCutoff(fc, options.order, rate_hz, 2);
  return butterworthLowpass(options.order, fc, rate_hz);
}

}  // namespace md::signal
