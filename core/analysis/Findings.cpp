#include "analysis/Findings.h"

#include "analysis/FindingText.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>

namespace md::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per path point: how far the difference lies beyond the expert (outside the
// corridor, or beyond zero without one), the margin it must exceed there, and
// on which side (+1 above, -1 below; positions have one side).
struct Judged {
  std::vector<double> excess, margin;
  std::vector<int> side;
  std::vector<char> corridor;  // judged against the corridor (else the threshold)
  explicit Judged(size_t P) : excess(P, kNaN), margin(P, kNaN), side(P, 0), corridor(P, 0) {}
  bool significant(size_t p) const { return std::isfinite(excess[p]) && excess[p] > margin[p]; }
};

double beyond(double d, double lo, double hi) { return d > hi ? d - hi : d < lo ? lo - d : 0.0; }

// A scalar difference d(p); `c` the corridor series (nullptr: none) and its column.
Judged judgeScalar(const AlignedQuantities& q, const Eigen::VectorXd& d, const CorridorSeries* c,
                   Eigen::Index col, double threshold, double margin) {
  Judged j(q.points());
  for (size_t p = 0; p < q.points(); ++p) {
    const double v = d(static_cast<Eigen::Index>(p));
    if (!std::isfinite(v)) continue;
    const auto i = static_cast<Eigen::Index>(q.referenceIndex(p));
    double lo = 0.0, hi = 0.0;
    j.margin[p] = threshold;
    if (c && std::isfinite(c->lo(i, col))) {
      lo = c->lo(i, col);
      hi = c->hi(i, col);
      j.margin[p] = margin;
      j.corridor[p] = 1;
    }
    j.excess[p] = beyond(v, lo, hi);
    j.side[p] = v > hi ? 1 : v < lo ? -1 : 0;
  }
  return j;
}

// Marker k's waist-frame offset: the excess is the length of the per-axis
// excess vector (without a corridor: the distance).
Judged judgePosition(const AlignedQuantities& q, Eigen::Index k, const CorridorSeries* c,
                     Eigen::Index col, double threshold, double margin) {
  Judged j(q.points());
  for (size_t p = 0; p < q.points(); ++p) {
    const Eigen::Vector3d d = q.offset.row(static_cast<Eigen::Index>(p)).segment<3>(3 * k);
    if (!d.allFinite()) continue;
    const auto i = static_cast<Eigen::Index>(q.referenceIndex(p));
    const bool corridor = c && c->lo.block<1, 3>(i, 3 * col).allFinite();
    Eigen::Vector3d e = d;
    if (corridor)
      for (int a = 0; a < 3; ++a) e(a) = beyond(d(a), c->lo(i, 3 * col + a), c->hi(i, 3 * col + a));
    j.excess[p] = e.norm();
    j.margin[p] = corridor ? margin : threshold;
    j.side[p] = 1;
    j.corridor[p] = corridor;
  }
  return j;
}

struct Span {
  size_t first = 0, last = 0;
};

// Runs of significant points of one side, merged across short gaps, kept
// when significant for long enough (blips merged across gaps do not add up
// to a finding). Durations and gaps are on the expert's clock, the axis the
// statements use.
std::vector<Span> spansOf(const Judged& j, const AlignedQuantities& q, const FindingsOptions& o) {
  auto significant = [&](size_t p) { return j.significant(p); };
  auto gapSeconds = [&](size_t a, size_t b) {
    return static_cast<double>(q.reference_frame[b] - q.reference_frame[a] - 1) /
           q.reference_rate_hz;
  };
  auto significantSeconds = [&](const Span& s) {
    int64_t frames = 0, last = -1;
    for (size_t p = s.first; p <= s.last; ++p)
      if (significant(p) && q.reference_frame[p] != last) {
        ++frames;
        last = q.reference_frame[p];
      }
    return static_cast<double>(frames) / q.reference_rate_hz;
  };
  std::vector<Span> runs;
  std::vector<int> sides;
  for (size_t p = 0; p < q.points(); ++p) {
    if (!significant(p)) continue;
    if (!runs.empty() && runs.back().last + 1 == p && sides.back() == j.side[p])
      runs.back().last = p;
    else {
      runs.push_back({p, p});
      sides.push_back(j.side[p]);
    }
  }
  std::vector<Span> merged;
  std::vector<int> mergedSides;
  for (size_t r = 0; r < runs.size(); ++r) {
    if (!merged.empty() && mergedSides.back() == sides[r] &&
        gapSeconds(merged.back().last, runs[r].first) <= o.merge_gap_s)
      merged.back().last = runs[r].last;
    else {
      merged.push_back(runs[r]);
      mergedSides.push_back(sides[r]);
    }
  }
  std::vector<Span> out;
  for (const Span& s : merged)
    if (significantSeconds(s) >= o.min_duration_s - 1e-9) out.push_back(s);
  return out;
}

// The numbers of a finding over span s of difference d(p).
Finding measured(Quantity quantity, const Span& s, const Eigen::VectorXd& d, const Judged& j,
                 const AlignedQuantities& q) {
  Finding f;
  f.quantity = quantity;
  f.first_point = s.first;
  f.last_point = s.last;
  f.reference_first = q.reference_frame[s.first];
  f.reference_last = q.reference_frame[s.last];
  f.target_first = f.target_last = q.target_frame[s.first];
  double sum = 0.0, sev = 0.0;
  int n = 0;
  size_t peakAt = s.first;
  for (size_t p = s.first; p <= s.last; ++p) {
    f.target_first = std::min(f.target_first, q.target_frame[p]);
    f.target_last = std::max(f.target_last, q.target_frame[p]);
    const double v = d(static_cast<Eigen::Index>(p));
    if (std::isfinite(v) && (!std::isfinite(d(static_cast<Eigen::Index>(peakAt))) ||
                             std::abs(v) > std::abs(d(static_cast<Eigen::Index>(peakAt)))))
      peakAt = p;
    // The statement's number and the ranking: where it counts, not across
    // the short gaps merged in.
    if (j.significant(p) && std::isfinite(v)) {
      sum += v;
      ++n;
      sev += j.excess[p] / j.margin[p];
      f.against_corridor = f.against_corridor || j.corridor[p];
    }
  }
  f.value = n ? sum / n : kNaN;
  f.peak = d(static_cast<Eigen::Index>(peakAt));
  f.peak_percent = q.percent[peakAt];
  f.severity = n ? sev / n : 0.0;
  f.reference_start_s = static_cast<double>(f.reference_first) / q.reference_rate_hz;
  f.reference_end_s = static_cast<double>(f.reference_last) / q.reference_rate_hz;
  f.target_start_s = static_cast<double>(f.target_first) / q.target_rate_hz;
  f.target_end_s = static_cast<double>(f.target_last) / q.target_rate_hz;
  f.start_percent = q.percent[s.first];
  f.end_percent = q.percent[s.last];
  return f;
}

// Which way a marker is off, from the mean offset over the span: the largest
// component of (x right, y forward, z up). Sideways is said against the body
// midline for a left or right marker ("further out"), else in the novice's
// own left/right (a mirrored comparison reflects x).
std::string positionDirection(const Eigen::Vector3d& m, int side, bool mirrored) {
  Eigen::Index a = 0;
  m.cwiseAbs().maxCoeff(&a);
  if (a == 2) return m(2) > 0 ? "higher" : "lower";
  if (a == 1) return m(1) > 0 ? "further forward" : "further back";
  if (side != 0) return m(0) * side > 0 ? "further out to the side" : "further in";
  return (m(0) > 0) != mirrored ? "further right" : "further left";
}

std::string limitsText(const QuantityLimits& l) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%.0f mm position, %.0f mm/s speed, %.0f\u00b0 joint angle, %.0f ms timing, %.0f "
                "%% tempo",
                l.position_mm, l.speed_mm_s, l.angle_deg, l.timing_ms, l.tempo_percent);
  return buf;
}

