// AlignedCursor: the shared playback position and its time mapping.
#include "model/AlignedCursor.h"

#include "UiTestSupport.h"

#include <QSignalSpy>

using md::ui::AlignedCursor;
using md::ui::Role;

class TestCursor : public QObject {
  Q_OBJECT

 private slots:
  void emptyHasNoFrames() {
    AlignedCursor c;
    QCOMPARE(c.stepCount(), 0);
    QCOMPARE(c.frame(Role::Reference), -1);
    QCOMPARE(c.frame(Role::Target), -1);
    c.setStep(10);
    QCOMPARE(c.step(), 0);
  }

  void sameRateFollowsOneToOne() {
    AlignedCursor c;
    c.setTake(Role::Reference, 500, 80.0);
    c.setTake(Role::Target, 300, 80.0);
    QCOMPARE(c.stepCount(), 500);  // the longer take sets the timeline
    QCOMPARE(c.stepRate(), 80.0);
    QSignalSpy frames(&c, &AlignedCursor::framesChanged);
    c.setStep(123);
    QCOMPARE(frames.count(), 1);
    QCOMPARE(frames.first().at(0).toLongLong(), 123);
    QCOMPARE(frames.first().at(1).toLongLong(), 123);
    QCOMPARE(c.time_s(), 123.0 / 80.0);
    c.setStep(400);  // past the shorter take: it holds its last frame
    QCOMPARE(c.frame(Role::Reference), 400);
    QCOMPARE(c.frame(Role::Target), 299);
  }

  void differentRatesMapByTime() {
    AlignedCursor c;
    c.setTake(Role::Reference, 1000, 100.0);  // 9.99 s
    c.setTake(Role::Target, 250, 25.0);       // 9.96 s
    QCOMPARE(c.stepRate(), 100.0);            // the finer rate: no frame skipped
    QCOMPARE(c.stepCount(), 1000);
    c.setStep(400);  // 4.00 s
    QCOMPARE(c.frame(Role::Reference), 400);
    QCOMPARE(c.frame(Role::Target), 100);
    c.setStep(404);  // 4.04 s -> target frame 101
    QCOMPARE(c.frame(Role::Target), 101);
    c.setStep(5000);  // clamped to the end
    QCOMPARE(c.step(), 999);
    QCOMPARE(c.frame(Role::Target), 249);
  }

  void keepsTimeWhenSecondTakeArrives() {
    AlignedCursor c;
    c.setTake(Role::Reference, 800, 50.0);
    c.setStep(100);  // 2 s
    QSignalSpy timeline(&c, &AlignedCursor::timelineChanged);
    c.setTake(Role::Target, 1000, 100.0);
    QCOMPARE(timeline.count(), 1);
    QCOMPARE(c.stepRate(), 100.0);
    QCOMPARE(c.step(), 200);  // still 2 s
    QCOMPARE(c.frame(Role::Reference), 100);
    QCOMPARE(c.frame(Role::Target), 200);
  }

  void removingATake() {
    AlignedCursor c;
    c.setTake(Role::Reference, 100, 80.0);
    c.setTake(Role::Target, 50, 80.0);
    c.setTake(Role::Reference, 0, 0.0);
    QCOMPARE(c.frame(Role::Reference), -1);
    QCOMPARE(c.stepCount(), 50);
  }

