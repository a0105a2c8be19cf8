// The two takes' timelines, one track each (reference above, target below),
// each on its own take's time: its segments as labelled blocks, its notes as
// pins, the cursor's frame as a line; after a match the warping path links
// the tracks and the aligned motions are marked. Scrubbing a track moves the
// shared cursor; segment and note edits go to the TakeDocument (undoable).
// Proposed segments (ProposalSet) show below a track's segments, hatched and
// dashed, until accepted; their edits are undoable too. Like every view it
// only shows and edits the document, the proposals and the cursor.
#pragma once

#include "model/Role.h"

#include <QWidget>

#include <array>
#include <functional>
#include <utility>
#include <vector>

class QMenu;

namespace md::ui {

class AlignedCursor;
class ProposalSet;
class TakeDocument;

class AlignedTimeline : public QWidget {
  Q_OBJECT

 public:
  // Asks the user for a text (segment label, note); an empty answer cancels.
  // The default shows a QInputDialog; tests install their own.
  using LabelProvider =
      std::function<QString(const QString& title, const QString& prompt, const QString& initial)>;

  // What lies under a point of the widget.
  struct Hit {
    enum Kind {
      None,
      Track,
      Segment,
      SegmentStart,
      SegmentEnd,
      Note,
      Proposal,
      ProposalStart,
      ProposalEnd
    } kind = None;
    Role role = Role::Reference;
    int index = -1;     // the segment's or note's index in the document (proposal's in the set)
    qint64 frame = -1;  // the take's frame under the point (-1 off the tracks)
  };

  AlignedTimeline(TakeDocument* document, AlignedCursor* cursor, QWidget* parent = nullptr);

  void setLabelProvider(LabelProvider provider);
  // The proposals shown and edited (none without; the window sets the session's).
  void setProposals(ProposalSet* proposals);
  ProposalSet* proposals() const { return proposals_; }

  // The track mark in / mark out and "Add note" at the cursor apply to: the
  // last one clicked (the reference at first).
  Role activeRole() const { return active_; }
  void setActiveRole(Role role);
  // The frame marked in on `role`, waiting for mark out (-1: none).
  qint64 markedIn(Role role) const { return markIn_[index(role)]; }

  // Geometry in widget coordinates (for tests and tools as well as painting).
  QRect trackRect(Role role) const;
  // Where segments (proposals: false) or proposals (true) are drawn: the
  // track without proposals, else its upper and lower half. Null when none.
  QRect laneRect(Role role, bool proposals) const;
  int xOfFrame(Role role, qint64 frame) const;  // the frame's centre
  qint64 frameAtX(Role role, int x) const;      // clamped to the take; -1 without one
  Hit hitTest(QPoint pos) const;
  QPoint notePin(Role role, int i) const;  // centre of the note's pin head
  QString toolTipAt(QPoint pos) const;
  // The warping-path links drawn between the tracks, (reference, target) frames.
  const std::vector<std::pair<qint64, qint64>>& links() const { return links_; }
  // The note of `role` within `tolerance` frames of `frame` (nearest), or -1.
  int noteNear(Role role, qint64 frame, qint64 tolerance) const;

  // The seconds shown, [start, end], on the reference's time axis. Both
  // tracks share the scale; after a match the target's axis is shifted so
  // that the aligned motions start at the same x (offset(Target) seconds).
  double visibleStart() const { return view0_; }
  double visibleEnd() const { return view1_; }
  double offset(Role role) const { return offset_[index(role)]; }
  void setVisibleRange(double start_s, double end_s);
  void showAll();
  // Zooms onto frames [first, last] of `role`, with half a second either side.
  void showFrames(md::ui::Role role, qint64 first, qint64 last);

  // The right-click menu for `pos` (empty when nothing applies); the caller
  // owns it. Public so that tests can trigger its actions without exec().
  QMenu* contextMenuAt(QPoint pos);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  // Mark in at the active track's cursor frame; mark out there creates the
  // segment [in, out] with a label asked for ("Segment N" suggested).
  bool markIn();
  bool markOut();
  bool renameSegment(md::ui::Role role, int i);
  bool deleteSegment(md::ui::Role role, int i);
  bool addNote(md::ui::Role role, qint64 frame);
  bool editNote(md::ui::Role role, int i);
  bool deleteNote(md::ui::Role role, int i);
  // "Set as reference motion" on reference segment `i`.
  void pickReferenceSegment(int i);
  bool relabelProposal(md::ui::Role role, int i);

 signals:
  void referenceSegmentPicked(int index);  // into document()->segments(Reference)
  // "Label from the other take's figures" / "Cut automatically" on a track.
  void proposeRequested(md::ui::Role role, bool automatic);
  void activeRoleChanged(md::ui::Role role);
  void message(const QString& text);  // for the status bar

 protected:
  bool event(QEvent* e) override;
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;

 private:
  struct TakeInfo {
    qint64 frames = 0;
    double rate = 1.0;
    QString name;
  };
  enum class Drag { None, Scrub, Start, End };

  void rebuildTakes();
  void rebuildAlignment();
  double xToTime(double x) const;
  double timeToX(double t) const;
  double pixelsPerFrame(Role role) const;
  double frameX(Role role, double frame) const;  // x of a frame's left edge
  QString nextLabel(Role role) const;
  QString ask(const QString& title, const QString& prompt, const QString& initial);
  void scrubTo(Role role, int x);
  void followCursor();
  std::pair<qint64, qint64> shownRange(Role role, int i, bool proposal = false) const;
  int proposalCount(Role role) const;
  // The nearest block edge within reach, else the block under `pos`.
  void hitBlocks(Hit& h, QPoint pos, bool proposals) const;
  void addProposalActions(QMenu* m, const Hit& h);

  TakeDocument* doc_;
  AlignedCursor* cursor_;
  ProposalSet* proposals_ = nullptr;
  LabelProvider ask_;
  Role active_ = Role::Reference;
  std::array<qint64, 2> markIn_{-1, -1};

  // Precomputed on change (takes, alignment), so painting only maps to pixels.
  std::array<TakeInfo, 2> takes_;
  std::array<double, 2> offset_{};    // axis seconds of each take's 0 s
  double axis0_ = 0.0, axis1_ = 1.0;  // the axis covering both takes
  std::vector<std::pair<qint64, qint64>> links_;
  double view0_ = 0.0, view1_ = 1.0;

  // A drag in progress: scrubbing `dragRole_`, or an edge of segment (or,
  // with dragProposal_, proposal) dragIndex_.
  Drag drag_ = Drag::None;
  bool dragProposal_ = false;
  Role dragRole_ = Role::Reference;
  int dragIndex_ = -1;
  int pressX_ = 0;
  qint64 dragStart_ = 0, dragEnd_ = 0;  // the range shown while dragging
  qint64 origStart_ = 0, origEnd_ = 0;
};

}  // namespace md::ui
