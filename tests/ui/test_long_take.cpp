// A long session (issue 16): two takes of MOTIONDIFF_LONG_MINUTES minutes
// (default 30) at 200 Hz with 41 markers, made from the demo takes resampled
// and repeated, open on the loader's worker, draw, play, scrub and start a
// whole-take match with the default band on a worker that Cancel stops; the
// GUI thread never blocks for long and the process stays under 2 GB.
// The figures are printed (docs/performance.md quotes them).
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "io/ReadTake.h"
#include "model/AlignedCursor.h"
#include "model/Playback.h"
#include "model/Session.h"
#include "model/TakeDocument.h"
#include "signal/Resample.h"
#include "widgets/AlignedTimeline.h"
#include "widgets/ComparePanel.h"
#include "widgets/TimelineSlider.h"

#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTimer>

#include <algorithm>
#include <fstream>
#include <random>
#include <string>

using md::ui::MainWindow;
using md::ui::MatchRunner;
using md::ui::Role;
using md::ui::TakeLoader;

namespace {

int minutes() {
  const QByteArray m = qgetenv("MOTIONDIFF_LONG_MINUTES");
  bool ok = false;
  const int v = m.toInt(&ok);
  return ok && v > 0 ? v : 30;
}

// A real take at 200 Hz, repeated to `minutes` (what a long session looks like
// to the program: the same markers, gaps and noise, many times over).
md::Take longTake(const std::filesystem::path& p, int length) {
  const md::Take one = md::signal::resample(md::io::readTake(p), 200.0);
  md::Take t = one;
  const int64_t frames = static_cast<int64_t>(length) * 60 * 200, n = one.frameCount();
  t.resize(frames, one.markerCount());
  for (int64_t f = 0; f < frames; f += n) {
    const int64_t k = std::min(n, frames - f);
    t.positions.middleRows(f, k) = one.positions.topRows(k);
    t.valid.middleRows(f, k) = one.valid.topRows(k);
  }
  t.events.clear();
  return t;
}

// What the coach feels with one pair of takes of a given length.
struct Feel {
  qint64 open_ms = 0, open_block = 0;  // opening both; the GUI thread's longest block
  double fps = 0, worst_paint = 0;     // 3 s of playing
  qint64 play_block = 0;
  double scrub_mean = 0;  // a jump anywhere until the 3D view has drawn it
  qint64 scrub_worst = 0, timeline_ms = 0;
  double resident_mb = 0;
};

// Opens the pair (takes of `length` minutes) in `w`, plays and scrubs.
Feel feel(MainWindow& w, int length) {
  Feel f;
  QSignalSpy idle(w.loader(), &TakeLoader::idle);
  {
    md::test::LatencyProbe probe;
    w.openTake(Role::Reference, md::test::demoPath("15.c3d"), QStringLiteral("/none.csv"));
    w.openTake(Role::Target, md::test::demoPath("ll_qq_02_2.c3d"), QStringLiteral("/none.csv"));
    if (!(w.loader()->pending() == 0 || idle.wait(300000)) || !w.document()->hasBoth()) return f;
    f.open_ms = probe.clock.elapsed();
    QTest::qWait(300);  // the first frames drawn with both
    f.open_block = probe.block();
  }
  f.resident_mb = md::test::statusMB("VmRSS");
  auto* view = w.sceneView();
  {
    int rendered = 0;
    auto c = QObject::connect(view, &md::ui::SceneView::frameRendered, [&] {
      ++rendered;
      f.worst_paint = std::max(f.worst_paint, view->lastTiming().paint_ms);
    });
    md::test::LatencyProbe probe;
    w.playback()->play();
    QTest::qWait(3000);
    w.playback()->stop();
    QObject::disconnect(c);
    f.fps = rendered / 3.0;
    f.play_block = probe.block();
  }
  std::mt19937 rng(7);
  std::uniform_int_distribution<qint64> pick(0, w.cursor()->stepCount() - 1);
  qint64 total = 0;
  for (int i = 0; i < 20; ++i) {
    QSignalSpy drawn(view, &md::ui::SceneView::frameRendered);
    QElapsedTimer t;
    t.start();
    w.cursor()->setStep(pick(rng));
    drawn.wait(2000);
    f.scrub_worst = std::max(f.scrub_worst, t.elapsed());
    total += t.elapsed();
  }
  f.scrub_mean = total / 20.0;
  QElapsedTimer t;
  t.start();
  w.alignedTimeline()->repaint();
  f.timeline_ms = t.elapsed();
  qInfo(
      "%d-minute takes (%lld frames x %d markers): opened in %lld ms, GUI thread's longest "
      "block %lld ms; playing %.1f frames/s, worst paint %.1f ms, longest block %lld ms; "
      "scrub %.1f ms mean, %lld ms worst; timeline repaint %lld ms; resident %.0f MB, "
      "peak so far %.0f MB",
      length, static_cast<long long>(w.cursor()->stepCount()),
      static_cast<int>(w.document()->prepared(Role::Reference)->take.markerCount()),
      static_cast<long long>(f.open_ms), static_cast<long long>(f.open_block), f.fps, f.worst_paint,
      static_cast<long long>(f.play_block), f.scrub_mean, static_cast<long long>(f.scrub_worst),
      static_cast<long long>(f.timeline_ms), f.resident_mb, md::test::statusMB("VmHWM"));
  return f;
}

int gLength = 1;  // the reader's length in minutes (set before each pair opens)

md::Take takeOfLength(const std::filesystem::path& p) { return longTake(p, gLength); }

}  // namespace