std::vector<std::string> notesOf(const Findings& r, const std::optional<ExpertCorridor>& c) {
  std::vector<std::string> notes;
  char buf[400];
  if (c) {
    std::snprintf(buf, sizeof buf,
                  "Significance: outside the expert's corridor (mean \u00b1 %g SD over %d "
                  "performances of %s, widened to hold each) by more than %s; for at least %.2f s.",
                  r.options.corridor_sd, c->performances,
                  r.motion.empty() ? "the motion" : r.motion.c_str(),
                  limitsText(r.options.corridor_margin).c_str(), r.options.min_duration_s);
  } else {
    std::snprintf(buf, sizeof buf,
                  "Significance: one expert performance, so fixed thresholds: %s; for at least "
                  "%.2f s.",
                  limitsText(r.options.threshold).c_str(), r.options.min_duration_s);
  }
  notes.push_back(buf);
  if (r.mirrored)
    notes.push_back(
        "Mirrored comparison: the novice's left is compared with the expert's right, and the "
        "novice's right with the expert's left.");
  if (r.size_normalised) {
    std::snprintf(buf, sizeof buf,
                  "Body size normalised: positions and speeds scaled to a standard body (expert "
                  "x %.3f, novice x %.3f).",
                  r.quantities.reference_scale, r.quantities.target_scale);
    notes.push_back(buf);
  }
  return notes;
}

