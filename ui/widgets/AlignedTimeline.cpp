#include "widgets/AlignedTimeline.h"

#include "widgets/DisplayText.h"

#include "Theme.h"
#include "io/Take.h"
#include "model/AlignedCursor.h"
#include "model/ProposalSet.h"
#include "model/TakeDocument.h"

#include <QContextMenuEvent>
#include <QHelpEvent>
#include <QInputDialog>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QRegularExpression>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <memory>

namespace md::ui {

namespace {

// Layout (pixels): role titles on the left, then per role its tick row and
// track; the warping-path links span the gap between the two tracks.
constexpr int kLeft = 92;
constexpr int kRight = 10;
constexpr int kTicks = 18;
constexpr int kTrack = 34;
constexpr int kGap = 32;
constexpr int kEdge = 4;           // grab distance of a segment edge
constexpr int kPin = 5;            // radius of a note pin's head
constexpr int kLinks = 40;         // warping-path links drawn (plus the ends)
constexpr double kMinSpan = 0.25;  // seconds: the deepest zoom

const QColor kAligned(0xd8, 0x14, 0x5a);  // the slider's mark of the aligned pair

QString axisLabel(double s, double step) {
  if (step < 1.0) return QString::number(s, 'f', step < 0.1 ? 2 : 1);
  const int whole = static_cast<int>(std::lround(s));
  if (whole < 60) return QStringLiteral("%1 s").arg(whole);
  return QStringLiteral("%1:%2").arg(whole / 60).arg(whole % 60, 2, 10, QLatin1Char('0'));
}

// The tick interval giving at least `minPx` pixels between ticks.
double tickStep(double pxPerSecond, double minPx) {
  static constexpr double kSteps[] = {0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600};
  for (double s : kSteps)
    if (s * pxPerSecond >= minPx) return s;
  return 1200.0;
}

Role other(Role r) { return r == Role::Reference ? Role::Target : Role::Reference; }

// A menu entry with an object name (tests find it) running `fn`.
template <class F>
QAction* addNamed(QMenu* m, const QString& text, const char* name, F&& fn) {
  QAction* a = m->addAction(text);
  a->setObjectName(QString::fromLatin1(name));
  QObject::connect(a, &QAction::triggered, m, std::forward<F>(fn));
  return a;
}

}  // namespace

AlignedTimeline::AlignedTimeline(TakeDocument* document, AlignedCursor* cursor, QWidget* parent)
    : QWidget(parent), doc_(document), cursor_(cursor) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(QString());  // tooltips come from event(): what is under the mouse
  ask_ = [this](const QString& title, const QString& prompt, const QString& initial) {
    bool ok = false;
    const QString s =
        QInputDialog::getText(this, title, prompt, QLineEdit::Normal, initial, &ok).trimmed();
    return ok ? s : QString();
  };

  connect(doc_, &TakeDocument::takeChanged, this, [this](Role r) {
    markIn_[index(r)] = -1;
    rebuildTakes();
  });
  connect(doc_, &TakeDocument::segmentsChanged, this, [this](Role r) {
    // An undo during an edge drag replaced the list the drag pointed into.
    if (!dragProposal_ && drag_ != Drag::None && drag_ != Drag::Scrub && dragRole_ == r)
      drag_ = Drag::None;
    update();
  });
  connect(doc_, &TakeDocument::notesChanged, this, [this] { update(); });
  connect(cursor_, &AlignedCursor::alignmentChanged, this, [this] { rebuildAlignment(); });
  connect(cursor_, &AlignedCursor::timelineChanged, this, [this] { rebuildAlignment(); });
  connect(cursor_, &AlignedCursor::framesChanged, this, [this] {
    followCursor();
    update();
  });
  rebuildTakes();
}

void AlignedTimeline::setLabelProvider(LabelProvider provider) { ask_ = std::move(provider); }

void AlignedTimeline::setProposals(ProposalSet* proposals) {
  if (proposals_) disconnect(proposals_, nullptr, this, nullptr);
  proposals_ = proposals;
  if (proposals_)
    connect(proposals_, &ProposalSet::proposalsChanged, this, [this](Role r) {
      // An undo during a proposal's edge drag replaced the list it pointed into.
      if (dragProposal_ && drag_ != Drag::None && drag_ != Drag::Scrub && dragRole_ == r)
        drag_ = Drag::None;
      update();
    });
  update();
}

int AlignedTimeline::proposalCount(Role role) const {
  return proposals_ ? proposals_->count(role) : 0;
}

void AlignedTimeline::setActiveRole(Role role) {
  if (role == active_) return;
  active_ = role;
  update();
  emit activeRoleChanged(role);
}

QSize AlignedTimeline::sizeHint() const { return {600, 2 * (kTicks + kTrack) + kGap + 4}; }

QSize AlignedTimeline::minimumSizeHint() const {
  return {kLeft + kRight + 100, sizeHint().height()};
}

