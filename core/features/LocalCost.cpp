#include "features/LocalCost.h"

#include <stdexcept>
#include <string>

namespace md::features {

namespace {

std::vector<int> mapIndices(const std::vector<std::string>& r, const std::vector<std::string>& t) {
  std::vector<int> m(r.size(), -1);
  if (r == t) {
    for (size_t k = 0; k < r.size(); ++k) m[k] = static_cast<int>(k);
    return m;
  }
  for (size_t k = 0; k < r.size(); ++k)
    for (size_t q = 0; q < t.size(); ++q)
      if (r[k] == t[q]) {
        m[k] = static_cast<int>(q);
        break;
      }
  return m;
}

// The cost of one marker into `out` (N x M), `ref` a scratch buffer.
void fill(const SegmentFeatures& R, const SegmentFeatures& T, Criterion base, int r, int t,
          Eigen::MatrixXd& out, Eigen::Matrix<double, Eigen::Dynamic, 3>& ref) {
  const Eigen::Index N = R.frames, M = T.frames;
  out.resize(N, M);
  switch (base) {
    case Criterion::Distance: {
      ref = R.pos.middleCols<3>(3 * r);  // contiguous columns for the vectorised loop
      for (Eigen::Index j = 0; j < M; ++j) {
        const double x = T.pos(j, 3 * t), y = T.pos(j, 3 * t + 1), z = T.pos(j, 3 * t + 2);
        out.col(j).array() = ((ref.col(0).array() - x).square() +
                              (ref.col(1).array() - y).square() + (ref.col(2).array() - z).square())
                                 .sqrt();
      }
      break;
    }
    case Criterion::Velocity:
    case Criterion::Acceleration:
    case Criterion::Angle: {
      const Eigen::MatrixXd& a = base == Criterion::Velocity       ? R.speed
                                 : base == Criterion::Acceleration ? R.accel
                                                                   : R.angle;
      const Eigen::MatrixXd& b = base == Criterion::Velocity       ? T.speed
                                 : base == Criterion::Acceleration ? T.accel
                                                                   : T.angle;
      for (Eigen::Index j = 0; j < M; ++j) out.col(j).array() = (a.col(r).array() - b(j, t)).abs();
      break;
    }
    default:
      throw std::invalid_argument("not a per-marker quantity");
  }
}

const std::vector<std::string>& namesOf(const SegmentFeatures& s, Criterion c) {
  return usesJoints(c) ? s.joint_names : s.marker_names;
}

int checkedTarget(const SegmentFeatures& R, Criterion c, int index,
                  const std::vector<int>& target_index) {
  const auto& names = namesOf(R, c);
  if (index < 0 || index >= static_cast<int>(names.size()))
    throw std::invalid_argument(std::string(usesJoints(c) ? "joint" : "marker") + " index " +
                                std::to_string(index) + " is out of range (" +
                                std::to_string(names.size()) + ")");
  const int t = target_index[static_cast<size_t>(index)];
  if (t < 0)
    throw std::invalid_argument(std::string(usesJoints(c) ? "joint '" : "marker '") +
                                names[static_cast<size_t>(index)] +
                                "' of the reference is missing in the target");
  return t;
}

}  // namespace

void markerCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c, int index,
                Eigen::MatrixXd& out) {
  if (c == Criterion::Combined) throw std::invalid_argument("combined has no per-marker cost");
  const auto map = mapIndices(namesOf(R, c), namesOf(T, c));
  const int t = checkedTarget(R, c, index, map);
  Eigen::Matrix<double, Eigen::Dynamic, 3> ref;
  fill(R, T, baseQuantity(c), index, t, out, ref);
}

CostAccumulator::CostAccumulator(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c)
    : R_(R), T_(T), c_(c) {
  if (c == Criterion::Combined)
    throw std::invalid_argument("CostAccumulator: combined is a sum of criteria, not one");
  target_index_ = mapIndices(namesOf(R, c), namesOf(T, c));
  sum_.setZero(R.frames, T.frames);
  if (isVariance(c)) sq_.setZero(R.frames, T.frames);
}

void CostAccumulator::add(int index) {
  const int t = checkedTarget(R_, c_, index, target_index_);
  fill(R_, T_, baseQuantity(c_), index, t, cell_, ref_);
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
  CostAccumulator acc(R, T, c);
  acc.add(attention);
  return acc.cost();
}

}  // namespace md::features
