#include "analysis/SegmentProposal.h"

#include "analysis/Alignment.h"
#include "analysis/AutoCriterion.h"
#include "analysis/detail/LocalCosts.h"
#include "analysis/detail/Parallel.h"
#include "body/Mirror.h"
#include "features/Attention.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"
#include "match/Dtw.h"
#include "match/SubsequenceDtw.h"
#include "segment/Grouping.h"
#include "segment/IntervalSelection.h"
#include "segment/Novelty.h"
#include "segment/SpeedProfile.h"
#include "segment/TakeRows.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace md::analysis {

namespace {

using features::SegmentFeatures;

struct Run {
  const ProposalControl& control;
  void poll() const {
    if (control.cancel && control.cancel->load()) throw match::Cancelled();
  }
  void progress(double f) const {
    if (control.progress) control.progress(std::clamp(f, 0.0, 1.0));
  }
};

// Steps done out of a total, from any worker thread; the callback is called
// one at a time, never going backwards, and cancellation is polled.
class ProgressCounter {
 public:
  ProgressCounter(const Run& run, size_t total) : run_(run), total_(std::max<size_t>(1, total)) {}
  void step() {
    run_.poll();
    std::lock_guard lock(mutex_);
    ++done_;
    const double f = std::min(0.99, static_cast<double>(done_) / static_cast<double>(total_));
    if (f > last_) {
      last_ = f;
      run_.progress(f);
    }
  }
  void retotal(size_t total) {
    std::lock_guard lock(mutex_);
    total_ = std::max(total, done_ + 1);
  }

