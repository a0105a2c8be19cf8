#include "features/Attention.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace md::features {

Eigen::VectorXd pathLengths(const SegmentFeatures& R) {
  Eigen::VectorXd len = Eigen::VectorXd::Zero(R.markers);
  for (int k = 0; k < R.markers; ++k) {
    auto p = R.pos.middleCols<3>(3 * k);
    for (Eigen::Index f = 0; f + 1 < R.frames; ++f) len(k) += (p.row(f + 1) - p.row(f)).norm();
  }
  return len;
}

Eigen::VectorXd angleChanges(const SegmentFeatures& R) {
  Eigen::VectorXd ch = Eigen::VectorXd::Zero(R.joints);
  if (R.frames >= 2)
    for (int j = 0; j < R.joints; ++j)
      ch(j) =
          (R.angle.col(j).tail(R.frames - 1) - R.angle.col(j).head(R.frames - 1)).cwiseAbs().sum();
  return ch;
}

std::vector<int> rankByScore(const Eigen::VectorXd& score) {
  std::vector<int> idx(static_cast<size_t>(score.size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    const bool fa = std::isfinite(score(a)), fb = std::isfinite(score(b));
    if (fa != fb) return fa;
    return fa && score(a) > score(b);
  });
  return idx;
}

std::vector<int> ranking(const SegmentFeatures& R, Criterion c) {
  if (c == Criterion::Combined)
    throw std::invalid_argument("combined has no single attention ranking; rank its terms");
  return rankByScore(usesJoints(c) ? angleChanges(R) : pathLengths(R));
}

std::vector<int> topN(const std::vector<int>& ranking, int n) {
  const size_t k = std::min(ranking.size(), static_cast<size_t>(std::max(n, 0)));
  return {ranking.begin(), ranking.begin() + static_cast<std::ptrdiff_t>(k)};
}

namespace {

std::vector<int> byName(const SegmentFeatures& R, Criterion c,
                        const std::vector<std::string>& names, bool skip_unknown) {
  const auto& space = usesJoints(c) ? R.joint_names : R.marker_names;
  std::vector<int> out;
  for (const auto& n : names) {
    auto it = std::find(space.begin(), space.end(), n);
    if (it != space.end()) {
      out.push_back(static_cast<int>(it - space.begin()));
      continue;
    }
    if (skip_unknown) continue;
    std::string valid;
    for (const auto& s : space) valid += (valid.empty() ? "" : ", ") + s;
    throw std::invalid_argument(std::string("unknown attention ") +
                                (usesJoints(c) ? "joint '" : "marker '") + n +
                                "' (valid: " + valid + ")");
  }
  return out;
}

}  // namespace

std::vector<int> attentionByName(const SegmentFeatures& R, Criterion c,
                                 const std::vector<std::string>& names) {
  return byName(R, c, names, false);
}

std::vector<int> selectAttention(const SegmentFeatures& R, Criterion c,
                                 const CriterionOptions& options, bool skip_unknown) {
  if (!options.attention.empty()) return byName(R, c, options.attention, skip_unknown);
  return topN(ranking(R, c), options.markers);
}

}  // namespace md::features
