#include "analysis/detail/LocalCosts.h"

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

}  // namespace md::analysis::detail