bool overlapMostly(const Finding& a, const Finding& b) {
  const size_t lo = std::max(a.first_point, b.first_point);
  const size_t hi = std::min(a.last_point, b.last_point);
  if (hi < lo) return false;
  const size_t shorter = std::min(a.last_point - a.first_point, b.last_point - b.first_point) + 1;
  return 2 * (hi - lo + 1) >= shorter;
}

}  // namespace

const char* quantityName(Quantity q) {
  switch (q) {
    case Quantity::Position:
      return "position";
    case Quantity::Speed:
      return "speed";
    case Quantity::Angle:
      return "angle";
    case Quantity::Timing:
      return "timing";
    case Quantity::Tempo:
      return "tempo";
  }
  return "";
}

double QuantityLimits::of(Quantity q) const {
  switch (q) {
    case Quantity::Position:
      return position_mm;
    case Quantity::Speed:
      return speed_mm_s;
    case Quantity::Angle:
      return angle_deg;
    case Quantity::Timing:
      return timing_ms;
    case Quantity::Tempo:
      return tempo_percent;
  }
  return kNaN;
}

void validate(const FindingsOptions& o) {
  auto positive = [](double v, const std::string& what) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument("findings: " + what + " must be a positive number");
  };
  for (Quantity q :
       {Quantity::Position, Quantity::Speed, Quantity::Angle, Quantity::Timing, Quantity::Tempo}) {
    positive(o.threshold.of(q), std::string(quantityName(q)) + " threshold");
    positive(o.corridor_margin.of(q), std::string(quantityName(q)) + " corridor margin");
  }
  positive(o.min_duration_s, "the minimum duration");
  if (!(o.corridor_sd >= 0) || !std::isfinite(o.corridor_sd))
    throw std::invalid_argument("findings: the corridor's SD factor must be 0 or more");
  if (!(o.merge_gap_s >= 0) || !std::isfinite(o.merge_gap_s))
    throw std::invalid_argument("findings: the merge gap must be 0 or more");
}

