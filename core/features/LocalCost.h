// Local costs d(i, j) between every reference frame i and target frame j
// (N x M matrices for the DTW), for the six criteria of method.md.
//
// Building block: one marker's (or joint's) cost matrix,
//   distance / distance-variance: |p_R,m(i) - p_T,m(j)|
//   velocity: | |v_R,m(i)| - |v_T,m(j)| |, acceleration: the same with |a|,
//   angle / angle-variance: | theta_R,m(i) - theta_T,m(j) |.
// A CostAccumulator adds markers one at a time and keeps sum x and sum x^2,
// so the caller can walk a nested top-n ranking (n = 1, 2, 4, 8 ...) and read
// the cost after each n without recomputing: sum criteria return sum x, the
// variance criteria the population variance E[x^2] - E[x]^2 (tiny negative
// round-off clamped to 0). Work is vectorised over i, one column j at a time,
// into buffers allocated once per accumulator.
//
// Indices are the reference's (SegmentFeatures::markers or joints); the target's
// marker (joint) of the same name is used, so takes missing different markers
// still compare like with like.
#pragma once

#include "features/Criterion.h"
#include "features/SegmentFeatures.h"

#include <Eigen/Core>

#include <vector>

namespace md::features {

// One marker's (joint's for angle criteria) N x M cost matrix into `out` (resized).
// `c` may be any criterion but Combined. Throws std::invalid_argument for a bad
// index or a marker the target lacks.
void markerCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c, int index,
                Eigen::MatrixXd& out);

class CostAccumulator {
 public:
  // `c` must not be Combined (std::invalid_argument). R and T must outlive it.
  CostAccumulator(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c);

  void add(int index);
  void add(const std::vector<int>& indices);
  int count() const { return n_; }
  Criterion criterion() const { return c_; }

  const Eigen::MatrixXd& sum() const { return sum_; }        // sum over added of x
  const Eigen::MatrixXd& sumSquares() const { return sq_; }  // sum of x^2 (variance criteria)
  // The criterion's cost over the markers added so far (zeros when none).
  void cost(Eigen::MatrixXd& out) const;
  Eigen::MatrixXd cost() const;

 private:
  const SegmentFeatures& R_;
  const SegmentFeatures& T_;
  Criterion c_;
  int n_ = 0;
  std::vector<int> target_index_;  // reference index -> target index (-1: absent)
  Eigen::MatrixXd sum_, sq_, cell_;
  Eigen::Matrix<double, Eigen::Dynamic, 3> ref_;  // scratch: one reference marker, contiguous
};

// The criterion's cost over the given attention indices (c != Combined).
Eigen::MatrixXd localCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                          const std::vector<int>& attention);

}  // namespace md::features
