// Matching in the main window with the demo takes: bones drawn, the match
// runs on a worker (the UI thread keeps ticking), the cursor follows the
// warping path, differences are listed, and Cancel stops a long match fast.
#include "widgets/MainWindow.h"

#include "Theme.h"
#include "UiTestSupport.h"
#include "analysis/PreparedTake.h"
#include "io/ReadTake.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "widgets/ComparePanel.h"
#include "widgets/TimelineSlider.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>

using md::ui::AlignedCursor;
using md::ui::MainWindow;
using md::ui::MatchRunner;
using md::ui::Role;
using md::ui::TakeLoader;
using Mirror = md::analysis::MatchSettings::Mirror;

using md::test::LatencyProbe;

class TestMatch : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  QStringList reported_;

  bool match() {
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    w_->startMatch();
    return done.wait(120000) && done.first().at(0).toBool();
  }

 private slots:
  void initTestCase() {
    w_ = std::make_unique<MainWindow>();
    w_->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    w_->resize(1280, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    QVERIFY2(md::test::loadDemoTakes(*w_), qPrintable(reported_.join('\n')));
  }

  void loadsPreparedTakesWithSegmentsAndBones() {
    const auto ref = w_->document()->prepared(Role::Reference);
    const auto tgt = w_->document()->prepared(Role::Target);
    QVERIFY(ref && tgt);
    QVERIFY(!ref->model.links.empty());
    QCOMPARE(ref->segments.size(), size_t{21});  // 15.csv, found beside the take
    QCOMPARE(tgt->segments.size(), size_t{14});
    QVERIFY(w_->matchAction()->isEnabled());
    // The combo lists "Whole takes" then every reference segment.
    QCOMPARE(w_->comparePanel()->segmentCombo()->count(), 22);

    auto* v = w_->sceneView();
    w_->cursor()->setStep(1200);
    QVERIFY(v->boneCount(Role::Reference) > 20);
    QVERIFY(v->boneCount(Role::Target) > 20);
    QVERIFY(v->boneCount(Role::Reference) <= static_cast<int>(ref->model.links.size()));
    // Bones only (markers hidden by a tiny scale would be another test): the
    // pixels of both colours cover much more than the markers alone.
    v->resetCamera();
    const QImage img = v->grabFramebuffer();
    const int blue = md::test::countHue(img, md::ui::dancerColor(Role::Reference));
    const int orange = md::test::countHue(img, md::ui::dancerColor(Role::Target));
    qInfo("bones %d + %d, pixels blue %d orange %d", v->boneCount(Role::Reference),
          v->boneCount(Role::Target), blue, orange);
    QVERIFY(blue > 1000 && orange > 1000);
    v->setBones(Role::Reference, {});
    QCOMPARE(v->boneCount(Role::Reference), 0);
    const int blueNoBones =
        md::test::countHue(v->grabFramebuffer(), md::ui::dancerColor(Role::Reference));
    QVERIFY2(blueNoBones < blue * 0.8, "the bones add no pixels");
    v->setBones(Role::Reference, ref->model.links);
  }

  void matchesTheReferenceSegmentOnAWorker() {
    QVERIFY(w_->selectReferenceSegment("C-10"));
    w_->comparePanel()->setMirror(Mirror::Either);
    LatencyProbe probe;
    QVERIFY(match());
    const auto m = w_->lastMatch();
    QVERIFY(m);
    qInfo("C-10 matched %s %lld..%lld cost %.1f%s in %.0f ms, UI max gap %lld ms (%d ticks)",
          m->alignment.target.label.c_str(), static_cast<long long>(m->alignment.target.start),
          static_cast<long long>(m->alignment.target.end), m->alignment.normalized,
          m->mirrored ? " mirrored" : "", m->elapsed_ms, static_cast<long long>(probe.maxGap),
          probe.ticks);
    QCOMPARE(m->alignment.reference.start, 3032);  // the first C-10
    QCOMPARE(m->alignment.reference.end, 3178);
    QCOMPARE(m->ranking.size(), size_t{14});  // every target segment ranked
    QVERIFY(std::is_sorted(m->ranking.begin(), m->ranking.end(),
                           [](const auto& a, const auto& b) { return a.cost < b.cost; }));
    QCOMPARE(m->ranking.front().segment, m->alignment.target);
    QCOMPARE(m->ranking.front().cost, m->alignment.normalized);
    QCOMPARE(w_->comparePanel()->rankingTable()->rowCount(), 14);
    QVERIFY(w_->cursor()->isAligned());
    QCOMPARE(w_->cursor()->pathIndex(), 0);
  }

  void cursorFollowsThePath() {
    const auto m = w_->lastMatch();
    QVERIFY(m);
    const auto& a = m->alignment;
    const auto& path = a.path;
    QVERIFY(path.size() > 100);
    // The slider marks the aligned pair.
    QCOMPARE(w_->timeline()->alignedFirst(), w_->cursor()->stepOfPathIndex(0));
    QCOMPARE(w_->timeline()->alignedLast(),
             w_->cursor()->stepOfPathIndex(static_cast<qint64>(path.size()) - 1));
    for (size_t p : {size_t{0}, path.size() / 3, path.size() / 2, path.size() - 1}) {
      w_->slider()->setValue(static_cast<int>(w_->cursor()->stepOfPathIndex(p)));
      QCOMPARE(w_->cursor()->pathIndex(), static_cast<qint64>(p));
      QCOMPARE(w_->sceneView()->displayedFrame(Role::Reference), a.reference.start + path[p].first);
      QCOMPARE(w_->sceneView()->displayedFrame(Role::Target), a.target.start + path[p].second);
    }
    // Before the pair each take shows its own time, ending at the pair's start.
    const qint64 first = w_->cursor()->stepOfPathIndex(0);
    w_->slider()->setValue(static_cast<int>(first - 80));  // one second before
    QCOMPARE(w_->cursor()->phase(), AlignedCursor::Phase::Before);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Reference), a.reference.start - 80);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Target), a.target.start - 80);
    const qint64 last = w_->cursor()->stepOfPathIndex(static_cast<qint64>(path.size()) - 1);
    w_->slider()->setValue(static_cast<int>(last + 40));
    QCOMPARE(w_->cursor()->phase(), AlignedCursor::Phase::After);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Reference), a.reference.end + 40);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Target), a.target.end + 40);
    QVERIFY2(w_->frameStatus().startsWith("After the aligned pair"), qPrintable(w_->frameStatus()));
  }

  void playFollowsTheReferencesRealTime() {
    const auto m = w_->lastMatch();
    const auto& a = m->alignment;
    w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(0));
    w_->speedCombo()->setCurrentIndex(w_->speedCombo()->findData(2.0));
    QCOMPARE(w_->playSpeed(), 2.0);
    QElapsedTimer clock;
    clock.start();
    w_->togglePlay();
    QTest::qWait(500);  // 0.5 s at 2x = 1 s of the reference: 80 frames at 80 Hz
    w_->togglePlay();
    // The clock, not the timer, sets the position: compare with the real time
    // that passed (a loaded machine may stretch the wait).
    const double expected = clock.nsecsElapsed() * 1e-9 * 2.0 * 80.0;
    const qint64 moved = w_->sceneView()->displayedFrame(Role::Reference) - a.reference.start;
    qInfo("reference advanced %lld frames at 2x, %.0f expected from the clock",
          static_cast<long long>(moved), expected);
    QVERIFY(moved >= 0.6 * expected - 5 && moved <= expected + 3);
    // Still on the path: both frames are a path point's.
    const qint64 p = w_->cursor()->pathIndex();
    QVERIFY(p >= 0);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Target),
             a.target.start + a.path[static_cast<size_t>(p)].second);
    w_->speedCombo()->setCurrentIndex(w_->speedCombo()->findData(1.0));
  }

  void listsTheMostDifferentMarkers() {
    const auto m = w_->lastMatch();
    const size_t p = m->alignment.path.size() / 2;
    w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(static_cast<qint64>(p)));
    const auto* t = w_->comparePanel()->differenceTable();
    QCOMPARE(t->rowCount(), 5);
    const auto top = m->differences.top(p, 5);
    QCOMPARE(top.size(), size_t{5});
    for (int r = 0; r < 5; ++r) {
      QCOMPARE(t->item(r, 1)->text(),
               QString::fromStdString(m->differences.names[static_cast<size_t>(top[r].marker)]));
      if (r > 0) QVERIFY(top[r].mm <= top[r - 1].mm);
    }
    qInfo("most different at path point %zu: %s %.0f mm", p, qPrintable(t->item(0, 1)->text()),
          top[0].mm);
    QVERIFY(top[0].mm > 0 && top[0].mm < 3000);
    // The novice's markers wear the difference colours now, not orange alone.
    w_->sceneView()->resetCamera();
    const QImage img = w_->sceneView()->grabFramebuffer();
    const QColor hot = md::ui::differenceColor(m->differences.scale_mm, m->differences.scale_mm);
    QVERIFY(md::test::countHue(img, hot, {}, 20) > 50);
    // Outside the pair: no list.
    w_->cursor()->setStep(0);
    QCOMPARE(t->rowCount(), 0);
  }

  void clickingARankedMotionAlignsWithIt() {
    const auto before = w_->lastMatch();
    QVERIFY(before && !before->wholeTakes());
    const auto second = before->ranking[1];
    auto* table = w_->comparePanel()->rankingTable();
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    const QRect cell = table->visualItemRect(table->item(1, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QVERIFY(done.wait(60000));
    const auto m = w_->lastMatch();
    QCOMPARE(m->alignment.target, second.segment);
    QCOMPARE(m->mirrored, second.mirrored);
    QVERIFY(qAbs(m->alignment.normalized - second.cost) < 1e-6 * second.cost);
    QCOMPARE(m->ranking.size(), before->ranking.size());  // the full ranking stays
    QCOMPARE(table->rowCount(), static_cast<int>(before->ranking.size()));
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Target),
             m->alignment.target.start + m->alignment.path.front().second);
    QVERIFY(table->item(1, 0)->font().bold());
  }

  void matchRanksTheTargetSegmentsAsEdited() {
    auto* doc = w_->document();
    const auto original = doc->segments(Role::Target);
    QCOMPARE(original.size(), size_t{14});
    // The coach deletes all but two target motions and renames one: Match
    // ranks exactly what the timeline shows, not the file read at load.
    QVERIFY(doc->replaceSegments(Role::Target, {original[3], original[9]}, "keep two"));
    QVERIFY(doc->renameSegment(Role::Target, 1, "mine"));
    QVERIFY(w_->selectReferenceSegment("C-10"));
    QVERIFY(match());
    const auto m = w_->lastMatch();
    QVERIFY(m && !m->searched());
    QCOMPARE(m->ranking.size(), size_t{2});
    QStringList labels;
    for (const auto& r : m->ranking) labels << QString::fromStdString(r.segment.label);
    QVERIFY2(labels.contains("mine"), qPrintable(labels.join(',')));
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    QCOMPARE(doc->segments(Role::Target).size(), size_t{14});
  }

  void targetWithoutSegmentsIsSearched() {
    auto* doc = w_->document();
    QVERIFY(doc->replaceSegments(Role::Target, {}, "no segments"));
    QVERIFY(w_->selectReferenceSegment("C-10"));
    w_->comparePanel()->setCriterion(md::features::Criterion::Distance);
    w_->comparePanel()->setMarkers(1);
    w_->comparePanel()->setMirror(Mirror::On);
    QVERIFY(match());
    const auto m = w_->lastMatch();
    QVERIFY(m && m->searched());
    QCOMPARE(m->ranking.size(), size_t{md::ui::kSearchCount});
    QCOMPARE(m->ranking.front().segment.label, std::string("found 1"));
    // ll_qq_02_2.csv (not used here) has her C-10 at 2364..2520.
    const auto& t = m->alignment.target;
    QVERIFY2(t.start <= 2520 && 2364 <= t.end,
             qPrintable(QString("%1..%2").arg(t.start).arg(t.end)));
    QVERIFY(m->mirrored);
    QVERIFY(w_->cursor()->isAligned());
    QVERIFY(w_->statusBar()->currentMessage().contains("searched"));
    doc->undoStack()->undo();
    QCOMPARE(doc->segments(Role::Target).size(), size_t{14});
    // Back to the engine's defaults for the tests after this one.
    const md::analysis::MatchSettings defaults;
    w_->comparePanel()->setCriterion(defaults.criterion.criterion);
    w_->comparePanel()->setMarkers(defaults.criterion.markers);
    w_->comparePanel()->setMirror(defaults.mirror);
  }

  void uiStaysResponsiveDuringAWholeTakeMatch() {
    w_->comparePanel()->segmentCombo()->setCurrentIndex(0);  // whole takes
    w_->setWholeTakeBand(10.0);
    // Let the repaints still queued from the last test (a 3D frame costs tens
    // of ms under llvmpipe) happen before measuring.
    QTest::qWait(400);
    LatencyProbe probe;
    // "While matching" ends when the result reaches the GUI thread; drawing
    // it afterwards is a render like any other (llvmpipe, on the GUI thread).
    qint64 matchMs = 0, matchGap = 0;
    int matchTicks = 0;
    auto stopProbe = connect(w_->matcher(), &MatchRunner::finished, this, [&] {
      matchMs = probe.clock.elapsed();
      matchGap = std::max(probe.maxGap, matchMs - probe.last);
      matchTicks = probe.ticks;
    });
    QVERIFY(match());
    disconnect(stopProbe);
    const auto m = w_->lastMatch();
    QVERIFY(m->wholeTakes());
    // The machine may be shared (these run on 2 cores other builds also use):
    // the GUI thread's own latency with nothing to do, over as long, is the
    // floor the match is measured against.
    qint64 idleGap = 0;
    {
      LatencyProbe idle;
      QTest::qWait(static_cast<int>(std::min<qint64>(matchMs, 4000)));
      idleGap = idle.maxGap;
    }
    qInfo(
        "whole takes aligned in %.0f ms, path %zu points; UI max gap %lld ms over %d ticks "
        "; idle GUI thread afterwards: max gap %lld ms",
        m->elapsed_ms, m->alignment.path.size(), static_cast<long long>(matchGap), matchTicks,
        static_cast<long long>(idleGap));
    QVERIFY(matchTicks > 5);
    // < 100 ms; on an overloaded machine, no worse than idle plus 150 ms.
    const qint64 limit = std::max<qint64>(100, idleGap + 150);
    QVERIFY2(matchGap < limit, "the UI thread stalled while matching");
    QCOMPARE(m->alignment.path.front(), (md::match::PathPoint{0, 0}));
  }

  void cancelStopsALongMatchQuickly() {
    // Long takes (the demo take five times over, 25,640 frames) aligned whole
    // without a band: hundreds of millions of cells, seconds of work.
    MainWindow w([](const std::filesystem::path& p) {
      md::Take t = md::io::readTake(p);
      md::Take longer = t;
      const int64_t n = t.frameCount();
      longer.resize(5 * n, t.markerCount());
      for (int k = 0; k < 5; ++k) {
        longer.positions.middleRows(k * n, n) = t.positions;
        longer.valid.middleRows(k * n, n) = t.valid;
      }
      return longer;
    });
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy idle(w.loader(), &TakeLoader::idle);
    w.openTake(Role::Reference, md::test::demoPath("15.c3d"), QStringLiteral("/none.csv"));
    w.openTake(Role::Target, md::test::demoPath("ll_qq_02_2.c3d"), QStringLiteral("/none.csv"));
    QVERIFY(w.loader()->pending() == 0 || idle.wait(120000));
    QVERIFY(w.document()->hasBoth());
    w.session()->setReferenceMotion(std::nullopt);
    w.setWholeTakeBand(0.0);  // the full matrix
    QSignalSpy cancelled(w.matcher(), &MatchRunner::cancelled);
    QSignalSpy done(&w, &MainWindow::matchDone);
    w.startMatch();
    QVERIFY(w.matcher()->isRunning());
    QTest::qWait(700);  // well into the work
    QVERIFY2(w.matcher()->isRunning(), "the match ended before it could be cancelled");
    QVERIFY(w.comparePanel()->cancelButton()->isEnabled());
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(w.comparePanel()->cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(cancelled.count() == 1, 5000);
    const qint64 ms = t.elapsed();
    // The worker itself stops at core's next poll of the flag.
    QTRY_VERIFY_WITH_TIMEOUT(w.matcher()->activeWorkers() == 0, 5000);
    const qint64 workerMs = t.elapsed();
    qInfo("cancelled %lld ms after pressing Cancel; the worker thread returned after %lld ms",
          static_cast<long long>(ms), static_cast<long long>(workerMs));
    QVERIFY2(ms < 200, "cancelling took too long");
    QVERIFY2(workerMs < 2000, "the cancelled worker kept computing");
    QCOMPARE(done.count(), 1);
    QCOMPARE(done.first().at(0).toBool(), false);
    QVERIFY(!w.matcher()->isRunning());
    QVERIFY(w.matchAction()->isEnabled());
    QCOMPARE(w.comparePanel()->findChild<QLabel*>(QStringLiteral("matchStatus"))->text(),
             QStringLiteral("Match cancelled."));
  }

  void noMarkerSetStillOpensInAFrameMadeFromTheTake() {
    // Twelve markers named M0..M11: no set, no pelvis. The take still opens
    // and can be compared, in a body frame made from the take (docs/body.md),
    // and the coach is told so.
    MainWindow w([](const std::filesystem::path& p) {
      return *md::test::syntheticTake(p.filename().string(), 200, 12, 80.0, 0.0);
    });
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy loaded(w.loader(), &TakeLoader::loaded);
    QSignalSpy idle(w.loader(), &TakeLoader::idle);
    w.openTake(Role::Reference, "/x/synthetic");
    QVERIFY(idle.wait(60000));
    QCOMPARE(loaded.count(), 1);
    const QString note = loaded.first().at(2).toString();
    QVERIFY2(note.contains("body frame made from the take"), qPrintable(note));
    QVERIFY(w.document()->hasModel(Role::Reference));
    QVERIFY(w.document()->prepared(Role::Reference)->take_frame);
    QVERIFY2(w.statusBar()->currentMessage().contains("body frame made from the take"),
             qPrintable(w.statusBar()->currentMessage()));
    w.cursor()->setStep(5);
    QVERIFY(w.sceneView()->visibleMarkerCount(Role::Reference) > 0);
    QCOMPARE(w.sceneView()->boneCount(Role::Reference), 0);  // nothing says which markers join
    // With the same cloud as the target, Match compares the two.
    w.openTake(Role::Target, "/x/synthetic2");
    QVERIFY(idle.wait(60000));
    QVERIFY(w.matchAction()->isEnabled());
    // Such a body has no joints: an angle match is refused, and the panel
    // keeps saying why (not the "choose the motion, then Match" hint).
    auto* combo = w.comparePanel()->findChild<QComboBox*>(QStringLiteral("criterionCombo"));
    combo->setCurrentIndex(combo->findText(QStringLiteral("angle")));
    QCOMPARE(w.session()->settings().criterion.criterion, md::features::Criterion::Angle);
    QSignalSpy done(&w, &MainWindow::matchDone);
    w.startMatch();
    QVERIFY(done.count() == 1 || done.wait(60000));
    QCOMPARE(done.first().at(0).toBool(), false);
    QVERIFY(!w.lastMatch());
    const QString said =
        w.comparePanel()->findChild<QLabel*>(QStringLiteral("matchStatus"))->text();
    QVERIFY2(said.startsWith(QStringLiteral("Could not match: criterion angle: the takes have no "
                                            "joint angle in common")),
             qPrintable(said));
    QVERIFY(w.matchAction()->isEnabled());
  }

  void cleanupTestCase() { w_.reset(); }
};

MD_UI_TEST_MAIN(TestMatch)
#include "test_match.moc"
