// How the DTW routines receive local costs d(i, j) >= 0: a row-major matrix,
// or a row filler that computes costs on the fly (never materialising N x M).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <utility>

namespace md::match {

using Index = Eigen::Index;
// Row-major so that the recursion, which walks rows, reads memory contiguously.
using CostMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// A read-only view of a cost matrix (any row-major block; a column-major
// argument is converted into a temporary by Eigen).
using CostRef = Eigen::Ref<const CostMatrix, 0, Eigen::OuterStride<>>;

// Writes d(i, j) for j in [j0, j1] to out[0 .. j1-j0]. One indirect call per
// row segment, so type erasure costs nothing per cell.
using RowFill = std::function<void(Index i, Index j0, Index j1, double* out)>;

// A type-erased cost source: a matrix (data/stride) or a row filler.
struct CostView {
  Index rows = 0;
  Index cols = 0;
  const double* data = nullptr;  // row-major, when set
  Index stride = 0;              // distance between rows of data
  RowFill fill;                  // used when data is null

  // Keeps a pointer: the matrix must outlive the view. Takes a CostMatrix (not
  // a CostRef) so that a column-major argument cannot bind to a temporary copy.
  static CostView matrix(const CostMatrix& c) {
    return raw(c.data(), c.rows(), c.cols(), c.cols());
  }
  // Any row-major storage: element (i, j) at data[i * stride + j].
  static CostView raw(const double* data, Index rows, Index cols, Index stride) {
    return CostView{rows, cols, data, stride, {}};
  }
  static CostView rowFiller(Index rows, Index cols, RowFill f) {
    return CostView{rows, cols, nullptr, 0, std::move(f)};
  }
  // Wraps a per-cell functor double(Index i, Index j); the cell loop is inlined
  // inside the row filler.
  template <class F>
  static CostView cellFunctor(Index rows, Index cols, F f) {
    return rowFiller(rows, cols, [f = std::move(f)](Index i, Index j0, Index j1, double* out) {
      for (Index j = j0; j <= j1; ++j) out[j - j0] = f(i, j);
    });
  }
};

}  // namespace md::match
