// Incremental cost-only DTW: the caller pushes the rows of d one at a time.
// For callers that produce the rows of several cost matrices together (e.g.
// nested top-n marker sums: one pass over the per-marker rows feeds the DTWs
// of n = 1..8), so that no N x M matrix is ever stored or re-streamed.
#pragma once

#include "match/Band.h"
#include "match/Dtw.h"
#include "match/DtwKernels.h"
#include "match/DtwOptions.h"

#include <vector>

namespace md::match {

class DtwStream {
 public:
  DtwStream(Index n, Index m, const DtwOptions& opts = {});
  // d(i, 0 .. M-1) for the next row i; only the band's columns are read.
  // Throws std::logic_error after N rows.
  void push(const double* row);
  bool done() const { return next_ == n_; }
  // The same value as dtwCost on the whole matrix; throws std::logic_error
  // before all N rows were pushed.
  DtwResult result() const;

 private:
  void flush();
  Index n_, m_, next_ = 0, pendingFrom_ = 0;
  DtwOptions opts_;
  Band band_;
  detail::StripWork strip_;
  detail::Work rows_;
  std::vector<double> pending_;  // up to 8 rows (symmetric patterns)
  double raw_ = detail::kInf;
};

}  // namespace md::match
