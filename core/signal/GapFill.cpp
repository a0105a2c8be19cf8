#include "signal/GapFill.h"

#include "signal/CubicSpline.h"
#include "signal/RigidFit.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace md::signal {

int64_t GapFillReport::filledSamples() const { return filled_mask.count(); }

int64_t GapFillReport::unfilledSamples() const {
  int64_t n = 0;
  for (const MarkerRange& r : unfilled) n += r.frames.size();
  return n;
}

namespace {

constexpr int kMaxGroup = 64;

Eigen::Vector3d point(const Positions& p, int64_t f, int m) {
  return p.block<1, 3>(f, 3 * m).transpose();
}

// Rigid-body filling of one marker's remaining gaps.
class RigidFiller {
 public:
  RigidFiller(Positions& p, const Validity& measured, Validity& valid, GapFillReport& report,
              const RigidGroups& groups)
      : p_(p), measured_(measured), valid_(valid), report_(report), groups_(groups) {}

  // Fills the frames of marker m's gaps that are at least min_len samples long.
  void fillMarker(int m, int64_t min_len = 0) {
    const int64_t frames = measured_.rows();
    candidates_.clear();
    for (size_t g = 0; g < groups_.size(); ++g) {
      const auto& grp = groups_[g];
      if (grp.size() >= 4 && std::find(grp.begin(), grp.end(), m) != grp.end())
        candidates_.push_back(g);
    }
    if (candidates_.empty()) return;
    forEachRun(valid_, m, false, [&](int64_t g0, int64_t g1) {
      if (g1 - g0 < min_len) return;
      cache_.assign(candidates_.size(), Cache{});
      for (int64_t f = g0; f < g1; ++f) fillFrame(m, f, g0, g1, frames);
    });
  }

 private:
  struct Cache {
    uint64_t donors = 0;  // donor mask the references below belong to
    int64_t before = -1, after = -1;
    bool searched = false;
  };

  uint64_t donorMask(const std::vector<int>& grp, int m, int64_t f) const {
    uint64_t mask = 0;
    const int size = std::min<int>(static_cast<int>(grp.size()), kMaxGroup);
    for (int i = 0; i < size; ++i)
      if (grp[i] != m && measured_(f, grp[i])) mask |= uint64_t{1} << i;
    return mask;
  }

  bool allMeasured(const std::vector<int>& grp, uint64_t mask, int m, int64_t f) const {
    if (!measured_(f, m)) return false;
    for (int i = 0; i < kMaxGroup && (mask >> i); ++i)
      if (((mask >> i) & 1) && !measured_(f, grp[i])) return false;
    return true;
  }

  // Estimate of marker m at f from the donors `mask` of group grp, moved from reference r.
  bool estimate(const std::vector<int>& grp, uint64_t mask, int m, int64_t r, int64_t f,
                Eigen::Vector3d& out) {
    int k = 0;
    for (int i = 0; i < kMaxGroup && (mask >> i); ++i) {
      if (!((mask >> i) & 1)) continue;
      from_[k] = point(p_, r, grp[i]);
      to_[k] = point(p_, f, grp[i]);
      ++k;
    }
    const auto t = fitRigid(std::span(from_.data(), k), std::span(to_.data(), k));
    if (!t) return false;
    out = t->apply(point(p_, r, m));
    return true;
  }

  void fillFrame(int m, int64_t f, int64_t g0, int64_t g1, int64_t frames) {
    int best_donors = 0;
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    for (size_t c = 0; c < candidates_.size(); ++c) {
      const auto& grp = groups_[candidates_[c]];
      const uint64_t mask = donorMask(grp, m, f);
      const int nd = std::popcount(mask);
      if (nd < 3 || nd <= best_donors) continue;
      Cache& cache = cache_[c];
      // m is missing throughout [g0, g1), so the nearest references to any f in the gap are
      // the nearest to the gap itself: search once per donor set.
      if (!cache.searched || cache.donors != mask) {
        cache = Cache{mask, -1, -1, true};
        for (int64_t r = g0 - 1; r >= 0; --r)
          if (allMeasured(grp, mask, m, r)) {
            cache.before = r;
            break;
          }
        for (int64_t r = g1; r < frames; ++r)
          if (allMeasured(grp, mask, m, r)) {
            cache.after = r;
            break;
          }
      }
      Eigen::Vector3d eb, ea;
      const bool hb = cache.before >= 0 && estimate(grp, mask, m, cache.before, f, eb);
      const bool ha = cache.after >= 0 && estimate(grp, mask, m, cache.after, f, ea);
      if (!hb && !ha) continue;
      if (hb && ha) {
        const double w =
            static_cast<double>(f - cache.before) / static_cast<double>(cache.after - cache.before);
        best = (1.0 - w) * eb + w * ea;
      } else {
        best = hb ? eb : ea;
      }
      best_donors = nd;
    }
    if (best_donors == 0) return;
    p_.block<1, 3>(f, 3 * m) = best.transpose();
    valid_(f, m) = true;
    report_.filled_mask(f, m) = true;
    auto& filled = report_.filled;
    if (!filled.empty() && filled.back().marker == m &&
        filled.back().method == FillMethod::RigidBody && filled.back().frames.end == f)
      ++filled.back().frames.end;
    else
      filled.push_back({m, {f, f + 1}, FillMethod::RigidBody});
  }