Findings computeFindings(const PreparedTake& reference, const PreparedTake& target,
                         const Alignment& alignment, bool mirrored, const MatchSettings& settings,
                         const std::vector<Alignment>& repeats, const FindingsOptions& options) {
  validate(options);
  for (const auto& r : repeats)
    if (r.reference.start != alignment.reference.start ||
        r.reference.end != alignment.reference.end)
      throw std::invalid_argument("findings: the expert's repeats are aligned to frames " +
                                  std::to_string(r.reference.start) + ".." +
                                  std::to_string(r.reference.end) + ", the pair to frames " +
                                  std::to_string(alignment.reference.start) + ".." +
                                  std::to_string(alignment.reference.end));

  Findings r;
  r.reference_name = reference.take.name;
  r.target_name = target.take.name;
  r.motion = alignment.reference.label;
  r.mirrored = mirrored;
  r.size_normalised = settings.features.normalise_size;
  r.options = options;
  r.quantities = alignedQuantities(reference, target, alignment, mirrored, settings.features);
  r.timing = timing(alignment, reference.take.rate_hz, target.take.rate_hz);
  if (!repeats.empty())
    r.corridor = expertCorridor(reference, repeats, settings.features, options.corridor_sd);
  const AlignedQuantities& q = r.quantities;
  const ExpertCorridor* c = r.corridor ? &*r.corridor : nullptr;
  const auto& th = options.threshold;
  const auto& mg = options.corridor_margin;

  // Left (-1) or right (+1) of the body, by the reference's lr pairs.
  std::vector<int> side(static_cast<size_t>(reference.take.markerCount()), 0);
  for (const auto& [l, rt] : reference.model.lr_pairs) {
    side[static_cast<size_t>(l)] = -1;
    side[static_cast<size_t>(rt)] = 1;
  }

  std::vector<Finding> found;
  auto add = [&](Quantity quantity, const Eigen::VectorXd& d, const Judged& j, int item,
                 const ComparedItem* ci, auto&& direction) {
    for (const Span& s : spansOf(j, q, options)) {
      Finding f = measured(quantity, s, d, j, q);
      f.item = item;
      if (ci) {
        f.name = ci->name;
        f.expert_name = ci->expert_name;
        f.novice_name = ci->novice_name;
      }
      f.unit = quantity == Quantity::Position ? "mm"
               : quantity == Quantity::Speed  ? "mm/s"
               : quantity == Quantity::Angle  ? "deg"
                                              : "ms";
      f.direction = direction(f);
      found.push_back(std::move(f));
    }
  };

  const auto P = static_cast<Eigen::Index>(q.points());
  for (size_t k = 0; k < q.markers.size(); ++k) {
    const ComparedItem& m = q.markers[k];
    const auto kk = static_cast<Eigen::Index>(k);
    const int takeMarker = reference.model.markers[static_cast<size_t>(m.reference_index)];
    if (options.positions) {
      const Judged j = judgePosition(q, kk, c ? &c->offset : nullptr, m.reference_index,
                                     th.position_mm, mg.position_mm);
      add(Quantity::Position, q.distance.col(kk), j, static_cast<int>(k), &m,
          [&](const Finding& f) {
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            int n = 0;
            for (size_t p = f.first_point; p <= f.last_point; ++p) {
              const Eigen::Vector3d d =
                  q.offset.row(static_cast<Eigen::Index>(p)).segment<3>(3 * kk);
              if (d.allFinite()) mean += d, ++n;
            }
            return positionDirection(n ? Eigen::Vector3d(mean / n) : mean,
                                     side[static_cast<size_t>(takeMarker)], mirrored);
          });
    }
    if (options.speeds) {
      const Judged j = judgeScalar(q, q.speed.col(kk), c ? &c->speed : nullptr, m.reference_index,
                                   th.speed_mm_s, mg.speed_mm_s);
      add(Quantity::Speed, q.speed.col(kk), j, static_cast<int>(k), &m,
          [](const Finding& f) { return f.value > 0 ? "faster" : "slower"; });
    }
  }
  if (options.angles)
    for (size_t k = 0; k < q.joints.size(); ++k) {
      const ComparedItem& jt = q.joints[k];
      const auto kk = static_cast<Eigen::Index>(k);
      const Judged j = judgeScalar(q, q.angle.col(kk), c ? &c->angle : nullptr, jt.reference_index,
                                   th.angle_deg, mg.angle_deg);
      add(Quantity::Angle, q.angle.col(kk), j, static_cast<int>(k), &jt,
          [](const Finding& f) { return angleDirection(f.name, f.value); });
    }
  if (options.timing) {
    Eigen::VectorXd lag(P);
    for (Eigen::Index p = 0; p < P; ++p)
      lag(p) = r.timing.lag_ms[static_cast<size_t>(q.referenceIndex(static_cast<size_t>(p)))];
    const Judged j = judgeScalar(q, lag, c ? &c->lag : nullptr, 0, th.timing_ms, mg.timing_ms);
    add(Quantity::Timing, lag, j, -1, nullptr,
        [](const Finding& f) { return f.peak > 0 ? "late" : "early"; });

    // The tempo: one value for the whole motion.
    const double tempo = 100.0 * (r.timing.tempo_ratio - 1.0);
    const bool corridor = c && std::isfinite(c->tempo.lo);
    const double lo = corridor ? c->tempo.lo : 0.0, hi = corridor ? c->tempo.hi : 0.0;
    const double margin = corridor ? mg.tempo_percent : th.tempo_percent;
    if (beyond(tempo, lo, hi) > margin) {
      Judged whole(q.points());
      std::fill(whole.excess.begin(), whole.excess.end(), beyond(tempo, lo, hi));
      std::fill(whole.margin.begin(), whole.margin.end(), margin);
      std::fill(whole.corridor.begin(), whole.corridor.end(), corridor);
      Finding f = measured(Quantity::Tempo, {0, q.points() - 1},
                           Eigen::VectorXd::Constant(P, tempo), whole, q);
      f.unit = "%";
      f.direction = tempo > 0 ? "slower" : "faster";
      found.push_back(std::move(f));
    }
  }

  std::stable_sort(found.begin(), found.end(), [](const Finding& a, const Finding& b) {
    if (a.severity != b.severity) return a.severity > b.severity;
    return a.last_point - a.first_point > b.last_point - b.first_point;
  });
  if (options.one_per_body_part) {
    // Groups as sets of take markers of the reference.
    std::vector<std::set<int>> groups;
    for (const auto& g : reference.model.rigid_groups) groups.emplace_back(g.begin(), g.end());
    auto sameBodyPart = [&](const Finding& a, const Finding& b) {
      const int ma =
          reference.model.markers[static_cast<size_t>(q.markers[a.item].reference_index)];
      const int mb =
          reference.model.markers[static_cast<size_t>(q.markers[b.item].reference_index)];
      for (const auto& g : groups)
        if (g.count(ma) && g.count(mb)) return true;
      return false;
    };
    std::vector<Finding> kept;
    for (auto& f : found) {
      bool said = false;
      if (f.quantity == Quantity::Position || f.quantity == Quantity::Speed)
        for (const auto& k : kept)
          if (k.quantity == f.quantity && k.item != f.item && sameBodyPart(f, k) &&
              overlapMostly(f, k)) {
            said = true;
            break;
          }
      if (!said) kept.push_back(std::move(f));
    }
    found = std::move(kept);
  }
  r.findings = std::move(found);
  for (auto& f : r.findings) f.text = findingText(f, r);
  r.notes = notesOf(r, r.corridor);
  return r;
}

}  // namespace md::analysis