// --- derived data, rebuilt on change -------------------------------------

void AlignedTimeline::rebuildTakes() {
  for (Role r : kRoles) {
    TakeInfo& t = takes_[index(r)];
    const TakePtr take = doc_->take(r);
    t.frames = take ? take->frameCount() : 0;
    t.rate = take && take->rate_hz > 0 && std::isfinite(take->rate_hz) ? take->rate_hz : 1.0;
    t.name = take ? QString::fromStdString(take->name) : QString();
  }
  rebuildAlignment();
}

void AlignedTimeline::rebuildAlignment() {
  // With an alignment the target's axis is shifted so that the two aligned
  // motions start one above the other: the links then show the warping
  // itself, and zooming onto one motion shows the other too.
  offset_ = {0.0, 0.0};
  if (cursor_->isAligned())
    offset_[1] = static_cast<double>(cursor_->alignedStart(Role::Reference)) / takes_[0].rate -
                 static_cast<double>(cursor_->alignedStart(Role::Target)) / takes_[1].rate;
  const double old0 = axis0_, old1 = axis1_;
  axis0_ = axis1_ = 0.0;
  bool any = false;
  for (Role r : kRoles) {
    const TakeInfo& t = takes_[index(r)];
    if (t.frames <= 0) continue;
    const double a = offset_[index(r)], b = a + static_cast<double>(t.frames) / t.rate;
    axis0_ = any ? std::min(axis0_, a) : a;
    axis1_ = any ? std::max(axis1_, b) : b;
    any = true;
  }
  if (!any) axis1_ = 1.0;
  if (axis0_ != old0 || axis1_ != old1) showAll();

  links_.clear();
  if (cursor_->isAligned()) {
    const auto& path = cursor_->path();
    const qint64 r0 = cursor_->alignedStart(Role::Reference);
    const qint64 t0 = cursor_->alignedStart(Role::Target);
    const auto n = static_cast<qint64>(path.size());
    // Evenly spaced along the path, both ends included.
    qint64 prev = -1;
    for (int k = 0; k <= kLinks; ++k) {
      const qint64 p = std::llround(static_cast<double>(k) * static_cast<double>(n - 1) / kLinks);
      if (p == prev) continue;
      prev = p;
      const auto& pt = path[static_cast<size_t>(p)];
      links_.emplace_back(r0 + pt.first, t0 + pt.second);
    }
  }
  update();
}

// --- geometry ---------------------------------------------------------------

QRect AlignedTimeline::trackRect(Role role) const {
  const int y = role == Role::Reference ? kTicks : kTicks + kTrack + kGap;
  return {kLeft, y, std::max(1, width() - kLeft - kRight), kTrack};
}

QRect AlignedTimeline::laneRect(Role role, bool proposals) const {
  const QRect inner = trackRect(role).adjusted(0, 2, 0, -2);
  if (proposalCount(role) == 0) return proposals ? QRect() : inner;
  const int half = inner.height() / 2;
  return proposals
             ? QRect(inner.left(), inner.top() + half + 1, inner.width(), inner.height() - half - 1)
             : QRect(inner.left(), inner.top(), inner.width(), half);
}

double AlignedTimeline::timeToX(double t) const {
  const double w = std::max(1, width() - kLeft - kRight);
  return kLeft + (t - view0_) / std::max(1e-9, view1_ - view0_) * w;
}

double AlignedTimeline::xToTime(double x) const {
  const double w = std::max(1, width() - kLeft - kRight);
  return view0_ + (x - kLeft) / w * (view1_ - view0_);
}

double AlignedTimeline::frameX(Role role, double frame) const {
  return timeToX(frame / takes_[index(role)].rate + offset_[index(role)]);
}

double AlignedTimeline::pixelsPerFrame(Role role) const {
  const double w = std::max(1, width() - kLeft - kRight);
  return w / std::max(1e-9, view1_ - view0_) / takes_[index(role)].rate;
}

int AlignedTimeline::xOfFrame(Role role, qint64 frame) const {
  return static_cast<int>(std::lround(frameX(role, static_cast<double>(frame) + 0.5)));
}

qint64 AlignedTimeline::frameAtX(Role role, int x) const {
  const TakeInfo& t = takes_[index(role)];
  if (t.frames <= 0) return -1;
  const auto f = static_cast<qint64>(std::floor((xToTime(x) - offset_[index(role)]) * t.rate));
  return std::clamp<qint64>(f, 0, t.frames - 1);
}

QPoint AlignedTimeline::notePin(Role role, int i) const {
  const auto& notes = doc_->notes(role);
  if (i < 0 || i >= static_cast<int>(notes.size())) return {-1, -1};
  return {xOfFrame(role, notes[static_cast<size_t>(i)].frame), trackRect(role).top() + kPin + 1};
}

