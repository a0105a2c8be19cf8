#include "work/MatchRunner.h"

namespace md::ui {

MatchRunner::MatchRunner(QObject* parent) : QObject(parent) {}

MatchRunner::~MatchRunner() { slot_.stopAll(this); }

void MatchRunner::start(MatchRequest request) {
  slot_.start(
      this,
      [rq = std::move(request)](const std::atomic<bool>& cancel, QPromise<MatchOutcome>& promise) {
        auto report = [&promise](int done, int total) {
          promise.setProgressRange(0, total);
          promise.setProgressValue(done);
        };
        promise.addResult(runMatch(rq, cancel, report));
      },
      [this](int done, int total) { emit progress(done, total); });
  emit started();
}

void MatchRunner::cancel() {
  // The window is free again at once; the worker's late result is dropped.
  if (slot_.cancel()) emit cancelled();
}

}  // namespace md::ui