class TestLongTake : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;

 private slots:
  void initTestCase() {
    if (!QFileInfo::exists(md::test::demoPath("15.c3d"))) QSKIP("the demo takes are absent");
  }

  void asSmoothAsADemoLengthTake() {
    // The same pair at the demo's length (1 minute) and long, each in its own
    // window, one after the other: the long one must feel the same. Measured
    // against the short one, so a loaded machine slows both alike.
    Feel shortFeel, longFeel;
    for (const int length : {1, minutes()}) {
      gLength = length;
      auto w = std::make_unique<MainWindow>(&takeOfLength);
      w->setErrorReporter([](const QString& title, const QString& text) {
        qWarning("%s: %s", qPrintable(title), qPrintable(text));
      });
      w->resize(1600, 1000);
      w->show();
      QVERIFY(QTest::qWaitForWindowExposed(w.get()));
      QTest::qWait(300);
      const Feel f = feel(*w, length);
      QVERIFY2(f.open_ms > 0, "the takes did not open");
      (length == 1 ? shortFeel : longFeel) = f;
      if (length == minutes()) w_ = std::move(w);  // kept for the match below
    }
    QCOMPARE(w_->cursor()->stepCount(), static_cast<qint64>(minutes()) * 60 * 200);
    // The takes are 30 times longer: work on the GUI thread that grows with the
    // take shows as many times the short figure (17 s of blocked repaints before
    // the worker pool was separated); twice plus a slack absorbs a shared machine.
    auto close = [](double longer, double shorter, double slack) {
      return longer <= 2.0 * shorter + slack;
    };
    QVERIFY2(close(longFeel.open_block, shortFeel.open_block, 100),
             "the GUI thread blocks longer while long takes open");
    QVERIFY2(longFeel.fps >= 0.5 * shortFeel.fps, "long takes play at fewer frames per second");
    QVERIFY2(close(longFeel.play_block, shortFeel.play_block, 100),
             "the GUI thread blocks longer while long takes play");
    QVERIFY2(close(longFeel.scrub_mean, shortFeel.scrub_mean, 50),
             "scrubbing long takes is slower");
    QVERIFY2(close(longFeel.timeline_ms, shortFeel.timeline_ms, 30),
             "the timeline repaint grows with the take");
  }

  void wholeTakeMatchRunsOnAWorkerAndCancels() {
    // The default band (the session's whole-take band); a 30-minute pair is
    // tens of billions of cells: minutes of work (bench_align measures it),
    // so the test checks progress, the GUI thread and Cancel.
    QVERIFY(w_);
    w_->session()->setReferenceMotion(std::nullopt);
    qint64 idleBlock = 0;
    {
      md::test::LatencyProbe idle;
      QTest::qWait(1000);
      idleBlock = idle.block();
    }
    QSignalSpy progress(w_->matcher(), &MatchRunner::progress);
    QSignalSpy cancelled(w_->matcher(), &MatchRunner::cancelled);
    md::test::LatencyProbe probe;
    w_->startMatch();
    QVERIFY(w_->matcher()->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() > 0, 20000);
    QTest::qWait(1000);
    const bool stillRunning = w_->matcher()->isRunning();
    QElapsedTimer t;
    t.start();
    if (stillRunning) QTest::mouseClick(w_->comparePanel()->cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(w_->matcher()->activeWorkers() == 0, 10000);
    const qint64 stopMs = t.elapsed();
    qInfo(
        "whole-take match: %lld progress reports; cancelled, the worker returned after %lld "
        "ms; GUI thread's longest block %lld ms; process peak %.0f MB",
        static_cast<long long>(progress.count()), static_cast<long long>(stopMs),
        static_cast<long long>(probe.block()), md::test::statusMB("VmHWM"));
    if (stillRunning) QCOMPARE(cancelled.count(), 1);
    // The worker stops at its next poll: between stages, and every few DTW
    // rows; the longest stage without a poll is one take's features
    // (about a second for 30 minutes on an idle 2-core machine).
    QVERIFY2(stopMs < 5000, "the cancelled worker kept computing");
    QVERIFY2(probe.block() < std::max<qint64>(150, 2 * idleBlock + 150),
             "the GUI thread blocked while matching");
    QVERIFY(w_->matchAction()->isEnabled());
  }

  void memoryStaysUnderTwoGigabytes() {
    const double peak = md::test::statusMB("VmHWM");
    qInfo("process peak resident set %.0f MB", peak);
    QVERIFY2(peak < 2048, "a long session needs more than 2 GB");
  }

  void cleanupTestCase() { w_.reset(); }
};

MD_UI_TEST_MAIN(TestLongTake)
#include "test_long_take.moc"
