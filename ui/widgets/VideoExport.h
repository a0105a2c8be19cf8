// Writes the 3D view as an AVI (MJPG): the aligned part of the timeline (the
// whole timeline before a match) at the reference's real time, or slowed
// (speed 0.25-1: one frame per speed/fps seconds of play time,
// AlignedCursor::stepAtPlayTime), each frame with a timecode (both takes'
// times and frames, the speed). One frame is
// rendered and written per timer tick, so the window stays responsive and
// Cancel works; the file appears under its name only when complete
// (written to a temporary file beside it, then renamed).
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>

#include <memory>

class QImage;
class QProgressDialog;
class QTimer;
class QWidget;

namespace md::ui {

class AlignedCursor;
class SceneView;

class VideoExporter : public QObject {
  Q_OBJECT

 public:
  struct Plan {
    qint64 firstStep = 0, lastStep = -1;
    double startTime_s = 0.0, endTime_s = 0.0;  // play time of the first and last step
    int frames = 0;
    double fps = 0.0;
    double speed = 1.0;  // play time per video time: 0.5 shows the dance at half speed
  };
  // What an export of the cursor's timeline at `fps` and `speed` writes
  // (frames 0 when there is nothing to export, or fps / speed out of range).
  static Plan plan(const AlignedCursor& cursor, double fps, double speed = 1.0);
  static constexpr double kMinSpeed = 0.25, kMaxSpeed = 1.0;

  VideoExporter(SceneView* view, AlignedCursor* cursor, QObject* parent = nullptr);
  ~VideoExporter() override;

  // Starts writing `path`. With `dialogParent` a progress dialog with Cancel
  // shows. False, with `error` set, when it cannot start (nothing loaded,
  // already running, bad fps); later problems arrive as finished(false, ...).
  bool start(const QString& path, double fps = 25.0, QWidget* dialogParent = nullptr,
             QString* error = nullptr, double speed = 1.0);
  bool isRunning() const;
  void cancel();
  // Whether the last export ended by cancel() (then finished(false, "cancelled")).
  bool wasCancelled() const { return cancelled_; }

 signals:
  void progress(int done, int total);
  // ok: `message` says what was written; else why not (or "cancelled").
  void finished(bool ok, const QString& message);

 private:
  void writeNext();
  void stampTimecode(QImage& img, double speed) const;
  void stop(bool ok, const QString& message);

  struct Run;
  SceneView* view_;
  AlignedCursor* cursor_;
  QTimer* timer_;
  std::unique_ptr<Run> run_;
  bool inTick_ = false;
  bool cancelled_ = false;
  QPointer<QProgressDialog> dialog_;
};

}  // namespace md::ui
