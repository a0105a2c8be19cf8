#include "features/LocalCost.h"

#include "features/Attention.h"
#include "features/SegmentCost.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace md::features {

namespace {

using Eigen::Index;

const std::vector<std::string>& namesOf(const SegmentFeatures& s, Criterion c) {
  return usesJoints(c) ? s.joint_names : s.marker_names;
}

int components(Criterion base) { return base == Criterion::Distance ? 3 : 1; }

// Component `c` of base quantity `base` of marker (joint) m at frame f.
double quantity(const SegmentFeatures& s, Criterion base, int m, int c, Index f) {
  switch (base) {
    case Criterion::Distance:
      return s.pos(f, 3 * m + c);
    case Criterion::Velocity:
      return s.speed(f, m);
    case Criterion::Acceleration:
      return s.accel(f, m);
    case Criterion::Angle:
      return s.angle(f, m);
    default:
      throw std::invalid_argument("not a per-marker quantity");
  }
}

std::vector<LocalCostRows::Resolved> resolve(const SegmentFeatures& R, const SegmentFeatures& T,
                                             const std::vector<CostTerm>& terms,
                                             const std::string& target, bool swap) {
  std::vector<LocalCostRows::Resolved> out;
  for (const CostTerm& t : terms) {
    if (t.criterion == Criterion::Combined)
      throw std::invalid_argument("combined is a sum of criteria, not one term");
    LocalCostRows::Resolved r{t.criterion, t.weight, {}};
    const std::vector<int> ti = targetIndices(R, T, t.criterion, t.attention, target);
    for (size_t k = 0; k < ti.size(); ++k)
      r.markers.emplace_back(swap ? ti[k] : t.attention[k], swap ? t.attention[k] : ti[k]);
    out.push_back(std::move(r));
  }
  return out;
}

// An empty attention list would make every cell cost 0: a "perfect" match
// that compares nothing. Said instead, with what to do.
void requireSomethingToCompare(const std::vector<CostTerm>& terms, const CriterionOptions& o) {
  for (const auto& t : terms)
    if (!t.attention.empty()) return;
  const std::string name(criterionName(o.criterion));
  if (o.criterion != Criterion::Combined && usesJoints(o.criterion))
    throw std::invalid_argument(noCommonJointMessage(o.criterion));
  throw std::invalid_argument("criterion " + name + ": the takes have no " +
                              (o.criterion == Criterion::Combined ? "marker or joint" : "marker") +
                              " in common to compare");
}

}  // namespace

std::string noCommonJointMessage(Criterion c) {
  return "criterion " + std::string(criterionName(c)) +
         ": the takes have no joint angle in common (a joint is compared only when both takes "
         "define it from the same landmarks); choose a marker criterion such as distance or "
         "acceleration";
}

std::vector<CostTerm> criterionTerms(const SegmentFeatures& R, const CriterionOptions& options,
                                     const CriterionScales* scales) {
  if (options.criterion != Criterion::Combined) {
    std::vector<CostTerm> one = {
        {options.criterion, selectAttention(R, options.criterion, options), 1.0}};
    requireSomethingToCompare(one, options);
    return one;
  }
  if (!scales) throw std::invalid_argument("the combined criterion needs CriterionScales");
  if (options.attention.empty() && scales->markers != options.markers)
    throw std::invalid_argument(
        "criterion scales were estimated for n = " + std::to_string(scales->markers) +
        ", not n = " + std::to_string(options.markers));
  if (options.combined.empty()) throw std::invalid_argument("combined criterion has no terms");
  std::vector<CostTerm> terms;
  for (const auto& term : options.combined) {
    if (term.criterion == Criterion::Combined)
      throw std::invalid_argument("combined cannot contain itself");
    if (term.weight == 0.0) continue;
    terms.push_back({term.criterion, selectAttention(R, term.criterion, options, true),
                     term.weight / scales->of(term.criterion)});
  }
  requireSomethingToCompare(terms, options);
  return terms;
}

std::vector<int> targetIndices(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                               const std::vector<int>& attention, const std::string& target) {
  const bool joints = usesJoints(c);
  const auto& rn = namesOf(R, c);
  const auto& tn = namesOf(T, c);
  std::vector<int> out;
  out.reserve(attention.size());
  for (int k : attention) {
    if (k < 0 || k >= static_cast<int>(rn.size()))
      throw std::invalid_argument(std::string(joints ? "joint" : "marker") + " index " +
                                  std::to_string(k) + " is out of range (" +
                                  std::to_string(rn.size()) + ")");
    const std::string& name = rn[static_cast<size_t>(k)];
    int t = -1;
    if (static_cast<size_t>(k) < tn.size() && tn[static_cast<size_t>(k)] == name) {
      t = k;  // the usual case: both takes have one marker set
    } else {
      for (size_t q = 0; q < tn.size() && t < 0; ++q)
        if (tn[q] == name) t = static_cast<int>(q);
    }
    if (t < 0)
      throw std::invalid_argument(target + " has no " + (joints ? "joint '" : "marker '") + name +
                                  "' (an attention " + (joints ? "joint" : "marker") +
                                  " of the reference)");
    out.push_back(t);
  }
  return out;
}

LocalCostRows::LocalCostRows(const SegmentFeatures& R, const SegmentFeatures& T,
                             const std::vector<CostTerm>& terms, const std::string& target) {
  init(R, T, resolve(R, T, terms, target, false));
}

