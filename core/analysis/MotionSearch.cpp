#include "analysis/MotionSearch.h"

#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"
#include "match/SubsequenceDtw.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace md::analysis {

namespace {

std::vector<Occurrence> searchOne(const PreparedTake& reference, const Segment& referenceRange,
                                  const PreparedTake& target, const MatchSettings& settings,
                                  const SearchOptions& options) {
  using features::Criterion;
  const Segment whole = wholeTake(target);
  requireInside(reference, referenceRange);
  if (whole.end < 0) throw std::invalid_argument(target.file.string() + " has no frames");
  auto poll = [&] {
    if (options.cancel && options.cancel->load()) throw match::Cancelled();
  };
  const auto R = features::computeFeatures(reference.take, reference.model, referenceRange.start,
                                           referenceRange.end, settings.features);
  poll();
  const auto T = features::computeFeatures(target.take, target.model, whole.start, whole.end,
                                           settings.features);
  poll();

  match::SubsequenceOptions so;
  so.k = options.k;
  so.with_paths = false;  // each span is aligned again below, as segment pairs are
  so.dtw.cancel = options.cancel;
  const auto& opts = settings.criterion;
  std::vector<match::SubsequenceMatch> found;
  if (opts.criterion == Criterion::Combined) {
    const features::CriterionScales scales = features::estimateScales({R}, opts);
    const match::CostMatrix local = features::segmentCost(R, T, opts, &scales);
    poll();
    found = match::subsequenceDtw(match::CostView::matrix(local), so);
  } else {
    // As in align(): accumulated target-major, so the M x N column-major sum is
    // the N x M row-major matrix the DTW reads, never copied.
    const std::vector<int> idx = features::selectAttention(R, opts.criterion, opts);
    const bool joints = features::usesJoints(opts.criterion);
    const auto& names = joints ? R.joint_names : R.marker_names;
    features::CostAccumulator acc(T, R, opts.criterion);
    for (int k : idx) {
      const std::string& name = names.at(static_cast<size_t>(k));
      const int kt = joints ? T.jointIndex(name) : T.markerIndex(name);
      if (kt < 0) throw std::invalid_argument(target.file.string() + " has no " + name);
      acc.add(kt);
      poll();
    }
    Eigen::MatrixXd variance;
    const Eigen::MatrixXd* cost = &acc.sum();
    if (features::isVariance(opts.criterion)) {
      acc.cost(variance);
      cost = &variance;
    }
    poll();
    found =
        match::subsequenceDtw(match::CostView::raw(cost->data(), R.frames, T.frames, T.frames), so);
  }

  std::vector<Occurrence> out;
  out.reserve(found.size());
  for (const auto& f : found) {
    poll();
    Occurrence o;
    o.span.label = referenceRange.label;
    o.span.start = f.start;
    o.span.end = f.end;
    o.search_cost = f.normalized;
    AlignControl control;
    control.cancel = options.cancel;
    o.alignment = align(reference, referenceRange, target, o.span, settings, control);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace

std::vector<Occurrence> searchMotion(const PreparedTake& reference, const Segment& referenceRange,
                                     const PreparedTake& target, const MatchSettings& settings,
                                     const SearchOptions& options) {
  using Mirror = MatchSettings::Mirror;
  std::vector<Occurrence> all;
  if (settings.mirror != Mirror::On)
    all = searchOne(reference, referenceRange, target, settings, options);
  if (settings.mirror != Mirror::Off) {
    const PreparedTake reflected = mirroredCopy(target);
    for (Occurrence& o : searchOne(reference, referenceRange, reflected, settings, options)) {
      o.mirrored = true;
      all.push_back(std::move(o));
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Occurrence& a, const Occurrence& b) {
    return a.search_cost < b.search_cost;
  });
  // Greedy: the closer version of two overlapping spans wins.
  std::vector<Occurrence> out;
  for (Occurrence& o : all) {
    if (out.size() >= options.k) break;
    const bool clash = std::any_of(out.begin(), out.end(), [&](const Occurrence& kept) {
      return o.span.start <= kept.span.end && kept.span.start <= o.span.end;
    });
    if (!clash) out.push_back(std::move(o));
  }
  return out;
}

}  // namespace md::analysis
