// The aligned timelines in the main window with the demo takes and a match:
// scrubbing either track moves the shared cursor along the warping path (and
// in each take's own time outside it), segments are marked, renamed, deleted
// and resized as undoable edits, notes show as pins and in the status bar,
// and playback loops the aligned pair.
#include "widgets/AlignedTimeline.h"

#include "UiTestSupport.h"
#include "analysis/PreparedTake.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "widgets/ComparePanel.h"
#include "widgets/MainWindow.h"
#include "widgets/ProposalBar.h"

#include <QBoxLayout>
#include <QMenu>
#include <QSignalSpy>
#include <QStatusBar>
#include <QUndoStack>

#include <algorithm>
#include <memory>

using md::Segment;
using md::ui::AlignedCursor;
using md::ui::AlignedTimeline;
using md::ui::MainWindow;
using md::ui::Role;
using md::ui::TakeLoader;
using Hit = AlignedTimeline::Hit;
using Mirror = md::analysis::MatchSettings::Mirror;

class TestTimeline : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  AlignedTimeline* tl_ = nullptr;
  AlignedCursor* c_ = nullptr;
  QString answer_;  // what the label provider answers
  QStringList asked_;

  const md::analysis::Alignment& alignment() const { return w_->lastMatch()->alignment; }

  // A point on `role`'s track at `frame`, below the note pins' heads.
  QPoint at(Role role, qint64 frame) const {
    return {tl_->xOfFrame(role, frame), tl_->trackRect(role).top() + 22};
  }
  // The first path point whose `role` coordinate is `rel`.
  qint64 firstPoint(Role role, qint64 rel) const {
    const auto& path = alignment().path;
    for (size_t p = 0; p < path.size(); ++p)
      if ((role == Role::Reference ? path[p].first : path[p].second) == rel)
        return static_cast<qint64>(p);
    return -1;
  }
  // A path coordinate of `role` shared by several points (the other take
  // moving on while this one waits): there "the first point" is a choice.
  qint64 repeatedCoordinate(Role role) const {
    const auto& path = alignment().path;
    for (size_t p = path.size() / 2; p + 1 < path.size(); ++p) {
      const auto v = role == Role::Reference ? path[p].first : path[p].second;
      if (v == (role == Role::Reference ? path[p + 1].first : path[p + 1].second)) return v;
    }
    return role == Role::Reference ? path[path.size() / 2].first : path[path.size() / 2].second;
  }
  int segmentIndex(Role role, const std::string& label, int64_t start = -1) const {
    const auto& segs = w_->document()->segments(role);
    for (size_t i = 0; i < segs.size(); ++i)
      if (segs[i].label == label && (start < 0 || segs[i].start == start))
        return static_cast<int>(i);
    return -1;
  }
  QAction* action(const char* name) const {
    return w_->findChild<QAction*>(QString::fromLatin1(name));
  }
  static QAction* menuAction(QMenu* m, const char* name) {
    return m ? m->findChild<QAction*>(QString::fromLatin1(name)) : nullptr;
  }

  // Drags on `role`'s track from frame `from` to `to`; checks the cursor
  // follows the path (first point of the frame) with the other take's frame.
  void checkScrub(Role role, qint64 from, qint64 to) {
    const auto& a = alignment();
    const Role other = role == Role::Reference ? Role::Target : Role::Reference;
    const qint64 start = role == Role::Reference ? a.reference.start : a.target.start;
    const qint64 otherStart = role == Role::Reference ? a.target.start : a.reference.start;
    const Hit h = tl_->hitTest(at(role, from));
    QVERIFY(h.kind == Hit::Segment || h.kind == Hit::Track);
    QCOMPARE(h.frame, from);
    QTest::mousePress(tl_, Qt::LeftButton, {}, at(role, from));
    qint64 p = firstPoint(role, from - start);
    QVERIFY(p >= 0);
    QCOMPARE(c_->step(), c_->stepOfPathIndex(p));
    QCOMPARE(c_->frame(role), from);
    QTest::mouseMove(tl_, at(role, to));
    p = firstPoint(role, to - start);
    QCOMPARE(c_->step(), c_->stepOfPathIndex(p));
    QCOMPARE(c_->frame(role), to);
    const auto& pt = a.path[static_cast<size_t>(p)];
    QCOMPARE(c_->frame(other), otherStart + (role == Role::Reference ? pt.second : pt.first));
    QTest::mouseRelease(tl_, Qt::LeftButton, {}, at(role, to));
    QCOMPARE(tl_->activeRole(), role);  // the track clicked last
  }

 private slots:
  void initTestCase() {
    w_ = std::make_unique<MainWindow>();
    QStringList reported;
    w_->setErrorReporter([&reported](const QString&, const QString& text) { reported << text; });
    w_->resize(1280, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    QVERIFY2(md::test::loadDemoTakes(*w_), qPrintable(reported.join('\n')));
    w_->setErrorReporter({});
    tl_ = w_->alignedTimeline();
    c_ = w_->cursor();
    QVERIFY(tl_);
    tl_->setLabelProvider([this](const QString&, const QString&, const QString& initial) {
      asked_ << initial;
      return answer_;
    });
    QVERIFY(w_->selectReferenceSegment("C-10"));
    w_->comparePanel()->setMirror(Mirror::Either);
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    w_->startMatch();
    QVERIFY(done.wait(120000) && done.first().at(0).toBool());
    QVERIFY(c_->isAligned());
  }

  void sitsBetweenTheViewAndTheTransportRow() {
    auto* col = qobject_cast<QBoxLayout*>(w_->centralWidget()->layout());
    QVERIFY(col);
    // ... then the proposal bar, then the frame read-out.
    QCOMPARE(col->indexOf(tl_), col->count() - 3);
    QCOMPARE(col->indexOf(w_->proposalBar()), col->count() - 2);
    QVERIFY(tl_->isVisible() && tl_->height() >= tl_->sizeHint().height());
    QVERIFY(tl_->trackRect(Role::Reference).bottom() < tl_->trackRect(Role::Target).top());
    // Loop in the Playback menu, the marks in the Edit menu.
    auto inMenu = [](QAction* a, const QString& title) {
      for (QObject* o : a->associatedObjects())
        if (auto* m = qobject_cast<QMenu*>(o); m && m->title() == title) return true;
      return false;
    };
    QVERIFY(inMenu(w_->loopAction(), "&Playback"));
    QVERIFY(w_->loopAction()->isCheckable());
    QVERIFY(inMenu(w_->markInAction(), "&Edit"));
    QCOMPARE(w_->markInAction()->shortcut(), QKeySequence(Qt::Key_I));
    QCOMPARE(w_->markOutAction()->shortcut(), QKeySequence(Qt::Key_O));
  }

  void drawsThePathAsLinks() {
    const auto& a = alignment();
    const auto& links = tl_->links();
    QVERIFY(links.size() >= 30 && links.size() <= 41);
    // The aligned motions start one above the other (the target's axis shifted).
    QVERIFY(std::abs(tl_->xOfFrame(Role::Reference, a.reference.start) -
                     tl_->xOfFrame(Role::Target, a.target.start)) <= 1);
    QCOMPARE(tl_->offset(Role::Target), (a.reference.start - a.target.start) / 80.0);
    using Link = std::pair<qint64, qint64>;
    QVERIFY(links.front() ==
            Link(a.reference.start + a.path.front().first, a.target.start + a.path.front().second));
    QVERIFY(links.back() ==
            Link(a.reference.start + a.path.back().first, a.target.start + a.path.back().second));
  }

  void dragOnTheReferenceFollowsThePath() {
    const auto& a = alignment();
    tl_->showFrames(Role::Reference, a.reference.start, a.reference.end);
    const qint64 from = a.reference.start + a.path[a.path.size() / 4].first;
    checkScrub(Role::Reference, from, a.reference.start + repeatedCoordinate(Role::Reference));
  }

  void dragOnTheTargetFollowsThePath() {
    const auto& a = alignment();
    tl_->showFrames(Role::Target, a.target.start, a.target.end);
    const qint64 from = a.target.start + a.path[a.path.size() / 4].second;
    checkScrub(Role::Target, from, a.target.start + repeatedCoordinate(Role::Target));
  }

  void outsideThePairEachTakeShowsItsOwnTime() {
    const auto& a = alignment();
    tl_->showFrames(Role::Reference, a.reference.start, a.reference.end);
    QTest::mousePress(tl_, Qt::LeftButton, {}, at(Role::Reference, a.reference.start - 20));
    QCOMPARE(c_->phase(), AlignedCursor::Phase::Before);
    QCOMPARE(c_->frame(Role::Reference), a.reference.start - 20);
    QCOMPARE(c_->frame(Role::Target), a.target.start - 20);  // both 80 Hz
    QTest::mouseMove(tl_, at(Role::Reference, a.reference.end + 15));
    QCOMPARE(c_->phase(), AlignedCursor::Phase::After);
    QCOMPARE(c_->frame(Role::Reference), a.reference.end + 15);
    QCOMPARE(c_->frame(Role::Target), a.target.end + 15);
    QTest::mouseRelease(tl_, Qt::LeftButton, {}, at(Role::Reference, a.reference.end + 15));
  }

  void markInMarkOutCreatesAnUndoableSegment() {
    auto* doc = w_->document();
    tl_->showFrames(Role::Target, 0, 360);
    QTest::mouseClick(tl_, Qt::LeftButton, {}, at(Role::Target, 100));
    QCOMPARE(tl_->activeRole(), Role::Target);
    QCOMPARE(c_->frame(Role::Target), 100);
    const size_t before = doc->segments(Role::Target).size();
    QVERIFY(!tl_->markOut());  // nothing marked in yet
    QCOMPARE(doc->segments(Role::Target).size(), before);

    answer_ = "Swing";
    asked_.clear();
    w_->markInAction()->trigger();
    QCOMPARE(tl_->markedIn(Role::Target), 100);
    c_->setStep(c_->stepOfFrame(Role::Target, 180));
    w_->markOutAction()->trigger();
    QCOMPARE(asked_, QStringList{"Segment 1"});  // the suggested label
    QCOMPARE(tl_->markedIn(Role::Target), -1);
    QCOMPARE(doc->segments(Role::Target).size(), before + 1);
    const int i = segmentIndex(Role::Target, "Swing");
    QVERIFY(i >= 0);
    QCOMPARE(doc->segments(Role::Target)[static_cast<size_t>(i)].start, 100);
    QCOMPARE(doc->segments(Role::Target)[static_cast<size_t>(i)].end, 180);
    QCOMPARE(segmentIndex(Role::Reference, "Swing"), -1);  // on the active track only

    action("undoAction")->trigger();
    QCOMPARE(segmentIndex(Role::Target, "Swing"), -1);
    action("redoAction")->trigger();
    QCOMPARE(segmentIndex(Role::Target, "Swing"), i);

    // A cancelled label creates nothing and keeps the mark.
    answer_.clear();
    QVERIFY(tl_->markIn());
    QVERIFY(!tl_->markOut());
    QCOMPARE(doc->segments(Role::Target).size(), before + 1);
    QCOMPARE(tl_->markedIn(Role::Target), 180);
    answer_ = "Next";
    asked_.clear();
    c_->setStep(c_->stepOfFrame(Role::Target, 200));
    QVERIFY(tl_->markOut());
    QCOMPARE(asked_, QStringList{"Segment 1"});
    QCOMPARE(
        doc->segments(Role::Target)[static_cast<size_t>(segmentIndex(Role::Target, "Next"))].end,
        200);
  }

  void renameAndDeleteThroughTheWidget() {
    auto* doc = w_->document();
    const int i = segmentIndex(Role::Target, "Swing");
    QVERIFY(i >= 0);
    answer_ = "Turn";
    QVERIFY(tl_->renameSegment(Role::Target, i));
    QCOMPARE(segmentIndex(Role::Target, "Swing"), -1);
    const int j = segmentIndex(Role::Target, "Turn");
    QVERIFY(j >= 0);
    const size_t n = doc->segments(Role::Target).size();
    QVERIFY(tl_->deleteSegment(Role::Target, j));
    QCOMPARE(doc->segments(Role::Target).size(), n - 1);
    QCOMPARE(segmentIndex(Role::Target, "Turn"), -1);
    doc->undoStack()->undo();
    QCOMPARE(segmentIndex(Role::Target, "Turn"), j);
    QVERIFY(tl_->deleteSegment(Role::Target, segmentIndex(Role::Target, "Turn")));
    QVERIFY(tl_->deleteSegment(Role::Target, segmentIndex(Role::Target, "Next")));
  }

  void segmentMenuPicksTheReferenceMotionByIndex() {
    const auto& a = alignment();
    const auto& segs = w_->document()->segments(Role::Reference);
    const int k = segmentIndex(Role::Reference, "C-10", a.reference.start);
    QVERIFY(k >= 0 && k + 1 < static_cast<int>(segs.size()));
    tl_->showFrames(Role::Reference, a.reference.start, a.reference.end);
    const QPoint mid = at(Role::Reference, (a.reference.start + a.reference.end) / 2);
    std::unique_ptr<QMenu> menu(tl_->contextMenuAt(mid));
    QVERIFY(menu);
    for (const char* name : {"renameSegment", "deleteSegment", "pickReference", "addNote"})
      QVERIFY2(menuAction(menu.get(), name), name);
    // A later C-10 exists too; "Set as reference motion" picks this very one.
    const Segment next = segs[static_cast<size_t>(k + 1)];
    tl_->showFrames(Role::Reference, next.start, next.end);
    menu.reset(tl_->contextMenuAt(at(Role::Reference, (next.start + next.end) / 2)));
    QSignalSpy picked(tl_, &AlignedTimeline::referenceSegmentPicked);
    menuAction(menu.get(), "pickReference")->trigger();
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.first().at(0).toInt(), k + 1);
    QCOMPARE(w_->comparePanel()->referenceSegment(), std::optional<Segment>(next));
    // The target's segments are not reference motions.
    tl_->showFrames(Role::Target, a.target.start, a.target.end);
    menu.reset(tl_->contextMenuAt(at(Role::Target, (a.target.start + a.target.end) / 2)));
    QVERIFY(menu && menuAction(menu.get(), "renameSegment"));
    QVERIFY(!menuAction(menu.get(), "pickReference"));
    QVERIFY(w_->selectReferenceSegment("C-10"));
  }

  void notesShowAsPinsAndInTheStatusBar() {
    auto* doc = w_->document();
    tl_->showFrames(Role::Reference, 0, 360);  // frames before 1105 have no segment
    const QPoint empty = at(Role::Reference, 200);
    QCOMPARE(tl_->hitTest(empty).kind, Hit::Track);
    std::unique_ptr<QMenu> menu(tl_->contextMenuAt(empty));
    QVERIFY(menu);
    // Nothing to rename or delete there: a note, or proposing the track's segments.
    QVERIFY(!menuAction(menu.get(), "renameSegment") && !menuAction(menu.get(), "editNote"));
    QVERIFY(menuAction(menu.get(), "addNote") && menuAction(menu.get(), "cutAutomatically"));
    answer_ = "Hold the frame";
    menuAction(menu.get(), "addNote")->trigger();
    QCOMPARE(doc->notes(Role::Reference).size(), size_t{1});
    QCOMPARE(doc->notes(Role::Reference)[0].frame, 200);

    const QPoint pin = tl_->notePin(Role::Reference, 0);
    QCOMPARE(pin.x(), tl_->xOfFrame(Role::Reference, 200));
    QCOMPARE(tl_->hitTest(pin).kind, Hit::Note);
    QVERIFY(tl_->toolTipAt(pin).contains("Hold the frame"));
    QVERIFY(!tl_->toolTipAt(empty).contains("Hold the frame"));
    // Hover: the frame, counted from 0 as in the segment files, and its time.
    QVERIFY2(tl_->toolTipAt(empty).contains("frame 200 (2.50 s)"),
             qPrintable(tl_->toolTipAt(empty)));

    // The status bar shows it while the cursor is within two frames of it.
    c_->setStep(c_->stepOfFrame(Role::Reference, 202));
    QVERIFY(w_->statusBar()->currentMessage().contains("Hold the frame"));
    c_->setStep(c_->stepOfFrame(Role::Reference, 210));
    QVERIFY(!w_->statusBar()->currentMessage().contains("Hold the frame"));

    menu.reset(tl_->contextMenuAt(pin));
    QVERIFY(menu && menuAction(menu.get(), "editNote") && menuAction(menu.get(), "deleteNote"));
    answer_ = "Hold it";
    menuAction(menu.get(), "editNote")->trigger();
    QCOMPARE(doc->notes(Role::Reference)[0].text, std::string("Hold it"));
    menuAction(menu.get(), "deleteNote")->trigger();
    QVERIFY(doc->notes(Role::Reference).empty());
    QVERIFY(tl_->hitTest(pin).kind != Hit::Note);
    doc->undoStack()->undo();
    QCOMPARE(tl_->hitTest(pin).kind, Hit::Note);
  }

  void edgeDragChangesTheRangeInOneUndoStep() {
    auto* doc = w_->document();
    const auto& a = alignment();
    const int k = segmentIndex(Role::Reference, "C-10", a.reference.start);
    QVERIFY(k >= 0);
    const Segment old = doc->segments(Role::Reference)[static_cast<size_t>(k)];
    tl_->showFrames(Role::Reference, old.start, old.end);
    // The end edge: between the last frame and the next.
    const int x = (tl_->xOfFrame(Role::Reference, old.end) +
                   tl_->xOfFrame(Role::Reference, old.end + 1) + 1) /
                  2;
    const QPoint edge(x, tl_->trackRect(Role::Reference).top() + 22);
    const Hit h = tl_->hitTest(edge);
    QCOMPARE(h.kind, Hit::SegmentEnd);
    QCOMPARE(h.index, k);
    const int steps = doc->undoStack()->index();
    const int dx =
        tl_->xOfFrame(Role::Reference, old.end + 12) - tl_->xOfFrame(Role::Reference, old.end);
    QTest::mousePress(tl_, Qt::LeftButton, {}, edge);
    QTest::mouseMove(tl_, edge + QPoint(dx / 2, 0));
    QTest::mouseMove(tl_, edge + QPoint(dx, 0));
    QCOMPARE(doc->undoStack()->index(), steps);  // nothing applied until release
    QTest::mouseRelease(tl_, Qt::LeftButton, {}, edge + QPoint(dx, 0));
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    const int moved = segmentIndex(Role::Reference, "C-10", old.start);
    QCOMPARE(doc->segments(Role::Reference)[static_cast<size_t>(moved)].end, old.end + 12);
    doc->undoStack()->undo();
    QCOMPARE(doc->segments(Role::Reference)[static_cast<size_t>(k)], old);
    // A click on the edge, without a drag, edits nothing and moves the cursor.
    QTest::mouseClick(tl_, Qt::LeftButton, {}, edge);
    QCOMPARE(doc->undoStack()->index(), steps);
    QCOMPARE(c_->frame(Role::Reference), tl_->frameAtX(Role::Reference, edge.x()));
    // At the whole-take view the short blocks have no handles: they scrub.
    tl_->showAll();
    const auto& segs = doc->segments(Role::Reference);
    auto width = [&](size_t i) {
      return tl_->xOfFrame(Role::Reference, segs[i].end + 1) -
             tl_->xOfFrame(Role::Reference, segs[i].start);
    };
    size_t narrow = 0;  // a block under 16 px (no handles) between such blocks
    for (size_t i = 1; i + 1 < segs.size() && !narrow; ++i)
      if (width(i - 1) < 16 && width(i) < 16 && width(i) >= 8 && width(i + 1) < 16) narrow = i;
    QVERIFY(narrow > 0);
    // 3 px inside its start: within reach of an edge, were there handles.
    const Hit mid = tl_->hitTest(at(Role::Reference, segs[narrow].start) + QPoint(3, 0));
    QCOMPARE(mid.kind, Hit::Segment);
    QCOMPARE(mid.index, static_cast<int>(narrow));
    QVERIFY(w_->selectReferenceSegment("C-10"));
  }

  void wheelZoomsAboutThePointerAndScrolls() {
    tl_->showAll();
    const double full = tl_->visibleEnd() - tl_->visibleStart();
    const QPoint p = at(Role::Reference, 2000);
    auto wheel = [this, p](int delta, Qt::KeyboardModifiers mods) {
      QWheelEvent e(QPointF(p), QPointF(tl_->mapToGlobal(p)), QPoint(), QPoint(0, delta),
                    Qt::NoButton, mods, Qt::NoScrollPhase, false);
      QApplication::sendEvent(tl_, &e);
      return e.isAccepted();
    };
    const qint64 under = tl_->frameAtX(Role::Reference, p.x());
    QVERIFY(std::abs(under - 2000) <= 8);
    QVERIFY(!wheel(120, Qt::NoModifier));  // not zoomed: the wheel is not ours
    QVERIFY(wheel(3 * 120, Qt::ControlModifier));
    const double span = tl_->visibleEnd() - tl_->visibleStart();
    QVERIFY(span < 0.6 * full);
    QVERIFY(std::abs(tl_->frameAtX(Role::Reference, p.x()) - under) <= 1);  // stays put
    const double start = tl_->visibleStart();
    QVERIFY(wheel(-120, Qt::NoModifier));  // zoomed: scrolls on
    QVERIFY(tl_->visibleStart() > start);
    QCOMPARE(tl_->visibleEnd() - tl_->visibleStart(), span);
    QVERIFY(wheel(-20 * 120, Qt::ControlModifier));
    QCOMPARE(tl_->visibleEnd() - tl_->visibleStart(), full);  // out no further than all
  }

  void loopWrapsPlayback() {
    const qint64 n = static_cast<qint64>(alignment().path.size());
    const qint64 first = c_->stepOfPathIndex(0);
    const qint64 from = c_->stepAtPlayTime(c_->pairEndTime() - 0.2);
    QVERIFY(from > first + 40);
    QCOMPARE(w_->playSpeed(), 1.0);
    w_->loopAction()->setChecked(true);
    c_->setStep(from);
    w_->togglePlay();
    QTest::qWait(700);  // 0.2 s to the pair's end, then back to its start
    const qint64 looped = c_->step();
    w_->togglePlay();
    qInfo("looped from step %lld to %lld (pair %lld..%lld)", static_cast<long long>(from),
          static_cast<long long>(looped), static_cast<long long>(first),
          static_cast<long long>(first + n - 1));
    QVERIFY(looped >= first && looped < from);
    QCOMPARE(c_->phaseAt(looped), AlignedCursor::Phase::Aligned);

    // Without the loop the same playback runs on past the pair.
    w_->loopAction()->setChecked(false);
    c_->setStep(from);
    w_->togglePlay();
    QTest::qWait(700);
    w_->togglePlay();
    QCOMPARE(c_->phase(), AlignedCursor::Phase::After);
  }
};

MD_UI_TEST_MAIN(TestTimeline)
#include "test_timeline.moc"
