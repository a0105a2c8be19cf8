#include "work/MatchRunner.h"

#include <QPointer>
#include <QtConcurrent/QtConcurrent>

namespace md::ui {

MatchRunner::MatchRunner(QObject* parent) : QObject(parent) {}

MatchRunner::~MatchRunner() {
  if (cancel_) cancel_->store(true);
  if (watcher_) watcher_->waitForFinished();
}

void MatchRunner::start(MatchRequest request) {
  if (cancel_) cancel_->store(true);  // the old job stops; its result is ignored
  const quint64 gen = ++generation_;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  running_ = true;
  emit started();

  auto* watcher = new QFutureWatcher<MatchOutcome>(this);
  watcher_ = watcher;
  // Progress crosses threads through the future (delivered here, on the GUI
  // thread, by the watcher); the worker never sees this object.
  connect(watcher, &QFutureWatcherBase::progressValueChanged, this, [this, watcher, gen](int v) {
    if (gen == generation_) emit progress(v, watcher->progressMaximum());
  });
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen] {
    const MatchOutcome o = watcher->result();
    watcher->deleteLater();
    if (watcher_ == watcher) watcher_ = nullptr;
    if (gen != generation_) return;
    running_ = false;
    if (o.result)
      emit finished(o.result);
    else if (o.cancelled)
      emit cancelled();
    else
      emit failed(QString::fromStdString(o.error));
  });
  watcher->setFuture(QtConcurrent::run(
      [rq = std::move(request), flag = cancel_](QPromise<MatchOutcome>& promise) {
        auto report = [&promise](int done, int total) {
          promise.setProgressRange(0, total);
          promise.setProgressValue(done);
        };
        promise.addResult(runMatch(rq, *flag, report));
      }));
}

void MatchRunner::cancel() {
  if (running_ && cancel_) cancel_->store(true);
}

}  // namespace md::ui
