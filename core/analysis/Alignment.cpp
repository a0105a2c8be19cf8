#include "analysis/Alignment.h"

#include "analysis/detail/LocalCosts.h"

#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"
#include "match/Dtw.h"

#include <memory>
#include <stdexcept>

namespace md::analysis {

Segment wholeTake(const PreparedTake& t) {
  Segment s;
  s.label = t.take.name;
  s.start = 0;
  s.end = t.take.frameCount() - 1;
  return s;
}

void requireInside(const PreparedTake& p, const Segment& s) {
  if (s.start < 0 || s.end < s.start || s.end >= p.take.frameCount())
    throw std::invalid_argument(p.file.string() + ": frames " + std::to_string(s.start) + ".." +
                                std::to_string(s.end) + " are outside the take (0.." +
                                std::to_string(p.take.frameCount() - 1) + ")");
}

Alignment align(const PreparedTake& reference, const Segment& referenceRange,
                const PreparedTake& target, const Segment& targetRange,
                const MatchSettings& settings, const AlignControl& control) {
  using features::Criterion;
  requireInside(reference, referenceRange);
  requireInside(target, targetRange);
  auto poll = [&] {
    if (control.cancel && control.cancel->load()) throw match::Cancelled();
  };

  const auto R = features::computeFeatures(reference.take, reference.model, referenceRange.start,
                                           referenceRange.end, settings.features);
  poll();
  const auto T = features::computeFeatures(target.take, target.model, targetRange.start,
                                           targetRange.end, settings.features);
  poll();
  const auto& opts = settings.criterion;
  match::DtwOptions dtw = settings.dtw;
  if (control.cancel) dtw.cancel = control.cancel;

  match::DtwPathResult res;
  detail::withLocalCosts(
      R, T, opts, target.file.string(), poll,
      [&] {
        if (control.step) control.step();
      },
      [&](const double* data) {
        const Eigen::Map<const match::CostMatrix> local(data, R.frames, T.frames);
        res = match::dtwPath(match::CostRef(local), dtw);
      });

  Alignment a;
  a.criterion = opts.criterion;
  a.reference = referenceRange;
  a.target = targetRange;
  a.cost = res.cost;
  a.normalized = res.normalized;
  a.path = std::move(res.path);

  // Per-marker differences: combined shows the distance markers (the
  // quantity a coach reads most directly); the others their own quantity.
  const Criterion shown = opts.criterion == Criterion::Combined
                              ? Criterion::Distance
                              : features::baseQuantity(opts.criterion);
  auto idx = features::selectAttention(R, shown, opts, true);
  const auto& names = features::usesJoints(shown) ? R.joint_names : R.marker_names;
  Eigen::MatrixXd m;
  for (int k : idx) {
    a.markers.push_back(names.at(static_cast<size_t>(k)));
    if (!control.per_marker) continue;
    features::markerCost(R, T, shown, k, m);
    std::vector<double> along;
    along.reserve(a.path.size());
    for (auto [i, j] : a.path) along.push_back(m(i, j));
    a.per_marker.push_back(std::move(along));
    poll();
  }
  return a;
}

}  // namespace md::analysis
