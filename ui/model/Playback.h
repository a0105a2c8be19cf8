// Playing the session: the clock that moves the AlignedCursor, its speed and
// whether it loops over the aligned pair (3D Slicer's sequence browser keeps
// the same state on its node). The play button, the speed box and the Loop
// action only show and edit this object.
#pragma once

#include <QElapsedTimer>
#include <QObject>

class QTimer;

namespace md::ui {

class AlignedCursor;

class Playback : public QObject {
  Q_OBJECT

 public:
  explicit Playback(AlignedCursor* cursor, QObject* parent = nullptr);

  bool isPlaying() const;
  double speed() const { return speed_; }
  bool loops() const { return loop_; }

 public slots:
  void toggle();
  void play();
  void stop();
  // Real-time factor (0.25-2 in the GUI); playing goes on from where it is.
  void setSpeed(double speed);
  // Playing past the aligned pair's end jumps back to its start.
  void setLoop(bool on);
  // Stops and moves the cursor by `n` steps.
  void stepBy(qint64 n);

 signals:
  void playingChanged(bool playing);
  void speedChanged(double speed);
  void loopChanged(bool on);

 private:
  void tick();

  AlignedCursor* cursor_;
  QTimer* timer_;
  QElapsedTimer clock_;
  qint64 startStep_ = 0;
  double startTime_ = 0.0;
  double speed_ = 1.0;
  bool loop_ = false;
};

}  // namespace md::ui
