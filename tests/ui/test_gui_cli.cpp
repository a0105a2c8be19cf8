// The `motiondiff` binary's command line: --demo --screenshot --quit writes
// a PNG showing both dancers, refused files give exit code 2 and a message,
// and the binary loads no Qt5.
#include "startup/CommandLine.h"

#include "Theme.h"
#include "UiTestSupport.h"

#include <QFile>
#include <QProcess>

using md::ui::parseCommandLine;
using md::ui::ParsedCommandLine;
using md::ui::Role;

namespace {

struct Run {
  int code = -1;
  QString out;
  QString err;
};

Run runGui(const QStringList& args, int timeout_ms = 180000) {
  QProcess p;
  p.start(QStringLiteral(MD_GUI), args);
  Run r;
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("timed out");
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

}  // namespace

class TestGuiCli : public QObject {
  Q_OBJECT

  QTemporaryDir tmp_;

 private slots:
  void parsesFilesAndOptions() {
    auto p = parseCommandLine({"motiondiff", "a.c3d", "b.c3d", "--screenshot", "s.png", "--quit",
                               "--frame", "12", "--size", "1024x640"});
    QCOMPARE(p.action, ParsedCommandLine::Action::Run);
    QCOMPARE(p.options.reference, QString("a.c3d"));
    QCOMPARE(p.options.target, QString("b.c3d"));
    QCOMPARE(p.options.screenshot, QString("s.png"));
    QVERIFY(p.options.quit);
    QCOMPARE(p.options.frame, 12);
    QCOMPARE(p.options.size, QSize(1024, 640));
  }

  void parsesSegmentOptions() {
    auto p = parseCommandLine({"motiondiff", "a.c3d", "b.c3d", "--reference-segments", "a.csv",
                               "--target-segments", "b.csv", "--segment", "C-1", "--mirror", "on"});
    QCOMPARE(p.action, ParsedCommandLine::Action::Run);
    QCOMPARE(p.options.referenceSegments, QString("a.csv"));
    QCOMPARE(p.options.targetSegments, QString("b.csv"));
    QCOMPARE(p.options.segment, QString("C-1"));
    QCOMPARE(p.options.mirror, QString("on"));
    QVERIFY(p.options.match);
    QVERIFY(!parseCommandLine({"motiondiff", "--no-match"}).options.match);
    QCOMPARE(parseCommandLine({"motiondiff", "--mirror", "sideways"}).action,
             ParsedCommandLine::Action::Error);
    // A word option refused names the words it takes; accepted, lower-cased.
    const std::pair<const char*, const char*> bad[] = {
        {"--mirror", "--mirror wants off, on or either"},
        {"--layout", "--layout wants side, overlay or ghost"},
        {"--camera", "--camera wants front, side, top or follow"}};
    for (const auto& [opt, text] : bad) {
      const auto r = parseCommandLine({"motiondiff", opt, "nonsense"});
      QCOMPARE(r.action, ParsedCommandLine::Action::Error);
      QVERIFY2(r.message.startsWith(text), qPrintable(r.message.left(80)));
    }
    // --bvh-unit: a unit or millimetres per unit; 0 (not given) keeps the engine's.
    QCOMPARE(parseCommandLine({"motiondiff", "--bvh-unit", "in"}).options.bvhUnitMm, 25.4);
    QCOMPARE(parseCommandLine({"motiondiff", "--bvh-unit", "56.44"}).options.bvhUnitMm, 56.44);
    QCOMPARE(parseCommandLine({"motiondiff"}).options.bvhUnitMm, 0.0);
    QCOMPARE(parseCommandLine({"motiondiff", "s.motiondiff", "--bvh-unit", "in"}).action,
             ParsedCommandLine::Action::Error);  // a project keeps its own unit
    const auto unit = parseCommandLine({"motiondiff", "--bvh-unit", "yards"});
    QCOMPARE(unit.action, ParsedCommandLine::Action::Error);
    QVERIFY2(unit.message.startsWith("--bvh-unit: unknown length unit 'yards'"),
             qPrintable(unit.message.left(80)));
    const auto ok = parseCommandLine({"motiondiff", "--layout", "Ghost", "--camera", "TOP"});
    QCOMPARE(ok.action, ParsedCommandLine::Action::Run);
    QCOMPARE(ok.options.layout, QString("ghost"));
    QCOMPARE(ok.options.camera, QString("top"));
  }