  Positions& p_;
  const Validity& measured_;
  Validity& valid_;
  GapFillReport& report_;
  const RigidGroups& groups_;
  std::vector<size_t> candidates_;
  std::vector<Cache> cache_;
  std::array<Eigen::Vector3d, kMaxGroup> from_, to_;
};

}  // namespace

GapFillReport fillGaps(Positions& positions, Validity& valid, double rate_hz,
                       const GapFillOptions& options, const RigidGroups& groups) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("fillGaps: rate must be positive");
  const int markers = static_cast<int>(valid.cols());
  const int64_t frames = valid.rows();
  for (const auto& grp : groups)
    for (int m : grp)
      if (m < 0 || m >= markers) throw std::invalid_argument("fillGaps: marker index out of range");
  GapFillReport report;
  report.filled_mask.setConstant(frames, markers, false);
  if (!options.enabled) {
    for (int m = 0; m < markers; ++m)
      forEachRun(valid, m, false, [&](int64_t b, int64_t e) {
        report.unfilled.push_back({m, {b, e}});
      });
    return report;
  }

  const Validity measured = valid;  // donors, references and spline support: measured only
  // Tolerance so that e.g. 0.2 s * 100 Hz counts as 20 samples despite rounding.
  const int64_t max_len = static_cast<int64_t>(std::floor(options.max_gap_s * rate_hz + 1e-9));
  const int support = std::max(1, options.spline_support);

  // Knock-out tests on real takes (docs/gapfill-evaluation.md): from about 0.1 s a
  // rigid-body estimate beats the spline wherever a group has donors, so such
  // gaps get the rigid fit first and the spline only where it cannot reach.
  const bool rigid = options.rigid_body && !groups.empty();
  std::optional<RigidFiller> rigidFiller;
  if (rigid) rigidFiller.emplace(positions, measured, valid, report, groups);
  const int64_t rigid_from =
      std::max<int64_t>(1, static_cast<int64_t>(std::ceil(options.rigid_from_s * rate_hz - 1e-9)));
  if (rigid && options.rigid_from_s < options.max_gap_s)
    for (int m = 0; m < markers; ++m) rigidFiller->fillMarker(m, rigid_from);

  CubicSpline spline;
  std::vector<double> kx, ky;
  kx.reserve(2 * support);
  ky.reserve(6 * support);
  for (int m = 0; m < markers; ++m) {
    forEachRun(measured, m, false, [&](int64_t g0, int64_t g1) {
      if (g0 == 0 || g1 == frames || g1 - g0 > max_len) return;
      for (int64_t f = g0; f < g1; ++f)
        if (valid(f, m)) return;  // (partly) filled by the rigid fit already
      kx.clear();
      ky.clear();
      int64_t first = g0;
      while (first > 0 && g0 - first < support && measured(first - 1, m)) --first;
      int64_t last = g1;
      while (last < frames && last - g1 < support && measured(last, m)) ++last;
      for (int64_t f = first; f < last; ++f) {
        if (f == g0) f = g1;
        kx.push_back(static_cast<double>(f));
        for (int c = 0; c < 3; ++c) ky.push_back(positions(f, 3 * m + c));
      }
      spline.fit(kx, ky, 3, options.spline_end);
      for (int64_t f = g0; f < g1; ++f) {
        spline.evaluate(static_cast<double>(f), &positions(f, 3 * m));
        valid(f, m) = true;
        report.filled_mask(f, m) = true;
      }
      report.filled.push_back({m, {g0, g1}, FillMethod::Spline});
    });
  }

  if (rigid)
    for (int m = 0; m < markers; ++m) rigidFiller->fillMarker(m);

  for (int m = 0; m < markers; ++m)
    forEachRun(valid, m, false, [&](int64_t b, int64_t e) {
      report.unfilled.push_back({m, {b, e}});
    });
  return report;
}

GapFillReport fillGaps(Take& take, const GapFillOptions& options, const RigidGroups& groups) {
  return fillGaps(take.positions, take.valid, take.rate_hz, options, groups);
}

}  // namespace md::signal