 private:
  const Run& run_;
  size_t total_, done_ = 0;
  double last_ = 0;
  std::mutex mutex_;
};

// The search runs at a coarse rate: the cleaned motion holds nothing above
// the low-pass cutoff, so four samples per cutoff period lose nothing a
// figure's shape depends on; the shortest figure keeps at least 16 samples.
int coarseStep(const MatchSettings& s, double rate, int64_t shortestFrames) {
  if (!s.clean.filter.enabled || !(s.clean.filter.cutoff_hz > 0)) return 1;
  const int q = std::max(1, static_cast<int>(std::floor(rate / (4.0 * s.clean.filter.cutoff_hz))));
  return std::max(1, std::min<int>(q, static_cast<int>(shortestFrames / 16)));
}

// The figure's attention markers fixed by name from its full-rate features,
// so the coarse search and the full-rate refinement add up the same markers.
features::CriterionOptions attentionOf(const SegmentFeatures& R,
                                       const features::CriterionOptions& opts) {
  if (opts.criterion == features::Criterion::Combined || !opts.attention.empty()) return opts;
  features::CriterionOptions fixed = opts;
  const bool joints = features::usesJoints(opts.criterion);
  for (int k : features::selectAttention(R, opts.criterion, opts))
    fixed.attention.push_back((joints ? R.joint_names : R.marker_names).at(static_cast<size_t>(k)));
  return fixed;
}

// The local costs as a row filler: the DTW computes each row into its own
// buffers, so memory is O(M) however long the target (the cells are the
// same bits however the rows are cut, features/detail/CostKernels.h). The
// DTW polls the cancel flag (subsequenceOptions, DtwOptions::cancel).
template <class Use>
void withCosts(const SegmentFeatures& R, const SegmentFeatures& T,
               const features::CriterionOptions& opts, const std::string& file, const Run& run,
               Use&& use) {
  run.poll();
  const features::LocalCostRows rows = detail::localCostRows(R, T, opts, file);
  use(detail::costView(rows));
}

match::SubsequenceOptions subsequenceOptions(const Run& run) {
  match::SubsequenceOptions so;
  so.k = 1;
  so.with_paths = false;
  so.dtw.cancel = run.control.cancel;
  return so;
}

// The cost a span must beat to be proposed as a figure: the best match of the
// figure anywhere else in its own reference take (the closest other figure, or
// a stretch across two, of the same dancer; spans touching a figure with the
// same label excluded). A span closer than that is the figure by the
// nearest-neighbour rule over the reference routine. Infinite when the
// reference holds nothing else (the caller falls back to the target).
double acceptanceCost(const Segment& figure, const SegmentFeatures& coarseFigure,
                      const features::CriterionOptions& criterion,
                      const std::vector<Segment>& figures, const SegmentFeatures& wholeReference,
                      int q, const std::string& file, const Run& run) {
  double best = std::numeric_limits<double>::infinity();
  if (wholeReference.frames < coarseFigure.frames / 2 + 1) return best;
  withCosts(coarseFigure, wholeReference, criterion, file, run, [&](const match::CostView& d) {
    const auto prof = match::subsequenceProfile(d, subsequenceOptions(run));
    for (Eigen::Index e = 0; e < prof.cost.size(); ++e) {
      if (!std::isfinite(prof.cost(e))) continue;
      const int64_t s = static_cast<int64_t>(prof.start[static_cast<size_t>(e)]) * q;
      const int64_t t = static_cast<int64_t>(e) * q + q - 1;
      const bool same = std::any_of(figures.begin(), figures.end(), [&](const Segment& g) {
        return g.label == figure.label && s <= g.end && g.start <= t;
      });
      if (!same) best = std::min(best, prof.cost(e));
    }
  });
  return best / coarseFigure.frames;
}

// The target as recorded or reflected, thinned for the search.
struct TargetVersion {
  bool mirrored = false;
  SegmentFeatures coarse;
};

struct Figure {
  Segment range;
  SegmentFeatures full, coarse;
  features::CriterionOptions criterion;
};

struct Spot {
  size_t figure = 0;
  size_t version = 0;
  int64_t start = 0, end = 0;  // full-rate target frames
  double cost = 0;             // normalised by the figure's length
  double gain = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::infinity();
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  return v[mid];
}

double gainOf(double cost, double threshold, int64_t length) {
  return cost < threshold ? static_cast<double>(length) * (1.0 - cost / threshold) : 0.0;
}

// Coarse frames [a, b] (inclusive) as full-rate frames of a take of `frames`.
std::pair<int64_t, int64_t> fullRate(int64_t a, int64_t b, int q, int64_t frames) {
  return {std::min(a * q, frames - 1), std::min(b * q + q - 1, frames - 1)};
}

// Every clear local minimum of the figure's subsequence profile.
void spotFigure(const Figure& f, size_t fi, const TargetVersion& t, size_t vi, int q,
                int64_t frames, const std::string& file, const Run& run, double threshold,
                std::vector<Spot>& out) {
  match::SubsequenceProfile prof;
  withCosts(f.coarse, t.coarse, f.criterion, file, run, [&](const match::CostView& d) {
    prof = match::subsequenceProfile(d, subsequenceOptions(run));
  });
  const Eigen::VectorXd c = prof.cost / static_cast<double>(f.coarse.frames);
  const Eigen::VectorXd negated = -c.array().isFinite().select(c, 1e300);
  for (int64_t e : segment::peaks(negated, std::max<int64_t>(1, f.coarse.frames / 2), -threshold)) {
    Spot s;
    s.figure = fi;
    s.version = vi;
    std::tie(s.start, s.end) =
        fullRate(static_cast<int64_t>(prof.start[static_cast<size_t>(e)]), e, q, frames);
    s.cost = c(e);
    s.gain = gainOf(s.cost, threshold, s.end - s.start + 1);
    if (s.gain > 0) out.push_back(s);
  }
}

// The figures carried through one alignment of the whole reference routine.
void spotRoutine(const Take& coarseReference, const body::BodyModel& model,
                 const std::vector<Figure>& figs, const TargetVersion& t, size_t vi, int q,
                 int64_t frames, const MatchSettings& settings, const std::string& file,
                 const Run& run, const std::vector<double>& thresholds, std::vector<Spot>& out) {
  int64_t first = figs.front().range.start, last = figs.front().range.end;
  for (const auto& f : figs) {
    first = std::min(first, f.range.start);
    last = std::max(last, f.range.end);
  }
  const int64_t cf = first / q, cl = std::min(last / q, coarseReference.frameCount() - 1);
  const SegmentFeatures R =
      features::computeFeatures(coarseReference, model, cf, cl, settings.features);
  const auto opts = attentionOf(R, settings.criterion);
  withCosts(R, t.coarse, opts, file, run, [&](const match::CostView& d) {
    match::SubsequenceOptions so = subsequenceOptions(run);
    so.with_paths = true;
    const auto found = match::subsequenceDtw(d, so);
    if (found.empty()) return;
    const auto& path = found.front().path;
    for (size_t fi = 0; fi < figs.size(); ++fi) {
      const auto a = static_cast<match::Index>(figs[fi].range.start / q - cf);
      const auto b = static_cast<match::Index>(figs[fi].range.end / q - cf);
      match::Index js = -1, je = -1;
      double sum = 0;
      for (const auto& [i, j] : path) {
        if (i < a || i > b) continue;
        if (js < 0) js = j;
        je = j;
        double cell = 0;
        d.fill(i, j, j, &cell);
        sum += cell;
      }
      if (js < 0) continue;
      Spot s;
      s.figure = fi;
      s.version = vi;
      std::tie(s.start, s.end) = fullRate(js, je, q, frames);
      s.cost = sum / static_cast<double>(b - a + 1);
      s.gain = gainOf(s.cost, thresholds[fi], s.end - s.start + 1);
      if (s.gain > 0) out.push_back(s);
    }
  });
}

// Full-rate features of frames [first, last] of the target, reflected when
// asked; frame 0 of the result is `first`.
SegmentFeatures windowFeatures(const PreparedTake& t, bool mirrored, int64_t first, int64_t last,
                               const MatchSettings& settings) {
  Take w = segment::takeRows(t.take, first, last);
  if (mirrored) w = body::mirrored(w, t.model);
  return features::computeFeatures(w, t.model, 0, w.frameCount() - 1, settings.features);
}

Eigen::VectorXd smoothedSpeed(const SegmentFeatures& f) {
  // 0.1 s: steadies the minimum against marker jitter, shorter than a step.
  const int w = std::max(1, static_cast<int>(std::lround(0.1 * f.rate_hz)) | 1);
  return segment::movingAverage(segment::wholeBodySpeed(f), w);
}

// Adjacent proposals that overlap after refinement share the frame of least
// whole-body speed in their overlap as the boundary.
void resolveOverlaps(std::vector<Proposal>& ps, const PreparedTake& take,
                     const MatchSettings& settings) {
  std::sort(ps.begin(), ps.end(),
            [](const Proposal& a, const Proposal& b) { return a.segment.start < b.segment.start; });
  for (size_t i = 1; i < ps.size(); ++i) {
    Segment& a = ps[i - 1].segment;
    Segment& b = ps[i].segment;
    if (a.end < b.start) continue;
    const int64_t lo = b.start, hi = std::min(a.end, b.end);
    const Eigen::VectorXd speed = smoothedSpeed(windowFeatures(take, false, lo, hi, settings));
    const int64_t cut = lo + segment::lowestNear(speed, (hi - lo) / 2, (hi - lo + 1) / 2);
    a.end = std::max(a.start, cut - 1);
    b.start = std::max(cut, a.end + 1);
  }
  ps.erase(std::remove_if(ps.begin(), ps.end(),
                          [](const Proposal& p) { return p.segment.end < p.segment.start; }),
           ps.end());
}

void checkRates(const PreparedTake& a, const PreparedTake& b) {
  if (!(a.take.rate_hz > 0) || !(b.take.rate_hz > 0))
    throw std::invalid_argument("segmenting needs takes with a frame rate");
  if (std::abs(a.take.rate_hz - b.take.rate_hz) > 1e-6 * a.take.rate_hz)
    throw std::invalid_argument(b.file.string() + " is at " + std::to_string(b.take.rate_hz) +
                                " Hz and " + a.file.string() + " at " +
                                std::to_string(a.take.rate_hz) + " Hz: resample one of them");
}

std::vector<Proposal> finish(std::vector<Proposal> ps, const PreparedTake& take,
                             const std::optional<segment::BeatGrid>& beats) {
  if (!beats) return ps;
  std::vector<Segment> segs = segmentsOf(ps);
  // Snapping is per segment and monotone: proposals that survive keep their order.
  std::vector<Proposal> out;
  for (size_t i = 0; i < ps.size(); ++i) {
    const auto snapped =
        segment::snapToBeats({segs[i]}, *beats, take.take.rate_hz, take.take.frameCount());
    if (snapped.empty()) continue;
    ps[i].segment = snapped.front();
    out.push_back(ps[i]);
  }
  return out;
}

}  // namespace