  void demoPointsAtTheBundledTakes() {
    auto p = parseCommandLine({"motiondiff", "--demo"});
    QCOMPARE(p.action, ParsedCommandLine::Action::Run);
    QCOMPARE(p.options.segment, QString("C-10"));  // the demo opens on a matched figure
    // The demo's dancers are partners: compared mirrored, by marker distance.
    QCOMPARE(p.options.mirror, QString("on"));
    QCOMPARE(p.options.criterion, QString("distance"));
    QCOMPARE(parseCommandLine({"motiondiff", "--demo", "--mirror", "either"}).options.mirror,
             QString("either"));
    QCOMPARE(
        parseCommandLine({"motiondiff", "--criterion", "angle", "--markers", "4"}).options.markers,
        4);
    QCOMPARE(parseCommandLine({"motiondiff", "--criterion", "nonsense"}).action,
             ParsedCommandLine::Action::Error);
    QVERIFY(p.options.reference.endsWith("15.c3d"));
    QVERIFY(p.options.target.endsWith("ll_qq_02_2.c3d"));
    QVERIFY(QFile::exists(p.options.reference));
    QVERIFY(QFile::exists(p.options.target));
  }

  void refusesBadArguments() {
    QCOMPARE(parseCommandLine({"motiondiff", "--demo", "a.c3d"}).action,
             ParsedCommandLine::Action::Error);
    QCOMPARE(parseCommandLine({"motiondiff", "a", "b", "c"}).action,
             ParsedCommandLine::Action::Error);
    // Frames count from 0 (as in the segment files): 0 is the first, -1 none.
    QCOMPARE(parseCommandLine({"motiondiff", "--frame", "0"}).action,
             ParsedCommandLine::Action::Run);
    QCOMPARE(parseCommandLine({"motiondiff", "--frame", "-1"}).action,
             ParsedCommandLine::Action::Error);
    QCOMPARE(parseCommandLine({"motiondiff", "--size", "big"}).action,
             ParsedCommandLine::Action::Error);
    QCOMPARE(parseCommandLine({"motiondiff", "--nope"}).action, ParsedCommandLine::Action::Error);
    QCOMPARE(parseCommandLine({"motiondiff", "--help"}).action, ParsedCommandLine::Action::Help);
  }

  void demoScreenshotShowsBothDancers() {
    QVERIFY(tmp_.isValid());
    const QString png = tmp_.filePath("demo.png");
    const Run r = runGui({"--demo", "--screenshot", png, "--quit"});
    QVERIFY2(r.code == 0, qPrintable(QString("exit %1: %2").arg(r.code).arg(r.err)));
    qInfo("%s", qPrintable(r.out.trimmed()));
    // Written after loading and matching: the first C-10 of the expert was matched.
    QVERIFY2(r.out.contains("matched C-10 3032..3178 with"), qPrintable(r.out));
    // The demo compares the partners mirrored by distance: it finds the same figure.
    QVERIFY2(r.out.contains("with C-10 2364..2520 (mirrored)"), qPrintable(r.out));
    QVERIFY(QFileInfo(png).size() > 10000);
    const QImage img(png);
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), QSize(1280, 800));
    QVERIFY2(md::test::countHue(img, md::ui::dancerColor(Role::Reference)) > 200,
             "no expert markers in the screenshot");
    QVERIFY2(md::test::countHue(img, md::ui::dancerColor(Role::Target)) > 200,
             "no novice markers in the screenshot");
  }

  void filesWithSegmentOptionsMatchTheChosenFigure() {
    const QString png = tmp_.filePath("files.png");
    const Run r = runGui({md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"),
                          "--reference-segments", md::test::demoPath("15.csv"), "--segment", "C-11",
                          "--screenshot", png, "--quit", "--size", "1200x760"});
    QVERIFY2(r.code == 0, qPrintable(QString("exit %1: %2").arg(r.code).arg(r.err)));
    QVERIFY2(r.out.contains("matched C-11 3179..3338 with"), qPrintable(r.out));
    const QImage img(png);
    QCOMPARE(img.size(), QSize(1200, 760));
    QVERIFY(md::test::countHue(img, md::ui::dancerColor(Role::Reference)) > 200);
    QVERIFY(md::test::countHue(img, md::ui::dancerColor(Role::Target)) > 200);
  }

  void refusedFileExitsWithTwoAndNamesIt() {
    const QString bad = tmp_.filePath("not-a-take.c3d");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("garbage bytes", 13);
    f.close();
    const QString png = tmp_.filePath("bad.png");
    const Run r = runGui({bad, "--screenshot", png, "--quit"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("not-a-take.c3d"), qPrintable(r.err));
    QVERIFY(QFileInfo(png).size() > 0);  // the window is still shown, and grabbed
  }

  void badArgumentsExitWithOne() {
    const Run r = runGui({"--frame", "x"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--frame"));
  }

  void loadsNoQt5() {
    QProcess ldd;
    ldd.start(QStringLiteral("ldd"), {QStringLiteral(MD_GUI)});
    QVERIFY(ldd.waitForFinished(30000));
    const QString out = QString::fromUtf8(ldd.readAllStandardOutput());
    QVERIFY2(!out.contains("libQt5"), qPrintable(out));
    QVERIFY(out.contains("libQt6Widgets"));
  }
};

MD_UI_TEST_MAIN(TestGuiCli)
#include "test_gui_cli.moc"
