#include "signal/CubicSpline.h"

#include <algorithm>
#include <stdexcept>

namespace md::signal {

// Second-derivative (moment) formulation: for interior knot i,
//   h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (d[i] - d[i-1]),
// with d the secant slopes. Natural ends set M[0] = M[n-1] = 0. Not-a-knot ends demand a
// continuous third derivative at knot 1 and n-2, i.e. M[0] = ((h0+h1) M1 - h0 M2) / h1 (and
// the mirror), which substituted into the first and last rows keeps the system tridiagonal.
void CubicSpline::fit(std::span<const double> x, std::span<const double> y, int dims,
                      SplineEnd end) {
  if (dims < 1 || dims > 3) throw std::invalid_argument("CubicSpline: dims must be 1..3");
  const size_t n = x.size();
  if (n == 0 || y.size() != n * static_cast<size_t>(dims))
    throw std::invalid_argument("CubicSpline: need at least one knot and dims values per knot");
  dims_ = dims;
  x_.assign(x.begin(), x.end());
  y_.assign(y.begin(), y.end());
  m_.assign(n * dims, 0.0);
  if (n <= 2) return;  // constant or straight line

  auto h = [&](size_t i) { return x_[i + 1] - x_[i]; };
  auto rhs = [&](size_t i, int c) {
    const double d1 = (y_[(i + 1) * dims + c] - y_[i * dims + c]) / h(i);
    const double d0 = (y_[i * dims + c] - y_[(i - 1) * dims + c]) / h(i - 1);
    return 6.0 * (d1 - d0);
  };

  if (n == 3) {
    const double h0 = h(0), h1 = h(1);
    for (int c = 0; c < dims; ++c) {
      if (end == SplineEnd::NotAKnot) {  // one parabola: M0 = M1 = M2
        const double mval = rhs(1, c) / (3.0 * (h0 + h1));
        for (size_t i = 0; i < 3; ++i) m_[i * dims + c] = mval;
      } else {
        m_[dims + c] = rhs(1, c) / (2.0 * (h0 + h1));
      }
    }
    return;
  }

  // Unknowns M[1..n-2]: rows r = 0..n-3 for knot i = r + 1.
  const size_t rows = n - 2;
  diag_.assign(rows, 0.0);
  sup_.assign(rows, 0.0);
  sub_.assign(rows, 0.0);
  for (size_t r = 0; r < rows; ++r) {
    const size_t i = r + 1;
    sub_[r] = h(i - 1);
    diag_[r] = 2.0 * (h(i - 1) + h(i));
    sup_[r] = h(i);
  }
  if (end == SplineEnd::NotAKnot) {
    const double h0 = h(0), h1 = h(1);
    diag_[0] += h0 * (h0 + h1) / h1;
    sup_[0] -= h0 * h0 / h1;
    const double hl = h(n - 2), hp = h(n - 3);
    diag_[rows - 1] += hl * (hl + hp) / hp;
    sub_[rows - 1] -= hl * hl / hp;
  }
  // Thomas algorithm, forward elimination shared by the channels.
  std::vector<double>& cp = sup_;  // reuse: modified super-diagonal
  std::vector<double>& dp = diag_;
  for (int c = 0; c < dims; ++c) m_[dims + c] = rhs(1, c);
  for (size_t r = 1; r < rows; ++r) {
    const double w = sub_[r] / dp[r - 1];
    dp[r] -= w * cp[r - 1];
    for (int c = 0; c < dims; ++c) m_[(r + 1) * dims + c] = rhs(r + 1, c) - w * m_[r * dims + c];
  }
  for (int c = 0; c < dims; ++c) {
    m_[rows * dims + c] /= dp[rows - 1];
    for (size_t r = rows - 1; r-- > 0;)
      m_[(r + 1) * dims + c] = (m_[(r + 1) * dims + c] - cp[r] * m_[(r + 2) * dims + c]) / dp[r];
  }
  for (int c = 0; c < dims; ++c) {
    if (end == SplineEnd::NotAKnot) {
      const double h0 = h(0), h1 = h(1);
      m_[c] = ((h0 + h1) * m_[dims + c] - h0 * m_[2 * dims + c]) / h1;
      const double hl = h(n - 2), hp = h(n - 3);
      m_[(n - 1) * dims + c] =
          ((hl + hp) * m_[(n - 2) * dims + c] - hl * m_[(n - 3) * dims + c]) / hp;
    }
  }
}

void CubicSpline::evaluate(double t, double* out) const {
  const size_t n = x_.size();
  if (n == 1) {
    for (int c = 0; c < dims_; ++c) out[c] = y_[c];
    return;
  }
  // Interval i with x[i] <= t < x[i+1], clamped to the end pieces.
  size_t i = static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), t) - x_.begin());
  i = std::clamp<size_t>(i, 1, n - 1) - 1;
  const double h = x_[i + 1] - x_[i];
  const double A = (x_[i + 1] - t) / h;
  const double B = (t - x_[i]) / h;
  for (int c = 0; c < dims_; ++c) {
    const double m0 = m_[i * dims_ + c], m1 = m_[(i + 1) * dims_ + c];
    out[c] = A * y_[i * dims_ + c] + B * y_[(i + 1) * dims_ + c] +
             ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
  }
}

}  // namespace md::signal
