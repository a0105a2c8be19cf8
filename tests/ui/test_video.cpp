// The video panels and the video export: a panel shows the video frame at
// take frame / take rate + offset, decoded off the GUI thread (newest
// request wins), says "no video at this time" outside the video and names a
// bad file; the export writes the aligned part of the demo as an MJPG AVI
// with one frame per 1/25 s of the reference's time, atomically, and can be
// cancelled; `motiondiff --export-video` does the same unattended.
#include "analysis/PreparedTake.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "startup/CommandLine.h"
#include "view/SceneView.h"
#include "widgets/ComparePanel.h"
#include "widgets/MainWindow.h"
#include "widgets/VideoExport.h"
#include "widgets/VideoPanel.h"

#include "Theme.h"
#include "UiTestSupport.h"

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>

using md::ui::MainWindow;
using md::ui::Role;
using md::ui::VideoExporter;
using md::ui::VideoPanel;

namespace {

constexpr int kVideoFrames = 50;
constexpr double kVideoFps = 25.0;

// Frame i is a flat grey of level 20 + 4 i: MJPG keeps a flat image within a
// level or two, so the level tells the frame.
int greyOf(qint64 frame) { return 20 + 4 * static_cast<int>(frame); }
qint64 frameOfGrey(int level) { return std::lround((level - 20) / 4.0); }

bool writeTestVideo(const QString& path) {
  cv::VideoWriter w(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kVideoFps,
                    cv::Size(64, 48), true);
  if (!w.isOpened()) return false;
  for (int i = 0; i < kVideoFrames; ++i)
    w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(greyOf(i))));
  return true;
}

int frameCount(const QString& path) {
  cv::VideoCapture cap(path.toStdString());
  return cap.isOpened() ? static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)) : -1;
}

}  // namespace

class TestVideo : public QObject {
  Q_OBJECT

  QTemporaryDir tmp_;
  QString video_;

  // A take of 400 frames at 100 Hz (4 s) in the reference role.
  static md::ui::PreparedPtr take() {
    auto p = std::make_shared<md::analysis::PreparedTake>();
    p->take = *md::test::syntheticTake("expert", 400, 5, 100.0, 0.0);
    return p;
  }

  // Moves the cursor to take frame `frame` and waits for the panel's picture:
  // true when it shows video frame `expected` (told by its grey level).
  static bool showsFrame(VideoPanel& panel, md::ui::AlignedCursor& cursor, qint64 frame,
                         qint64 expected) {
    cursor.setStep(frame);
    if (cursor.frame(Role::Reference) != frame || panel.wantedFrame() != expected) return false;
    if (!QTest::qWaitFor([&] { return panel.shownFrame() == expected; }, 5000)) return false;
    const QImage img = panel.shownImage();
    return !img.isNull() &&
           frameOfGrey(qGray(img.pixel(img.width() / 2, img.height() / 2))) == expected;
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    video_ = tmp_.filePath("grey.avi");
    QVERIFY(writeTestVideo(video_));
    QCOMPARE(frameCount(video_), kVideoFrames);
  }

