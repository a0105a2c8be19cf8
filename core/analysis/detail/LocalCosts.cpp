#include "analysis/detail/LocalCosts.h"

#include "features/Attention.h"
#include "features/SegmentCost.h"

namespace md::analysis::detail {

features::LocalCostRows localCostRows(const features::SegmentFeatures& R,
                                      const features::SegmentFeatures& T,
                                      const features::CriterionOptions& opts,
                                      const std::string& targetFile) {
  if (opts.criterion == features::Criterion::Combined) {
    const features::CriterionScales scales = features::estimateScales(std::vector{&R}, opts);
    return features::LocalCostRows(R, T, features::criterionTerms(R, opts, &scales), targetFile);
  }
  return features::LocalCostRows(R, T, features::criterionTerms(R, opts), targetFile);
}

match::CostView costView(const features::LocalCostRows& rows) {
  return match::CostView::rowFiller(rows.rows(), rows.cols(),
                                    [&rows](match::Index i, match::Index j0, match::Index j1,
                                            double* out) { rows.fill(i, j0, j1, out); });
}

void withLocalCosts(const features::SegmentFeatures& R, const features::SegmentFeatures& T,
                    const features::CriterionOptions& opts, const std::string& targetFile,
                    const std::function<void()>& poll, const std::function<void()>& afterMarker,
                    const std::function<void(const double* data)>& use) {
  const features::LocalCostRows rows = localCostRows(R, T, opts, targetFile);
  const Eigen::Index n = rows.rows(), m = rows.cols();
  const int ticks =
      static_cast<int>(features::selectAttention(
                           R,
                           features::baseQuantity(opts.criterion == features::Criterion::Combined
                                                      ? features::Criterion::Distance
                                                      : opts.criterion),
                           opts, true)
                           .size());
  match::CostMatrix local(n, m);
  int done = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i % 64 == 0) poll();
    rows.fill(i, 0, m - 1, local.row(i).data());
    for (; done < ticks && (i + 1) * ticks >= (done + 1) * n; ++done) afterMarker();
  }
  poll();
  use(local.data());
}

features::SegmentFeatures subsetFeatures(const features::SegmentFeatures& s,
                                         const std::vector<int>& markers,
                                         const std::vector<int>& joints) {
  features::SegmentFeatures o;
  o.frames = s.frames;
  o.markers = static_cast<int>(markers.size());
  o.joints = static_cast<int>(joints.size());
  o.rate_hz = s.rate_hz;
  o.first = s.first;
  o.last = s.last;
  o.reference_frame = s.reference_frame;
  o.scale = s.scale;
  o.bridged = s.bridged;
  o.pos.resize(s.frames, 3 * o.markers);
  o.speed.resize(s.frames, o.markers);
  o.accel.resize(s.frames, o.markers);
  o.angle.resize(s.frames, o.joints);
  for (size_t k = 0; k < markers.size(); ++k) {
    const auto m = static_cast<Eigen::Index>(markers[k]), q = static_cast<Eigen::Index>(k);
    o.pos.middleCols<3>(3 * q) = s.pos.middleCols<3>(3 * m);
    o.speed.col(q) = s.speed.col(m);
    o.accel.col(q) = s.accel.col(m);
    o.marker_names.push_back(s.marker_names.at(static_cast<size_t>(m)));
    if (static_cast<size_t>(m) < s.take_markers.size())
      o.take_markers.push_back(s.take_markers[static_cast<size_t>(m)]);
  }
  for (size_t k = 0; k < joints.size(); ++k) {
    o.angle.col(static_cast<Eigen::Index>(k)) = s.angle.col(joints[k]);
    o.joint_names.push_back(s.joint_names.at(static_cast<size_t>(joints[k])));
  }
  return o;
}

}  // namespace md::analysis::detail
