#include "signal/Derivatives.h"

#include "signal/Ranges.h"

#include <limits>
#include <stdexcept>

namespace md::signal {

Kinematics differentiate(const Positions& p, const Validity& valid, double rate_hz) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("differentiate: rate must be positive");
  if (p.rows() != valid.rows() || p.cols() != 3 * valid.cols())
    throw std::invalid_argument("differentiate: positions and validity disagree in shape");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rate2 = rate_hz * rate_hz;
  Kinematics k;
  k.velocity.setConstant(p.rows(), p.cols(), nan);
  k.acceleration.setConstant(p.rows(), p.cols(), nan);
  k.velocity_valid.setConstant(valid.rows(), valid.cols(), false);
  k.acceleration_valid.setConstant(valid.rows(), valid.cols(), false);

  for (Eigen::Index m = 0; m < valid.cols(); ++m) {
    const Eigen::Index c = 3 * m;
    forEachRun(valid, m, true, [&](int64_t b, int64_t e) {
      const int64_t n = e - b;
      if (n < 2) return;
      auto pos = [&](int64_t f) { return p.block<1, 3>(f, c); };
      for (int64_t f = b + 1; f + 1 < e; ++f)
        k.velocity.block<1, 3>(f, c) = (pos(f + 1) - pos(f - 1)) * (0.5 * rate_hz);
      k.velocity.block<1, 3>(b, c) = (pos(b + 1) - pos(b)) * rate_hz;
      k.velocity.block<1, 3>(e - 1, c) = (pos(e - 1) - pos(e - 2)) * rate_hz;
      k.velocity_valid.col(m).segment(b, n).setConstant(true);
      if (n < 3) return;
      for (int64_t f = b + 1; f + 1 < e; ++f)
        k.acceleration.block<1, 3>(f, c) = (pos(f + 1) - 2.0 * pos(f) + pos(f - 1)) * rate2;
      k.acceleration.block<1, 3>(b, c) = k.acceleration.block<1, 3>(b + 1, c);
      k.acceleration.block<1, 3>(e - 1, c) = k.acceleration.block<1, 3>(e - 2, c);
      k.acceleration_valid.col(m).segment(b, n).setConstant(true);
    });
  }
  return k;
}

Kinematics differentiate(const Take& take) {
  return differentiate(take.positions, take.valid, take.rate_hz);
}

MarkerScalars magnitudes(const Positions& v) {
  MarkerScalars out(v.rows(), v.cols() / 3);
  for (Eigen::Index f = 0; f < v.rows(); ++f)
    for (Eigen::Index m = 0; m < out.cols(); ++m) out(f, m) = v.block<1, 3>(f, 3 * m).norm();
  return out;
}

}  // namespace md::signal
