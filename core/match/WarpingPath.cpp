#include "match/WarpingPath.h"

#include <vector>

namespace md::match {

namespace {

bool allowed(StepPattern step, Index di, Index dj) {
  if (step == StepPattern::Asymmetric) return di == 1 && dj >= 0 && dj <= 2;
  return (di == 1 && dj == 0) || (di == 0 && dj == 1) || (di == 1 && dj == 1);
}

double stepWeight(StepPattern step, Index di, Index dj) {
  return step == StepPattern::Symmetric2 && di == 1 && dj == 1 ? 2.0 : 1.0;
}

template <class Cost>
double pathCostImpl(const WarpingPath& path, StepPattern step, Cost&& d) {
  if (path.empty()) return 0;
  double s = startWeight(step) * d(path[0].first, path[0].second);
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto [i, j] = path[k];
    s += stepWeight(step, i - path[k - 1].first, j - path[k - 1].second) * d(i, j);
  }
  return s;
}

}  // namespace

bool isValidStepSequence(const WarpingPath& path, StepPattern step) {
  if (path.empty()) return false;
  for (std::size_t k = 1; k < path.size(); ++k)
    if (!allowed(step, path[k].first - path[k - 1].first, path[k].second - path[k - 1].second))
      return false;
  return true;
}

double pathCost(const WarpingPath& path, const CostRef& d, StepPattern step) {
  return pathCostImpl(path, step, [&](Index i, Index j) { return d(i, j); });
}

double pathCost(const WarpingPath& path, const CostView& d, StepPattern step) {
  if (d.data)
    return pathCostImpl(path, step, [&](Index i, Index j) { return d.data[i * d.stride + j]; });
  return pathCostImpl(path, step, [&](Index i, Index j) {
    double v;
    d.fill(i, j, j, &v);
    return v;
  });
}

}  // namespace md::match