  void panelShowsTheFrameAtTheTakesTime() {
    md::ui::TakeDocument doc;
    md::ui::AlignedCursor cursor;
    doc.setTake(Role::Reference, take());
    cursor.setTake(Role::Reference, 400, 100.0);
    VideoPanel panel(Role::Reference, &doc, &cursor);
    panel.resize(400, 300);
    panel.show();
    QSignalSpy opened(&panel, &VideoPanel::videoOpened);
    panel.openVideo(video_);
    QVERIFY(opened.wait(5000));
    QVERIFY(panel.statusText().contains(QStringLiteral("grey.avi")));
    QVERIFY(panel.statusText().contains(QStringLiteral("25 fps")));

    // Take frame 100 at 100 Hz is 1.00 s: video frame 25 at 25 fps.
    QVERIFY(showsFrame(panel, cursor, 100, 25));
    QVERIFY(showsFrame(panel, cursor, 104, 26));  // forward by one: a plain read
    QVERIFY(showsFrame(panel, cursor, 12, 3));    // back: a seek
    // The offset shifts the video clock: 0.12 s + 0.5 s = 0.62 s -> frame 15.
    panel.offsetBox()->setValue(0.5);
    QCOMPARE(panel.offset(), 0.5);
    QCOMPARE(panel.offsetBox()->minimum(), -600.0);
    QCOMPARE(panel.offsetBox()->maximum(), 600.0);
    QCOMPARE(panel.offsetBox()->singleStep(), 0.01);
    QVERIFY(showsFrame(panel, cursor, 12, 15));
    // Outside the video: before its start and past its end.
    panel.setOffset(-0.5);
    cursor.setStep(20);  // 0.2 s - 0.5 s < 0
    QCOMPARE(panel.wantedFrame(), -1);
    QCOMPARE(panel.messageText(), QStringLiteral("No video at this time"));
    QCOMPARE(panel.shownFrame(), -1);
    panel.setOffset(0.0);
    cursor.setStep(250);  // 2.5 s, the video lasts 2 s
    QCOMPARE(panel.wantedFrame(), -1);
    QCOMPARE(panel.messageText(), QStringLiteral("No video at this time"));
    QVERIFY(showsFrame(panel, cursor, 196, 49));  // its last frame
  }

  void scrubbingShowsTheNewestPosition() {
    md::ui::TakeDocument doc;
    md::ui::AlignedCursor cursor;
    doc.setTake(Role::Reference, take());
    cursor.setTake(Role::Reference, 400, 100.0);
    VideoPanel panel(Role::Reference, &doc, &cursor);
    QSignalSpy opened(&panel, &VideoPanel::videoOpened);
    panel.openVideo(video_);
    QVERIFY(opened.wait(5000));
    QSignalSpy shown(&panel, &VideoPanel::frameShown);
    // 150 moves in one go, as a fast scrub: the GUI thread never waits,
    // and the decoder skips what was overtaken.
    QElapsedTimer clock;
    clock.start();
    for (qint64 f = 0; f < 150; ++f) cursor.setStep(190 - f);
    const qint64 posting_ms = clock.elapsed();
    QTRY_COMPARE_WITH_TIMEOUT(panel.shownFrame(), qint64{10}, 5000);  // 0.41 s -> frame 10
    QTest::qWait(100);
    qInfo("150 cursor moves posted in %lld ms; %lld frames decoded and shown",
          static_cast<long long>(posting_ms), static_cast<long long>(shown.count()));
    QVERIFY(shown.count() < 150);
    QCOMPARE(frameOfGrey(qGray(panel.shownImage().pixel(32, 24))), 10);
    QVERIFY2(posting_ms < 500, "moving the cursor waited for the decoder");
  }

  void badFilesAreNamedInTheError() {
    md::ui::TakeDocument doc;
    md::ui::AlignedCursor cursor;
    VideoPanel panel(Role::Target, &doc, &cursor);
    QSignalSpy failed(&panel, &VideoPanel::videoFailed);
    const QString broken = tmp_.filePath("broken.avi");
    {
      QFile f(broken);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(QByteArray("RIFF\x10\0\0\0AVI LIST this is not a video at all", 40));
      f.write(QByteArray(4096, '\x5a'));
    }
    panel.openVideo(broken);
    QVERIFY(failed.wait(10000));
    QVERIFY2(failed.first().at(0).toString().contains(QStringLiteral("broken.avi")),
             qPrintable(failed.first().at(0).toString()));
    QVERIFY(panel.statusText().contains(QStringLiteral("broken.avi")));
    QVERIFY(!panel.hasVideo());
    panel.openVideo(tmp_.filePath("missing.avi"));
    QVERIFY(failed.wait(5000));
    QVERIFY(panel.statusText().contains(QStringLiteral("missing.avi")));
    QVERIFY(panel.statusText().contains(QStringLiteral("no such file")));
    // A good file after a bad one works.
    QSignalSpy opened(&panel, &VideoPanel::videoOpened);
    panel.openVideo(video_);
    QVERIFY(opened.wait(5000));
    QVERIFY(panel.hasVideo());
  }

