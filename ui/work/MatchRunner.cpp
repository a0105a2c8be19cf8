#include "work/MatchRunner.h"

#include "work/WorkerPool.h"

#include <QtConcurrent/QtConcurrent>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace md::ui {

namespace {

// Lowers the calling thread's CPU priority while it lives: on a busy machine
// the matching thread then yields to the GUI thread, which keeps the window
// responsive (Linux: per-thread nice; Qt's thread priorities do nothing for
// normal threads there). Restored afterwards, as pool threads are reused.
class BackgroundPriority {
 public:
  BackgroundPriority() {
#ifdef Q_OS_LINUX
    tid_ = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    old_ = getpriority(PRIO_PROCESS, tid_);
    ok_ = errno == 0 && setpriority(PRIO_PROCESS, tid_, std::min(old_ + 5, 19)) == 0;
#endif
  }
  ~BackgroundPriority() {
#ifdef Q_OS_LINUX
    // Lowering the nice value back may be refused without privileges; then it stays.
    if (ok_) setpriority(PRIO_PROCESS, tid_, old_);
#endif
  }
  BackgroundPriority(const BackgroundPriority&) = delete;
  BackgroundPriority& operator=(const BackgroundPriority&) = delete;

 private:
#ifdef Q_OS_LINUX
  id_t tid_ = 0;
  int old_ = 0;
  bool ok_ = false;
#endif
};

}  // namespace

MatchRunner::MatchRunner(QObject* parent) : QObject(parent) {}

MatchRunner::~MatchRunner() {
  if (cancel_) cancel_->store(true);
  // Each job has its own flag, all raised by cancel() or start(); wait for
  // them so no worker outlives the takes' owners' expectations at exit.
  for (auto* w : findChildren<QFutureWatcher<MatchOutcome>*>()) w->waitForFinished();
}

void MatchRunner::start(MatchRequest request) {
  if (cancel_) cancel_->store(true);  // the old job stops; its result is ignored
  const quint64 gen = ++generation_;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  running_ = true;
  emit started();

  auto* watcher = new QFutureWatcher<MatchOutcome>(this);
  ++workers_;
  // Progress crosses threads through the future (delivered here, on the GUI
  // thread, by the watcher); the worker never sees this object.
  connect(watcher, &QFutureWatcherBase::progressValueChanged, this, [this, watcher, gen](int v) {
    if (gen == generation_) emit progress(v, watcher->progressMaximum());
  });
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen] {
    const MatchOutcome o = watcher->result();
    watcher->deleteLater();
    --workers_;
    emit workerStopped();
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
      workerPool(), [rq = std::move(request), flag = cancel_](QPromise<MatchOutcome>& promise) {
        auto report = [&promise](int done, int total) {
          promise.setProgressRange(0, total);
          promise.setProgressValue(done);
        };
        const BackgroundPriority background;
        promise.addResult(runMatch(rq, *flag, report));
      }));
}

void MatchRunner::cancel() {
  if (!running_) return;
  if (cancel_) cancel_->store(true);
  ++generation_;  // whatever the worker still returns is not shown
  running_ = false;
  emit cancelled();
}

}  // namespace md::ui
