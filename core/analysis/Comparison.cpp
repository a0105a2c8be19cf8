#include "analysis/Comparison.h"

#include "analysis/AutoCriterion.h"
#include "analysis/MirrorDecision.h"
#include "analysis/MotionSearch.h"
#include "body/CommonLandmarks.h"
#include "features/LocalCost.h"
#include "match/Cancelled.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace md::analysis {

namespace {

using Mirror = MatchSettings::Mirror;

struct Version {
  const PreparedTake* take;
  bool mirrored;
};

std::string range(const Segment& s) {
  return (s.label.empty() ? std::string() : s.label + " ") + std::to_string(s.start) + ".." +
         std::to_string(s.end);
}

// Which versions of the target compete, and why (the rule in Comparison.h).
std::vector<Version> chooseVersions(const ComparisonRequest& rq, ComparisonMode mode,
                                    const PreparedTake* reflected, const MatchSettings& settings,
                                    MirrorDecisionInfo& info) {
  const PreparedTake* recorded = rq.target;
  switch (settings.mirror) {
    case Mirror::Off:
      info = {false, "setting", 0, 0, 0};
      return {{recorded, false}};
    case Mirror::On:
      info = {true, "setting", 0, 0, 0};
      return {{reflected, true}};
    case Mirror::Either:
      break;
  }
  if (settings.mirror_choice == MatchSettings::MirrorChoice::PerTakePair) {
    if (sameTakeFile(rq.reference->file, rq.target->file)) {
      info = {false, "same take", 0, 0, 0};
      return {{recorded, false}};
    }
    const bool segmented = mode == ComparisonMode::Ranked || mode == ComparisonMode::Picked;
    if (segmented && !rq.reference_segments.empty() && !rq.target_segments.empty()) {
      const TakePairDecision d =
          decideTakePair(*rq.reference, rq.reference_segments, *rq.target, *reflected,
                         rq.target_segments, settings, settings.dtw.cancel);
      info = {d.reflected, "take pair", d.median_recorded, d.median_reflected, d.motions};
      return {d.reflected ? Version{reflected, true} : Version{recorded, false}};
    }
  }
  info = {false, "motion", 0, 0, 0};
  return {{recorded, false}, {reflected, true}};
}

}  // namespace

ComparisonRequest requestFor(const PreparedTake& reference, const PreparedTake& target,
                             const MatchSettings& settings,
                             std::optional<Segment> reference_motion) {
  ComparisonRequest rq;
  rq.reference = &reference;
  rq.target = &target;
  rq.reference_motion = std::move(reference_motion);
  rq.reference_segments = reference.segments;
  rq.target_segments = target.segments;
  rq.settings = settings;
  return rq;
}

