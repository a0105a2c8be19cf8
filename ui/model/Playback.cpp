#include "model/Playback.h"

#include "model/AlignedCursor.h"

#include <QTimer>

#include <algorithm>

namespace md::ui {

Playback::Playback(AlignedCursor* cursor, QObject* parent)
    : QObject(parent), cursor_(cursor), timer_(new QTimer(this)) {
  timer_->setInterval(15);  // as fast as the view can follow; the clock sets the step
  connect(timer_, &QTimer::timeout, this, &Playback::tick);
  // A new timeline (take, match) stops playing what is no longer there.
  connect(cursor_, &AlignedCursor::timelineChanged, this, [this] { stop(); });
}

bool Playback::isPlaying() const { return timer_->isActive(); }

void Playback::toggle() { isPlaying() ? stop() : play(); }

void Playback::play() {
  if (isPlaying() || cursor_->stepCount() < 2) return;
  if (cursor_->step() >= cursor_->stepCount() - 1) cursor_->setStep(0);
  startStep_ = cursor_->step();
  startTime_ = cursor_->playTime(startStep_);
  clock_.start();
  timer_->start();
  emit playingChanged(true);
}

void Playback::stop() {
  if (!isPlaying()) return;
  timer_->stop();
  emit playingChanged(false);
}

void Playback::setSpeed(double speed) {
  if (!(speed > 0) || speed == speed_) return;
  // Keep playing from where the cursor is, at the new speed.
  if (isPlaying()) {
    startStep_ = cursor_->step();
    startTime_ = cursor_->playTime(startStep_);
    clock_.restart();
  }
  speed_ = speed;
  emit speedChanged(speed_);
}

void Playback::setLoop(bool on) {
  if (on == loop_) return;
  loop_ = on;
  emit loopChanged(on);
}

void Playback::stepBy(qint64 n) {
  stop();
  cursor_->setStep(cursor_->step() + n);
}

void Playback::tick() {
  // Real time from the clock, not one step per tick: a slow frame drops
  // steps instead of slowing the dance down. Play time (AlignedCursor): the
  // reference's real time along the path.
  const double t = startTime_ + clock_.nsecsElapsed() * 1e-9 * speed_;
  if (loop_ && cursor_->loopsFrom(startTime_)) {
    cursor_->setStep(cursor_->stepAtPlayTime(cursor_->loopedPlayTime(startTime_, t)));
    return;
  }
  const qint64 step = std::max(startStep_, cursor_->stepAtPlayTime(t));
  cursor_->setStep(step);
  if (step >= cursor_->stepCount() - 1) stop();
}

}  // namespace md::ui
