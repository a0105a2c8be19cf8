#include "analysis/MirrorDecision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace md::analysis {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Per row, the smallest finite cost among `cols`; rows without one are skipped.
std::vector<double> bestMatches(const CostTable& c, const std::vector<size_t>& rows,
                                const std::vector<size_t>& cols) {
  std::vector<double> best;
  for (size_t r : rows) {
    double b = std::numeric_limits<double>::infinity();
    for (size_t t : cols)
      if (std::isfinite(c[r][t])) b = std::min(b, c[r][t]);
    if (std::isfinite(b)) best.push_back(b);
  }
  return best;
}

void checkShape(const CostTable& a, const CostTable& b) {
  if (a.size() != b.size()) throw std::invalid_argument("cost tables differ in rows");
  for (size_t r = 0; r < a.size(); ++r)
    if (a[r].size() != b[r].size()) throw std::invalid_argument("cost tables differ in columns");
}

bool decide(const CostTable& recorded, const CostTable& reflected, const std::vector<size_t>& rows,
            const std::vector<size_t>& cols) {
  const double rec = median(bestMatches(recorded, rows, cols));
  const double refl = median(bestMatches(reflected, rows, cols));
  return std::isfinite(rec) && std::isfinite(refl) && refl < rec;
}

std::vector<size_t> iota(size_t n) {
  std::vector<size_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

}  // namespace

bool reflectedFitsBetter(const CostTable& recorded, const CostTable& reflected) {
  checkShape(recorded, reflected);
  return decide(recorded, reflected, iota(recorded.size()),
                iota(recorded.empty() ? 0 : recorded.front().size()));
}

CostTable choosePerTakePair(const CostTable& recorded, const CostTable& reflected,
                            const std::vector<size_t>& ref_take,
                            const std::vector<size_t>& target_take,
                            const std::function<bool(size_t, size_t)>& same_take,
                            std::vector<TakePairMirror>* decisions) {
  checkShape(recorded, reflected);
  if (ref_take.size() != recorded.size() ||
      (!recorded.empty() && target_take.size() != recorded.front().size()))
    throw std::invalid_argument("take indices do not match the cost tables");
  std::map<size_t, std::vector<size_t>> rowsOf, colsOf;
  for (size_t r = 0; r < ref_take.size(); ++r) rowsOf[ref_take[r]].push_back(r);
  for (size_t t = 0; t < target_take.size(); ++t) colsOf[target_take[t]].push_back(t);
  CostTable out = recorded;
  if (decisions) decisions->clear();
  for (const auto& [a, rows] : rowsOf)
    for (const auto& [b, cols] : colsOf) {
      bool any = false;
      for (size_t r : rows)
        for (size_t t : cols) any = any || std::isfinite(recorded[r][t]);
      if (!any) continue;
      const bool flip = !(same_take && same_take(a, b)) && decide(recorded, reflected, rows, cols);
      if (decisions) decisions->push_back({a, b, flip});
      if (flip)
        for (size_t r : rows)
          for (size_t t : cols) out[r][t] = reflected[r][t];
    }
  return out;
}

}  // namespace md::analysis
