#include "analysis/ExpertCorridor.h"

#include "analysis/AlignedQuantities.h"
#include "analysis/Timing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bands cell by cell over per-performance N x C matrices.
CorridorSeries bands(const std::vector<Eigen::MatrixXd>& perf, double k) {
  CorridorSeries s;
  const auto N = perf.front().rows(), C = perf.front().cols();
  for (auto* m : {&s.mean, &s.sd, &s.lo, &s.hi}) m->resize(N, C);
  std::vector<double> v(perf.size());
  for (Eigen::Index i = 0; i < N; ++i)
    for (Eigen::Index c = 0; c < C; ++c) {
      for (size_t r = 0; r < perf.size(); ++r) v[r] = perf[r](i, c);
      const CorridorBand b = corridorBand(v, k);
      s.mean(i, c) = b.mean;
      s.sd(i, c) = b.sd;
      s.lo(i, c) = b.lo;
      s.hi(i, c) = b.hi;
    }
  return s;
}

}  // namespace

CorridorBand corridorBand(const std::vector<double>& values, double k) {
  CorridorBand b;
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v)) {
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      ++b.count;
    }
  if (b.count < 2) {
    b.mean = b.sd = b.lo = b.hi = kNaN;
    return b;
  }
  b.mean = sum / b.count;
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - b.mean) * (v - b.mean);
  b.sd = std::sqrt(ss / (b.count - 1));
  b.lo = std::min(b.mean - k * b.sd, lo);
  b.hi = std::max(b.mean + k * b.sd, hi);
  return b;
}

std::vector<Segment> repeatsOf(const PreparedTake& reference, const Segment& motion) {
  return repeatsOf(reference.segments, motion);
}

std::vector<Segment> repeatsOf(const std::vector<Segment>& segments, const Segment& motion) {
  std::vector<Segment> out;
  for (const auto& s : segments)
    if (s.label == motion.label && !(s.start == motion.start && s.end == motion.end))
      out.push_back(s);
  return out;
}

std::vector<Alignment> alignRepeats(const PreparedTake& reference, const Segment& motion,
                                    const MatchSettings& settings) {
  return alignRepeats(reference, motion, reference.segments, settings);
}

std::vector<Alignment> alignRepeats(const PreparedTake& reference, const Segment& motion,
                                    const std::vector<Segment>& segments,
                                    const MatchSettings& settings) {
  AlignControl control;
  control.per_marker = false;
  std::vector<Alignment> out;
  for (const auto& r : repeatsOf(segments, motion))
    out.push_back(align(reference, motion, reference, r, settings, control));
  return out;
}

ExpertCorridor expertCorridor(const PreparedTake& reference, const std::vector<Alignment>& repeats,
                              const features::FeatureOptions& features, double k) {
  if (repeats.empty()) throw std::invalid_argument("expert corridor: no repeats");
  const Segment& motion = repeats.front().reference;
  for (const auto& r : repeats)
    if (r.reference.start != motion.start || r.reference.end != motion.end)
      throw std::invalid_argument("expert corridor: the repeats are aligned to different motions");
  const int64_t N = motion.length();

  ExpertCorridor c;
  c.performances = static_cast<int>(repeats.size()) + 1;
  c.sd_factor = k;
  std::vector<Eigen::MatrixXd> offset, speed, angle, lag, absAngle;
  std::vector<double> tempo{0.0};
  for (const auto& r : repeats) {
    const AlignedQuantities q = alignedQuantities(reference, reference, r, false, features);
    if (c.marker_names.empty() && c.joint_names.empty()) {
      for (const auto& m : q.markers) c.marker_names.push_back(m.name);
      for (const auto& j : q.joints) c.joint_names.push_back(j.name);
      // The reference motion itself: difference 0 (where it has a gap the
      // novice's difference is NaN and judged nowhere).
      offset.push_back(Eigen::MatrixXd::Zero(N, q.offset.cols()));
      speed.push_back(Eigen::MatrixXd::Zero(N, q.speed.cols()));
      angle.push_back(Eigen::MatrixXd::Zero(N, q.angle.cols()));
      lag.push_back(Eigen::MatrixXd::Zero(N, 1));
      absAngle.push_back(meanPerReferenceFrame(r.path, N, q.reference_angle));
    }
    c.repeats.push_back(r.target);
    offset.push_back(meanPerReferenceFrame(r.path, N, q.offset));
    speed.push_back(meanPerReferenceFrame(r.path, N, q.speed));
    angle.push_back(meanPerReferenceFrame(r.path, N, q.angle));
    absAngle.push_back(meanPerReferenceFrame(r.path, N, q.target_angle));
    const Timing t = timing(r, reference.take.rate_hz, reference.take.rate_hz);
    lag.push_back(Eigen::Map<const Eigen::VectorXd>(t.lag_ms.data(), N));
    tempo.push_back(100.0 * (t.tempo_ratio - 1.0));
  }
  c.offset = bands(offset, k);
  c.speed = bands(speed, k);
  c.angle = bands(angle, k);
  c.lag = bands(lag, k);
  c.tempo = corridorBand(tempo, k);
  const CorridorSeries a = bands(absAngle, k);
  c.angle_mean_deg = a.mean;
  c.angle_sd_deg = a.sd;
  return c;
}

}  // namespace md::analysis
