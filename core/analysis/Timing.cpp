#include "analysis/Timing.h"

#include "analysis/AlignedQuantities.h"

#include <cmath>
#include <stdexcept>

namespace md::analysis {

Timing timing(const Alignment& a, double reference_rate_hz, double target_rate_hz) {
  if (!(reference_rate_hz > 0) || !(target_rate_hz > 0) || !std::isfinite(reference_rate_hz) ||
      !std::isfinite(target_rate_hz))
    throw std::invalid_argument("timing: the frame rates must be positive");
  if (a.path.empty()) throw std::invalid_argument("timing: the warping path is empty");
  const int64_t N = a.reference.length(), M = a.target.length();
  Timing t;
  t.reference_duration_s = static_cast<double>(N) / reference_rate_hz;
  t.target_duration_s = static_cast<double>(M) / target_rate_hz;
  t.tempo_ratio = t.target_duration_s / t.reference_duration_s;

  Eigen::MatrixXd j(static_cast<Eigen::Index>(a.path.size()), 1);
  for (size_t p = 0; p < a.path.size(); ++p) {
    if (a.path[p].second < 0 || a.path[p].second >= M)
      throw std::invalid_argument("timing: the path leaves the target range");
    j(static_cast<Eigen::Index>(p), 0) = static_cast<double>(a.path[p].second);
  }
  const Eigen::MatrixXd jOfI = meanPerReferenceFrame(a.path, N, j);
  // One-frame ranges have no tempo to stretch by: the novice is on time.
  const double s = N > 1 && M > 1 ? static_cast<double>(M - 1) / static_cast<double>(N - 1) : 0.0;
  t.lag_ms.resize(static_cast<size_t>(N));
  for (int64_t i = 0; i < N; ++i)
    t.lag_ms[static_cast<size_t>(i)] =
        s > 0 ? 1000.0 * (jOfI(i, 0) / s - static_cast<double>(i)) / reference_rate_hz : 0.0;
  return t;
}

}  // namespace md::analysis
