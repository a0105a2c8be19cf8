#include "body/BodySize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace md::body {

double bodySize(const Take& take, const BodyModel& model, int64_t first, int64_t last) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (model.size_chains.empty()) return nan;
  if (last < 0 || last >= take.frameCount()) last = take.frameCount() - 1;
  std::vector<double> per_frame;
  for (int64_t f = std::max<int64_t>(first, 0); f <= last; ++f) {
    double total = 0.0;
    bool ok = true;
    for (const auto& chain : model.size_chains) {
      for (const auto& p : chain) ok = ok && p.valid(take, f);
      if (!ok) break;
      for (size_t k = 1; k < chain.size(); ++k)
        total += (chain[k].at(take.positions, f) - chain[k - 1].at(take.positions, f)).norm();
    }
    if (ok) per_frame.push_back(total / static_cast<double>(model.size_chains.size()));
  }
  if (per_frame.empty()) return nan;
  const size_t n = per_frame.size();
  std::sort(per_frame.begin(), per_frame.end());
  return n % 2 ? per_frame[n / 2] : 0.5 * (per_frame[n / 2 - 1] + per_frame[n / 2]);
}

double sizeScale(double measure_mm, double standard_mm) {
  if (!(measure_mm > 0) || !(standard_mm > 0) || !std::isfinite(measure_mm) ||
      !std::isfinite(standard_mm))
    return 1.0;
  return standard_mm / measure_mm;
}

}  // namespace md::body
