#include "features/SegmentCost.h"

#include "features/Attention.h"
#include "features/LocalCost.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace md::features {

namespace {

size_t slot(Criterion c) {
  for (size_t k = 0; k < std::size(kBaseCriteria); ++k)
    if (kBaseCriteria[k] == c) return k;
  throw std::invalid_argument("combined has no scale of its own");
}

double median(std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

double CriterionScales::of(Criterion c) const { return scale[slot(c)]; }
void CriterionScales::set(Criterion c, double s) { scale[slot(c)] = s; }

CriterionScales estimateScales(const std::vector<SegmentFeatures>& refs,
                               const CriterionOptions& options, const ScaleOptions& so) {
  std::vector<const SegmentFeatures*> p;
  for (const auto& r : refs) p.push_back(&r);
  return estimateScales(p, options, so);
}

CriterionScales estimateScales(const std::vector<const SegmentFeatures*>& refs,
                               const CriterionOptions& options, const ScaleOptions& so) {
  if (refs.empty()) throw std::invalid_argument("estimateScales: no reference segments");
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t a = 0; a < refs.size(); ++a)
    for (size_t b = 0; b < refs.size(); ++b)
      if (a != b || refs.size() == 1) pairs.emplace_back(a, b);
  // Evenly spread subsample, so the estimate covers all segments and stays cheap.
  const size_t want = static_cast<size_t>(std::max(so.max_pairs, 1));
  if (pairs.size() > want) {
    std::vector<std::pair<size_t, size_t>> sub;
    for (size_t k = 0; k < want; ++k) sub.push_back(pairs[k * pairs.size() / want]);
    pairs = std::move(sub);
  }
  CriterionScales s;
  s.markers = options.markers;
  for (const auto& term : options.combined) {
    std::vector<double> cells;
    for (const auto& [a, b] : pairs) {
      // Strided cells of the column-major N x M matrix, computed one at a
      // time: a whole take's matrix is never built.
      const LocalCostRows rows(
          *refs[a], *refs[b],
          {{term.criterion, selectAttention(*refs[a], term.criterion, options, true), 1.0}});
      const Eigen::Index N = rows.rows(), n = N * rows.cols();
      const Eigen::Index step = std::max<Eigen::Index>(1, n / std::max(so.cells_per_pair, 1));
      for (Eigen::Index k = 0; k < n; k += step) {
        double v;
        rows.fill(k % N, k / N, k / N, &v);
        if (std::isfinite(v)) cells.push_back(v);
      }
    }
    const double m = median(cells);
    s.set(term.criterion, (m > 0 && std::isfinite(m)) ? m : 1.0);
  }
  return s;
}

Eigen::MatrixXd segmentCost(const SegmentFeatures& R, const SegmentFeatures& T,
                            const CriterionOptions& options, const CriterionScales* scales) {
  return fullMatrix(R, T, criterionTerms(R, options, scales));
}

}  // namespace md::features