std::pair<qint64, qint64> AlignedTimeline::shownRange(Role role, int i, bool proposal) const {
  if ((drag_ == Drag::Start || drag_ == Drag::End) && role == dragRole_ && i == dragIndex_ &&
      proposal == dragProposal_)
    return {dragStart_, dragEnd_};
  const Segment& s = proposal ? proposals_->proposals(role)[static_cast<size_t>(i)].segment
                              : doc_->segments(role)[static_cast<size_t>(i)];
  return {s.start, s.end};
}

void AlignedTimeline::hitBlocks(Hit& h, QPoint pos, bool proposals) const {
  const Role r = h.role;
  const int n = proposals ? proposalCount(r) : static_cast<int>(doc_->segments(r).size());
  int edgeD = kEdge + 1;
  for (int i = 0; i < n; ++i) {
    const auto [s, e] = shownRange(r, i, proposals);
    const int x0 = static_cast<int>(std::lround(frameX(r, static_cast<double>(s))));
    const int x1 = static_cast<int>(std::lround(frameX(r, static_cast<double>(e + 1))));
    // A block too narrow for handles stays scrubbable; zoom in to resize it.
    if (x1 - x0 < 4 * kEdge) continue;
    if (const int d = std::abs(pos.x() - x0); d < edgeD)
      edgeD = d, h.kind = proposals ? Hit::ProposalStart : Hit::SegmentStart, h.index = i;
    if (const int d = std::abs(pos.x() - x1); d < edgeD)
      edgeD = d, h.kind = proposals ? Hit::ProposalEnd : Hit::SegmentEnd, h.index = i;
  }
  if (h.index >= 0) return;
  for (int i = 0; i < n; ++i) {
    const auto [s, e] = shownRange(r, i, proposals);
    if (h.frame >= s && h.frame <= e) {
      h.kind = proposals ? Hit::Proposal : Hit::Segment;
      h.index = i;
      return;
    }
  }
}

AlignedTimeline::Hit AlignedTimeline::hitTest(QPoint pos) const {
  Hit h;
  for (Role r : kRoles) {
    const QRect band = trackRect(r);
    if (!band.adjusted(0, -2, 0, 2).contains(pos) || takes_[index(r)].frames <= 0) continue;
    h.role = r;
    h.frame = frameAtX(r, pos.x());
    if (pos.x() >
        static_cast<int>(std::lround(frameX(r, static_cast<double>(takes_[index(r)].frames)))) +
            kEdge)
      return h;  // past the take's end: nothing there
    if (pos.x() < static_cast<int>(std::lround(frameX(r, 0.0))) - kEdge)
      return h;  // before its start
    h.kind = Hit::Track;
    // Pins first: they are small and sit on top of the segments.
    const auto& notes = doc_->notes(r);
    int best = -1, bestD = kPin + 2;
    for (int i = 0; i < static_cast<int>(notes.size()); ++i) {
      const QPoint c = notePin(r, i);
      const int d = std::max(std::abs(pos.x() - c.x()), std::abs(pos.y() - c.y()));
      if (d <= bestD) best = i, bestD = d;
    }
    if (best >= 0) {
      h.kind = Hit::Note;
      h.index = best;
      return h;
    }
    // Segments in their lane, proposals in theirs (the lower half, when any).
    const QRect lane = laneRect(r, true);
    hitBlocks(h, pos, !lane.isNull() && pos.y() >= lane.top() - 1);
    return h;
  }
  return h;
}

int AlignedTimeline::noteNear(Role role, qint64 frame, qint64 tolerance) const {
  const auto& notes = doc_->notes(role);
  int best = -1;
  qint64 bestD = tolerance + 1;
  for (int i = 0; i < static_cast<int>(notes.size()); ++i) {
    const qint64 d = std::abs(notes[static_cast<size_t>(i)].frame - frame);
    if (d < bestD) best = i, bestD = d;
  }
  return best;
}

QString AlignedTimeline::toolTipAt(QPoint pos) const {
  const Hit h = hitTest(pos);
  if (h.kind == Hit::None) return {};
  const double rate = takes_[index(h.role)].rate;
  QString s = tr("%1 %2").arg(roleTitle(h.role), frameText(h.frame, rate));
  if (h.kind == Hit::Note) {
    const Note& n = doc_->notes(h.role)[static_cast<size_t>(h.index)];
    s = tr("Note at %1: %2").arg(frameText(n.frame, rate), QString::fromStdString(n.text));
  } else if (h.kind == Hit::Proposal || h.kind == Hit::ProposalStart ||
             h.kind == Hit::ProposalEnd) {
    const analysis::Proposal& p = proposals_->proposals(h.role)[static_cast<size_t>(h.index)];
    s += tr("\nProposed: %1, %2, score %3%4")
             .arg(QString::fromStdString(p.segment.label),
                  framesText(p.segment.start, p.segment.end, rate))
             .arg(p.score, 0, 'f', 2)
             .arg(p.mirrored ? tr(", mirrored") : QString());
    s += h.kind == Hit::Proposal ? tr("\nRight-click to accept, reject, merge, split or relabel")
                                 : tr(" (drag the edge to change)");
  } else if (h.kind != Hit::Track) {
    // The whole label, however narrow the block it is drawn in.
    const Segment& g = doc_->segments(h.role)[static_cast<size_t>(h.index)];
    s += tr("\n%1: %2")
             .arg(segmentName(doc_->segments(h.role), static_cast<size_t>(h.index)),
                  framesText(g.start, g.end, rate));
    if (h.kind != Hit::Segment) s += tr(" (drag the edge to change)");
  }
  return s;
}

