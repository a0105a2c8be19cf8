#include "widgets/ProposalBar.h"

#include "model/ProposalSet.h"
#include "model/Session.h"
#include "model/TakeDocument.h"
#include "widgets/ProposalDialog.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include <cmath>

namespace md::ui {

namespace {

Role other(Role r) { return r == Role::Reference ? Role::Target : Role::Reference; }
QString roleWord(Role r) { return roleTitle(r).toLower(); }

}  // namespace

ProposalBar::ProposalBar(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("proposalBar"));
  ask_ = [this](const QString& title, const QString& what,
                const ProposalOptions& last) -> std::optional<ProposalOptions> {
    ProposalDialog d(title, what, last, this);
    if (d.exec() != QDialog::Accepted) return std::nullopt;
    return d.options();
  };
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(10, 2, 10, 2);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("proposalStatus"));
  status_->setWordWrap(false);
  // Cut rather than widen the window; the whole text is the tooltip.
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("proposalProgress"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(180);
  progress_->setTextVisible(false);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("proposalCancel"));
  cancel_->setToolTip(tr("Stop proposing segments"));
  acceptAll_ = new QPushButton(tr("Accept all"), this);
  acceptAll_->setObjectName(QStringLiteral("acceptAllProposals"));
  acceptAll_->setToolTip(tr("Make every proposal of the track a segment (undoable)"));
  rejectAll_ = new QPushButton(tr("Reject all"), this);
  rejectAll_->setObjectName(QStringLiteral("rejectAllProposals"));
  rejectAll_->setToolTip(tr("Drop every proposal of the track (undoable)"));
  row->addWidget(status_, 1);
  row->addWidget(progress_);
  row->addWidget(cancel_);
  row->addWidget(acceptAll_);
  row->addWidget(rejectAll_);
  // Always there, one height: showing progress or buttons never resizes the
  // 3D view above (a render the GUI thread would wait for).
  setFixedHeight(sizeHint().height());

  ProposalSet* ps = set();
  ProposalRunner* runner = ps->runner();
  connect(cancel_, &QPushButton::clicked, ps, &ProposalSet::cancel);
  connect(acceptAll_, &QPushButton::clicked, this, [this] { set()->acceptAll(role_); });
  connect(rejectAll_, &QPushButton::clicked, this, [this] { set()->rejectAll(role_); });
  connect(runner, &ProposalRunner::started, this, [this](Role role, bool automatic) {
    role_ = role;
    running_ = automatic ? tr("Cutting the %1 take automatically\u2026").arg(roleWord(role))
                         : tr("Labelling the %1 take from the %2's figures\u2026")
                               .arg(roleWord(role), roleSubject(other(role)));
    progress_->setValue(0);
    emit message(running_, 0);
    refresh();
  });
  connect(runner, &ProposalRunner::progress, this,
          [this](double f) { progress_->setValue(static_cast<int>(std::lround(1000 * f))); });
  connect(runner, &ProposalRunner::cancelled, this, [this] {
    running_.clear();
    emit message(tr("Proposing segments cancelled"), 4000);
    refresh();
  });
  connect(runner, &ProposalRunner::failed, this, [this](const QString& reason) {
    running_.clear();
    emit message(tr("Could not propose segments: %1").arg(reason), 8000);
    refresh();
  });
  connect(ps, &ProposalSet::proposed, this, [this](Role role, int n, bool automatic, double ms) {
    running_.clear();
    role_ = role;
    emit message(
        n == 0 ? tr("No %1 segments found to propose").arg(roleWord(role))
               : tr("%1 %2 segments proposed (%3) in %4 s: right-click one to accept, "
                    "reject, merge, split or relabel it")
                     .arg(n)
                     .arg(roleWord(role),
                          automatic
                              ? tr("cut automatically")
                              : tr("labelled from the %1's figures").arg(roleSubject(other(role))))
                     .arg(ms / 1000.0, 0, 'f', 1),
        8000);
    refresh();
  });
  connect(ps, &ProposalSet::proposalsChanged, this, [this](Role role) {
    // Accept all / Reject all follow the track that has proposals.
    if (set()->count(role) > 0)
      role_ = role;
    else if (set()->count(role_) == 0 && set()->count(other(role_)) > 0)
      role_ = other(role_);
    refresh();
  });
  refresh();
}

ProposalSet* ProposalBar::set() const { return session_->proposals(); }

bool ProposalBar::propose(Role role, bool automatic) {
  ProposalSet* ps = set();
  const QString why = automatic ? ps->whyNotCut(role) : ps->whyNotLabel(role);
  if (!why.isEmpty()) {
    emit message(why, 6000);
    return false;
  }
  const QString title =
      automatic
          ? tr("Cut %1 automatically").arg(roleWord(role))
          : tr("Label %1 from the %2's figures").arg(roleWord(role), roleSubject(other(role)));
  const QString what =
      automatic
          ? tr("The %1 take is cut where its motion changes; parts that look alike get the same "
               "name (A, B, \u2026). The proposals wait on the timeline for you to accept them.")
                .arg(roleWord(role))
          : tr("Every one of the %1 segments of the %2 take is looked for in the %3 take, and "
               "the best set that does not overlap is proposed with their labels. The "
               "proposals wait on the timeline for you to accept them.")
                .arg(ps->document()->segments(other(role)).size())
                .arg(roleWord(other(role)), roleWord(role));
  const std::optional<ProposalOptions> o = ask_ ? ask_(title, what, last_) : last_;
  if (!o) return false;
  last_ = *o;
  const auto& settings = session_->settings();
  return automatic ? ps->startCut(role, settings, *o) : ps->startLabel(role, settings, *o);
}

void ProposalBar::refresh() {
  ProposalSet* ps = set();
  const bool running = ps->isRunning();
  const int n = ps->count(role_), m = ps->count(other(role_));
  progress_->setVisible(running);
  cancel_->setVisible(running);
  acceptAll_->setVisible(n > 0);
  rejectAll_->setVisible(n > 0);
  acceptAll_->setText(tr("Accept all %1").arg(n));
  QString text = running_;
  if (!running && n == 0 && m == 0)
    text =
        tr("Segments can be proposed: right-click a track to label it from the other "
           "take's figures, or to cut it automatically");
  if (!running && n > 0) {
    text = tr("%1 proposed %2 segments").arg(n).arg(roleWord(role_));
    if (m > 0) text += tr(" (and %1 %2 ones)").arg(m).arg(roleWord(other(role_)));
    text += tr(": right-click one to accept, reject, merge, split or relabel it; drag its ends");
  }
  status_->setText(text);
  // Match ranks segments only: a proposal counts once accepted.
  status_->setToolTip(n > 0 || m > 0 ? text + tr("\nMatch uses the accepted ones only.") : text);
  // The hint in the read-out's quiet colour; what is running or waiting in the text's.
  status_->setEnabled(running || n > 0 || m > 0);
}

}  // namespace md::ui
