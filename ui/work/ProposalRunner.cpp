#include "work/ProposalRunner.h"

#include <cmath>

namespace md::ui {

namespace {

// QFuture's progress is an int: thousandths of the run.
constexpr int kSteps = 1000;

}  // namespace

ProposalRunner::ProposalRunner(QObject* parent) : QObject(parent) {}

ProposalRunner::~ProposalRunner() { slot_.stopAll(this); }

void ProposalRunner::start(ProposalRequest request) {
  const Role role = request.role;
  const bool automatic = request.automatic;
  role_ = role;
  slot_.start(
      this,
      [rq = std::move(request)](const std::atomic<bool>& cancel,
                                QPromise<ProposalOutcome>& promise) {
        promise.setProgressRange(0, kSteps);
        // Core calls this one at a time, from whichever of its threads got there.
        auto report = [&promise](double f) {
          promise.setProgressValue(static_cast<int>(std::lround(f * kSteps)));
        };
        promise.addResult(runProposal(rq, cancel, report));
      },
      [this](int v, int) { emit progress(static_cast<double>(v) / kSteps); });
  emit started(role, automatic);
}

void ProposalRunner::cancel() {
  if (slot_.cancel()) emit cancelled();
}

}  // namespace md::ui
