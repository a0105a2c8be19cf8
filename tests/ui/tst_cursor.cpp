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
#include "tst_cursor.moc"