// --- view range ---------------------------------------------------------------

void AlignedTimeline::setVisibleRange(double start_s, double end_s) {
  const double full = std::max(1e-3, axis1_ - axis0_);
  const double span = std::clamp(end_s - start_s, std::min(kMinSpan, full), full);
  view0_ = std::clamp(start_s, axis0_, axis1_ - span);
  view1_ = view0_ + span;
  update();
}

void AlignedTimeline::showAll() { setVisibleRange(axis0_, axis1_); }

void AlignedTimeline::showFrames(Role role, qint64 first, qint64 last) {
  const TakeInfo& t = takes_[index(role)];
  const double off = offset_[index(role)];
  setVisibleRange(static_cast<double>(first) / t.rate + off - 0.5,
                  static_cast<double>(last + 1) / t.rate + off + 0.5);
}

void AlignedTimeline::followCursor() {
  // Zoomed in and playing on: keep the reference's cursor in sight.
  if (drag_ != Drag::None || view1_ - view0_ >= axis1_ - axis0_) return;
  const Role r = takes_[0].frames > 0 ? Role::Reference : Role::Target;
  const qint64 f = cursor_->frame(r);
  if (f < 0) return;
  const double t = (static_cast<double>(f) + 0.5) / takes_[index(r)].rate + offset_[index(r)];
  const double span = view1_ - view0_;
  if (t < view0_ || t > view1_) setVisibleRange(t - 0.1 * span, t + 0.9 * span);
}

// --- edits ------------------------------------------------------------------

QString AlignedTimeline::ask(const QString& title, const QString& prompt, const QString& initial) {
  return ask_ ? ask_(title, prompt, initial).trimmed() : QString();
}

QString AlignedTimeline::nextLabel(Role role) const {
  static const QRegularExpression kNumbered(QStringLiteral("^Segment (\\d+)$"));
  int n = 0;
  for (const Segment& s : doc_->segments(role)) {
    const auto m = kNumbered.match(QString::fromStdString(s.label));
    if (m.hasMatch()) n = std::max(n, m.captured(1).toInt());
  }
  return tr("Segment %1").arg(n + 1);
}

bool AlignedTimeline::markIn() {
  const qint64 f = cursor_->frame(active_);
  if (f < 0) {
    emit message(tr("No %1 take to mark").arg(roleTitle(active_).toLower()));
    return false;
  }
  markIn_[index(active_)] = f;
  emit message(tr("%1 mark in at %2; mark out (O) at the motion's end")
                   .arg(roleTitle(active_), frameText(f, takes_[index(active_)].rate)));
  update();
  return true;
}

bool AlignedTimeline::markOut() {
  const Role r = active_;
  const qint64 in = markIn_[index(r)];
  const qint64 f = cursor_->frame(r);
  if (in < 0 || f < 0) {
    emit message(tr("Mark in (I) on the %1 track first").arg(roleTitle(r).toLower()));
    return false;
  }
  const qint64 s = std::min(in, f), e = std::max(in, f);
  const QString label =
      ask(tr("New %1 segment").arg(roleTitle(r).toLower()),
          tr("Label of %1:").arg(framesText(s, e, takes_[index(r)].rate)), nextLabel(r));
  if (label.isEmpty()) return false;  // cancelled: the mark in stays
  Segment seg;
  seg.label = label.toStdString();
  seg.start = s;
  seg.end = e;
  if (doc_->addSegment(r, std::move(seg)) < 0) return false;
  markIn_[index(r)] = -1;
  emit message(tr("Added %1 segment %2").arg(roleTitle(r).toLower(), label));
  update();
  return true;
}

bool AlignedTimeline::renameSegment(Role role, int i) {
  const auto& segs = doc_->segments(role);
  if (i < 0 || i >= static_cast<int>(segs.size())) return false;
  const QString old = QString::fromStdString(segs[static_cast<size_t>(i)].label);
  const QString label = ask(tr("Rename segment"), tr("Label:"), old);
  if (label.isEmpty()) return false;
  return doc_->renameSegment(role, i, label.toStdString());
}

bool AlignedTimeline::deleteSegment(Role role, int i) { return doc_->removeSegment(role, i); }