std::vector<Segment> segmentsOf(const std::vector<Proposal>& proposals) {
  std::vector<Segment> out;
  out.reserve(proposals.size());
  for (const auto& p : proposals) out.push_back(p.segment);
  return out;
}

std::vector<Proposal> labelFromReference(const PreparedTake& reference,
                                         const std::vector<Segment>& figures,
                                         const PreparedTake& target, const MatchSettings& requested,
                                         const LabelOptions& options,
                                         const ProposalControl& control) {
  const MatchSettings settings = withoutAuto(requested);
  const Run run{control};
  if (figures.empty())
    throw std::invalid_argument(reference.file.string() + " has no figures to label with");
  if (target.take.frameCount() == 0)
    throw std::invalid_argument(target.file.string() + " has no frames");
  for (const Segment& f : figures) requireInside(reference, f);
  checkRates(reference, target);
  if (options.beats) segment::requireValid(*options.beats, target.take.rate_hz);

  int64_t shortest = figures.front().length();
  for (const Segment& f : figures) shortest = std::min(shortest, f.length());
  const int q = coarseStep(settings, target.take.rate_hz, shortest);
  const int64_t frames = target.take.frameCount();

  using Mirror = MatchSettings::Mirror;
  std::vector<bool> versions;
  if (settings.mirror != Mirror::On) versions.push_back(false);
  if (settings.mirror != Mirror::Off) versions.push_back(true);
  // Progress: one unit per figure and version searched, one per proposal refined
  // (counted as one figure's worth until their number is known).
  ProgressCounter progress(run, figures.size() * versions.size() + figures.size());
  run.progress(0);

  // The search reads thinned takes; features at the full rate are computed
  // only for the figures and the windows refined.
  const Take coarseTarget = segment::takeRows(target.take, 0, frames - 1, q);
  std::vector<TargetVersion> ts;
  for (bool m : versions) {
    TargetVersion t;
    t.mirrored = m;
    const Take reflected = m ? body::mirrored(coarseTarget, target.model) : Take{};
    const Take& src = m ? reflected : coarseTarget;
    t.coarse =
        features::computeFeatures(src, target.model, 0, src.frameCount() - 1, settings.features);
    ts.push_back(std::move(t));
    run.poll();
  }
  const Take coarseReference =
      segment::takeRows(reference.take, 0, reference.take.frameCount() - 1, q);
  const SegmentFeatures wholeReference = features::computeFeatures(
      coarseReference, reference.model, 0, coarseReference.frameCount() - 1, settings.features);
  std::vector<Figure> figs(figures.size());
  const std::string file = target.file.string();
  std::vector<double> thresholds(figs.size());
  detail::parallelFor(figs.size(), control.threads, [&](size_t fi) {
    Figure& f = figs[fi];
    f.range = figures[fi];
    f.full = features::computeFeatures(reference.take, reference.model, f.range.start, f.range.end,
                                       settings.features);
    f.criterion = attentionOf(f.full, settings.criterion);
    const int64_t cs = std::min<int64_t>(f.range.start / q, coarseReference.frameCount() - 1);
    const int64_t ce =
        std::clamp<int64_t>((f.range.end + 1) / q - 1, cs, coarseReference.frameCount() - 1);
    f.coarse =
        features::computeFeatures(coarseReference, reference.model, cs, ce, settings.features);
    thresholds[fi] = acceptanceCost(f.range, f.coarse, f.criterion, figures, wholeReference, q,
                                    reference.file.string(), run);
  });

  std::vector<std::vector<Spot>> perFigure(figs.size() * ts.size());
  detail::parallelFor(perFigure.size(), control.threads, [&](size_t job) {
    const size_t fi = job % figs.size(), vi = job / figs.size();
    if (!std::isfinite(thresholds[fi]) && vi == 0) {
      // Nothing else in the reference: chance level in this target instead,
      // the median of the figure's local minima there.
      std::vector<Spot> all;
      spotFigure(figs[fi], fi, ts[0], 0, q, frames, file, run, 1e300, all);
      std::vector<double> costs;
      for (const Spot& s : all) costs.push_back(s.cost);
      thresholds[fi] = median(costs);
    }
  });
  detail::parallelFor(perFigure.size(), control.threads, [&](size_t job) {
    const size_t fi = job % figs.size(), vi = job / figs.size();
    spotFigure(figs[fi], fi, ts[vi], vi, q, frames, file, run, thresholds[fi], perFigure[job]);
    progress.step();
  });
  std::vector<std::vector<Spot>> spots(ts.size());
  for (size_t job = 0; job < perFigure.size(); ++job) {
    auto& to = spots[job / figs.size()];
    to.insert(to.end(), perFigure[job].begin(), perFigure[job].end());
  }
  if (options.method == LabelOptions::Method::Routine) {
    for (size_t vi = 0; vi < ts.size(); ++vi) {
      spots[vi].clear();
      spotRoutine(coarseReference, reference.model, figs, ts[vi], vi, q, frames, settings, file,
                  run, thresholds, spots[vi]);
    }
  }

  // One version per take pair (a dancer keeps one side through a take) unless
  // asked per segment: the version whose best set gains more.
  auto choose = [&](const std::vector<Spot>& s) {
    std::vector<segment::Candidate> c;
    // Coarse ends are uncertain by a coarse step, so neighbours that truly
    // touch may overlap by a step: they compete only beyond that.
    for (const Spot& x : s) c.push_back({x.start + q, std::max(x.start + q, x.end - q), x.gain});
    std::vector<Spot> chosen;
    for (size_t i : segment::selectNonOverlapping(c, options.max_segments)) chosen.push_back(s[i]);
    return chosen;
  };
  auto total = [](const std::vector<Spot>& s) {
    double g = 0;
    for (const Spot& x : s) g += x.gain;
    return g;
  };
  std::vector<Spot> chosen;
  if (ts.size() == 2 && settings.mirror_choice == MatchSettings::MirrorChoice::PerSegment) {
    std::vector<Spot> both = spots[0];
    both.insert(both.end(), spots[1].begin(), spots[1].end());
    chosen = choose(both);
  } else {
    for (const auto& s : spots) {
      auto c = choose(s);
      if (chosen.empty() || total(c) > total(chosen)) chosen = std::move(c);
    }
  }

  progress.retotal(figures.size() * versions.size() + chosen.size());
  std::vector<Proposal> out(chosen.size());
  detail::parallelFor(chosen.size(), control.threads, [&](size_t k) {
    const Spot& s = chosen[k];
    const Figure& f = figs[s.figure];
    const bool mirrored = ts[s.version].mirrored;
    Proposal& p = out[k];
    p.segment.label = f.range.label;
    p.segment.start = s.start;
    p.segment.end = s.end;
    p.cost = s.cost;
    p.figure = static_cast<int>(s.figure);
    p.mirrored = mirrored;
    // The coarse ends are off by up to a coarse step and the path's slack;
    // search again at the full rate in a window that covers both.
    const int64_t margin = std::max<int64_t>(4 * q, f.full.frames / 10);
    const int64_t first = std::max<int64_t>(0, s.start - margin);
    const int64_t last = std::min<int64_t>(frames - 1, s.end + margin);
    if (options.refine == LabelOptions::Refine::Dtw) {
      const SegmentFeatures window = windowFeatures(target, mirrored, first, last, settings);
      withCosts(f.full, window, f.criterion, file, run, [&](const match::CostView& d) {
        const auto m = match::subsequenceDtw(d, subsequenceOptions(run));
        if (m.empty()) return;
        p.segment.start = first + m.front().start;
        p.segment.end = first + m.front().end;
        p.cost = m.front().normalized;
      });
    } else if (options.refine == LabelOptions::Refine::SpeedMinimum) {
      const Eigen::VectorXd speed =
          smoothedSpeed(windowFeatures(target, false, first, last, settings));
      const int64_t radius = q + std::lround(0.1 * target.take.rate_hz);
      p.segment.start = first + segment::lowestNear(speed, s.start - first, radius);
      p.segment.end = std::max(p.segment.start,
                               first + segment::lowestNear(speed, s.end + 1 - first, radius) - 1);
    }
    p.score = std::clamp(1.0 - p.cost / thresholds[s.figure], 0.0, 1.0);
    progress.step();
  });
  resolveOverlaps(out, target, settings);
  run.progress(1);
  return finish(std::move(out), target, options.beats);
}