Comparison compare(const ComparisonRequest& rq, const CompareControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!rq.reference || !rq.target) throw std::invalid_argument("two takes are needed");
  // Different marker sets: both compared on the landmarks both have, in
  // copies (the caller's takes stay as they are; GUI and CLI alike).
  std::optional<PreparedTake> refCommon, tgtCommon;
  std::vector<std::string> leftOut, jointsLeftOut;
  if (rq.reference != rq.target) {
    body::BodyModel mr = rq.reference->model, mt = rq.target->model;
    auto nameOf = [](const PreparedTake& t) {
      return t.file.empty() ? t.take.name : t.file.filename().string();
    };
    const std::vector<std::string> names = {nameOf(*rq.reference), nameOf(*rq.target)};
    const auto left = body::keepCommonLandmarks({&mr, &mt}, names);
    if (!left.empty()) {
      leftOut = body::describeLeftOut(left, names);
      std::vector<body::LeftOut> joints;
      std::copy_if(left.begin(), left.end(), std::back_inserter(joints),
                   [](const body::LeftOut& l) { return l.joint; });
      jointsLeftOut = body::describeLeftOut(joints, names);
      refCommon = *rq.reference;
      refCommon->model = std::move(mr);
      tgtCommon = *rq.target;
      tgtCommon->model = std::move(mt);
    }
  }
  const PreparedTake& ref = refCommon ? *refCommon : *rq.reference;
  const PreparedTake& tgt = tgtCommon ? *tgtCommon : *rq.target;
  for (const PreparedTake* t : {&ref, &tgt})
    if (t->model.markers.empty())
      throw std::invalid_argument(t->file.string() +
                                  ": no marker set fits the take, so it cannot be matched");
  auto poll = [&] {
    if (control.cancel && control.cancel->load()) throw match::Cancelled();
  };

  MatchSettings settings = rq.settings;
  settings.dtw.cancel = control.cancel;
  const bool whole = !rq.reference_motion;
  Comparison out;
  out.left_out = std::move(leftOut);
  if (settings.criterion.criterion == features::Criterion::Auto) {
    // Learnt from the expert's own motions only (AutoCriterion.h).
    PreparedTake expert = ref;
    expert.segments = rq.reference_segments;
    RunControl rc;
    rc.cancel = control.cancel;
    const AutoChoice choice = chooseAuto({expert}, settings, {}, rc);
    poll();
    settings = applyAuto(settings, choice);
    out.choice = choice.reason;
  }
  out.criterion = settings.criterion;
  // An angle criterion with no joint both takes define alike would compare
  // nothing (every cost 0): refused here with the joints' reasons, which the
  // caller would otherwise only see after a result.
  if (features::usesJoints(settings.criterion.criterion) &&
      (ref.model.joints.empty() || tgt.model.joints.empty())) {
    std::string why = features::noCommonJointMessage(settings.criterion.criterion);
    for (const auto& l : jointsLeftOut) why += "\n  " + l;
    throw std::invalid_argument(why);
  }
  out.mode = whole                        ? ComparisonMode::WholeTakes
             : rq.target_motion           ? ComparisonMode::Picked
             : rq.target_segments.empty() ? ComparisonMode::Searched
                                          : ComparisonMode::Ranked;
  if (whole) {
    settings.dtw.band_percent = settings.whole_take_band_percent;
    out.whole_take_band_percent = settings.whole_take_band_percent;
  }
  const Segment refSeg = whole ? wholeTake(ref) : *rq.reference_motion;
  requireInside(ref, refSeg);
  out.reference_rate_hz = ref.take.rate_hz;

  std::optional<PreparedTake> reflectedTake;
  if (settings.mirror != Mirror::Off) reflectedTake = mirroredCopy(tgt);
  poll();
  const std::vector<Version> versions =
      chooseVersions(rq, out.mode, reflectedTake ? &*reflectedTake : nullptr, settings, out.mirror);

  std::vector<Segment> candidates;
  if (out.mode == ComparisonMode::WholeTakes)
    candidates.push_back(wholeTake(tgt));
  else if (out.mode == ComparisonMode::Picked)
    candidates.push_back(*rq.target_motion);
  else if (out.mode == ComparisonMode::Ranked)
    candidates = rq.target_segments;
  for (const Segment& c : candidates) requireInside(tgt, c);

  // Progress: one step per alignment (whole takes: per attention marker and
  // the DTW), then the differences and the cost matrix.
  const int perAlign = whole ? std::max(1, settings.criterion.markers) + 1 : 1;
  const int aligns = out.mode == ComparisonMode::Searched
                         ? 1
                         : static_cast<int>(candidates.size() * versions.size()) + 1;
  const int total = aligns * perAlign + 2;
  int done = 0;
  auto tick = [&] {
    if (control.progress) control.progress(++done < total ? done : total - 1, total);
  };
  if (control.progress) control.progress(0, total);

  const PreparedTake* winnerTake = nullptr;
  if (out.mode == ComparisonMode::Searched) {
    MatchSettings s = settings;
    s.mirror = versions.size() == 2   ? Mirror::Either
               : versions[0].mirrored ? Mirror::On
                                      : Mirror::Off;
    SearchOptions so;
    so.k = rq.search_count;
    so.cancel = control.cancel;
    auto found = searchMotion(ref, refSeg, tgt, s, so);
    // Named by rank: the coach never named these places.
    int place = 0;
    for (Occurrence& o : found) {
      o.span.label = "found " + std::to_string(++place);
      o.alignment.target.label = o.span.label;
      out.ranking.push_back({o.span, o.search_cost, o.mirrored});
    }
    if (found.empty())
      throw std::runtime_error("the reference motion " + range(refSeg) + " does not fit in " +
                               tgt.file.string());
    out.cost_name = "search cost";
    out.cost = found.front().search_cost;
    out.mirrored = found.front().mirrored;
    winnerTake = out.mirrored ? &*reflectedTake : &tgt;
    out.alignment = std::move(found.front().alignment);
    if (versions.size() == 2) out.mirror.reflected = out.mirrored;
    tick();
  } else {
    tick();  // the mirror decision
    double best = std::numeric_limits<double>::infinity();
    const Segment* bestSeg = nullptr;
    for (const Segment& cand : candidates) {
      RankedCandidate row{cand, std::numeric_limits<double>::infinity(), false};
      for (const Version& v : versions) {
        poll();
        // Whole takes: one candidate, so its per-marker quantities come with
        // it (along the path only, O(path x markers)) rather than a second DTW.
        AlignControl ac{control.cancel, whole,
                        whole ? std::function<void()>(tick) : std::function<void()>()};
        Alignment a = align(ref, refSeg, *v.take, cand, settings, ac);
        if (a.normalized < row.cost) {
          row.cost = a.normalized;
          row.mirrored = v.mirrored;
        }
        if (a.normalized < best) {
          best = a.normalized;
          bestSeg = &cand;
          winnerTake = v.take;
          out.mirrored = v.mirrored;
          out.alignment = std::move(a);
        }
        if (!whole) tick();
      }
      out.ranking.push_back(std::move(row));
    }
    if (!winnerTake || !std::isfinite(best))
      throw std::runtime_error("no target motion could be aligned with the reference " +
                               range(refSeg));
    if (versions.size() == 2) out.mirror.reflected = out.mirrored;
    out.cost = best;
    // The winner again with its per-marker quantities (whole takes have them
    // already); the same DTW, so the same path and cost.
    if (!whole)
      out.alignment =
          align(ref, refSeg, *winnerTake, *bestSeg, settings, {control.cancel, true, {}});
    std::stable_sort(
        out.ranking.begin(), out.ranking.end(),
        [](const RankedCandidate& a, const RankedCandidate& b) { return a.cost < b.cost; });
  }
  poll();
  if (!whole)
    if (const auto scale =
            similarityScale(ref, refSeg, rq.reference_segments, settings, control.cancel))
      out.similarity = similarityOf(out.alignment.normalized, *scale);
  out.differences = computeDifferences(ref, tgt, *winnerTake, out.mirrored, out.alignment);
  tick();
  if (rq.cost_matrix_side > 0) {
    try {
      out.cost_matrix =
          reducedCostMatrix(ref, out.alignment.reference, *winnerTake, out.alignment.target,
                            settings, {.max_side = rq.cost_matrix_side, .cancel = control.cancel});
    } catch (const match::Cancelled&) {
      throw;
    } catch (const std::exception&) {
      out.cost_matrix = {};  // only a picture: the comparison stands without it
    }
  }
  if (control.progress) control.progress(total, total);
  out.elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<MarkerDifference> topDifferences(const Comparison& c, std::size_t n) {
  auto all = rankMarkers(c.differences);
  if (all.size() > n) all.resize(n);
  return all;
}

std::string summaryLine(const Comparison& c) {
  const auto& a = c.alignment;
  char cost[64];
  std::snprintf(cost, sizeof cost, "%.2f", c.cost);
  std::string s = c.mode == ComparisonMode::WholeTakes
                      ? "matched the whole takes " + range(a.reference) + " with " + range(a.target)
                      : "matched " + range(a.reference) + " with " + range(a.target);
  if (c.mirrored) s += " (mirrored)";
  s += ", " + c.cost_name + " " + cost;
  if (c.similarity)
    s += ", similarity " + std::to_string(static_cast<int>(std::lround(c.similarity->percent))) +
         " % (" + c.similarity->band + ")";
  return s;
}

}  // namespace md::analysis
