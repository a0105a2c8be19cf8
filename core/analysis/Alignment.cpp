#include "analysis/Alignment.h"

#include "analysis/AutoCriterion.h"

#include "analysis/detail/LocalCosts.h"

#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "match/Band.h"
#include "match/Cancelled.h"
#include "match/Dtw.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <future>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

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

namespace {

match::DtwOptions alignDtw(const MatchSettings& settings, const AlignControl& control) {
  match::DtwOptions dtw = settings.dtw;
  if (control.cancel) dtw.cancel = control.cancel;
  dtw.threads = control.threads;
  dtw.path_memory_limit = std::min(dtw.path_memory_limit, kAlignPathBudget);
  return dtw;
}

std::string megabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
  return buf;
}

// Calls step() `count` times as the DTW's first pass reaches rows (q/count) N,
// q = 1..count; thread-safe (the DTW's workers fill rows at once).
class RowProgress {
 public:
  RowProgress(const std::function<void()>& step, int count, match::Index rows)
      : step_(step), count_(step ? count : 0), rows_(rows) {}
  void reached(match::Index i) {
    if (count_ == 0) return;
    match::Index seen = furthest_.load(std::memory_order_relaxed);
    while (i > seen && !furthest_.compare_exchange_weak(seen, i)) {
    }
    if (i <= seen) return;
    std::lock_guard lock(m_);
    while (done_ < count_ && (i + 1) * count_ >= (done_ + 1) * rows_) {
      ++done_;
      step_();
    }
  }

 private:
  const std::function<void()>& step_;
  int count_;
  match::Index rows_;
  std::atomic<match::Index> furthest_{-1};
  std::mutex m_;
  int done_ = 0;
};

// What computeFeatures holds at its peak for a range: the waist-frame block of
// every marker, then speeds, accelerations and angles.
double featureBytes(const PreparedTake& p, const Segment& range) {
  const double markers = p.take.markerCount(), joints = static_cast<double>(p.model.joints.size());
  return static_cast<double>(range.length()) * (5 * markers + joints) * sizeof(double);
}

}  // namespace

AlignEstimate estimateAlignment(int64_t referenceFrames, int64_t targetFrames,
                                const MatchSettings& settings, const AlignControl& control) {
  const match::DtwOptions dtw = alignDtw(settings, control);
  const match::Band band(referenceFrames, targetFrames, dtw.band_percent);
  const match::PathPlan plan = match::planPath(referenceFrames, targetFrames, dtw);
  AlignEstimate e;
  e.cells = band.cells();
  e.path_bytes = plan.bytes;
  e.path_method = plan.method;
  // The copies of the attention columns: at most every marker's positions.
  e.cost_bytes = static_cast<std::size_t>(referenceFrames + targetFrames) * 3 *
                 static_cast<std::size_t>(std::max(settings.criterion.markers, 1)) * sizeof(double);
  const unsigned workers =
      dtw.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : dtw.threads;
  // Divide and conquer adds about one cost pass per level (one or two);
  // crossings only small blocks along the path.
  const double passes = plan.method == match::PathMethod::DivideAndConquer ? 2.0 : 1.0;
  e.seconds = e.cells * passes / kNominalCellsPerSecond / workers;
  return e;
}

