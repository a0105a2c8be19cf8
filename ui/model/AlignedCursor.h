// The shared playback position (3D Slicer's sequence-browser pattern): one
// position on a common timeline, and from it the frame of each take shown
// there. The slider, the 3D view and the status bar only show and edit this
// object; none of them talks to another.
//
// Today the timeline is time: a step is 1/stepRate() seconds and each take's
// frame follows from its own rate, so takes of different rates stay in step.
// Later a step will be a position along a DTW warping path; only frameAt()
// changes then.
#pragma once

#include "model/Role.h"

#include <QObject>

namespace md::ui {

class AlignedCursor : public QObject {
  Q_OBJECT

 public:
  explicit AlignedCursor(QObject* parent = nullptr);

  // Declares the take playing `role` (frames <= 0 removes it). Keeps the
  // current time where possible, so loading the second take does not rewind.
  void setTake(Role role, qint64 frames, double rate_hz);

  qint64 stepCount() const { return stepCount_; }  // 0 when no take is set
  double stepRate() const { return stepRate_; }    // steps per second
  qint64 step() const { return step_; }
  double time_s() const { return timeAt(step_); }
  double timeAt(qint64 step) const { return static_cast<double>(step) / stepRate_; }

  // Frame index (0-based, into Take::positions) of `role` at the current
  // step, or -1 when that role has no take.
  qint64 frame(Role role) const { return frameAt(role, step_); }
  qint64 frameAt(Role role, qint64 step) const;
  qint64 frameCount(Role role) const { return tracks_[index(role)].frames; }

 public slots:
  // Moves the cursor (clamped to the timeline). No signal when unchanged.
  void setStep(qint64 step);

 signals:
  void timelineChanged(qint64 stepCount);
  void stepChanged(qint64 step);
  void framesChanged(qint64 reference, qint64 target);

 private:
  struct Track {
    qint64 frames = 0;
    double rate_hz = 0.0;
  };
  void rebuild(double keep_time_s);
  qint64 clampStep(qint64 s) const;

  std::array<Track, 2> tracks_;
  double stepRate_ = 1.0;
  qint64 stepCount_ = 0;
  qint64 step_ = 0;
};

}  // namespace md::ui