  void parsesExportVideo() {
    const auto p =
        md::ui::parseCommandLine({"motiondiff", "--demo", "--export-video", "out.avi", "--quit"});
    QCOMPARE(p.action, md::ui::ParsedCommandLine::Action::Run);
    QCOMPARE(p.options.exportVideo, QStringLiteral("out.avi"));
    QVERIFY(p.options.quit);
    QCOMPARE(md::ui::parseCommandLine({"motiondiff", "--export-video"}).action,
             md::ui::ParsedCommandLine::Action::Error);
    const auto views =
        md::ui::parseCommandLine({"motiondiff", "--layout", "Ghost", "--camera", "top"});
    QCOMPARE(views.options.layout, QStringLiteral("ghost"));
    QCOMPARE(views.options.camera, QStringLiteral("top"));
    QCOMPARE(md::ui::parseCommandLine({"motiondiff", "--layout", "stacked"}).action,
             md::ui::ParsedCommandLine::Action::Error);
    QCOMPARE(md::ui::parseCommandLine({"motiondiff", "--camera", "under"}).action,
             md::ui::ParsedCommandLine::Action::Error);
  }

  void exportsTheAlignedDemo() {
    MainWindow w;
    QStringList reported;
    w.setErrorReporter([&reported](const QString&, const QString& text) { reported << text; });
    w.resize(1100, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* exporter = w.videoExporter();
    QString error;
    QVERIFY(!exporter->start(tmp_.filePath("none.avi"), 25.0, nullptr, &error));
    QVERIFY2(error.contains(QStringLiteral("no take")), qPrintable(error));

    QVERIFY2(md::test::loadDemoTakes(w), qPrintable(reported.join('\n')));
    QVERIFY(w.findChild<QAction*>(QStringLiteral("exportVideoAction"))->isEnabled());
    // Opening a video shows its dock, following the cursor like the 3D view.
    QVERIFY(!w.videoDock(Role::Reference)->isVisible());
    QSignalSpy opened(w.videoPanel(Role::Reference), &VideoPanel::videoOpened);
    w.videoPanel(Role::Reference)->openVideo(video_);
    QVERIFY(opened.wait(5000));
    QVERIFY(w.videoDock(Role::Reference)->isVisible());
    QVERIFY(w.findChild<QAction*>(QStringLiteral("videoPanelsAction"))->isChecked());
    w.cursor()->setStep(80);  // 1.0 s at the demo's 80 Hz: video frame 25
    QCOMPARE(w.videoPanel(Role::Reference)->wantedFrame(), qint64{25});
    QVERIFY(QTest::qWaitFor([&] { return w.videoPanel(Role::Reference)->shownFrame() == 25; }));
    QVERIFY(w.selectReferenceSegment(QStringLiteral("C-10")));
    // The demo's novice dances the expert's figures mirrored.
    w.comparePanel()->setMirror(md::analysis::MatchSettings::Mirror::On);
    QSignalSpy done(&w, &MainWindow::matchDone);
    w.startMatch();
    QVERIFY(done.wait(120000) && done.first().at(0).toBool());
    QVERIFY(w.lastMatch()->mirrored);
    // A mirrored match mirrors the novice's display.
    QVERIFY(w.findChild<QAction*>(QStringLiteral("mirrorTargetAction"))->isChecked());
    QVERIFY(w.sceneView()->isMirrored(Role::Target));

    const auto* cursor = w.cursor();
    const auto plan = VideoExporter::plan(*cursor, 25.0);
    const auto& a = w.lastMatch()->alignment;
    const double seconds = static_cast<double>(a.reference.end - a.reference.start) /
                           w.document()->take(Role::Reference)->rate_hz;
    QCOMPARE(plan.firstStep, cursor->stepOfPathIndex(0));
    QCOMPARE(plan.frames, static_cast<int>(std::floor(seconds * 25.0 + 1e-9)) + 1);
    const qint64 before = cursor->step();

    // Cancel: no file, no temporary left.
    QSignalSpy finished(exporter, &VideoExporter::finished);
    const QString cancelled = tmp_.filePath("cancelled.avi");
    QVERIFY(exporter->start(cancelled, 25.0, &w, &error));
    QVERIFY(exporter->isRunning());
    QTest::qWait(50);
    exporter->cancel();
    QCOMPARE(finished.count(), 1);
    QVERIFY(!finished.first().at(0).toBool());
    QVERIFY(exporter->wasCancelled());
    QVERIFY(!QFile::exists(cancelled));
    QCOMPARE(cursor->step(), before);

    const QString out = tmp_.filePath("demo.avi");
    QSignalSpy progress(exporter, &VideoExporter::progress);
    QVERIFY(exporter->start(out, 25.0, &w, &error));
    QVERIFY(!QFile::exists(out));  // only the temporary while it runs
    QVERIFY(finished.wait(120000));
    QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
    qInfo("%s", qPrintable(finished.last().at(1).toString()));
    QCOMPARE(progress.count(), plan.frames);
    QCOMPARE(cursor->step(), before);  // put back
    QVERIFY(QFile::exists(out));
    QCOMPARE(frameCount(out), plan.frames);
    cv::VideoCapture cap(out.toStdString());
    // The view's framebuffer, cut to even sizes.
    const QSize size = w.sceneView()->size() * w.sceneView()->devicePixelRatioF();
    QCOMPARE(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), size.width() & ~1);
    QCOMPARE(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT)), size.height() & ~1);
    QCOMPARE(cap.get(cv::CAP_PROP_FPS), 25.0);
    // Both dancers are in the written frames.
    cv::Mat frame;
    QVERIFY(cap.read(frame));
    const QImage img(frame.data, frame.cols, frame.rows, static_cast<qsizetype>(frame.step),
                     QImage::Format_BGR888);
    QVERIFY(md::test::countHue(img, md::ui::dancerColor(Role::Reference)) > 200);
    // Only the finished video is left in the folder.
    const QStringList left = QDir(tmp_.path()).entryList(QDir::Files | QDir::Hidden);
    for (const QString& f : left)
      QVERIFY2(!f.startsWith(QLatin1Char('.')), qPrintable(QStringLiteral("left over: ") + f));
  }

  void commandLineExportsAndQuits() {
    const QString out = tmp_.filePath("cli.avi");
    QProcess p;
    p.start(QStringLiteral(MD_GUI),
            {"--demo", "--size", "900x600", "--export-video", out, "--quit"});
    QVERIFY(p.waitForFinished(240000));
    const QString stdoutText = QString::fromUtf8(p.readAllStandardOutput());
    const QString stderrText = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(p.exitCode() == 0, qPrintable(stderrText));
    QVERIFY2(stdoutText.contains(QStringLiteral("wrote")), qPrintable(stdoutText));
    const int frames = frameCount(out);
    QVERIFY(frames > 10);
    QVERIFY2(stdoutText.contains(QStringLiteral("wrote %1 frames").arg(frames)),
             qPrintable(stdoutText));
    // A folder that does not exist: refused with its own exit code.
    QProcess bad;
    bad.start(QStringLiteral(MD_GUI), {"--demo", "--no-match", "--export-video",
                                       tmp_.filePath("no/such/dir/x.avi"), "--quit"});
    QVERIFY(bad.waitForFinished(240000));
    QCOMPARE(bad.exitCode(), 4);
    QVERIFY(QString::fromUtf8(bad.readAllStandardError()).contains(QStringLiteral("x.avi")));
  }
};

MD_UI_TEST_MAIN(TestVideo)
#include "test_video.moc"
