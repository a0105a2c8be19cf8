// Exact DTW over a local-cost matrix, a row filler or a per-cell functor:
// cost only (linear memory) or cost and warping path.
#pragma once

#include "match/Band.h"
#include "match/CostSource.h"
#include "match/DtwKernels.h"
#include "match/DtwOptions.h"
#include "match/PathMethod.h"
#include "match/WarpingPath.h"

#include <cstddef>
#include <stdexcept>

namespace md::match {

struct DtwResult {
  double cost = detail::kInf;        // raw accumulated cost g(N-1, M-1)
  double normalized = detail::kInf;  // cost / normaliser(step, N, M)
};

// What path recovery will do and the bytes it allocates (peak, estimated from
// the buffer sizes; the path vector itself included).
struct PathPlan {
  PathMethod method = PathMethod::DirectionMatrix;
  std::size_t bytes = 0;
  Index period = 0;  // Crossings: rows between two checkpoint rows
};
PathPlan planPath(Index n, Index m, const DtwOptions& opts = {});

struct DtwPathResult {
  double cost = detail::kInf;
  double normalized = detail::kInf;
  WarpingPath path;  // (0,0) ... (N-1,M-1); empty when infeasible (cost inf)
  PathPlan plan;
};

// Cost only: a few rows of memory (g rows, plus one strip of cost rows per
// worker for row fillers).
DtwResult dtwCost(const CostRef& d, const DtwOptions& opts = {});
DtwResult dtwCost(const CostView& d, const DtwOptions& opts = {});

DtwPathResult dtwPath(const CostRef& d, const DtwOptions& opts = {});
DtwPathResult dtwPath(const CostView& d, const DtwOptions& opts = {});

namespace detail {
template <class Src>
DtwResult costImpl(const Src& src, Index n, Index m, const DtwOptions& opts);
template <class Src>
DtwPathResult pathImpl(const Src& src, Index n, Index m, const DtwOptions& opts);
}  // namespace detail

// Per-cell functor double f(Index i, Index j), inlined into the recursion.
template <class F>
DtwResult dtwCost(Index n, Index m, const F& f, const DtwOptions& opts = {}) {
  return detail::costImpl(detail::CellRows<F>{&f}, n, m, opts);
}
template <class F>
DtwPathResult dtwPath(Index n, Index m, const F& f, const DtwOptions& opts = {}) {
  return detail::pathImpl(detail::CellRows<F>{&f}, n, m, opts);
}

}  // namespace md::match

#include "match/DtwImpl.h"
