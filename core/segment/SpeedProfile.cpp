#include "segment/SpeedProfile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace md::segment {

Eigen::VectorXd wholeBodySpeed(const features::SegmentFeatures& f) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(f.frames);
  if (f.speed.cols() == 0) return s;
  for (Eigen::Index r = 0; r < f.speed.rows(); ++r) {
    double sum = 0;
    int n = 0;
    for (Eigen::Index c = 0; c < f.speed.cols(); ++c) {
      const double v = f.speed(r, c);
      if (std::isfinite(v)) {
        sum += v;
        ++n;
      }
    }
    s(r) = n ? sum / n : 0.0;
  }
  return s;
}

Eigen::VectorXd movingAverage(const Eigen::VectorXd& x, int window) {
  const Eigen::Index n = x.size();
  const Eigen::Index h = std::max(0, window / 2);
  Eigen::VectorXd prefix(n + 1);
  prefix(0) = 0;
  for (Eigen::Index i = 0; i < n; ++i) prefix(i + 1) = prefix(i) + x(i);
  Eigen::VectorXd out(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index a = std::max<Eigen::Index>(0, i - h), b = std::min(n - 1, i + h);
    out(i) = (prefix(b + 1) - prefix(a)) / static_cast<double>(b - a + 1);
  }
  return out;
}

int64_t lowestNear(const Eigen::VectorXd& x, int64_t at, int64_t radius) {
  const int64_t n = x.size();
  if (n == 0) return at;
  const int64_t a = std::clamp<int64_t>(at - radius, 0, n - 1);
  const int64_t b = std::clamp<int64_t>(at + radius, 0, n - 1);
  int64_t best = std::clamp<int64_t>(at, a, b);
  for (int64_t i = a; i <= b; ++i)
    if (x(i) < x(best) || (x(i) == x(best) && std::llabs(i - at) < std::llabs(best - at))) best = i;
  return best;
}

}  // namespace md::segment
