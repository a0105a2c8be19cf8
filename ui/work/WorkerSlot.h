// One background job at a time for a runner (MatchRunner, ProposalRunner):
// the job runs on MotionDiff's worker pool (WorkerPool.h) at background priority; a
// std::atomic<bool> that core polls cancels it; a generation counter drops the result of a job that
// was cancelled or replaced, so only the current job's progress and result reach the runner's
// thread.
#pragma once

#include "work/BackgroundPriority.h"
#include "work/WorkerPool.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QtConcurrent/QtConcurrent>

#include <atomic>
#include <memory>
#include <utility>

namespace md::ui {

template <class Outcome>
class WorkerSlot {
 public:
  // Cancels the job still running, then runs `job(cancel, promise)` (which
  // adds its Outcome to the promise). For this job only, on `owner`'s thread:
  // `onProgress(value, maximum)`, then owner's finished(result), cancelled()
  // or failed(reason) signal as the outcome says; workerStopped() when any
  // worker returns. `owner` outlives the workers (see stopAll).
  template <class Owner, class Job, class Progress>
  void start(Owner* owner, Job job, Progress onProgress) {
    if (cancel_) cancel_->store(true);  // the old job stops; its result is ignored
    const quint64 gen = ++generation_;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    running_ = true;
    auto* watcher = new QFutureWatcher<Outcome>(owner);
    ++workers_;
    // Progress crosses threads through the future (delivered on the owner's
    // thread by the watcher); the worker never sees the owner.
    QObject::connect(watcher, &QFutureWatcherBase::progressValueChanged, owner,
                     [this, watcher, gen, onProgress](int v) {
                       if (gen == generation_) onProgress(v, watcher->progressMaximum());
                     });
    QObject::connect(watcher, &QFutureWatcherBase::finished, owner, [this, owner, watcher, gen] {
      const Outcome o = watcher->result();
      watcher->deleteLater();
      --workers_;
      emit owner->workerStopped();
      if (gen != generation_) return;
      running_ = false;
      if (o.result)
        emit owner->finished(o.result);
      else if (o.cancelled)
        emit owner->cancelled();
      else
        emit owner->failed(QString::fromStdString(o.error));
    });
    watcher->setFuture(QtConcurrent::run(
        workerPool(), [job = std::move(job), flag = cancel_](QPromise<Outcome>& promise) {
          const BackgroundPriority background;
          job(static_cast<const std::atomic<bool>&>(*flag), promise);
        }));
  }

  // Raises the flag and drops the job's result; false when none was running.
  bool cancel() {
    if (!running_) return false;
    if (cancel_) cancel_->store(true);
    ++generation_;
    running_ = false;
    return true;
  }

  // Cancels and waits for every worker of `owner` (its destructor): a
  // cancelled job ends at core's next poll of the flag.
  void stopAll(QObject* owner) {
    if (cancel_) cancel_->store(true);
    for (auto* w : owner->findChildren<QFutureWatcher<Outcome>*>()) w->waitForFinished();
  }

  bool isRunning() const { return running_; }
  int workers() const { return workers_; }

 private:
  std::shared_ptr<std::atomic<bool>> cancel_;
  quint64 generation_ = 0;
  bool running_ = false;
  int workers_ = 0;
};

}  // namespace md::ui
