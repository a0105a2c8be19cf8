#include "analysis/detail/LocalCosts.h"

#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "match/CostSource.h"

#include <stdexcept>

namespace md::analysis::detail {

void withLocalCosts(const features::SegmentFeatures& R, const features::SegmentFeatures& T,
                    const features::CriterionOptions& opts, const std::string& targetFile,
                    const std::function<void()>& poll, const std::function<void()>& afterMarker,
                    const std::function<void(const double* data)>& use) {
  if (opts.criterion == features::Criterion::Combined) {
    const features::CriterionScales scales = features::estimateScales({R}, opts);
    const match::CostMatrix local = features::segmentCost(R, T, opts, &scales);
    poll();
    use(local.data());
    return;
  }
  // Accumulated with the roles swapped: every criterion's per-cell cost is
  // symmetric, and T against R gives an M x N column-major matrix whose memory
  // is the N x M row-major matrix the DTW reads, so a whole take's matrix
  // (hundreds of MB) is never copied. One marker at a time, polling cancel.
  const std::vector<int> idx = features::selectAttention(R, opts.criterion, opts);
  const bool joints = features::usesJoints(opts.criterion);
  const auto& names = joints ? R.joint_names : R.marker_names;
  features::CostAccumulator acc(T, R, opts.criterion);
  for (int k : idx) {
    const std::string& name = names.at(static_cast<size_t>(k));
    const int kt = joints ? T.jointIndex(name) : T.markerIndex(name);
    if (kt < 0) throw std::invalid_argument(targetFile + " has no " + name);
    acc.add(kt);
    poll();
    afterMarker();
  }
  Eigen::MatrixXd variance;
  const Eigen::MatrixXd* cost = &acc.sum();
  if (features::isVariance(opts.criterion)) {
    acc.cost(variance);
    cost = &variance;
  }
  poll();
  use(cost->data());
}

}  // namespace md::analysis::detail
