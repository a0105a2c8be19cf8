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
  const double keep = time_s();
  tracks_[index(role)] = frames > 0 ? Track{frames, usableRate(rate_hz)} : Track{};
  rebuild(keep);
}

qint64 AlignedCursor::frameAt(Role role, qint64 step) const {
  const Track& t = tracks_[index(role)];
  if (t.frames <= 0) return -1;
  const auto f = static_cast<qint64>(std::llround(timeAt(step) * t.rate_hz));
  return std::clamp<qint64>(f, 0, t.frames - 1);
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

qint64 AlignedCursor::clampStep(qint64 s) const {
  return stepCount_ > 0 ? std::clamp<qint64>(s, 0, stepCount_ - 1) : 0;
}

}  // namespace md::ui
