// MainWindow with the real reader and the demo takes: loading on a worker,
// slider -> cursor -> view, both dancers drawn, and the error path.
#include "widgets/MainWindow.h"

#include "Theme.h"
#include "UiTestSupport.h"
#include "io/Take.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "widgets/ComparePanel.h"
#include "widgets/TakeLegend.h"

#include <QFile>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QThread>
#include <QTimer>
#include <QToolBar>

using md::ui::MainWindow;
using md::ui::Role;
using md::ui::TakeLoader;

namespace {

struct Reported {
  QString title;
  QString text;
};

QString writeGarbage(const QTemporaryDir& dir, const QString& name) {
  const QString path = dir.filePath(name);
  QFile f(path);
  if (f.open(QIODevice::WriteOnly)) f.write("\x01\x50garbage, not a C3D header\xff\xfe", 30);
  return path;
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  std::vector<Reported> reported_;
  QTemporaryDir tmp_;

  // Waits for the loader to go idle after the loads just started.
  static bool waitIdle(MainWindow& w) {
    if (w.loader()->pending() == 0) return true;
    QSignalSpy idle(w.loader(), &TakeLoader::idle);
    return idle.wait(120000);
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    w_ = std::make_unique<MainWindow>();
    w_->setErrorReporter([this](const QString& title, const QString& text) {
      reported_.push_back({title, text});
    });
    w_->resize(1280, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
  }

  void loadsDemoTakesOnAWorker() {
    QSignalSpy loaded(w_->loader(), &TakeLoader::loaded);
    QSignalSpy idle(w_->loader(), &TakeLoader::idle);
    bool onMainThread = true;
    connect(w_->loader(), &TakeLoader::loaded, this,
            [&onMainThread] { onMainThread &= QThread::currentThread() == qApp->thread(); });
    w_->openTake(Role::Reference, md::test::demoPath("15.c3d"));
    w_->openTake(Role::Target, md::test::demoPath("ll_qq_02_2.c3d"));
    QCOMPARE(w_->loader()->pending(), 2);  // returned at once: the reading runs elsewhere
    QVERIFY(idle.wait(120000));
    QVERIFY2(reported_.empty(), reported_.empty() ? "" : qPrintable(reported_.front().text));
    QCOMPARE(loaded.count(), 2);
    QVERIFY(onMainThread);

    const auto ref = w_->document()->take(Role::Reference);
    const auto tgt = w_->document()->take(Role::Target);
    QVERIFY(ref && tgt);
    QCOMPARE(ref->markerCount(), 41);
    QCOMPARE(tgt->markerCount(), 41);
    QCOMPARE(ref->rate_hz, 80.0);
    QCOMPARE(tgt->rate_hz, 80.0);
    QCOMPARE(w_->cursor()->stepCount(), std::max(ref->frameCount(), tgt->frameCount()));
    QCOMPARE(w_->slider()->maximum(), w_->cursor()->stepCount() - 1);
    QVERIFY(w_->windowTitle().contains(QString::fromStdString(ref->name)));
    QVERIFY(w_->windowTitle().contains(QString::fromStdString(tgt->name)));
    QVERIFY(w_->legend()->text(Role::Reference).contains(QString::fromStdString(ref->name)));
    QVERIFY(w_->legend()->text(Role::Target).contains(QString::fromStdString(tgt->name)));
  }

  void sliderDrivesCursorAndView() {
    QVERIFY(w_->document()->hasBoth());
    w_->slider()->setValue(400);
    QCOMPARE(w_->cursor()->step(), 400);
    QCOMPARE(w_->cursor()->frame(Role::Reference), 400);  // both 80 Hz: same frame
    QCOMPARE(w_->cursor()->frame(Role::Target), 400);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Reference), 400);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Target), 400);
    // One numbering for people: from 0, as the segment files and the CLI, with seconds.
    QVERIFY2(w_->legend()->text(Role::Reference).contains("frame 400 (5.00 s) of 0"),
             qPrintable(w_->legend()->text(Role::Reference)));
    QVERIFY2(w_->frameStatus().startsWith("Expert frame 400 of 0"), qPrintable(w_->frameStatus()));
    QVERIFY(w_->frameStatus().contains("novice frame 400 of 0"));

    w_->slider()->triggerAction(QAbstractSlider::SliderSingleStepAdd);
    QCOMPARE(w_->cursor()->step(), 401);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Target), 401);

    // And the other way: the cursor moves the slider.
    w_->cursor()->setStep(1200);
    QCOMPARE(w_->slider()->value(), 1200);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Reference), 1200);
  }

  void viewShowsBothDancers() {
    w_->cursor()->setStep(1200);
    const auto* v = w_->sceneView();
    QVERIFY(v->visibleMarkerCount(Role::Reference) > 20);
    QVERIFY(v->visibleMarkerCount(Role::Target) > 20);
    w_->sceneView()->resetCamera();
    const QImage img = w_->sceneView()->grabFramebuffer();
    const int blue = md::test::countHue(img, md::ui::dancerColor(Role::Reference));
    const int orange = md::test::countHue(img, md::ui::dancerColor(Role::Target));
    qInfo("view %dx%d: reference pixels %d, target pixels %d", img.width(), img.height(), blue,
          orange);
    QVERIFY2(blue > 200, "the expert's markers are not drawn");
    QVERIFY2(orange > 200, "the novice's markers are not drawn");
  }

  void playAdvancesInRealTime() {
    w_->cursor()->setStep(100);
    w_->togglePlay();
    QTest::qWait(500);  // 0.5 s at 80 Hz: about 40 steps, fewer if frames were slow
    w_->togglePlay();
    const qint64 moved = w_->cursor()->step() - 100;
    qInfo("played %lld steps in 0.5 s", static_cast<long long>(moved));
    QVERIFY(moved >= 20 && moved <= 60);
    QCOMPARE(w_->sceneView()->displayedFrame(Role::Reference), w_->cursor()->step());
    const qint64 stopped = w_->cursor()->step();
    QTest::qWait(100);
    QCOMPARE(w_->cursor()->step(), stopped);  // paused
  }

  void mouseDragRotatesTheView() {
    auto* v = w_->sceneView();
    w_->cursor()->setStep(1200);
    v->resetCamera();
    const QImage before = v->grabFramebuffer();
    const QPoint c = v->rect().center();
    auto send = [v](QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
      QMouseEvent e(type, at, v->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(v, &e);
    };
    send(QEvent::MouseButtonPress, c, Qt::LeftButton);
    for (int i = 1; i <= 10; ++i) send(QEvent::MouseMove, c + QPoint(15 * i, 0), Qt::LeftButton);
    send(QEvent::MouseButtonRelease, c + QPoint(150, 0), Qt::NoButton);
    const QImage after = v->grabFramebuffer();
    QVERIFY2(before != after, "dragging did not move the camera");
    v->resetCamera();
    QCOMPARE(v->grabFramebuffer(), before);  // R / View > Reset camera brings it back
  }

  void brokenFileReportsNameAndReason() {
    const QString broken = writeGarbage(tmp_, QStringLiteral("broken.c3d"));
    const auto before = w_->document()->take(Role::Target);
    reported_.clear();
    QSignalSpy failed(w_->loader(), &TakeLoader::failed);
    QSignalSpy windowFailed(w_.get(), &MainWindow::loadFailed);
    w_->openTake(Role::Target, broken);
    QVERIFY(waitIdle(*w_));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(windowFailed.count(), 1);
    QCOMPARE(reported_.size(), size_t{1});
    const QString reason = failed.first().at(2).toString();
    qInfo("reported: %s", qPrintable(reported_.front().text));
    QVERIFY(reason.contains("broken.c3d"));      // ReadError::what() names the file
    QVERIFY(reason.size() > broken.size() + 4);  // ... and says what is wrong
    QVERIFY(reported_.front().text.contains("broken.c3d"));
    QVERIFY(reported_.front().text.contains(reason));
    QVERIFY(reported_.front().title.contains("target"));
    QCOMPARE(w_->document()->take(Role::Target), before);  // the good take stays
  }

  void missingFileReportsError() {
    reported_.clear();
    w_->openTake(Role::Reference, tmp_.filePath("no-such-take.c3d"));
    QVERIFY(waitIdle(*w_));
    QCOMPARE(reported_.size(), size_t{1});
    QVERIFY(reported_.front().text.contains("no-such-take.c3d"));
    QVERIFY(w_->document()->has(Role::Reference));
  }

  void defaultReporterShowsAMessageBox() {
    MainWindow w;  // no reporter installed: the real QMessageBox
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString broken = writeGarbage(tmp_, QStringLiteral("garbage-take.c3d"));
    QString boxText;
    // The box is modal: inspect and close it from a timer inside its loop.
    QTimer poll;
    connect(&poll, &QTimer::timeout, this, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        boxText = box->text();
        box->accept();
      }
    });
    poll.start(50);
    w.openTake(Role::Reference, broken);
    QTRY_VERIFY_WITH_TIMEOUT(!boxText.isEmpty(), 60000);
    QVERIFY(boxText.contains("garbage-take.c3d"));
    QVERIFY(!w.document()->has(Role::Reference));
  }

  void screenshotOfTheWholeWindow() {
    w_->cursor()->setStep(1200);
    const QString path = tmp_.filePath("window.png");
    QString error;
    QVERIFY2(w_->saveScreenshot(path, &error), qPrintable(error));
    QVERIFY(QFileInfo(path).size() > 10000);
    QImage png(path);
    QVERIFY(!png.isNull());
    QCOMPARE(png.size(), w_->size() * w_->devicePixelRatioF());
    const QRect view(w_->sceneView()->mapTo(w_.get(), QPoint(0, 0)), w_->sceneView()->size());
    QVERIFY(md::test::countHue(png, md::ui::dancerColor(Role::Reference), view) > 200);
    QVERIFY(md::test::countHue(png, md::ui::dancerColor(Role::Target), view) > 200);
  }

  void comparisonPanelFitsTheDefaultWindow() {
    // At the default 1280 x 800 the comparison panel is not cut off: its
    // scroll area scrolls up and down only, so the dock must be as wide as
    // the panel's minimum (the Cancel button and the tables' last columns).
    QCOMPARE(w_->size(), QSize(1280, 800));
    auto* panel = w_->findChild<md::ui::ComparePanel*>();
    QVERIFY(panel);
    // The panel's Cancel button lies inside what its scroll area shows.
    QWidget* shown = panel->parentWidget();  // the scroll area's viewport
    auto* cancel = panel->findChild<QWidget*>(QStringLiteral("cancelButton"));
    QVERIFY(shown && cancel);
    QVERIFY2(
        panel->width() <= shown->width(),
        qPrintable(
            QStringLiteral("panel %1 px wide, shown %2").arg(panel->width()).arg(shown->width())));
    QVERIFY(shown->rect().contains(QRect(cancel->mapTo(shown, QPoint(0, 0)), cancel->size())));
    QVERIFY(w_->sceneView()->width() >= 640);  // the 3D view keeps most of the window
    // Fits: no sideways scroll bar. A panel grown wider later (longer labels)
    // gets one, so none of it is out of reach.
    auto* area = qobject_cast<QScrollArea*>(shown->parentWidget());
    QVERIFY(area);
    QVERIFY(!area->horizontalScrollBar()->isVisible());
    const int was = panel->minimumWidth();
    panel->setMinimumWidth(shown->width() + 200);
    QTRY_VERIFY(area->horizontalScrollBar()->isVisible());
    panel->setMinimumWidth(was);
    QTRY_VERIFY(!area->horizontalScrollBar()->isVisible());
  }

  void injectedReaderWithDifferentRates() {
    // Same loader path, a stand-in reader: a 100 Hz expert and a 50 Hz novice.
    MainWindow w([](const std::filesystem::path& p) {
      return p.filename() == "a" ? *md::test::syntheticTake("a", 1000, 41, 100.0, -500)
                                 : *md::test::syntheticTake("b", 500, 41, 50.0, 500);
    });
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openTake(Role::Reference, "/x/a");
    w.openTake(Role::Target, "/x/b");
    QVERIFY(waitIdle(w));
    QCOMPARE(w.cursor()->stepRate(), 100.0);
    w.slider()->setValue(300);  // 3 s
    QCOMPARE(w.sceneView()->displayedFrame(Role::Reference), 300);
    QCOMPARE(w.sceneView()->displayedFrame(Role::Target), 150);
  }

  void toolbarOpensBothTakes() {
    auto* bar = w_->findChild<QToolBar*>(QStringLiteral("analysisToolBar"));
    QVERIFY(bar);
    const auto actions = bar->actions();
    QVERIFY(actions.size() >= 3);
    QCOMPARE(actions[0]->objectName(), QStringLiteral("openReferenceAction"));
    QCOMPARE(actions[1]->objectName(), QStringLiteral("openTargetAction"));
    // The same actions as File > Open reference / Open target (one shortcut each).
    QCOMPARE(actions[0]->shortcut(), QKeySequence(QKeySequence::Open));
    auto* file = w_->findChild<QMenu*>(QStringLiteral("fileMenu"));
    QVERIFY(file && file->actions().contains(actions[0]) && file->actions().contains(actions[1]));
  }

  void cleanupTestCase() { w_.reset(); }
};

MD_UI_TEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
