// Plain reference implementations for the tests: the full N x M matrix of g,
// each cell taking the minimum over the pattern's predecessors. Written
// independently of the kernels in core/match (no strips, no guards).
#pragma once

#include "match/Band.h"
#include "match/StepPattern.h"

#include <Eigen/Core>

#include <algorithm>
#include <limits>
#include <random>

namespace md::match::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr StepPattern kPatterns[] = {StepPattern::Symmetric2, StepPattern::Symmetric1,
                                            StepPattern::Asymmetric};

// g(N-1, M-1); band may be null (all cells allowed).
inline double bruteDtw(const Eigen::MatrixXd& d, StepPattern p, const Band* band = nullptr) {
  const Eigen::Index n = d.rows(), m = d.cols();
  Eigen::MatrixXd g = Eigen::MatrixXd::Constant(n, m, kInf);
  const double wd = p == StepPattern::Symmetric2 ? 2 : 1;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      if (band && !band->contains(i, j)) continue;
      if (i == 0 && j == 0) {
        g(0, 0) = (p == StepPattern::Symmetric2 ? 2 : 1) * d(0, 0);
        continue;
      }
      double best = kInf;
      if (p == StepPattern::Asymmetric) {
        for (Eigen::Index k = 0; k <= 2; ++k)
          if (i >= 1 && j >= k) best = std::min(best, g(i - 1, j - k) + d(i, j));
      } else {
        if (i >= 1) best = std::min(best, g(i - 1, j) + d(i, j));
        if (j >= 1) best = std::min(best, g(i, j - 1) + d(i, j));
        if (i >= 1 && j >= 1) best = std::min(best, g(i - 1, j - 1) + wd * d(i, j));
      }
      g(i, j) = best;
    }
  return g(n - 1, m - 1);
}

// Best normalised subsequence cost: min over all spans [s, e] of the closed DTW
// of d against columns s..e, divided by N.
inline double bruteSubsequence(const Eigen::MatrixXd& d, StepPattern p, Eigen::Index* bs = nullptr,
                               Eigen::Index* be = nullptr) {
  double best = kInf;
  for (Eigen::Index s = 0; s < d.cols(); ++s)
    for (Eigen::Index e = s; e < d.cols(); ++e) {
      const double c = bruteDtw(d.middleCols(s, e - s + 1), p);
      if (c < best) {
        best = c;
        if (bs) *bs = s;
        if (be) *be = e;
      }
    }
  return best / static_cast<double>(d.rows());
}

inline Eigen::MatrixXd randomCost(std::mt19937& rng, Eigen::Index n, Eigen::Index m,
                                  bool integers) {
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> k(0, 3);
  Eigen::MatrixXd d(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) d(i, j) = integers ? k(rng) : u(rng);
  return d;
}

}  // namespace md::match::test
