// The segments proposed for each track ("Label from expert", "Cut
// automatically") while the coach corrects them: apart from the segments
// until accepted, edited (ends, merge, split, relabel), accepted or rejected
// through the TakeDocument's undo stack, so every step can be undone. An
// accepted proposal becomes an ordinary segment (what Match then ranks).
// Proposing runs on a ProposalRunner worker; its result is one undoable step.
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/SegmentProposal.h"
#include "model/Role.h"
#include "work/ProposalRunner.h"

#include <QObject>
#include <QString>

#include <array>
#include <string>
#include <vector>

namespace md::ui {

class TakeDocument;

class ProposalSet : public QObject {
  Q_OBJECT

 public:
  explicit ProposalSet(TakeDocument* document, QObject* parent = nullptr);

  // In time order (start, then end, then label); may overlap after edits.
  const std::vector<analysis::Proposal>& proposals(Role role) const {
    return proposals_[index(role)];
  }
  int count(Role role) const { return static_cast<int>(proposals(role).size()); }
  TakeDocument* document() const { return doc_; }

  // Why `role` cannot be labelled from the other take's segments, or cut
  // automatically, now (a sentence for the coach); empty when it can.
  QString whyNotLabel(Role role) const;
  QString whyNotCut(Role role) const;
  // Starts on the worker (a run still going is cancelled); false, changing
  // nothing, when whyNot*() is not empty. The proposals arrive as proposed().
  bool startLabel(Role role, const analysis::MatchSettings& settings,
                  const ProposalOptions& options = {});
  bool startCut(Role role, const analysis::MatchSettings& settings,
                const ProposalOptions& options = {});
  ProposalRunner* runner() const { return runner_; }
  bool isRunning() const { return runner_->isRunning(); }

  // Edits, each one undoable step; false when it cannot apply (bad index, no
  // take, empty label, nothing would change).
  bool setProposals(Role role, std::vector<analysis::Proposal> proposals, const QString& what);
  bool accept(Role role, int i);  // becomes a segment of the track
  bool acceptAll(Role role);
  bool reject(Role role, int i);
  bool rejectAll(Role role);
  bool setRange(Role role, int i, int64_t start, int64_t end);
  bool relabel(Role role, int i, const std::string& label);
  bool mergeWithNext(Role role, int i);      // with proposal i + 1
  bool split(Role role, int i, int64_t at);  // [start, at - 1] and [at, end]

  // What the undo commands call: set without pushing a command.
  void applyProposals(Role role, std::vector<analysis::Proposal> proposals);

 public slots:
  void cancel() { runner_->cancel(); }

 signals:
  void proposalsChanged(md::ui::Role role);
  // A run's proposals are in (already applied): how many, and how long it took.
  void proposed(md::ui::Role role, int count, bool automatic, double elapsed_ms);

 private:
  std::vector<analysis::Proposal> normalised(Role role, std::vector<analysis::Proposal> p) const;
  bool push(Role role, std::vector<analysis::Proposal> after, const QString& what);
  bool valid(Role role, int i) const { return i >= 0 && i < count(role); }
  void onFinished(const ProposalResultPtr& result);

  TakeDocument* doc_;
  ProposalRunner* runner_;
  std::array<std::vector<analysis::Proposal>, 2> proposals_;
};

}  // namespace md::ui