bool AlignedTimeline::addNote(Role role, qint64 frame) {
  if (!doc_->has(role) || frame < 0) return false;
  const QString text =
      ask(tr("Add note"),
          tr("Note at %1 %2:")
              .arg(roleTitle(role).toLower(), frameText(frame, takes_[index(role)].rate)),
          QString());
  if (text.isEmpty()) return false;
  return doc_->addNote(role, frame, text.toStdString()) >= 0;
}

bool AlignedTimeline::editNote(Role role, int i) {
  const auto& notes = doc_->notes(role);
  if (i < 0 || i >= static_cast<int>(notes.size())) return false;
  const QString text =
      ask(tr("Edit note"), tr("Note:"), QString::fromStdString(notes[static_cast<size_t>(i)].text));
  if (text.isEmpty()) return false;
  return doc_->editNote(role, i, text.toStdString());
}

bool AlignedTimeline::deleteNote(Role role, int i) { return doc_->removeNote(role, i); }

bool AlignedTimeline::relabelProposal(Role role, int i) {
  if (!proposals_ || i < 0 || i >= proposals_->count(role)) return false;
  const QString old =
      QString::fromStdString(proposals_->proposals(role)[static_cast<size_t>(i)].segment.label);
  const QString label = ask(tr("Relabel proposal"), tr("Label:"), old);
  if (label.isEmpty()) return false;
  return proposals_->relabel(role, i, label.toStdString());
}

void AlignedTimeline::pickReferenceSegment(int i) {
  if (i >= 0 && i < static_cast<int>(doc_->segments(Role::Reference).size()))
    emit referenceSegmentPicked(i);
}

QMenu* AlignedTimeline::contextMenuAt(QPoint pos) {
  const Hit h = hitTest(pos);
  if (h.kind == Hit::None) return nullptr;
  auto* m = new QMenu(this);
  const Role r = h.role;
  const int i = h.index;
  const qint64 f = h.frame;
  auto add = [m](const QString& text, const char* name, auto&& fn) {
    return addNamed(m, text, name, fn);
  };
  switch (h.kind) {
    case Hit::Note:
      add(tr("&Edit note\u2026"), "editNote", [this, r, i] { editNote(r, i); });
      add(tr("&Delete note"), "deleteNote", [this, r, i] { deleteNote(r, i); });
      break;
    case Hit::Segment:
    case Hit::SegmentStart:
    case Hit::SegmentEnd:
      add(tr("&Rename\u2026"), "renameSegment", [this, r, i] { renameSegment(r, i); });
      add(tr("&Delete"), "deleteSegment", [this, r, i] { deleteSegment(r, i); });
      if (r == Role::Reference)
        add(tr("Set as &reference motion"), "pickReference",
            [this, i] { pickReferenceSegment(i); });
      m->addSeparator();
      [[fallthrough]];
    case Hit::Track:
      add(tr("Add &note here\u2026"), "addNote", [this, r, f] { addNote(r, f); });
      break;
    case Hit::Proposal:
    case Hit::ProposalStart:
    case Hit::ProposalEnd:
      addProposalActions(m, h);
      m->addSeparator();
      add(tr("Add &note here\u2026"), "addNote", [this, r, f] { addNote(r, f); });
      break;
    case Hit::None:
      break;
  }
  if (proposals_ && h.kind != Hit::Note) {
    // Proposing the track's segments: from the other take's figures, or alone.
    m->addSeparator();
    QAction* label = add(tr("&Label from the %1's figures\u2026").arg(roleSubject(other(r))),
                         "labelFromOther", [this, r] { emit proposeRequested(r, false); });
    label->setEnabled(proposals_->whyNotLabel(r).isEmpty());
    QAction* cut = add(tr("&Cut automatically\u2026"), "cutAutomatically",
                       [this, r] { emit proposeRequested(r, true); });
    cut->setEnabled(proposals_->whyNotCut(r).isEmpty());
  }
  return m;
}

void AlignedTimeline::addProposalActions(QMenu* m, const Hit& h) {
  const Role r = h.role;
  const int i = h.index;
  const qint64 f = h.frame;
  ProposalSet* ps = proposals_;
  const auto& p = ps->proposals(r)[static_cast<size_t>(i)].segment;
  addNamed(m, tr("&Accept %1").arg(QString::fromStdString(p.label)), "acceptProposal",
           [ps, r, i] { ps->accept(r, i); });
  addNamed(m, tr("Re&ject"), "rejectProposal", [ps, r, i] { ps->reject(r, i); });
  addNamed(m, tr("Re&label\u2026"), "relabelProposal", [this, r, i] { relabelProposal(r, i); });
  addNamed(m, tr("&Split here"), "splitProposal", [ps, r, i, f] {
    ps->split(r, i, f);
  })->setEnabled(p.start < f && f <= p.end);
  addNamed(m, tr("&Merge with next"), "mergeProposal", [ps, r, i] {
    ps->mergeWithNext(r, i);
  })->setEnabled(i + 1 < ps->count(r));
  m->addSeparator();
  addNamed(m, tr("Accept all %1 proposals").arg(ps->count(r)), "acceptAllProposals",
           [ps, r] { ps->acceptAll(r); });
  addNamed(m, tr("Reject all proposals"), "rejectAllProposals", [ps, r] { ps->rejectAll(r); });
}

