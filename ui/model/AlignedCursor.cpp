#include "model/AlignedCursor.h"

#include <algorithm>
#include <cmath>

namespace md::ui {

namespace {
// A take without a usable rate still plays, one frame per step.
double usableRate(double rate_hz) { return rate_hz > 0 && std::isfinite(rate_hz) ? rate_hz : 1.0; }
}  // namespace

AlignedCursor::AlignedCursor(QObject* parent) : QObject(parent) {}

void AlignedCursor::setTake(Role role, qint64 frames, double rate_hz) {
  const bool wasAligned = isAligned();
  const double keep = wasAligned ? 0.0 : time_s();
  path_.clear();
  pathTime_.clear();
  before_ = 0;
  tracks_[index(role)] = frames > 0 ? Track{frames, usableRate(rate_hz)} : Track{};
  rebuild(keep);
  if (wasAligned) emit alignmentChanged(false);
}

void AlignedCursor::setAlignment(qint64 refStart, qint64 tgtStart, Path path) {
  const Track& r = tracks_[index(Role::Reference)];
  const Track& t = tracks_[index(Role::Target)];
  if (path.empty() || r.frames <= 0 || t.frames <= 0) {
    clearAlignment();
    return;
  }
  path_ = std::move(path);
  start_ = {refStart, tgtStart};
  end_ = {refStart + path_.back().first, tgtStart + path_.back().second};
  rebuildAligned();
  emit alignmentChanged(true);
}

void AlignedCursor::clearAlignment() {
  if (!isAligned()) return;
  path_.clear();
  pathTime_.clear();
  before_ = 0;
  rebuild(0.0);
  emit alignmentChanged(false);
}

AlignedCursor::Phase AlignedCursor::phaseAt(qint64 step) const {
  if (!isAligned()) return Phase::Unaligned;
  if (step < before_) return Phase::Before;
  if (step < before_ + static_cast<qint64>(path_.size())) return Phase::Aligned;
  return Phase::After;
}

qint64 AlignedCursor::ownTimeFrame(Role role, qint64 anchor, double offset_s) const {
  const Track& t = tracks_[index(role)];
  const auto f = anchor + static_cast<qint64>(std::llround(offset_s * t.rate_hz));
  return std::clamp<qint64>(f, 0, t.frames - 1);
}

qint64 AlignedCursor::frameAt(Role role, qint64 step) const {
  const Track& t = tracks_[index(role)];
  if (t.frames <= 0) return -1;
  step = clampStep(step);
  const int r = index(role);
  switch (phaseAt(step)) {
    case Phase::Unaligned: {
      const auto f = static_cast<qint64>(std::llround(step / stepRate_ * t.rate_hz));
      return std::clamp<qint64>(f, 0, t.frames - 1);
    }
    case Phase::Before:
      return ownTimeFrame(role, start_[r], -static_cast<double>(before_ - step) / stepRate_);
    case Phase::Aligned: {
      const auto& pt = path_[static_cast<size_t>(step - before_)];
      return std::clamp<qint64>(start_[r] + (r == 0 ? pt.first : pt.second), 0, t.frames - 1);
    }
    case Phase::After: {
      const qint64 last = before_ + static_cast<qint64>(path_.size()) - 1;
      return ownTimeFrame(role, end_[r], static_cast<double>(step - last) / stepRate_);
    }
  }
  return -1;
}

double AlignedCursor::playTime(qint64 step) const {
  step = clampStep(step);
  if (!isAligned() || step < before_) return static_cast<double>(step) / stepRate_;
  const qint64 p = step - before_;
  const qint64 n = static_cast<qint64>(path_.size());
  if (p < n) return pathTime_[static_cast<size_t>(p)];
  return pathTime_.back() + static_cast<double>(p - (n - 1)) / stepRate_;
}

qint64 AlignedCursor::stepAtPlayTime(double t) const {
  if (stepCount_ <= 0) return 0;
  // playTime is non-decreasing in the step: binary search.
  qint64 lo = 0, hi = stepCount_ - 1;
  if (playTime(hi) <= t) return hi;
  while (lo < hi) {
    const qint64 mid = lo + (hi - lo + 1) / 2;
    if (playTime(mid) <= t)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

qint64 AlignedCursor::stepOfFrame(Role role, qint64 frame) const {
  const Track& t = tracks_[index(role)];
  if (t.frames <= 0 || stepCount_ <= 0) return 0;
  frame = std::clamp<qint64>(frame, 0, t.frames - 1);
  // Frames of this take as steps. The step rate is the finer of the two, so
  // rounding back (frameAt) returns the same frame.
  const auto steps = [&](qint64 frames) {
    return static_cast<qint64>(std::llround(static_cast<double>(frames) / t.rate_hz * stepRate_));
  };
  if (!isAligned()) return clampStep(steps(frame));
  const int r = index(role);
  if (frame < start_[r]) return clampStep(before_ - steps(start_[r] - frame));
  const qint64 last = before_ + static_cast<qint64>(path_.size()) - 1;
  if (frame > end_[r]) return clampStep(last + steps(frame - end_[r]));
  // Path coordinates never decrease: binary search for the first point there.
  const qint64 rel = frame - start_[r];
  const auto it = std::lower_bound(path_.begin(), path_.end(), rel, [r](const auto& pt, qint64 v) {
    return (r == 0 ? pt.first : pt.second) < v;
  });
  return clampStep(before_ + static_cast<qint64>(it - path_.begin()));
}

double AlignedCursor::pairEndTime() const {
  // As the unlooped timeline: the step after the last point comes 1/stepRate later.
  return isAligned() ? pathTime_.back() + 1.0 / stepRate_ : 0.0;
}

double AlignedCursor::loopedPlayTime(double start, double t) const {
  if (!loopsFrom(start)) return t;
  const double t0 = pathTime_.front(), t1 = pairEndTime();
  if (t < t1) return t;
  return t0 + std::fmod(t - t0, t1 - t0);
}

void AlignedCursor::setStep(qint64 step) {
  const qint64 s = clampStep(step);
  if (s == step_) return;
  step_ = s;
  emit stepChanged(step_);
  emit framesChanged(frame(Role::Reference), frame(Role::Target));
}

void AlignedCursor::rebuild(double keep_time_s) {
  // The finest rate sets the step so that no frame of either take is skipped.
  stepRate_ = 0.0;
  for (const Track& t : tracks_)
    if (t.frames > 0) stepRate_ = std::max(stepRate_, t.rate_hz);
  if (stepRate_ <= 0.0) stepRate_ = 1.0;

  stepCount_ = 0;
  for (const Track& t : tracks_) {
    if (t.frames <= 0) continue;
    const double last_s = static_cast<double>(t.frames - 1) / t.rate_hz;
    stepCount_ = std::max<qint64>(stepCount_, std::llround(last_s * stepRate_) + 1);
  }
  const qint64 old = step_;
  step_ = clampStep(std::llround(keep_time_s * stepRate_));
  emit timelineChanged(stepCount_);
  if (step_ != old) emit stepChanged(step_);
  emit framesChanged(frame(Role::Reference), frame(Role::Target));
}

void AlignedCursor::rebuildAligned() {
  stepRate_ = std::max(tracks_[0].rate_hz, tracks_[1].rate_hz);
  // Before: as long as the longer lead-in, in real time; after: the longer tail.
  double lead_s = 0.0, tail_s = 0.0;
  for (int r = 0; r < 2; ++r) {
    lead_s = std::max(lead_s, static_cast<double>(start_[r]) / tracks_[r].rate_hz);
    tail_s =
        std::max(tail_s, static_cast<double>(tracks_[r].frames - 1 - end_[r]) / tracks_[r].rate_hz);
  }
  before_ = static_cast<qint64>(std::ceil(lead_s * stepRate_ - 1e-9));
  const auto after = static_cast<qint64>(std::ceil(tail_s * stepRate_ - 1e-9));
  const qint64 n = static_cast<qint64>(path_.size());
  stepCount_ = before_ + n + after;

  // Along the path the reference keeps its real time; the path points sharing
  // one reference frame (the target catching up) share that frame's interval.
  const double refRate = tracks_[0].rate_hz;
  pathTime_.assign(path_.size(), 0.0);
  const double t0 = static_cast<double>(before_) / stepRate_;
  for (qint64 lo = 0; lo < n;) {
    qint64 hi = lo;
    while (hi < n && path_[hi].first == path_[lo].first) ++hi;
    const double base = t0 + static_cast<double>(path_[lo].first - path_[0].first) / refRate;
    for (qint64 p = lo; p < hi; ++p)
      pathTime_[p] = base + static_cast<double>(p - lo) / static_cast<double>(hi - lo) / refRate;
    lo = hi;
  }
  step_ = before_;
  emit timelineChanged(stepCount_);
  emit stepChanged(step_);
  emit framesChanged(frame(Role::Reference), frame(Role::Target));
}

qint64 AlignedCursor::clampStep(qint64 s) const {
  return stepCount_ > 0 ? std::clamp<qint64>(s, 0, stepCount_ - 1) : 0;
}

}  // namespace md::ui
