// Local costs between marker frames: d(i, j) = sum over the markers of the
// Euclidean distance between reference frame i and target frame j.
#pragma once

#include "match/CostSource.h"

#include <Eigen/Core>

#include <cmath>

namespace md::match {

// One row per frame, 3 columns per marker (x, y, z), row-major.
using Trajectories = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using TrajRef = Eigen::Ref<const Trajectories, 0, Eigen::OuterStride<>>;

// Per-cell functor for a compile-time marker count NM: no allocation, no
// virtual call, fully inlined into the DTW recursion (dtwCost(n, m, f)).
template <int NM>
struct MarkerDistance {
  const double* ref;
  Index ref_stride;
  const double* tgt;
  Index tgt_stride;
  double operator()(Index i, Index j) const {
    const double* a = ref + i * ref_stride;
    const double* b = tgt + j * tgt_stride;
    double s = 0;
    for (int m = 0; m < NM; ++m) {
      const double dx = a[3 * m] - b[3 * m], dy = a[3 * m + 1] - b[3 * m + 1],
                   dz = a[3 * m + 2] - b[3 * m + 2];
      s += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return s;
  }
};

template <int NM>
MarkerDistance<NM> markerDistance(const TrajRef& ref, const TrajRef& tgt) {
  return {ref.data(), ref.outerStride(), tgt.data(), tgt.outerStride()};
}

// The whole N x M matrix (all markers of ref and tgt; same marker count),
// vectorised over target frames from a structure-of-arrays copy of tgt.
CostMatrix markerDistanceMatrix(const TrajRef& ref, const TrajRef& tgt);

// out += the distance matrix of marker `marker` alone: per-marker matrices are
// computed once and accumulated, so nested attention-marker sets (n = 1..8)
// cost one matrix per added marker.
void accumulateMarkerDistance(const TrajRef& ref, const TrajRef& tgt, int marker, CostMatrix& out);

// On-the-fly costs for long takes (no N x M matrix). Copies tgt (SoA); keeps
// a pointer to ref, which must outlive the view.
CostView markerDistanceView(const TrajRef& ref, const TrajRef& tgt);

}  // namespace md::match
