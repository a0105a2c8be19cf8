// Runs MatchJob on a worker thread (QtConcurrent) for the main window: one
// match at a time, progress and results delivered to the GUI thread as
// signals, cancellation through a std::atomic<bool> that core polls.
#pragma once

#include "work/MatchJob.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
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
  bool isRunning() const { return running_; }

 public slots:
  // Raises the cancel flag; cancelled() follows once the worker has stopped.
  void cancel();

 signals:
  void started();
  void progress(int done, int total);
  void finished(md::ui::MatchResultPtr result);
  void cancelled();
  void failed(const QString& reason);

 private:
  std::shared_ptr<std::atomic<bool>> cancel_;
  QFutureWatcher<MatchOutcome>* watcher_ = nullptr;
  quint64 generation_ = 0;
  bool running_ = false;
};

}  // namespace md::ui

Q_DECLARE_METATYPE(md::ui::MatchResultPtr)
