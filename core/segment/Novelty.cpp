#include "segment/Novelty.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace md::segment {

Eigen::VectorXd noveltyCurve(const FrameVectors& x, int halfWidth) {
  const Eigen::Index n = x.rows();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  const int L = std::max(1, halfWidth);
  const int W = 2 * L;
  if (n < 2) return out;
  // band(i, k) = |x_i - x_{i+k}| for k = 0..W-1
  Eigen::MatrixXd band = Eigen::MatrixXd::Zero(n, W);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 1; k < W && i + k < n; ++k) band(i, k) = (x.row(i) - x.row(i + k)).norm();
  auto dist = [&](Eigen::Index a, Eigen::Index b) {
    if (a > b) std::swap(a, b);
    return band(a, b - a);
  };
  std::vector<double> taper(static_cast<size_t>(W));
  const double sigma = L / 2.0;
  for (int a = 0; a < W; ++a) {
    const double u = (a - L + 0.5) / sigma;  // offsets -L .. L-1, centred between frames
    taper[static_cast<size_t>(a)] = std::exp(-0.5 * u * u);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    // Offsets a, b in [-L, L): left side a < 0, right side a >= 0; the boundary
    // sits just before frame i. Clipped at the take's ends.
    double cross = 0, crossW = 0, within = 0, withinW = 0;
    for (int a = -L; a < L; ++a) {
      const Eigen::Index fa = i + a;
      if (fa < 0 || fa >= n) continue;
      for (int b = a + 1; b < L; ++b) {
        const Eigen::Index fb = i + b;
        if (fb < 0 || fb >= n) continue;
        const double w = taper[static_cast<size_t>(a + L)] * taper[static_cast<size_t>(b + L)];
        const double d = dist(fa, fb);
        if ((a < 0) != (b < 0)) {
          cross += w * d;
          crossW += w;
        } else {
          within += w * d;
          withinW += w;
        }
      }
    }
    if (crossW > 0 && withinW > 0) out(i) = cross / crossW - within / withinW;
  }
  return out;
}

std::vector<int64_t> peaks(const Eigen::VectorXd& x, int64_t minDistance, double threshold) {
  std::vector<int64_t> cand;
  const int64_t n = x.size();
  for (int64_t i = 0; i < n; ++i) {
    const bool left = i == 0 || x(i) > x(i - 1);
    const bool right = i == n - 1 || x(i) >= x(i + 1);
    if (left && right && x(i) > threshold) cand.push_back(i);
  }
  std::stable_sort(cand.begin(), cand.end(), [&](int64_t a, int64_t b) { return x(a) > x(b); });
  std::vector<int64_t> kept;
  for (int64_t c : cand) {
    const bool near = std::any_of(kept.begin(), kept.end(),
                                  [&](int64_t k) { return std::llabs(k - c) < minDistance; });
    if (!near) kept.push_back(c);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace md::segment