Alignment align(const PreparedTake& reference, const Segment& referenceRange,
                const PreparedTake& target, const Segment& targetRange,
                const MatchSettings& requested, const AlignControl& control) {
  using features::Criterion;
  const MatchSettings settings = withoutAuto(requested);  // compare() resolves auto first
  requireInside(reference, referenceRange);
  requireInside(target, targetRange);
  // Refused before anything is computed: the sizes alone decide.
  const AlignEstimate est =
      estimateAlignment(referenceRange.length(), targetRange.length(), settings, control);
  if (control.max_cells > 0 && est.cells > control.max_cells) {
    char band[40] = "no band";
    if (settings.dtw.band_percent > 0)
      std::snprintf(band, sizeof band, "a %g %% band", settings.dtw.band_percent);
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "aligning %lld x %lld frames with %s would visit %.3g DTW cells (limit %.3g): "
                  "about %.0f s and %s; give a narrower band (e.g. 10 %%) or shorter ranges",
                  static_cast<long long>(referenceRange.length()),
                  static_cast<long long>(targetRange.length()), band, est.cells, control.max_cells,
                  est.seconds,
                  megabytes(static_cast<double>(est.path_bytes + est.cost_bytes)).c_str());
    throw std::invalid_argument(reference.file.string() + " against " + target.file.string() +
                                ": " + buf);
  }
  auto poll = [&] {
    if (control.cancel && control.cancel->load()) throw match::Cancelled();
  };
  const auto& opts = settings.criterion;
  // Per-marker differences: combined shows the distance markers (the
  // quantity a coach reads most directly); the others their own quantity.
  const Criterion shown = opts.criterion == Criterion::Combined
                              ? Criterion::Distance
                              : features::baseQuantity(opts.criterion);

  // The target's features beside the reference's on a second core when both
  // fit the budget together (else one after the other: long takes).
  auto targetFeatures = [&] {
    return features::computeFeatures(target.take, target.model, targetRange.start, targetRange.end,
                                     settings.features);
  };
  const bool together =
      control.threads != 1 && std::thread::hardware_concurrency() > 1 &&
      featureBytes(reference, referenceRange) + featureBytes(target, targetRange) <=
          kAlignFeatureBudget;
  std::future<features::SegmentFeatures> targetFull;
  if (together) targetFull = std::async(std::launch::async, targetFeatures);
  // The reference's features, then only the markers and joints the costs and
  // the differences use: a whole take's features are large.
  std::vector<features::CostTerm> terms;
  std::vector<int> idx;  // the shown markers, indices into R below
  features::SegmentFeatures R;
  {
    const auto full =
        features::computeFeatures(reference.take, reference.model, referenceRange.start,
                                  referenceRange.end, settings.features);
    poll();
    if (opts.criterion == Criterion::Combined) {
      const features::CriterionScales scales = features::estimateScales(std::vector{&full}, opts);
      terms = features::criterionTerms(full, opts, &scales);
    } else {
      terms = features::criterionTerms(full, opts);
    }
    idx = features::selectAttention(full, shown, opts, true);
    std::vector<int> markers, joints;
    // Index k of `full` -> its place in the subset (added on first use).
    auto place = [](std::vector<int>& kept, int k) {
      const auto it = std::find(kept.begin(), kept.end(), k);
      if (it != kept.end()) return static_cast<int>(it - kept.begin());
      kept.push_back(k);
      return static_cast<int>(kept.size()) - 1;
    };
    for (auto& t : terms)
      for (int& k : t.attention) k = place(features::usesJoints(t.criterion) ? joints : markers, k);
    for (int& k : idx) k = place(features::usesJoints(shown) ? joints : markers, k);
    R = detail::subsetFeatures(full, markers, joints);
  }
  features::SegmentFeatures T;
  {
    const auto full = together ? targetFull.get() : targetFeatures();
    poll();
    // The same markers and joints by name, in R's order.
    std::vector<int> markers(static_cast<size_t>(R.markers)), joints(static_cast<size_t>(R.joints));
    for (int k = 0; k < R.markers; ++k) markers[static_cast<size_t>(k)] = k;
    for (int k = 0; k < R.joints; ++k) joints[static_cast<size_t>(k)] = k;
    const std::string file = target.file.string();
    T = detail::subsetFeatures(full,
                               features::targetIndices(R, full, Criterion::Distance, markers, file),
                               features::targetIndices(R, full, Criterion::Angle, joints, file));
  }
  const features::LocalCostRows rows(R, T, terms, target.file.string());
  poll();

  // Progress ticks: one per attention marker, as the first pass advances.
  RowProgress progress(control.step, static_cast<int>(idx.size()), R.frames);
  const match::CostView costs = match::CostView::rowFiller(
      R.frames, T.frames, [&](match::Index i, match::Index j0, match::Index j1, double* out) {
        rows.fill(i, j0, j1, out);
        progress.reached(i);
      });
  const match::DtwPathResult res = match::dtwPath(costs, alignDtw(settings, control));

  Alignment a;
  a.criterion = opts.criterion;
  a.reference = referenceRange;
  a.target = targetRange;
  a.cost = res.cost;
  a.normalized = res.normalized;
  a.path = std::move(res.path);

  // Per-marker differences along the path only (T holds R's markers in R's order).
  const auto& names = features::usesJoints(shown) ? R.joint_names : R.marker_names;
  for (int k : idx) {
    a.markers.push_back(names.at(static_cast<size_t>(k)));
    if (!control.per_marker) continue;
    std::vector<double> along;
    along.reserve(a.path.size());
    for (auto [i, j] : a.path) along.push_back(features::markerValue(R, T, shown, k, k, i, j));
    a.per_marker.push_back(std::move(along));
  }
  return a;
}

}  // namespace md::analysis
