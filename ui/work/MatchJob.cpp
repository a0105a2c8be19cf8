#include "work/MatchJob.h"

#include "analysis/MotionSearch.h"

#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"
#include "match/Dtw.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace md::ui {

namespace {

using Mirror = analysis::MatchSettings::Mirror;

struct Version {
  const analysis::PreparedTake* take;
  bool mirrored;
};

}  // namespace

MatchOutcome runMatch(const MatchRequest& rq, const std::atomic<bool>& cancel,
                      const std::function<void(int, int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  MatchOutcome out;
  if (!rq.reference || !rq.target) {
    out.error = "two takes are needed";
    return out;
  }
  const analysis::PreparedTake& ref = *rq.reference;
  const analysis::PreparedTake& tgt = *rq.target;
  if (ref.model.markers.empty() || tgt.model.markers.empty()) {
    out.error = "both takes need a recognised marker set to be matched";
    return out;
  }
  analysis::MatchSettings settings = rq.settings;
  settings.dtw.cancel = &cancel;  // core polls it inside every DTW
  const bool whole = !rq.referenceSegment.has_value();
  if (whole) settings.dtw.band_percent = rq.wholeTakeBand_percent;

  try {
    // The reflected twin only when the mode asks for it (a copy of the take).
    std::optional<analysis::PreparedTake> mirroredTake;
    std::vector<Version> versions;
    if (settings.mirror != Mirror::Off) mirroredTake = analysis::mirroredCopy(tgt);
    if (settings.mirror != Mirror::On) versions.push_back({&tgt, false});
    if (mirroredTake) versions.push_back({&*mirroredTake, true});

    const Segment refSeg = whole ? analysis::wholeTake(ref) : *rq.referenceSegment;
    const bool search = !whole && !rq.targetSegment && rq.targetSegments.empty();
    std::vector<Segment> candidates;
    if (rq.targetSegment && !whole)
      candidates.push_back(*rq.targetSegment);
    else if (whole)
      candidates.push_back(analysis::wholeTake(tgt));
    else
      candidates = rq.targetSegments;

    auto result = std::make_shared<MatchResult>();
    result->wholeTake = whole;
    result->searched = search;
    // Whole takes: a step per attention marker and one for the DTW.
    const int perAlign = whole ? std::max(1, settings.criterion.markers) + 1 : 1;
    // + 1 for the differences, + 1 for the cost matrix (a search: one step).
    const int aligns = search ? 1 : static_cast<int>(candidates.size() * versions.size());
    const int total = aligns * perAlign + 2;
    int done = 0;
    if (progress) progress(done, total);
    auto tick = [&] {
      if (progress) progress(++done, total);
    };
    double best = std::numeric_limits<double>::infinity();
    const analysis::PreparedTake* bestTake = nullptr;
    if (search) {
      analysis::SearchOptions so;
      so.k = kSearchCount;
      so.cancel = &cancel;
      auto found = analysis::searchMotion(ref, refSeg, tgt, settings, so);
      // Listed like segments, in the search's order and with its cost (the
      // subsequence cost found them; the spans' own DTW costs favour short
      // spans), named by that rank since the coach never named these places.
      int place = 0;
      for (analysis::Occurrence& o : found) {
        o.span.label = "found " + std::to_string(++place);
        o.alignment.target.label = o.span.label;
        result->ranking.push_back({o.span, o.search_cost, o.mirrored});
      }
      if (!found.empty()) {
        best = found.front().alignment.normalized;
        result->mirrored = found.front().mirrored;
        bestTake = result->mirrored ? versions.back().take : versions.front().take;
        result->alignment = std::move(found.front().alignment);
      }
      tick();
    }
    for (const Segment& cand : candidates) {
      RankedTarget row{cand, std::numeric_limits<double>::infinity(), false};
      for (const Version& v : versions) {
        if (cancel.load()) throw match::Cancelled();
        analysis::Alignment a =
            // Whole takes: no per-marker matrices (the GUI shows Differences).
            whole ? analysis::align(ref, refSeg, *v.take, cand, settings, {&cancel, false, tick})
                  : analysis::align(ref, refSeg, *v.take, cand, settings);
        if (a.normalized < row.cost) {
          row.cost = a.normalized;
          row.mirrored = v.mirrored;
        }
        if (a.normalized < best) {
          best = a.normalized;
          bestTake = v.take;
          result->mirrored = v.mirrored;
          result->alignment = std::move(a);
        }
        tick();
      }
      result->ranking.push_back(std::move(row));
    }
    std::stable_sort(result->ranking.begin(), result->ranking.end(),
                     [](const RankedTarget& a, const RankedTarget& b) { return a.cost < b.cost; });
    if (!bestTake || !std::isfinite(best)) {
      out.error = "no target motion could be aligned with the reference";
      return out;
    }
    if (cancel.load()) throw match::Cancelled();
    result->differences =
        computeDifferences(ref, tgt, *bestTake, result->mirrored, result->alignment);
    tick();
    result->reference_rate_hz = ref.take.rate_hz;
    try {
      result->cost = analysis::reducedCostMatrix(ref, result->alignment.reference, *bestTake,
                                                 result->alignment.target, settings,
                                                 {.max_side = kCostMatrixSide, .cancel = &cancel});
    } catch (const match::Cancelled&) {
      throw;
    } catch (const std::exception&) {
      // Only a picture: the match itself stands without it.
      result->cost = {};
    }
    if (progress) progress(total, total);
    result->elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.result = std::move(result);
  } catch (const match::Cancelled&) {
    out.cancelled = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace md::ui
