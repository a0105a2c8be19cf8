#include "analysis/CostMatrix.h"

#include "analysis/Alignment.h"

#include "features/Attention.h"
#include "match/Cancelled.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace md::analysis {

namespace {

using Eigen::ArrayXd;
using Eigen::Index;
using features::Criterion;

// One criterion (not Combined) over its attention set, a row at a time:
// d(i, j) for every target frame j, the same per-marker quantity and the same
// sum / population variance as features::CostAccumulator.
class RowCriterion {
 public:
  RowCriterion(const features::SegmentFeatures& R, const features::SegmentFeatures& T, Criterion c,
               const std::vector<int>& attention, double weight)
      : R_(R), c_(c), base_(features::baseQuantity(c)), weight_(weight) {
    const bool joints = features::usesJoints(c);
    const auto& names = joints ? R.joint_names : R.marker_names;
    const auto M = static_cast<Index>(T.frames);
    for (int k : attention) {
      if (k < 0 || k >= static_cast<int>(names.size()))
        throw std::invalid_argument("attention index " + std::to_string(k) + " is out of range");
      const std::string& name = names[static_cast<size_t>(k)];
      const int kt = joints ? T.jointIndex(name) : T.markerIndex(name);
      if (kt < 0)
        throw std::invalid_argument(std::string(joints ? "joint '" : "marker '") + name +
                                    "' of the reference is missing in the target");
      ref_.push_back(k);
      // Contiguous copies of the target's columns: the row loop is vectorised over j.
      Column col;
      if (base_ == Criterion::Distance) {
        col.x = T.pos.col(3 * kt).array();
        col.y = T.pos.col(3 * kt + 1).array();
        col.z = T.pos.col(3 * kt + 2).array();
      } else {
        col.x = quantity(T).col(kt).array();
      }
      tgt_.push_back(std::move(col));
    }
    sum_.resize(M);
    sq_.resize(M);
    cell_.resize(M);
  }

  // out += weight * d(i, .)
  void addRow(Index i, ArrayXd& out) {
    sum_.setZero();
    if (features::isVariance(c_)) sq_.setZero();
    for (size_t k = 0; k < ref_.size(); ++k) {
      const Column& t = tgt_[k];
      const int r = ref_[k];
      if (base_ == Criterion::Distance) {
        const double x = R_.pos(i, 3 * r), y = R_.pos(i, 3 * r + 1), z = R_.pos(i, 3 * r + 2);
        cell_ = ((t.x - x).square() + (t.y - y).square() + (t.z - z).square()).sqrt();
      } else {
        cell_ = (t.x - quantity(R_)(i, r)).abs();
      }
      sum_ += cell_;
      if (features::isVariance(c_)) sq_ += cell_.square();
    }
    const auto n = static_cast<double>(ref_.size());
    if (n == 0) return;  // no attention: zero cost, as CostAccumulator
    if (features::isVariance(c_)) {
      cell_ = sq_ / n - (sum_ / n).square();
      // Clamp round-off below zero; NaN (a marker with no data) stays NaN.
      cell_ = (cell_ < 0.0).select(0.0, cell_);
      out += weight_ * cell_;
    } else {
      out += weight_ * sum_;
    }
  }

 private:
  struct Column {
    ArrayXd x, y, z;
  };
  const Eigen::MatrixXd& quantity(const features::SegmentFeatures& s) const {
    return base_ == Criterion::Velocity       ? s.speed
           : base_ == Criterion::Acceleration ? s.accel
                                              : s.angle;
  }

  const features::SegmentFeatures& R_;
  Criterion c_, base_;
  double weight_;
  std::vector<int> ref_;
  std::vector<Column> tgt_;
  ArrayXd sum_, sq_, cell_;
};

}  // namespace

