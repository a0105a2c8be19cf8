// Runs ProposalJob on a worker thread (QtConcurrent), as MatchRunner runs a
// match: one run at a time, progress and the proposals delivered to the GUI
// thread as signals, cancellation through a std::atomic<bool> core polls.
#pragma once

#include "work/ProposalJob.h"
#include "work/WorkerSlot.h"

#include <QObject>

#include <memory>

namespace md::ui {

using ProposalResultPtr = std::shared_ptr<const ProposalResult>;

class ProposalRunner : public QObject {
  Q_OBJECT

 public:
  explicit ProposalRunner(QObject* parent = nullptr);
  ~ProposalRunner() override;  // cancels and waits (a cancelled run ends within ms)

  // Starts `request`, cancelling a run still going (its result is dropped).
  void start(ProposalRequest request);
  // A run the user is waiting for (false at once after cancel()).
  bool isRunning() const { return slot_.isRunning(); }
  // The track of the run going on (meaningful while isRunning()).
  Role role() const { return role_; }
  // Worker threads still computing, cancelled ones included (they stop at
  // core's next poll of the flag).
  int activeWorkers() const { return slot_.workers(); }

 public slots:
  // Raises the cancel flag and emits cancelled() at once; the worker's late
  // result is dropped.
  void cancel();

 signals:
  void started(md::ui::Role role, bool automatic);
  void progress(double done);  // in [0, 1], rising
  void finished(md::ui::ProposalResultPtr result);
  void cancelled();
  void failed(const QString& reason);
  void workerStopped();

 private:
  WorkerSlot<ProposalOutcome> slot_;
  Role role_ = Role::Target;
};

}  // namespace md::ui

Q_DECLARE_METATYPE(md::ui::ProposalResultPtr)
