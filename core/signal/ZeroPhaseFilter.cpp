#include "signal/ZeroPhaseFilter.h"

#include <Eigen/LU>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace md::signal {

namespace {

// b and a divided by a[0] and zero-padded to the same length, as lfilter/lfilter_zi do.
FilterCoefficients normalised(const FilterCoefficients& c) {
  if (c.a.size() < 1 || c.b.size() < 1 || c.a[0] == 0.0)
    throw std::invalid_argument("filter: need non-empty b and a with a[0] != 0");
  const Eigen::Index n = std::max(c.a.size(), c.b.size());
  FilterCoefficients out;
  out.b = Eigen::VectorXd::Zero(n);
  out.a = Eigen::VectorXd::Zero(n);
  out.b.head(c.b.size()) = c.b / c.a[0];
  out.a.head(c.a.size()) = c.a / c.a[0];
  return out;
}

// One direct-form-II-transposed pass over `frames` samples of C interleaved channels,
// stepping by `step` samples (negative for the backward pass). The update order is that of
// SciPy's C kernel, so results agree to the last bit where the compiler allows.
template <int C>
void pass(const double* b, const double* a, size_t taps, double* x, int64_t frames, int64_t step,
          double* z /* C x (taps-1), channel-major */) {
  const size_t k = taps - 1;
  if (k == 0) {
    for (int64_t i = 0; i < frames; ++i, x += step)
      for (int ch = 0; ch < C; ++ch) x[ch] = b[0] * x[ch];
    return;
  }
  for (int64_t i = 0; i < frames; ++i, x += step) {
    for (int ch = 0; ch < C; ++ch) {
      double* zc = z + ch * k;
      const double xn = x[ch];
      const double yn = zc[0] + b[0] * xn;
      for (size_t j = 0; j + 1 < k; ++j) zc[j] = zc[j + 1] + xn * b[j + 1] - yn * a[j + 1];
      zc[k - 1] = xn * b[k] - yn * a[k];
      x[ch] = yn;
    }
  }
}

}  // namespace

Eigen::VectorXd lfilterZi(const FilterCoefficients& coefs) {
  const FilterCoefficients c = normalised(coefs);
  const Eigen::Index n = c.a.size();
  if (n < 2) return Eigen::VectorXd();
  // I - companion(a)^T: column 0 holds a[1:], the superdiagonal -1.
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n - 1, n - 1);
  for (Eigen::Index i = 0; i < n - 1; ++i) {
    m(i, 0) += c.a[i + 1];
    if (i + 1 < n - 1) m(i, i + 1) -= 1.0;
  }
  const Eigen::VectorXd rhs = c.b.tail(n - 1) - c.a.tail(n - 1) * c.b[0];
  return m.partialPivLu().solve(rhs);
}

void lfilter(const FilterCoefficients& coefs, std::span<const double> x, std::span<double> y,
             std::span<double> z) {
  const FilterCoefficients c = normalised(coefs);
  const size_t taps = static_cast<size_t>(c.a.size());
  if (y.size() != x.size() || z.size() != taps - 1)
    throw std::invalid_argument("lfilter: y must match x and z must hold taps-1 values");
  if (y.data() != x.data()) std::copy(x.begin(), x.end(), y.begin());
  pass<1>(c.b.data(), c.a.data(), taps, y.data(), static_cast<int64_t>(y.size()), 1, z.data());
}

ZeroPhaseFilter::ZeroPhaseFilter(const FilterCoefficients& c)
    : c_(normalised(c)), taps_(static_cast<size_t>(c_.a.size())), zi_(lfilterZi(c_)) {}

void ZeroPhaseFilter::apply(std::span<double> x, int padlen) {
  run<1>(x.data(), static_cast<int64_t>(x.size()), padlen);
}

void ZeroPhaseFilter::apply3(double* xyz, int64_t frames, int padlen) {
  run<3>(xyz, frames, padlen);
}

template <int C>
void ZeroPhaseFilter::run(double* data, int64_t n, int padlen) {
  const int64_t edge = padlen < 0 ? defaultPadlen() : padlen;
  if (n <= edge)
    throw std::invalid_argument("filtfilt: signal of " + std::to_string(n) +
                                " samples must be longer than padlen " + std::to_string(edge));
  const int64_t len = n + 2 * edge;
  const size_t k = taps_ - 1;
  // Layout: [extended signal, C channels interleaved][state, C x k].
  const size_t need = static_cast<size_t>(len) * C + C * k;
  if (work_.size() < need) work_.resize(need);
  double* ext = work_.data();
  double* z = ext + len * C;

  // Odd extension: 2*x[0] - x[edge..1] on the left, 2*x[n-1] - x[n-2..n-1-edge] on the right.
  for (int64_t i = 0; i < edge; ++i)
    for (int ch = 0; ch < C; ++ch) ext[i * C + ch] = 2.0 * data[ch] - data[(edge - i) * C + ch];
  std::copy(data, data + n * C, ext + edge * C);
  for (int64_t i = 0; i < edge; ++i)
    for (int ch = 0; ch < C; ++ch)
      ext[(edge + n + i) * C + ch] = 2.0 * data[(n - 1) * C + ch] - data[(n - 2 - i) * C + ch];

  const double* b = c_.b.data();
  const double* a = c_.a.data();
  // Forward pass from the steady state of the first extended sample.
  for (int ch = 0; ch < C; ++ch)
    for (size_t j = 0; j < k; ++j) z[ch * k + j] = zi_[j] * ext[ch];
  pass<C>(b, a, taps_, ext, len, C, z);
  // Backward pass (in place, walking from the end) from the steady state of the last output.
  for (int ch = 0; ch < C; ++ch)
    for (size_t j = 0; j < k; ++j) z[ch * k + j] = zi_[j] * ext[(len - 1) * C + ch];
  pass<C>(b, a, taps_, ext + (len - 1) * C, len, -C, z);

  std::copy(ext + edge * C, ext + (edge + n) * C, data);
}

std::vector<double> filtfilt(const FilterCoefficients& c, std::span<const double> x, int padlen) {
  std::vector<double> y(x.begin(), x.end());
  ZeroPhaseFilter f(c);
  f.apply(y, padlen);
  return y;
}

}  // namespace md::signal
