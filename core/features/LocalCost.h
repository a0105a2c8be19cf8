// Local costs d(i, j) between reference frame i and target frame j for the
// six criteria of method.md, and their weighted sums (combined).
//
// Building block: one marker's (or joint's) quantity x_m(i, j),
//   distance / distance-variance: |p_R,m(i) - p_T,m(j)|
//   velocity: | |v_R,m(i)| - |v_T,m(j)| |, acceleration: the same with |a|,
//   angle / angle-variance: | theta_R,m(i) - theta_T,m(j) |;
// a criterion is the sum over its attention markers of x_m, or (variance
// criteria) their population variance, by two passes (mean, then mean square
// deviation) so it stays exact when the spread is tiny against the mean.
//
// LocalCostRows is what the DTW consumes: d(i, j) a row (or any piece of a
// row) at a time, vectorised across the row, never an N x M buffer. The full
// matrices (localCost, markerCost, CostAccumulator) are for callers that ask
// for them explicitly; they give the same bits.
//
// Indices are the reference's (SegmentFeatures::markers or joints); the target's
// marker (joint) of the same name is used, so takes missing different markers
// still compare like with like.
#pragma once

#include "features/Criterion.h"
#include "features/SegmentFeatures.h"
#include "features/detail/CostKernels.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace md::features {

struct CriterionScales;

// One term of a local cost: `weight` times a base criterion over `attention`
// (indices in R's marker or joint space).
struct CostTerm {
  Criterion criterion = Criterion::Distance;  // not Combined
  std::vector<int> attention;
  double weight = 1.0;
};

// The terms CriterionOptions asks for with reference R: a single criterion over
// selectAttention, or for Combined each term weighted by weight / scale (terms
// of weight 0 left out). Combined needs `scales` (std::invalid_argument
// otherwise, or when they were estimated for another n while the attention
// comes from the ranking, or for no terms or a term that is Combined).
// Why a joint criterion cannot run: the takes keep no joint in common. One
// wording for every caller (criterionTerms, analysis::compare).
std::string noCommonJointMessage(Criterion c);

std::vector<CostTerm> criterionTerms(const SegmentFeatures& R, const CriterionOptions& options,
                                     const CriterionScales* scales = nullptr);

class LocalCostRows {
 public:
  // Rows: R's frames; columns: T's. Keeps copies of the attention columns
  // (O((N + M) x markers)); R and T need not outlive it. Throws
  // std::invalid_argument for a bad index or a marker (joint) `target` lacks.
  LocalCostRows(const SegmentFeatures& R, const SegmentFeatures& T,
                const std::vector<CostTerm>& terms, const std::string& target = "the target");
  // The kernel terms point into the copies: moving keeps them, copying would not.
  LocalCostRows(const LocalCostRows&) = delete;
  LocalCostRows& operator=(const LocalCostRows&) = delete;
  LocalCostRows(LocalCostRows&&) = default;
  LocalCostRows& operator=(LocalCostRows&&) = default;

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  // out[0 .. j1-j0] = d(i, j0 .. j1). Const and allocation-free: callable from
  // several threads at once.
  void fill(Eigen::Index i, Eigen::Index j0, Eigen::Index j1, double* out) const {
    kernel_(kterms_.data(), static_cast<int>(kterms_.size()),
            ref_.data() + static_cast<std::ptrdiff_t>(i) * ref_width_, j0, j1 - j0 + 1, out);
  }
  // Bytes held by the copies.
  std::size_t bytes() const;
  // Picks the instruction set of the row kernel (tests and benchmarks).
  void useIsa(detail::Isa isa) { kernel_ = detail::rowKernel(isa); }

  // A term with its markers resolved: (row-side index, column-side index).
  struct Resolved {
    Criterion criterion;
    double weight;
    std::vector<std::pair<int, int>> markers;
  };
  // Rows from `A`, columns from `B`, markers already paired.
  LocalCostRows(const SegmentFeatures& A, const SegmentFeatures& B,
                const std::vector<Resolved>& terms);

 private:
  void init(const SegmentFeatures& A, const SegmentFeatures& B, const std::vector<Resolved>& terms);

  Eigen::Index rows_ = 0, cols_ = 0;
  std::vector<detail::KernelTerm> kterms_;
  std::vector<double> tgt_;  // every term's target columns, component-major
  std::vector<double> ref_;  // row i: every term's reference values, ref_width_ doubles
  int ref_width_ = 0;
  detail::RowKernel kernel_ = nullptr;
};

// The target index of each reference index in `attention` for base criterion
// `c` (by name). Throws std::invalid_argument for a bad index or a name
// `target` lacks.
std::vector<int> targetIndices(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                               const std::vector<int>& attention,
                               const std::string& target = "the target");

// x_m(i, j) of base quantity `base` for reference index r and target index t,
// by the same arithmetic as the row kernel (the same bits).
double markerValue(const SegmentFeatures& R, const SegmentFeatures& T, Criterion base, int r, int t,
                   Eigen::Index i, Eigen::Index j);

// One marker's (joint's for angle criteria) N x M cost matrix into `out` (resized).
// `c` may be any criterion but Combined. Throws std::invalid_argument for a bad
// index or a marker the target lacks.
void markerCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c, int index,
                Eigen::MatrixXd& out);

// Full N x M matrices marker by marker, for a nested top-n ranking (n = 1, 2,
// 4, 8 ...): keeps sum x and sum x^2, so the caller reads the cost after each
// n without recomputing: sum criteria return sum x, the variance criteria
// E[x^2] - E[x]^2 (round-off below 0 clamped to 0; less exact than the two
// passes of LocalCostRows when the spread is tiny against the mean).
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
  Eigen::MatrixXd sum_, sq_, cell_;
};

// The criterion's N x M cost over the given attention indices (c != Combined).
Eigen::MatrixXd localCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                          const std::vector<int>& attention);

// Every cell of `rows` as an N x M column-major matrix (filled column by
// column from the transposed rows T x R: every criterion is symmetric in R, T).
Eigen::MatrixXd fullMatrix(const SegmentFeatures& R, const SegmentFeatures& T,
                           const std::vector<CostTerm>& terms);

}  // namespace md::features