  void followsTheWarpingPath() {
    AlignedCursor c;
    c.setTake(Role::Reference, 1000, 100.0);
    c.setTake(Role::Target, 800, 100.0);
    // Reference 300.., target 500..; the target waits at i = 1 (two points).
    AlignedCursor::Path path{{0, 0}, {1, 1}, {1, 2}, {2, 3}, {3, 3}, {4, 4}};
    QSignalSpy aligned(&c, &AlignedCursor::alignmentChanged);
    c.setAlignment(300, 500, path);
    QCOMPARE(aligned.count(), 1);
    QVERIFY(c.isAligned());
    // Before: the longer lead-in (500 frames of the target) at 100 Hz.
    QCOMPARE(c.stepOfPathIndex(0), 500);
    QCOMPARE(c.step(), 500);  // a match shows the pair's start
    QCOMPARE(c.pathIndex(), 0);
    for (qint64 p = 0; p < static_cast<qint64>(path.size()); ++p) {
      c.setStep(c.stepOfPathIndex(p));
      QCOMPARE(c.phase(), AlignedCursor::Phase::Aligned);
      QCOMPARE(c.frame(Role::Reference), 300 + path[p].first);
      QCOMPARE(c.frame(Role::Target), 500 + path[p].second);
    }
    // Before the pair each take runs its own time into its start.
    c.setStep(c.stepOfPathIndex(0) - 100);
    QCOMPARE(c.phase(), AlignedCursor::Phase::Before);
    QCOMPARE(c.frame(Role::Reference), 200);
    QCOMPARE(c.frame(Role::Target), 400);
    c.setStep(0);
    QCOMPARE(c.frame(Role::Reference), 0);  // held at its first frame
    QCOMPARE(c.frame(Role::Target), 0);
    // After: on from each take's end of the pair (304, 504).
    const qint64 last = c.stepOfPathIndex(5);
    c.setStep(last + 10);
    QCOMPARE(c.phase(), AlignedCursor::Phase::After);
    QCOMPARE(c.frame(Role::Reference), 314);
    QCOMPARE(c.frame(Role::Target), 514);
    QCOMPARE(c.stepCount(), last + 1 + 695);  // the reference's tail: 999 - 304
    c.setStep(c.stepCount() - 1);
    QCOMPARE(c.frame(Role::Reference), 999);
    QCOMPARE(c.frame(Role::Target), 799);
  }

  void playTimeIsTheReferencesTimeAlongThePath() {
    AlignedCursor c;
    c.setTake(Role::Reference, 100, 50.0);
    c.setTake(Role::Target, 100, 50.0);
    AlignedCursor::Path path{{0, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 4}, {3, 5}};
    c.setAlignment(10, 10, path);
    const qint64 s0 = c.stepOfPathIndex(0);
    QCOMPARE(c.playTime(s0), 10 / 50.0);
    // One reference frame = 1/50 s, shared by the three points at i = 1.
    QCOMPARE(c.playTime(s0 + 4) - c.playTime(s0), 2 / 50.0);
    QVERIFY(c.playTime(s0 + 2) > c.playTime(s0 + 1));
    QVERIFY(c.playTime(s0 + 3) < c.playTime(s0 + 4));
    for (qint64 s = 0; s + 1 < c.stepCount(); ++s) QVERIFY(c.playTime(s + 1) > c.playTime(s));
    // Playing one reference frame on from the start reaches i = 1.
    QCOMPARE(c.stepAtPlayTime(c.playTime(s0) + 1 / 50.0), s0 + 1);
    QCOMPARE(c.stepAtPlayTime(c.playTime(s0) + 2.5 / 50.0), s0 + 4);
    QCOMPARE(c.stepAtPlayTime(-1.0), 0);
    QCOMPARE(c.stepAtPlayTime(1e9), c.stepCount() - 1);
  }

  void newTakeDropsTheAlignment() {
    AlignedCursor c;
    c.setTake(Role::Reference, 100, 50.0);
    c.setTake(Role::Target, 100, 50.0);
    c.setAlignment(0, 0, {{0, 0}, {1, 1}});
    QSignalSpy aligned(&c, &AlignedCursor::alignmentChanged);
    c.setTake(Role::Target, 120, 50.0);
    QCOMPARE(aligned.count(), 1);
    QVERIFY(!c.isAligned());
    QCOMPARE(c.phase(), AlignedCursor::Phase::Unaligned);
    QCOMPARE(c.stepCount(), 120);
  }

  void stepOfFrameWithoutAlignment() {
    AlignedCursor c;
    QCOMPARE(c.stepOfFrame(Role::Reference, 10), 0);  // no take
    c.setTake(Role::Reference, 1000, 100.0);
    c.setTake(Role::Target, 250, 25.0);
    // Each take's own time: target frame 101 is 4.04 s, step 404.
    QCOMPARE(c.stepOfFrame(Role::Target, 101), 404);
    QCOMPARE(c.stepOfFrame(Role::Reference, 404), 404);
    for (qint64 f : {0, 1, 57, 249})
      QCOMPARE(c.frameAt(Role::Target, c.stepOfFrame(Role::Target, f)), f);
    QCOMPARE(c.stepOfFrame(Role::Target, 5000), c.stepOfFrame(Role::Target, 249));  // clamped
    QCOMPARE(c.stepOfFrame(Role::Target, -3), 0);
  }

