#include "signal/Spikes.h"

#include <limits>
#include <numeric>
#include <stdexcept>

namespace md::signal {

int64_t SpikeReport::total() const {
  return std::accumulate(removed_per_marker.begin(), removed_per_marker.end(), int64_t{0});
}

SpikeReport removeSpikes(Positions& positions, Validity& valid, double rate_hz,
                         const SpikeOptions& options) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("removeSpikes: rate must be positive");
  const int markers = static_cast<int>(valid.cols());
  const int64_t frames = valid.rows();
  SpikeReport report;
  report.removed_per_marker.assign(markers, 0);
  if (!options.enabled) return report;

  const double step_limit = options.max_speed_mm_s / rate_hz;  // mm per frame
  const double limit2_per_frame = step_limit * step_limit;
  std::vector<int64_t> idx;  // valid rows of the marker
  std::vector<char> keep;    // per entry of idx
  idx.reserve(frames);
  keep.reserve(frames);

  for (int m = 0; m < markers; ++m) {
    idx.clear();
    for (int64_t f = 0; f < frames; ++f)
      if (valid(f, m)) idx.push_back(f);
    const size_t n = idx.size();
    if (n < 2) continue;
    auto reachable = [&](size_t from, size_t to) {
      const double dt =
          static_cast<double>(idx[to] > idx[from] ? idx[to] - idx[from] : idx[from] - idx[to]);
      const auto d =
          positions.block<1, 3>(idx[to], 3 * m) - positions.block<1, 3>(idx[from], 3 * m);
      return d.squaredNorm() <= limit2_per_frame * dt * dt;
    };
    // The longest stretch without a fast step is the anchor of the trusted track.
    size_t best_begin = 0, best_len = 0, seg_begin = 0;
    for (size_t j = 1; j <= n; ++j) {
      if (j == n || !reachable(j - 1, j)) {
        if (j - seg_begin > best_len) {
          best_len = j - seg_begin;
          best_begin = seg_begin;
        }
        seg_begin = j;
      }
    }
    keep.assign(n, 0);
    for (size_t j = best_begin; j < best_begin + best_len; ++j) keep[j] = 1;
    size_t last = best_begin + best_len - 1;
    for (size_t j = best_begin + best_len; j < n; ++j)
      if (reachable(last, j)) keep[last = j] = 1;
    last = best_begin;
    for (size_t j = best_begin; j-- > 0;)
      if (reachable(last, j)) keep[last = j] = 1;

    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (size_t j = 0; j < n; ++j) {
      if (keep[j]) continue;
      const int64_t f = idx[j];
      valid(f, m) = false;
      positions.block<1, 3>(f, 3 * m).setConstant(nan);
      ++report.removed_per_marker[m];
      if (!report.removed.empty() && report.removed.back().marker == m &&
          report.removed.back().frames.end == f)
        ++report.removed.back().frames.end;
      else
        report.removed.push_back({m, {f, f + 1}});
    }
  }
  return report;
}

SpikeReport removeSpikes(Take& take, const SpikeOptions& options) {
  return removeSpikes(take.positions, take.valid, take.rate_hz, options);
}

}  // namespace md::signal