// --- input --------------------------------------------------------------------

void AlignedTimeline::scrubTo(Role role, int x) {
  const qint64 f = frameAtX(role, x);
  if (f >= 0) cursor_->setStep(cursor_->stepOfFrame(role, f));
}

bool AlignedTimeline::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* he = static_cast<QHelpEvent*>(e);
    const QString text = toolTipAt(he->pos());
    if (text.isEmpty())
      QToolTip::hideText();
    else
      QToolTip::showText(he->globalPos(), text, this);
    return true;
  }
  return QWidget::event(e);
}

void AlignedTimeline::mousePressEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  const Hit h = hitTest(pos);
  if (h.kind == Hit::None) {
    QWidget::mousePressEvent(e);
    return;
  }
  setActiveRole(h.role);
  if (e->button() != Qt::LeftButton) return;
  dragRole_ = h.role;
  pressX_ = pos.x();
  const bool proposal = h.kind == Hit::ProposalStart || h.kind == Hit::ProposalEnd;
  if (h.kind == Hit::SegmentStart || h.kind == Hit::SegmentEnd || proposal) {
    drag_ = h.kind == Hit::SegmentStart || h.kind == Hit::ProposalStart ? Drag::Start : Drag::End;
    dragProposal_ = proposal;
    dragIndex_ = h.index;
    const Segment& s = proposal
                           ? proposals_->proposals(h.role)[static_cast<size_t>(h.index)].segment
                           : doc_->segments(h.role)[static_cast<size_t>(h.index)];
    origStart_ = dragStart_ = s.start;
    origEnd_ = dragEnd_ = s.end;
    return;
  }
  drag_ = Drag::Scrub;
  scrubTo(h.role, pos.x());
}

void AlignedTimeline::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  switch (drag_) {
    case Drag::Scrub:
      scrubTo(dragRole_, pos.x());
      return;
    case Drag::Start:
    case Drag::End: {
      // Frames moved by the pointer since the press: the edge follows it.
      const auto delta =
          static_cast<qint64>(std::llround((pos.x() - pressX_) / pixelsPerFrame(dragRole_)));
      if (drag_ == Drag::Start)
        dragStart_ = std::clamp<qint64>(origStart_ + delta, 0, origEnd_);
      else
        dragEnd_ =
            std::clamp<qint64>(origEnd_ + delta, origStart_, takes_[index(dragRole_)].frames - 1);
      update();
      return;
    }
    case Drag::None: {
      const Hit h = hitTest(pos);
      const bool edge = h.kind == Hit::SegmentStart || h.kind == Hit::SegmentEnd ||
                        h.kind == Hit::ProposalStart || h.kind == Hit::ProposalEnd;
      setCursor(edge ? Qt::SizeHorCursor : Qt::ArrowCursor);
      return;
    }
  }
}

void AlignedTimeline::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  const Drag d = drag_;
  drag_ = Drag::None;
  // The whole drag as one undo step, applied on release.
  const bool moved = dragStart_ != origStart_ || dragEnd_ != origEnd_;
  if ((d == Drag::Start || d == Drag::End) && moved && dragProposal_)
    proposals_->setRange(dragRole_, dragIndex_, dragStart_, dragEnd_);
  else if ((d == Drag::Start || d == Drag::End) && moved)
    doc_->setSegmentRange(dragRole_, dragIndex_, dragStart_, dragEnd_);
  else if (d == Drag::Start || d == Drag::End)
    scrubTo(dragRole_, e->position().toPoint().x());  // a click on an edge, not a drag
  update();
}

void AlignedTimeline::wheelEvent(QWheelEvent* e) {
  const QPoint d = e->angleDelta();
  const double notches = (d.y() != 0 ? d.y() : d.x()) / 120.0;
  const double span = view1_ - view0_;
  if (e->modifiers() & Qt::ControlModifier) {
    // Zoom about the time under the pointer, which stays where it is.
    const double anchor = xToTime(e->position().x());
    const double f = std::pow(0.8, notches);
    setVisibleRange(anchor - (anchor - view0_) * f, anchor + (view1_ - anchor) * f);
  } else if (span < axis1_ - axis0_) {
    setVisibleRange(view0_ - notches * 0.1 * span, view1_ - notches * 0.1 * span);
  } else {
    e->ignore();
    return;
  }
  e->accept();
}