  void stepOfFrameFollowsThePathInverse() {
    AlignedCursor c;
    c.setTake(Role::Reference, 1000, 100.0);
    c.setTake(Role::Target, 800, 50.0);
    // Reference 300..304, target 200..204. Reference frame 301 has two
    // points (1 and 2), target frame 203 two (3 and 4).
    AlignedCursor::Path path{{0, 0}, {1, 1}, {1, 2}, {2, 3}, {3, 3}, {4, 4}};
    c.setAlignment(300, 200, path);
    QCOMPARE(c.stepOfFrame(Role::Reference, 301), c.stepOfPathIndex(1));  // the first of the two
    QCOMPARE(c.stepOfFrame(Role::Target, 203), c.stepOfPathIndex(3));
    QCOMPARE(c.stepOfFrame(Role::Reference, 304), c.stepOfPathIndex(5));
    // Every frame of the pair lands on its first point, with the other
    // take's frame of that point.
    for (qint64 p = 0; p < 6; ++p) {
      qint64 first = p;
      while (first > 0 && path[first - 1].second == path[p].second) --first;
      const qint64 s = c.stepOfFrame(Role::Target, 200 + path[p].second);
      QCOMPARE(s, c.stepOfPathIndex(first));
      QCOMPARE(c.frameAt(Role::Target, s), 200 + path[p].second);
      QCOMPARE(c.frameAt(Role::Reference, s), 300 + path[first].first);
    }
    // Outside the pair each take's own time, on both sides, both rates.
    for (qint64 f : {0, 1, 150, 299, 305, 306, 700, 999}) {
      const qint64 s = c.stepOfFrame(Role::Reference, f);
      QVERIFY(c.phaseAt(s) != AlignedCursor::Phase::Aligned);
      QCOMPARE(c.frameAt(Role::Reference, s), f);
    }
    for (qint64 f : {0, 100, 199, 205, 500, 799}) {
      const qint64 s = c.stepOfFrame(Role::Target, f);
      QVERIFY(c.phaseAt(s) != AlignedCursor::Phase::Aligned);
      QCOMPARE(c.frameAt(Role::Target, s), f);
    }
    QCOMPARE(c.stepOfFrame(Role::Target, 199), c.stepOfPathIndex(0) - 2);  // 1/50 s = 2 steps
    QCOMPARE(c.stepOfFrame(Role::Reference, 305), c.stepOfPathIndex(5) + 1);
  }

  void loopWrapsPlayTimeIntoThePair() {
    AlignedCursor c;
    c.setTake(Role::Reference, 100, 50.0);
    c.setTake(Role::Target, 100, 50.0);
    QVERIFY(!c.loopsFrom(0.0));  // no pair, no loop
    QCOMPARE(c.loopedPlayTime(0.0, 5.0), 5.0);
    c.setAlignment(10, 20, {{0, 0}, {1, 1}, {2, 1}, {3, 2}});
    const double t0 = c.playTime(c.stepOfPathIndex(0));
    const double t1 = c.pairEndTime();
    QCOMPARE(t1, c.playTime(c.stepOfPathIndex(3) + 1));  // where the unlooped timeline goes on
    QVERIFY(t1 > t0);
    QVERIFY(c.loopsFrom(0.0));
    QVERIFY(!c.loopsFrom(t1 + 0.01));  // started after the pair: plays on
    QCOMPARE(c.loopedPlayTime(t1 + 0.01, t1 + 1.0), t1 + 1.0);
    // Until the end as played, then back to the start, over and over.
    QCOMPARE(c.loopedPlayTime(0.0, t0 - 0.05), t0 - 0.05);
    QCOMPARE(c.loopedPlayTime(0.0, t1 - 0.001), t1 - 0.001);
    QCOMPARE(c.loopedPlayTime(0.0, t1), t0);
    const double span = t1 - t0;
    QVERIFY(std::abs(c.loopedPlayTime(0.0, t1 + 0.3 * span) - (t0 + 0.3 * span)) < 1e-9);
    QVERIFY(std::abs(c.loopedPlayTime(t0, t1 + 7.5 * span) - (t0 + 0.5 * span)) < 1e-9);
    QCOMPARE(c.stepAtPlayTime(c.loopedPlayTime(0.0, t1 + 1e-6)), c.stepOfPathIndex(0));
  }

  void noSignalWhenUnchanged() {
    AlignedCursor c;
    c.setTake(Role::Reference, 100, 80.0);
    c.setStep(5);
    QSignalSpy step(&c, &AlignedCursor::stepChanged);
    c.setStep(5);
    QCOMPARE(step.count(), 0);
  }
};

MD_UI_TEST_MAIN(TestCursor)
#include "test_cursor.moc"
