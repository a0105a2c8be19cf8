// Runs MatchJob on a worker thread (QtConcurrent) for the main window: one
// match at a time, progress and results delivered to the GUI thread as
// signals, cancellation through a std::atomic<bool> that core polls.
#pragma once

#include "work/MatchJob.h"
#include "work/WorkerSlot.h"

#include <QObject>

#include <memory>

namespace md::ui {

using MatchResultPtr = std::shared_ptr<const MatchResult>;

class MatchRunner : public QObject {
  Q_OBJECT

 public:
  explicit MatchRunner(QObject* parent = nullptr);
  ~MatchRunner() override;  // cancels and waits (a cancelled job ends within ms)

  // Starts `request`, cancelling a match still running (its result is dropped).
  void start(MatchRequest request);
  // A match the user is waiting for (false at once after cancel()).
  bool isRunning() const { return slot_.isRunning(); }
  // Worker threads still computing, cancelled ones included (they stop at
  // core's next poll of the flag: within one DTW row or one marker's costs).
  int activeWorkers() const { return slot_.workers(); }

 public slots:
  // Raises the cancel flag and emits cancelled() at once: the window is free
  // again immediately, and the worker's late result is dropped.
  void cancel();

 signals:
  void started();
  void progress(int done, int total);
  void finished(md::ui::MatchResultPtr result);
  void cancelled();
  void failed(const QString& reason);
  // A worker thread returned (after finished/failed, or after a cancel).
  void workerStopped();

 private:
  WorkerSlot<MatchOutcome> slot_;
};

}  // namespace md::ui

Q_DECLARE_METATYPE(md::ui::MatchResultPtr)
