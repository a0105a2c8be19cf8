#include "match/Band.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::match {

Band::Band(Eigen::Index n, Eigen::Index m, double percent)
    : n_(n), m_(m), w_(std::numeric_limits<double>::infinity()) {
  if (percent <= 0 || n <= 1 || m <= 1) return;
  const Eigen::Index L = std::max(n, m);
  const double slope = static_cast<double>(L - 1) / static_cast<double>(std::min(n, m) - 1);
  const double w = std::max({percent / 100.0 * static_cast<double>(L), (slope + 1) / 2, 1.0});
  if (w >= static_cast<double>(L)) return;  // covers everything
  full_ = false;
  w_ = w;
  lo_.resize(n);
  hi_.resize(n);
  // A tiny tolerance so that cells exactly on the boundary count as inside
  // whatever the rounding of i * slope.
  constexpr double eps = 1e-9;
  for (Eigen::Index i = 0; i < n; ++i) {
    double a, b;
    if (m >= n) {  // longer axis j: |j - i*s| <= w
      const double c = static_cast<double>(i) * slope;
      a = c - w;
      b = c + w;
    } else {  // longer axis i: |i - j*s| <= w  <=>  j in [(i-w)/s, (i+w)/s]
      a = (static_cast<double>(i) - w) / slope;
      b = (static_cast<double>(i) + w) / slope;
    }
    lo_[i] = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::ceil(a - eps)), 0, m - 1);
    hi_[i] = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor(b + eps)), 0, m - 1);
  }
}

double Band::cells() const {
  if (full_) return static_cast<double>(n_) * static_cast<double>(m_);
  double s = 0;
  for (Eigen::Index i = 0; i < n_; ++i) s += static_cast<double>(hi_[i] - lo_[i] + 1);
  return s;
}

}  // namespace md::match
