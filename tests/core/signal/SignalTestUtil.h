// Helpers shared by the signal tests: in-memory takes and plainly written
// reference implementations to check the optimised code against.
#pragma once

#include "io/Take.h"
#include "signal/Butterworth.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

namespace md::test {

// A take of `frames` x `markers`, all valid, positions from f(frame, marker, axis).
template <class F>
Take makeTake(int64_t frames, int markers, double rate, F f) {
  Take t;
  t.name = "synthetic";
  t.rate_hz = rate;
  for (int m = 0; m < markers; ++m) {
    std::string label(1, 'M');  // appended, not "M" + ...: g++ 12 warns falsely (-Wrestrict)
    label += std::to_string(m);
    t.labels.push_back(label);
    t.names.push_back(label);
  }
  t.resize(frames, markers);
  for (int64_t i = 0; i < frames; ++i)
    for (int m = 0; m < markers; ++m) {
      for (int a = 0; a < 3; ++a) t.positions(i, 3 * m + a) = f(i, m, a);
      t.valid(i, m) = true;
    }
  return t;
}

inline void makeGap(Take& t, int marker, int64_t begin, int64_t end) {
  for (int64_t f = begin; f < end; ++f) {
    t.valid(f, marker) = false;
    t.positions.block<1, 3>(f, 3 * marker).setConstant(std::nan(""));
  }
}

// filtfilt written out plainly: explicit odd extension, the textbook difference equation
// (direct form I) and, instead of lfilter_zi, a long warm-up on the constant first sample,
// which settles the filter into the same steady state.
inline std::vector<double> directFilter(const std::vector<double>& b, const std::vector<double>& a,
                                        const std::vector<double>& x, int warmup) {
  std::vector<double> in(warmup, x.front());
  in.insert(in.end(), x.begin(), x.end());
  std::vector<double> out(in.size(), 0.0);
  for (size_t n = 0; n < in.size(); ++n) {
    double acc = 0.0;
    for (size_t k = 0; k < b.size() && k <= n; ++k) acc += b[k] * in[n - k];
    for (size_t k = 1; k < a.size() && k <= n; ++k) acc -= a[k] * out[n - k];
    out[n] = acc / a[0];
  }
  return {out.begin() + warmup, out.end()};
}

inline std::vector<double> bruteFiltfilt(const signal::FilterCoefficients& c,
                                         const std::vector<double>& x, int padlen,
                                         int warmup = 20000) {
  const std::vector<double> b(c.b.data(), c.b.data() + c.b.size());
  const std::vector<double> a(c.a.data(), c.a.data() + c.a.size());
  const int n = static_cast<int>(x.size());
  std::vector<double> ext;
  for (int i = padlen; i >= 1; --i) ext.push_back(2 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (int i = 1; i <= padlen; ++i) ext.push_back(2 * x[n - 1] - x[n - 1 - i]);
  std::vector<double> y = directFilter(b, a, ext, warmup);
  std::reverse(y.begin(), y.end());
  y = directFilter(b, a, y, warmup);
  std::reverse(y.begin(), y.end());
  return {y.begin() + padlen, y.begin() + padlen + n};
}

// |H(e^{i 2 pi f / fs})| of b/a, evaluated directly from the coefficients.
inline double gain(const signal::FilterCoefficients& c, double f, double fs) {
  const std::complex<double> z = std::polar(1.0, -2.0 * std::numbers::pi * f / fs);  // z^-1
  std::complex<double> num = 0.0, den = 0.0, zk = 1.0;
  for (Eigen::Index k = 0; k < c.b.size(); ++k, zk *= z) num += c.b[k] * zk;
  zk = 1.0;
  for (Eigen::Index k = 0; k < c.a.size(); ++k, zk *= z) den += c.a[k] * zk;
  return std::abs(num / den);
}

inline double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

inline double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace md::test
