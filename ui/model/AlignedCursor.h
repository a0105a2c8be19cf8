// The shared playback position (3D Slicer's sequence-browser pattern): one
// position on a common timeline, and from it the frame of each take shown
// there. The slider, the 3D view, the panels and the status bar only show and
// edit this object; none of them talks to another.
//
// Without an alignment a step is 1/stepRate() seconds and each take's frame
// follows from its own rate. After a match the timeline has three parts:
//   before: each take plays its own time up to the start of its aligned motion;
//   aligned: step = B + p, a point p of the DTW warping path: reference frame
//            = reference start + path[p].first, target = target start + path[p].second;
//   after:  each take plays its own time on from the end of its aligned motion.
// Playback runs on "play time" (playTime / stepAtPlayTime): real time outside the
// pair, the reference's real time along the path (the target is warped to it).
#pragma once

#include "model/Role.h"

#include <QObject>

#include <utility>
#include <vector>

namespace md::ui {

class AlignedCursor : public QObject {
  Q_OBJECT

 public:
  using Path = std::vector<std::pair<qint64, qint64>>;
  enum class Phase { Unaligned, Before, Aligned, After };

  explicit AlignedCursor(QObject* parent = nullptr);

  // Declares the take playing `role` (frames <= 0 removes it). Keeps the
  // current time where possible, so loading the second take does not rewind.
  // Drops any alignment (it belonged to the old take).
  void setTake(Role role, qint64 frames, double rate_hz);

  // Follows `path` (segment-relative (i, j), as analysis::Alignment::path)
  // from reference frame `refStart` and target frame `tgtStart`; the cursor
  // moves to the first path point. Needs both takes. An empty path clears.
  void setAlignment(qint64 refStart, qint64 tgtStart, Path path);
  void clearAlignment();
  bool isAligned() const { return !path_.empty(); }
  const Path& path() const { return path_; }
  // Whether the cursor walks `path` (a WarpingPath: same length and ends). A
  // view's result may arrive while the cursor still has the previous alignment.
  template <class OtherPath>
  bool follows(const OtherPath& path) const {
    return isAligned() && !path.empty() && path_.size() == path.size() &&
           path_.front().first == path.front().first &&
           path_.front().second == path.front().second && path_.back().first == path.back().first &&
           path_.back().second == path.back().second;
  }
  qint64 alignedStart(Role role) const { return start_[index(role)]; }

  qint64 stepCount() const { return stepCount_; }  // 0 when no take is set
  double stepRate() const { return stepRate_; }    // steps per second outside the path
  qint64 step() const { return step_; }
  double time_s() const { return timeAt(step_); }
  // Seconds along the timeline (play time; without alignment step / rate).
  double timeAt(qint64 step) const { return playTime(step); }

  // Frame index (0-based, into Take::positions) of `role` at the current
  // step, or -1 when that role has no take.
  qint64 frame(Role role) const { return frameAt(role, step_); }
  qint64 frameAt(Role role, qint64 step) const;
  qint64 frameCount(Role role) const { return tracks_[index(role)].frames; }
  double frameRate(Role role) const { return tracks_[index(role)].rate_hz; }

  Phase phase() const { return phaseAt(step_); }
  Phase phaseAt(qint64 step) const;
  // The path point at the current step; -1 outside the aligned part.
  qint64 pathIndex() const { return phase() == Phase::Aligned ? step_ - before_ : -1; }
  qint64 stepOfPathIndex(qint64 p) const { return before_ + p; }

  double playTime(qint64 step) const;
  // The last step whose play time is <= t (clamped to the timeline).
  qint64 stepAtPlayTime(double t) const;

  // The inverse of frameAt: the step that shows `frame` of `role`. Inside the
  // aligned motion it is the first path point with that frame (the target
  // may wait on one reference frame, or the other way round); outside it, or
  // without an alignment, the step where that take's own time reaches the
  // frame. Clamped to the take and the timeline; 0 when the role has no take.
  qint64 stepOfFrame(Role role, qint64 frame) const;
  // The aligned motion's last frame per role (alignedStart: its first).
  qint64 alignedEnd(Role role) const { return end_[index(role)]; }

  // Looping the aligned pair: the play time at which its last point ends.
  double pairEndTime() const;
  // Whether playback started at play time `start` loops: with an alignment,
  // when it starts before the pair ends (started after it, it just runs on).
  bool loopsFrom(double start) const { return isAligned() && start < pairEndTime(); }
  // Where looped playback started at `start` is at play time `t`: as played
  // until the pair's end, then wrapped back to the pair's first point, over
  // and over. Unchanged when it does not loop.
  double loopedPlayTime(double start, double t) const;

 public slots:
  // Moves the cursor (clamped to the timeline). No signal when unchanged.
  void setStep(qint64 step);

 signals:
  void timelineChanged(qint64 stepCount);
  void alignmentChanged(bool aligned);
  void stepChanged(qint64 step);
  void framesChanged(qint64 reference, qint64 target);

 private:
  struct Track {
    qint64 frames = 0;
    double rate_hz = 0.0;
  };
  void rebuild(double keep_time_s);
  void rebuildAligned();
  qint64 clampStep(qint64 s) const;
  qint64 ownTimeFrame(Role role, qint64 anchor, double offset_s) const;

  std::array<Track, 2> tracks_;
  double stepRate_ = 1.0;
  qint64 stepCount_ = 0;
  qint64 step_ = 0;

  // Alignment (empty path: none).
  Path path_;
  std::array<qint64, 2> start_{};  // aligned motion's first frame per role
  std::array<qint64, 2> end_{};    // ... and last
  qint64 before_ = 0;              // steps before the path
  std::vector<double> pathTime_;   // play time of each path point
};

}  // namespace md::ui