void AlignedTimeline::contextMenuEvent(QContextMenuEvent* e) {
  const std::unique_ptr<QMenu> m(contextMenuAt(e->pos()));
  if (!m) return;
  setActiveRole(hitTest(e->pos()).role);
  m->exec(e->globalPos());
}

// --- painting -------------------------------------------------------------------

void AlignedTimeline::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  const QPalette& pal = palette();
  const QColor text = pal.color(QPalette::WindowText);
  QColor faint = pal.color(QPalette::Mid);
  const QFontMetrics fm(font());
  const double pxPerSecond =
      std::max(1, width() - kLeft - kRight) / std::max(1e-9, view1_ - view0_);
  const double step = tickStep(pxPerSecond, fm.horizontalAdvance(QStringLiteral("00:00")) + 16);

  std::array<int, 2> cursorX{-1, -1};
  for (Role r : kRoles) {
    const int ri = index(r);
    const TakeInfo& take = takes_[ri];
    const QRect band = trackRect(r);
    const QColor c = dancerColor(r);

    // Title: the role in its colour, bold when mark in/out applies to it.
    QFont title = font();
    title.setBold(r == active_);
    p.setFont(title);
    p.setPen(c);
    p.drawText(QRect(6, band.top(), kLeft - 10, band.height() / 2 + 2),
               Qt::AlignLeft | Qt::AlignBottom, roleTitle(r));
    p.setFont(font());
    p.setPen(faint);
    p.drawText(
        QRect(6, band.center().y() + 1, kLeft - 10, band.height() / 2),
        Qt::AlignLeft | Qt::AlignTop,
        fm.elidedText(take.frames > 0 ? take.name : tr("no take"), Qt::ElideRight, kLeft - 10));
    if (take.frames <= 0) {
      p.fillRect(band, pal.color(QPalette::Window).darker(104));
      continue;
    }
    p.save();
    p.setClipRect(QRect(kLeft, 0, band.width(), height()));

    // The take's extent, and its ticks (above the reference, below the target).
    const double end_s = static_cast<double>(take.frames) / take.rate;
    const double off = offset_[ri];
    const int xEnd = static_cast<int>(std::lround(timeToX(end_s + off)));
    const int xStart = static_cast<int>(std::lround(timeToX(off)));
    p.fillRect(QRect(QPoint(std::max(band.left(), xStart), band.top()),
                     QPoint(std::min(band.right(), xEnd), band.bottom())),
               pal.color(QPalette::Base));
    p.setPen(faint);
    const bool above = r == Role::Reference;
    const int tickY = above ? band.top() - 1 : band.bottom() + 1;
    // In the take's own seconds.
    for (double t = std::max(0.0, std::ceil((view0_ - off) / step) * step);
         t <= std::min(view1_ - off, end_s) + 1e-9; t += step) {
      const int x = static_cast<int>(std::lround(timeToX(t + off)));
      p.drawLine(x, tickY, x, above ? tickY - 3 : tickY + 3);
      // Labels centred on their tick, but kept on the track's side of the titles.
      const QRect lr(std::max(x - 40, kLeft - 40 + fm.horizontalAdvance(axisLabel(t, step)) / 2),
                     above ? 0 : tickY + 3, 80, kTicks - 3);
      p.drawText(lr, Qt::AlignHCenter | Qt::AlignVCenter, axisLabel(t, step));
    }

    // Segments: labelled blocks in the dancer's colour; the aligned one ringed.
    const bool aligned = cursor_->isAligned();
    const qint64 a0 = aligned ? cursor_->alignedStart(r) : -1;
    const qint64 a1 = aligned ? cursor_->alignedEnd(r) : -1;
    const auto& segs = doc_->segments(r);
    QColor fill = c;
    fill.setAlpha(70);
    const QRect segLane = laneRect(r, false);
    for (int i = 0; i < static_cast<int>(segs.size()); ++i) {
      const auto [s, e] = shownRange(r, i);
      const int x0 = static_cast<int>(std::lround(frameX(r, static_cast<double>(s))));
      const int x1 = static_cast<int>(std::lround(frameX(r, static_cast<double>(e + 1))));
      if (x1 < band.left() || x0 > band.right()) continue;
      const QRect box(x0, segLane.top(), std::max(1, x1 - x0), segLane.height());
      p.fillRect(box, fill);
      const bool isAligned = aligned && s == a0 && e == a1;
      p.setPen(QPen(isAligned ? kAligned : c, isAligned ? 2 : 1));
      p.drawRect(box.adjusted(0, 0, -1, -1));
      if (box.width() > 14) {
        p.setPen(text);
        p.drawText(box.adjusted(3, 0, -2, 0), Qt::AlignLeft | Qt::AlignVCenter,
                   fm.elidedText(segmentName(segs, static_cast<size_t>(i)), Qt::ElideRight,
                                 box.width() - 5));
      }
    }
    // Proposals: not segments yet, so hatched with a dashed edge and an
    // italic label, in their own lane under the segments.
    if (const QRect lane = laneRect(r, true); !lane.isNull()) {
      const auto& props = proposals_->proposals(r);
      QFont italic = font();
      italic.setItalic(true);
      p.setFont(italic);
      const QFontMetrics im(italic);
      QColor hatch = c;
      hatch.setAlpha(150);
      for (int i = 0; i < static_cast<int>(props.size()); ++i) {
        const auto [s, e] = shownRange(r, i, true);
        const int x0 = static_cast<int>(std::lround(frameX(r, static_cast<double>(s))));
        const int x1 = static_cast<int>(std::lround(frameX(r, static_cast<double>(e + 1))));
        if (x1 < band.left() || x0 > band.right()) continue;
        const QRect box(x0, lane.top(), std::max(1, x1 - x0), lane.height());
        p.fillRect(box, pal.color(QPalette::Base));
        p.fillRect(box, QBrush(hatch, Qt::BDiagPattern));
        p.setPen(QPen(c.darker(115), 1, Qt::DashLine));
        p.drawRect(box.adjusted(0, 0, -1, -1));
        if (box.width() > 14) {
          const QString label =
              im.elidedText(QString::fromStdString(props[static_cast<size_t>(i)].segment.label),
                            Qt::ElideRight, box.width() - 5);
          // On a patch of the base colour: the hatching would cross the letters.
          const QRect patch(box.left() + 2, box.top() + 1, im.horizontalAdvance(label) + 3,
                            box.height() - 2);
          p.fillRect(patch & box.adjusted(1, 1, -1, -1), pal.color(QPalette::Base));
          p.setPen(text);
          p.drawText(box.adjusted(3, 0, -2, 0), Qt::AlignLeft | Qt::AlignVCenter, label);
        }
      }
      p.setFont(font());
    }
    // The aligned motion, as the slider marks it, on the side facing the links.
    if (aligned) {
      const int x0 = static_cast<int>(std::lround(frameX(r, static_cast<double>(a0))));
      const int x1 = static_cast<int>(std::lround(frameX(r, static_cast<double>(a1 + 1))));
      p.fillRect(QRect(x0, above ? band.bottom() - 2 : band.top(), std::max(2, x1 - x0), 3),
                 kAligned);
    }

    // A pending mark in.
    if (markIn_[ri] >= 0) {
      const int x = xOfFrame(r, markIn_[ri]);
      p.setPen(QPen(c.darker(130), 2, Qt::DashLine));
      p.drawLine(x, band.top(), x, band.bottom());
      p.drawText(QRect(x + 3, band.top(), 30, 14), Qt::AlignLeft | Qt::AlignTop,
                 QStringLiteral("in"));
    }

    // Notes: pins with a head on the track's top.
    p.setRenderHint(QPainter::Antialiasing, true);
    const auto& notes = doc_->notes(r);
    for (int i = 0; i < static_cast<int>(notes.size()); ++i) {
      const QPoint head = notePin(r, i);
      if (head.x() < band.left() - kPin || head.x() > band.right() + kPin) continue;
      p.setPen(QPen(text, 1));
      p.drawLine(head.x(), head.y(), head.x(), band.bottom());
      p.setBrush(pal.color(QPalette::Highlight));
      p.drawEllipse(head, kPin - 1, kPin - 1);
      p.setBrush(Qt::NoBrush);
    }
    p.setRenderHint(QPainter::Antialiasing, false);

    // The cursor's frame of this take.
    if (const qint64 f = cursor_->frame(r); f >= 0) {
      cursorX[ri] = xOfFrame(r, f);
      p.setPen(QPen(text, 2));
      p.drawLine(cursorX[ri], band.top() - 2, cursorX[ri], band.bottom() + 2);
    }
    p.restore();
  }

  // The warping path between the tracks, and the cursor's own pair of frames.
  const int yTop = trackRect(Role::Reference).bottom() + 1;
  const int yBottom = trackRect(Role::Target).top() - 1;
  p.setClipRect(QRect(kLeft, yTop, std::max(1, width() - kLeft - kRight), yBottom - yTop + 1));
  p.setRenderHint(QPainter::Antialiasing, true);
  faint.setAlpha(170);
  p.setPen(QPen(faint, 1));
  for (const auto& [i, j] : links_)
    p.drawLine(xOfFrame(Role::Reference, i), yTop, xOfFrame(Role::Target, j), yBottom);
  if (cursorX[0] >= 0 && cursorX[1] >= 0) {
    const bool onPath = cursor_->phase() == AlignedCursor::Phase::Aligned;
    p.setPen(QPen(onPath ? kAligned : text, onPath ? 2 : 1, onPath ? Qt::SolidLine : Qt::DotLine));
    p.drawLine(cursorX[0], yTop, cursorX[1], yBottom);
  }
}

}  // namespace md::ui