LocalCostRows::LocalCostRows(const SegmentFeatures& A, const SegmentFeatures& B,
                             const std::vector<Resolved>& terms) {
  init(A, B, terms);
}

void LocalCostRows::init(const SegmentFeatures& A, const SegmentFeatures& B,
                         const std::vector<Resolved>& terms) {
  rows_ = A.frames;
  cols_ = B.frames;
  size_t tgtSize = 0;
  int width = 0;
  for (const Resolved& t : terms) {
    const int comps = components(baseQuantity(t.criterion));
    const int n = static_cast<int>(t.markers.size());
    tgtSize += static_cast<size_t>(n * comps) * static_cast<size_t>(cols_);
    width += n * comps;
  }
  tgt_.resize(tgtSize);
  ref_width_ = width;
  ref_.resize(static_cast<size_t>(rows_) * static_cast<size_t>(width));
  size_t off = 0;
  int roff = 0;
  for (const Resolved& t : terms) {
    const Criterion base = baseQuantity(t.criterion);
    const int comps = components(base);
    detail::KernelTerm kt;
    kt.comps = comps;
    kt.variance = isVariance(t.criterion);
    kt.weight = t.weight;
    kt.markers = static_cast<int>(t.markers.size());
    kt.tgt = tgt_.data() + off;
    kt.tgt_stride = cols_;
    kt.ref_offset = roff;
    for (int k = 0; k < kt.markers; ++k) {
      const auto [a, b] = t.markers[static_cast<size_t>(k)];
      for (int c = 0; c < comps; ++c) {
        double* col = tgt_.data() + off + static_cast<size_t>(k * comps + c) * cols_;
        for (Index j = 0; j < cols_; ++j) col[j] = quantity(B, base, b, c, j);
        for (Index i = 0; i < rows_; ++i)
          ref_[static_cast<size_t>(i) * width + roff + k * comps + c] = quantity(A, base, a, c, i);
      }
    }
    off += static_cast<size_t>(kt.markers * comps) * cols_;
    roff += kt.markers * comps;
    kterms_.push_back(kt);
  }
  kernel_ = detail::rowKernel();
}

std::size_t LocalCostRows::bytes() const {
  return (tgt_.size() + ref_.size()) * sizeof(double) + kterms_.size() * sizeof(detail::KernelTerm);
}

// Separate products and sums, as the row kernel (no FMA).
#if !defined(__clang__)
__attribute__((optimize("fp-contract=off")))
#endif
double
markerValue(const SegmentFeatures& R, const SegmentFeatures& T, Criterion base, int r, int t,
            Index i, Index j) {
  if (base == Criterion::Distance) {
    const double dx = T.pos(j, 3 * t) - R.pos(i, 3 * r);
    const double dy = T.pos(j, 3 * t + 1) - R.pos(i, 3 * r + 1);
    const double dz = T.pos(j, 3 * t + 2) - R.pos(i, 3 * r + 2);
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return std::abs(quantity(T, base, t, 0, j) - quantity(R, base, r, 0, i));
}

Eigen::MatrixXd fullMatrix(const SegmentFeatures& R, const SegmentFeatures& T,
                           const std::vector<CostTerm>& terms) {
  // Rows of T against R are the columns of the N x M column-major matrix.
  const LocalCostRows rows(T, R, resolve(R, T, terms, "the target", true));
  Eigen::MatrixXd out(R.frames, T.frames);
  for (Index j = 0; j < T.frames; ++j)
    if (R.frames > 0) rows.fill(j, 0, R.frames - 1, out.col(j).data());
  return out;
}

void markerCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c, int index,
                Eigen::MatrixXd& out) {
  if (c == Criterion::Combined) throw std::invalid_argument("combined has no per-marker cost");
  out = fullMatrix(R, T, {{baseQuantity(c), {index}, 1.0}});
}

CostAccumulator::CostAccumulator(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c)
    : R_(R), T_(T), c_(c) {
  if (c == Criterion::Combined)
    throw std::invalid_argument("CostAccumulator: combined is a sum of criteria, not one");
  sum_.setZero(R.frames, T.frames);
  if (isVariance(c)) sq_.setZero(R.frames, T.frames);
}

void CostAccumulator::add(int index) {
  markerCost(R_, T_, c_, index, cell_);
  sum_ += cell_;
  if (isVariance(c_)) sq_.array() += cell_.array().square();
  ++n_;
}

void CostAccumulator::add(const std::vector<int>& indices) {
  for (int k : indices) add(k);
}

void CostAccumulator::cost(Eigen::MatrixXd& out) const {
  if (!isVariance(c_) || n_ == 0) {
    out = sum_;
    if (n_ == 0) out.setZero();
    return;
  }
  const double inv = 1.0 / n_;
  out.resize(sum_.rows(), sum_.cols());
  out.array() = sq_.array() * inv - (sum_.array() * inv).square();
  // Clamp round-off below zero; NaN (a marker with no data) must stay NaN.
  out = (out.array() < 0.0).select(0.0, out);
}

Eigen::MatrixXd CostAccumulator::cost() const {
  Eigen::MatrixXd out;
  cost(out);
  return out;
}

Eigen::MatrixXd localCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                          const std::vector<int>& attention) {
  return fullMatrix(R, T, {{c, attention, 1.0}});
}

}  // namespace md::features
