// Interpolating cubic spline through up to three interleaved channels, used to
// bridge short gaps and to resample valid runs. Buffers are kept between fits so
// a spline reused over many gaps or runs does not allocate per sample.
#pragma once

#include "signal/Options.h"

#include <cstdint>
#include <span>
#include <vector>

namespace md::signal {

class CubicSpline {
 public:
  // Fits knots x (strictly increasing) with values y (dims values per knot, interleaved,
  // 1 <= dims <= 3). Fewer than 4 knots degrade the way SciPy's CubicSpline does for
  // not-a-knot: 3 knots give the parabola through them, 2 a straight line, 1 a constant.
  // With natural ends, 3 knots give the natural spline, 2 a line.
  void fit(std::span<const double> x, std::span<const double> y, int dims, SplineEnd end);

  // Values at t (dims of them into out). Outside the knots the end pieces are extended.
  void evaluate(double t, double* out) const;

  int dims() const { return dims_; }
  size_t knots() const { return x_.size(); }

 private:
  std::vector<double> x_, y_, m_;         // knots, values, second derivatives (dims per knot)
  std::vector<double> diag_, sup_, sub_;  // tridiagonal workspace
  int dims_ = 1;
};

}  // namespace md::signal
