#include "model/ProposalSet.h"

#include "analysis/ProposalEdit.h"
#include "model/SnapshotCommand.h"
#include "model/TakeDocument.h"

#include <QUndoStack>

#include <algorithm>

namespace md::ui {

namespace {

using analysis::Proposal;
using ProposalsCommand = SnapshotCommand<ProposalSet, Proposal, &ProposalSet::applyProposals>;

Role other(Role r) { return r == Role::Reference ? Role::Target : Role::Reference; }
QString roleWord(Role r) { return roleTitle(r).toLower(); }
QString labelOf(const Proposal& p) { return QString::fromStdString(p.segment.label); }

bool proposalLess(const Proposal& a, const Proposal& b) {
  if (a.segment.start != b.segment.start) return a.segment.start < b.segment.start;
  if (a.segment.end != b.segment.end) return a.segment.end < b.segment.end;
  return a.segment.label < b.segment.label;
}

}  // namespace

ProposalSet::ProposalSet(TakeDocument* document, QObject* parent)
    : QObject(parent), doc_(document), runner_(new ProposalRunner(this)) {
  connect(runner_, &ProposalRunner::finished, this, &ProposalSet::onFinished);
  connect(doc_, &TakeDocument::takeChanged, this, [this](Role role) {
    // A run on the old take (or labelled from it) no longer applies, nor do
    // proposals for it; its undo history is gone with the take.
    if (runner_->isRunning()) runner_->cancel();
    if (!proposals_[index(role)].empty()) applyProposals(role, {});
  });
}

QString ProposalSet::whyNotCut(Role role) const {
  if (!doc_->has(role)) return tr("Open a %1 take first").arg(roleWord(role));
  if (!doc_->hasModel(role))
    return tr("The %1 take has no recognised marker set").arg(roleWord(role));
  return {};
}

QString ProposalSet::whyNotLabel(Role role) const {
  if (QString why = whyNotCut(role); !why.isEmpty()) return why;
  const Role o = other(role);
  if (!doc_->has(o)) return tr("Open the %1's take first").arg(roleSubject(o));
  if (!doc_->hasModel(o)) return tr("The %1 take has no recognised marker set").arg(roleWord(o));
  if (doc_->segments(o).empty())
    return tr("The %1 take has no segments to label with: mark the %2's figures first")
        .arg(roleWord(o), roleSubject(o));
  return {};
}

bool ProposalSet::startLabel(Role role, const analysis::MatchSettings& settings,
                             const ProposalOptions& options) {
  if (!whyNotLabel(role).isEmpty()) return false;
  ProposalRequest rq;
  rq.role = role;
  rq.take = doc_->prepared(role);
  rq.reference = doc_->prepared(other(role));
  rq.figures = doc_->segments(other(role));
  rq.settings = settings;
  rq.options = options;
  runner_->start(std::move(rq));
  return true;
}

bool ProposalSet::startCut(Role role, const analysis::MatchSettings& settings,
                           const ProposalOptions& options) {
  if (!whyNotCut(role).isEmpty()) return false;
  ProposalRequest rq;
  rq.role = role;
  rq.automatic = true;
  rq.take = doc_->prepared(role);
  rq.settings = settings;
  rq.options = options;
  runner_->start(std::move(rq));
  return true;
}

void ProposalSet::onFinished(const ProposalResultPtr& r) {
  const int n = static_cast<int>(r->proposals.size());
  const QString what =
      r->automatic
          ? tr("Cut the %1 take automatically (%2 proposals)").arg(roleWord(r->role)).arg(n)
          : tr("Label the %1 take from the %2's figures (%3 proposals)")
                .arg(roleWord(r->role), roleSubject(other(r->role)))
                .arg(n);
  setProposals(r->role, r->proposals, what);
  emit proposed(r->role, n, r->automatic, r->elapsed_ms);
}

std::vector<Proposal> ProposalSet::normalised(Role role, std::vector<Proposal> ps) const {
  std::vector<Proposal> out;
  out.reserve(ps.size());
  for (Proposal& p : ps)
    if (doc_->fitToTake(role, p.segment)) out.push_back(std::move(p));
  std::stable_sort(out.begin(), out.end(), proposalLess);
  return out;
}

void ProposalSet::applyProposals(Role role, std::vector<Proposal> ps) {
  proposals_[index(role)] = std::move(ps);
  emit proposalsChanged(role);
}

bool ProposalSet::push(Role role, std::vector<Proposal> after, const QString& what) {
  const auto& cur = proposals(role);
  const bool same =
      after.size() == cur.size() &&
      std::equal(after.begin(), after.end(), cur.begin(), [](const Proposal& a, const Proposal& b) {
        return a.segment == b.segment && a.score == b.score;
      });
  if (same) return false;
  doc_->undoStack()->push(new ProposalsCommand(this, role, cur, std::move(after), what));
  return true;
}

bool ProposalSet::setProposals(Role role, std::vector<Proposal> ps, const QString& what) {
  if (!doc_->has(role)) return false;
  return push(role, normalised(role, std::move(ps)), what);
}

bool ProposalSet::accept(Role role, int i) {
  if (!valid(role, i)) return false;
  std::vector<Proposal> after = proposals(role);
  const Segment s = after[static_cast<size_t>(i)].segment;
  after.erase(after.begin() + i);
  // One step: the proposal goes, the segment comes.
  QUndoStack* undo = doc_->undoStack();
  undo->beginMacro(tr("Accept %1 segment %2").arg(roleWord(role), QString::fromStdString(s.label)));
  push(role, std::move(after), {});
  doc_->addSegment(role, s);
  undo->endMacro();
  return true;
}

bool ProposalSet::acceptAll(Role role) {
  if (proposals(role).empty()) return false;
  std::vector<Segment> segs = doc_->segments(role);
  for (const Proposal& p : proposals(role)) segs.push_back(p.segment);
  QUndoStack* undo = doc_->undoStack();
  undo->beginMacro(tr("Accept %1 proposed %2 segments").arg(count(role)).arg(roleWord(role)));
  push(role, {}, {});
  doc_->replaceSegments(role, std::move(segs), {});
  undo->endMacro();
  return true;
}

bool ProposalSet::reject(Role role, int i) {
  if (!valid(role, i)) return false;
  std::vector<Proposal> after = proposals(role);
  const QString what =
      tr("Reject %1 proposal %2").arg(roleWord(role), labelOf(after[static_cast<size_t>(i)]));
  after.erase(after.begin() + i);
  return push(role, std::move(after), what);
}

bool ProposalSet::rejectAll(Role role) {
  if (proposals(role).empty()) return false;
  return push(role, {}, tr("Reject %1 %2 proposals").arg(count(role)).arg(roleWord(role)));
}

bool ProposalSet::setRange(Role role, int i, int64_t start, int64_t end) {
  if (!valid(role, i)) return false;
  std::vector<Proposal> after = proposals(role);
  Proposal& p = after[static_cast<size_t>(i)];
  const QString what = tr("Change %1 proposal %2").arg(roleWord(role), labelOf(p));
  p.segment.start = start;
  p.segment.end = end;
  return push(role, normalised(role, std::move(after)), what);
}

bool ProposalSet::relabel(Role role, int i, const std::string& label) {
  if (!valid(role, i) || label.empty()) return false;
  std::vector<Proposal> after = proposals(role);
  Proposal& p = after[static_cast<size_t>(i)];
  const QString what = tr("Relabel %1 proposal %2 to %3")
                           .arg(roleWord(role), labelOf(p), QString::fromStdString(label));
  p.segment.label = label;
  return push(role, normalised(role, std::move(after)), what);
}

bool ProposalSet::mergeWithNext(Role role, int i) {
  if (!valid(role, i) || !valid(role, i + 1)) return false;
  std::vector<Proposal> after = proposals(role);
  const Proposal& a = after[static_cast<size_t>(i)];
  const Proposal& b = after[static_cast<size_t>(i) + 1];
  const QString what =
      tr("Merge %1 proposals %2 and %3").arg(roleWord(role), labelOf(a), labelOf(b));
  after[static_cast<size_t>(i)] = analysis::mergeProposals(a, b);
  after.erase(after.begin() + i + 1);
  return push(role, normalised(role, std::move(after)), what);
}

bool ProposalSet::split(Role role, int i, int64_t at) {
  if (!valid(role, i)) return false;
  std::vector<Proposal> after = proposals(role);
  const Proposal p = after[static_cast<size_t>(i)];
  if (!(p.segment.start < at && at <= p.segment.end)) return false;
  const auto [first, second] = analysis::splitProposal(p, at);
  after[static_cast<size_t>(i)] = first;
  after.insert(after.begin() + i + 1, second);
  return push(role, normalised(role, std::move(after)),
              tr("Split %1 proposal %2").arg(roleWord(role), labelOf(p)));
}

}  // namespace md::ui
