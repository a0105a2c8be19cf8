#include "analysis/MotionSearch.h"

#include "analysis/AutoCriterion.h"

#include "analysis/detail/LocalCosts.h"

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
  // The reference against the whole take, a row at a time: O(M) memory.
  const features::LocalCostRows rows =
      detail::localCostRows(R, T, settings.criterion, target.file.string());
  poll();
  const std::vector<match::SubsequenceMatch> found =
      match::subsequenceDtw(detail::costView(rows), so);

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
                                     const PreparedTake& target, const MatchSettings& requested,
                                     const SearchOptions& options) {
  // Criterion auto: learnt from the reference take's own motions, as compare() does.
  RunControl rc;
  rc.cancel = options.cancel;
  const MatchSettings settings =
      requested.criterion.criterion == features::Criterion::Auto
          ? applyAuto(requested, chooseAuto({reference}, requested, {}, rc))
          : requested;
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