ReducedCostMatrix reducedCostMatrix(const features::SegmentFeatures& R,
                                    const features::SegmentFeatures& T,
                                    const features::CriterionOptions& opts,
                                    const CostMatrixOptions& options,
                                    const features::CriterionScales* scales) {
  if (options.max_side < 1)
    throw std::invalid_argument("cost matrix: max_side must be at least 1, not " +
                                std::to_string(options.max_side));
  if (R.frames < 1 || T.frames < 1)
    throw std::invalid_argument("cost matrix: both ranges need at least one frame");

  // The terms of the criterion, weighted as features::segmentCost adds them.
  std::vector<RowCriterion> terms;
  if (opts.criterion == Criterion::Combined) {
    if (!scales) throw std::invalid_argument("the combined criterion needs CriterionScales");
    if (opts.combined.empty()) throw std::invalid_argument("combined criterion has no terms");
    for (const auto& term : opts.combined) {
      if (term.criterion == Criterion::Combined)
        throw std::invalid_argument("combined cannot contain itself");
      if (term.weight == 0.0) continue;
      terms.emplace_back(R, T, term.criterion,
                         features::selectAttention(R, term.criterion, opts, true),
                         term.weight / scales->of(term.criterion));
    }
  } else {
    terms.emplace_back(R, T, opts.criterion, features::selectAttention(R, opts.criterion, opts),
                       1.0);
  }

  ReducedCostMatrix out;
  out.ref_frames = R.frames;
  out.tgt_frames = T.frames;
  out.rows = std::min(R.frames, options.max_side);
  out.cols = std::min(T.frames, options.max_side);
  const auto cells = static_cast<size_t>(out.rows) * static_cast<size_t>(out.cols);
  std::vector<double> sum(cells, 0.0);
  std::vector<int> count(cells, 0);
  std::vector<int> colOf(static_cast<size_t>(T.frames));
  for (int64_t j = 0; j < T.frames; ++j) colOf[static_cast<size_t>(j)] = out.colOf(j);

  ArrayXd row(T.frames);
  for (Index i = 0; i < R.frames; ++i) {
    if (options.cancel && options.cancel->load()) throw match::Cancelled();
    row.setZero();
    for (auto& t : terms) t.addRow(i, row);
    const size_t base = static_cast<size_t>(out.rowOf(i)) * static_cast<size_t>(out.cols);
    for (Index j = 0; j < T.frames; ++j) {
      const double v = row(j);
      if (!std::isfinite(v)) continue;
      const size_t c = base + static_cast<size_t>(colOf[static_cast<size_t>(j)]);
      sum[c] += v;
      ++count[c];
    }
  }

  out.cells.resize(cells);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (size_t c = 0; c < cells; ++c) {
    if (count[c] == 0) {
      out.cells[c] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const auto v = static_cast<float>(sum[c] / count[c]);
    out.cells[c] = v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo <= hi) {
    out.min = lo;
    out.max = hi;
  }
  return out;
}

ReducedCostMatrix reducedCostMatrix(const PreparedTake& reference, const Segment& referenceRange,
                                    const PreparedTake& target, const Segment& targetRange,
                                    const MatchSettings& settings,
                                    const CostMatrixOptions& options) {
  requireInside(reference, referenceRange);
  requireInside(target, targetRange);
  if (options.max_side < 1)
    throw std::invalid_argument("cost matrix: max_side must be at least 1, not " +
                                std::to_string(options.max_side));
  // The same features and, for combined, the same scales as align().
  const auto R = features::computeFeatures(reference.take, reference.model, referenceRange.start,
                                           referenceRange.end, settings.features);
  if (options.cancel && options.cancel->load()) throw match::Cancelled();
  const auto T = features::computeFeatures(target.take, target.model, targetRange.start,
                                           targetRange.end, settings.features);
  if (settings.criterion.criterion == Criterion::Combined) {
    const features::CriterionScales scales = features::estimateScales({R}, settings.criterion);
    return reducedCostMatrix(R, T, settings.criterion, options, &scales);
  }
  return reducedCostMatrix(R, T, settings.criterion, options);
}

}  // namespace md::analysis