std::vector<Proposal> cutAutomatically(const PreparedTake& take, const MatchSettings& requested,
                                       const AutoCutOptions& options,
                                       const ProposalControl& control) {
  const MatchSettings settings = withoutAuto(requested);
  const Run run{control};
  const double rate = take.take.rate_hz;
  if (!(rate > 0)) throw std::invalid_argument(take.file.string() + " has no frame rate");
  if (take.take.frameCount() == 0)
    throw std::invalid_argument(take.file.string() + " has no frames");
  if (options.beats) segment::requireValid(*options.beats, rate);
  run.progress(0);

  // Lengths: two beats when the tempo is known; else one second, two beats
  // at 120 BPM, the middle of the ballroom and Latin tempi.
  const double unit_s = options.beats ? 2 * 60.0 / options.beats->bpm : 1.0;
  const int64_t unit = std::max<int64_t>(2, std::lround(unit_s * rate));
  const int q = coarseStep(settings, rate, unit);
  const Take coarseTake = segment::takeRows(take.take, 0, take.take.frameCount() - 1, q);
  const int64_t coarseFrames = coarseTake.frameCount();
  const SegmentFeatures coarse =
      features::computeFeatures(coarseTake, take.model, 0, coarseFrames - 1, settings.features);
  run.poll();
  const Eigen::VectorXd speed = smoothedSpeed(coarse);  // per thinned frame
  // A segment's thinned frames, first and last.
  auto thinned = [&](const Segment& s) {
    const int64_t a = std::min(s.start / q, coarseFrames - 1);
    return std::pair<int64_t, int64_t>{a, std::clamp(s.end / q, a, coarseFrames - 1)};
  };

  // Frame by frame, the per-marker quantity the match criterion compares
  // (acceleration by default; the combined criterion uses acceleration): a
  // figure's frames resemble each other, a new figure brings new ones.
  const features::Criterion quantity = settings.criterion.criterion == features::Criterion::Combined
                                           ? features::Criterion::Acceleration
                                           : features::baseQuantity(settings.criterion.criterion);
  segment::FrameVectors x;
  switch (quantity) {
    case features::Criterion::Distance:
      x = coarse.pos;
      break;
    case features::Criterion::Velocity:
      x = coarse.speed;
      break;
    case features::Criterion::Angle:
      x = coarse.angle;
      break;
    default:
      x = coarse.accel;
      break;
  }
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    for (Eigen::Index c = 0; c < x.cols(); ++c)
      if (!std::isfinite(x(r, c))) x(r, c) = 0;
  const int halfWidth = static_cast<int>(std::max<int64_t>(1, unit / q));
  const Eigen::VectorXd novelty = segment::noveltyCurve(x, halfWidth);
  run.poll();
  run.progress(0.4);
  // A boundary stands out from the take's own novelty: above its mean, and
  // one unit from a stronger one.
  std::vector<int64_t> peaks = segment::peaks(novelty, halfWidth, novelty.mean());
  if (options.max_segments > 0 && peaks.size() + 1 > options.max_segments) {
    std::stable_sort(peaks.begin(), peaks.end(),
                     [&](int64_t a, int64_t b) { return novelty(a) > novelty(b); });
    peaks.resize(options.max_segments - 1);
    std::sort(peaks.begin(), peaks.end());
  }
  const double strongest = novelty.maxCoeff() > 0 ? novelty.maxCoeff() : 1.0;
  // Cut at the peak itself: moving it to the nearest whole-body speed minimum
  // was measured and lost (docs/segmentation.md).
  std::vector<int64_t> cuts{0};
  std::vector<double> strength{1.0};
  for (int64_t p : peaks) {
    const int64_t at = std::min<int64_t>(p * q, take.take.frameCount() - 1);
    if (at <= cuts.back()) continue;
    cuts.push_back(at);
    strength.push_back(std::clamp(novelty(p) / strongest, 0.0, 1.0));
  }
  cuts.push_back(take.take.frameCount());
  strength.push_back(1.0);

  // Still stretches (standing before or after the routine) are not motions:
  // left out when their speed is below a quarter of the take's median.
  std::vector<double> all(speed.data(), speed.data() + speed.size());
  const double still = 0.25 * median(all);
  std::vector<Proposal> out;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    Proposal p;
    p.segment.start = cuts[k];
    p.segment.end = cuts[k + 1] - 1;
    if (p.segment.end < p.segment.start) continue;
    const auto [a, b] = thinned(p.segment);
    if (speed.segment(a, b - a + 1).mean() < still) continue;
    p.score = 0.5 * (strength[k] + strength[k + 1]);
    out.push_back(std::move(p));
  }
  run.progress(0.6);

  // Group by DTW cost between segments (the match criterion, coarse rate).
  const size_t n = out.size();
  Eigen::MatrixXd dist =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  std::vector<SegmentFeatures> segs;
  for (const auto& p : out) {
    const auto [a, b] = thinned(p.segment);
    segs.push_back(features::computeFeatures(coarseTake, take.model, a, b, settings.features));
  }
  for (size_t a = 0; a < n; ++a) {
    const auto opts = attentionOf(segs[a], settings.criterion);
    for (size_t b = a + 1; b < n; ++b) {
      double cost = std::numeric_limits<double>::infinity();
      withCosts(segs[a], segs[b], opts, take.file.string(), run, [&](const match::CostView& d) {
        match::DtwOptions o = settings.dtw;
        o.cancel = control.cancel;
        cost = match::dtwCost(d, o).normalized;
      });
      dist(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = cost;
      dist(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(a)) = cost;
    }
    run.progress(0.6 + 0.4 * static_cast<double>(a + 1) / static_cast<double>(n));
  }
  // Repeats of one figure cost far less than two different figures: a pair is
  // grouped when it costs under half the median cost between segments.
  std::vector<double> pairs;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      pairs.push_back(dist(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)));
  const std::vector<int> group = segment::groupByDistance(dist, 0.5 * median(pairs));
  for (size_t i = 0; i < n; ++i) {
    out[i].figure = group[i];
    out[i].segment.label = segment::groupName(group[i]);
    double c = 0;
    int members = 0;
    for (size_t j = 0; j < n; ++j)
      if (j != i && group[j] == group[i]) {
        c += dist(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        ++members;
      }
    out[i].cost = members ? c / members : 0.0;
  }
  run.progress(1);
  return finish(std::move(out), take, options.beats);
}

}  // namespace md::analysis
