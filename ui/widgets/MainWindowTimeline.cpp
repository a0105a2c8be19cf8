// MainWindow's timelines: the aligned-timeline widget between the 3D view and
// the transport row, segment marking and notes, proposed segments (Label from
// expert, Cut automatically, the proposal bar), and looping the aligned pair.
// Kept apart from MainWindow.cpp so that this feature's wiring stays in one place.
#include "model/AlignedCursor.h"
#include "model/Playback.h"
#include "model/ProposalSet.h"
#include "model/TakeDocument.h"
#include "widgets/AlignedTimeline.h"
#include "widgets/ComparePanel.h"
#include "widgets/MainWindow.h"
#include "widgets/ProposalBar.h"

#include <QAction>
#include <QBoxLayout>
#include <QComboBox>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolButton>

#include <algorithm>
#include <memory>

namespace md::ui {

void MainWindow::buildTimeline() {
  alignedTimeline_ = new AlignedTimeline(document_, cursor_, centralWidget());
  alignedTimeline_->setObjectName(QStringLiteral("alignedTimeline"));
  // Below the 3D view, above the transport row (the layout's last item).
  // The proposal bar under it, shown while segments are proposed or wait.
  alignedTimeline_->setProposals(session_->proposals());
  proposalBar_ = new ProposalBar(session_, centralWidget());
  if (auto* col = qobject_cast<QBoxLayout*>(centralWidget()->layout())) {
    col->insertWidget(std::max(0, col->count() - 1), alignedTimeline_);
    col->insertWidget(col->indexOf(alignedTimeline_) + 1, proposalBar_);
  }
  connect(alignedTimeline_, &AlignedTimeline::proposeRequested, proposalBar_,
          &ProposalBar::propose);
  connect(proposalBar_, &ProposalBar::message, this,
          [this](const QString& text, int timeout) { say(text, timeout); });

  loopAction_ = new QAction(tr("&Loop aligned pair"), this);
  loopAction_->setObjectName(QStringLiteral("loopAction"));
  loopAction_->setCheckable(true);
  connect(loopAction_, &QAction::toggled, session_->playback(), &Playback::setLoop);
  connect(session_->playback(), &Playback::loopChanged, loopAction_, &QAction::setChecked);
  loopAction_->setShortcut(QKeySequence(Qt::Key_L));
  loopAction_->setToolTip(tr("Loop the aligned pair (L)"));
  loopAction_->setStatusTip(tr("Playing past the aligned pair's end jumps back to its start"));

  markInAction_ = new QAction(tr("Mark &in"), this);
  markInAction_->setObjectName(QStringLiteral("markInAction"));
  markInAction_->setShortcut(QKeySequence(Qt::Key_I));
  markInAction_->setToolTip(tr("Mark a segment's start at the cursor, on the active track (I)"));
  connect(markInAction_, &QAction::triggered, alignedTimeline_, &AlignedTimeline::markIn);
  markOutAction_ = new QAction(tr("Mark &out"), this);
  markOutAction_->setObjectName(QStringLiteral("markOutAction"));
  markOutAction_->setShortcut(QKeySequence(Qt::Key_O));
  markOutAction_->setToolTip(tr("Mark the segment's end at the cursor and name it (O)"));
  connect(markOutAction_, &QAction::triggered, alignedTimeline_, &AlignedTimeline::markOut);
  auto* noteAction = new QAction(tr("Add &note at cursor\u2026"), this);
  noteAction->setObjectName(QStringLiteral("addNoteAction"));
  noteAction->setShortcut(QKeySequence(Qt::Key_N));
  connect(noteAction, &QAction::triggered, this, [this] {
    const Role r = alignedTimeline_->activeRole();
    alignedTimeline_->addNote(r, cursor_->frame(r));
  });

  // Menus: Playback gets Loop, Edit the segment marks.
  QMenu* playMenu = playMenu_;
  QMenu* editMenu = editMenu_;
  playMenu->addSeparator();
  playMenu->addAction(loopAction_);
  editMenu->addSeparator();
  editMenu->addAction(markInAction_);
  editMenu->addAction(markOutAction_);
  editMenu->addAction(noteAction);

  // Edit > Propose segments: each track labelled from the other's segments,
  // or cut automatically (also on the track's right-click menu).
  QMenu* propose = editMenu->addMenu(tr("&Propose segments"));
  propose->setObjectName(QStringLiteral("proposeMenu"));
  struct Item {
    Role role;
    bool automatic;
    const char* name;
  };
  for (const Item& it :
       {Item{Role::Target, false, "labelTargetAction"}, Item{Role::Target, true, "cutTargetAction"},
        Item{Role::Reference, false, "labelReferenceAction"},
        Item{Role::Reference, true, "cutReferenceAction"}}) {
    const Role other = it.role == Role::Reference ? Role::Target : Role::Reference;
    QAction* a = propose->addAction(
        it.automatic ? tr("Cut %1 automatically\u2026").arg(roleTitle(it.role).toLower())
                     : tr("Label %1 from the %2's figures\u2026")
                           .arg(roleTitle(it.role).toLower(), roleSubject(other)));
    a->setObjectName(QString::fromLatin1(it.name));
    connect(a, &QAction::triggered, proposalBar_,
            [this, it] { proposalBar_->propose(it.role, it.automatic); });
    if (it.role == Role::Target && it.automatic) propose->addSeparator();
  }
  connect(propose, &QMenu::aboutToShow, this, [this, propose] {
    ProposalSet* ps = session_->proposals();
    for (QAction* a : propose->actions()) {
      const QString n = a->objectName();
      if (n.isEmpty()) continue;
      const Role r = n.contains(QLatin1String("Target")) ? Role::Target : Role::Reference;
      const QString why =
          n.startsWith(QLatin1String("cut")) ? ps->whyNotCut(r) : ps->whyNotLabel(r);
      a->setEnabled(why.isEmpty());
      a->setStatusTip(why);
    }
  });

  // Buttons: Loop beside Play, the marks at the row's end.
  if (auto* row = qobject_cast<QBoxLayout*>(playButton_->parentWidget()->layout())) {
    auto button = [this](QAction* a, const QString& text) {
      auto* b = new QToolButton(playButton_->parentWidget());
      b->setDefaultAction(a);
      b->setText(text);
      b->setAutoRaise(true);
      return b;
    };
    row->insertWidget(row->indexOf(playButton_) + 1, button(loopAction_, tr("Loop")));
    row->addWidget(button(markInAction_, tr("In")));
    row->addWidget(button(markOutAction_, tr("Out")));
  }

  // "Set as reference motion": by index, as labels repeat in a take.
  connect(alignedTimeline_, &AlignedTimeline::referenceSegmentPicked, this, [this](int i) {
    const auto& segs = document_->segments(Role::Reference);
    if (i < 0 || i >= static_cast<int>(segs.size())) return;
    session_->setReferenceMotion(segs[static_cast<size_t>(i)]);
    say(tr("Reference motion: %1").arg(QString::fromStdString(segs[static_cast<size_t>(i)].label)),
        4000);
  });
  connect(alignedTimeline_, &AlignedTimeline::message, this,
          [this](const QString& text) { say(text, 5000); });

  // A note near the cursor (±2 frames) shows in the status bar while it is there.
  auto showNote = [this, shown = std::make_shared<QString>()] {
    QStringList parts;
    for (Role r : kRoles) {
      const qint64 f = cursor_->frame(r);
      const int i = f >= 0 ? alignedTimeline_->noteNear(r, f, 2) : -1;
      if (i >= 0)
        parts << tr("%1 note: %2")
                     .arg(roleTitle(r),
                          QString::fromStdString(document_->notes(r)[static_cast<size_t>(i)].text));
    }
    const QString text = parts.join(QStringLiteral("  \u00B7  "));
    if (!text.isEmpty()) {
      if (statusBar()->currentMessage() != text) say(text);
    } else if (!shown->isEmpty() && statusBar()->currentMessage() == *shown) {
      statusBar()->clearMessage();
    }
    *shown = text;
  };
  connect(cursor_, &AlignedCursor::framesChanged, this, showNote);
  connect(document_, &TakeDocument::notesChanged, this, showNote);
}

}  // namespace md::ui
