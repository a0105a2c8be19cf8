// Issue 12's defects, each as a coach met it: one rule for left and right in
// a mirrored pair (the GUI's table and `align --csv` byte for byte), one
// numbering (from 0, with seconds), a frame read-out that says what it
// means, messages readable in full, opening takes is not an edit, a hint
// that follows loading, one cost for a searched target, exports with normal
// permissions, and video panels whose text never covers the picture.
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "analysis/Comparison.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "widgets/ComparePanel.h"
#include "widgets/DifferencePlot.h"
#include "widgets/TakeLegend.h"
#include "widgets/VideoExport.h"
#include "widgets/VideoPanel.h"

#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProcess>
#include <QStatusBar>
#include <QTableWidget>

#include <sys/stat.h>

using md::ui::MainWindow;
using md::ui::Role;
using Mirror = md::analysis::MatchSettings::Mirror;

namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

int modeOf(const QString& path) {
  struct stat st {};
  return ::stat(path.toLocal8Bit().constData(), &st) == 0 ? static_cast<int>(st.st_mode & 0777)
                                                          : -1;
}

}  // namespace

class TestCoachConsistency : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  QStringList reported_;
  QTemporaryDir dir_;

  bool match() {
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    w_->startMatch();
    return done.wait(120000) && done.first().at(0).toBool();
  }

 private slots:
  void initTestCase() {
    ::umask(022);
    w_ = std::make_unique<MainWindow>();
    w_->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    w_->resize(1280, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    QVERIFY2(md::test::loadDemoTakes(*w_), qPrintable(reported_.join('\n')));
  }

  // Both dancers are drawn as soon as both takes are in, before the cursor
  // moves (the second take used to stay undrawn, "0 of 41 markers").
  void bothDancersAreDrawnOnceLoaded() {
    QTest::qWait(100);
    for (const Role r : {Role::Reference, Role::Target}) {
      QCOMPARE(w_->sceneView()->displayedFrame(r), w_->cursor()->frame(r));
      QVERIFY2(w_->sceneView()->visibleMarkerCount(r) > 30, "a dancer is not drawn");
    }
  }

  // 5 and 6: two takes opened, nothing edited: nothing to save; the hint moves on.
  void openingTakesIsNotAnEditAndTheHintFollows() {
    QVERIFY(!w_->document()->isModified());
    QVERIFY(!w_->windowTitle().endsWith('*'));
    const QString status = w_->comparePanel()->findChild<QLabel*>("matchStatus")->text();
    QVERIFY2(!status.contains("Load both takes"), qPrintable(status));
  }

  // 2 and 3: frames from 0 with seconds; the read-out names what it counts.
  void framesCountFromZeroAndTheReadOutSaysWhatItIs() {
    w_->cursor()->setStep(0);
    QVERIFY2(w_->legend()->text(Role::Reference).contains("frame 0 (0.00 s) of 0\u20135127"),
             qPrintable(w_->legend()->text(Role::Reference)));
    QVERIFY2(w_->frameStatus().startsWith("Expert frame 0 of 0\u20135127 (0.00 s)"),
             qPrintable(w_->frameStatus()));
    // The read-out is not in the status bar, where messages would cover it.
    auto* readout = w_->findChild<QLabel*>(QStringLiteral("frameReadout"));
    QVERIFY(readout);
    QVERIFY(!w_->statusBar()->isAncestorOf(readout));
    QCOMPARE(readout->text(), w_->frameStatus());
  }

  // 1 and 9: mirrored pair, one rule; the GUI's table is `align --csv`'s.
  void aMirroredPairNamesOneSideInTheGuiAndTheCli() {
    QVERIFY(w_->selectReferenceSegment(QStringLiteral("C-10")));
    w_->session()->setCriterion(md::features::Criterion::Distance);
    w_->session()->setMirror(Mirror::On);
    QVERIFY(match());
    const auto m = w_->lastMatch();
    QVERIFY(m->mirrored);
    // The panel's rows: the novice's marker by its own side; the tooltip says
    // which of the expert's it was held against; the heading states the rule.
    const auto& a = m->alignment;
    w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(static_cast<qint64>(a.path.size() / 2)));
    auto* table = w_->comparePanel()->differenceTable();
    QVERIFY(table->rowCount() > 0);
    const QString name = table->item(0, 1)->text();
    const QString tip = table->item(0, 1)->toolTip();
    QVERIFY2(tip.startsWith(name) && tip.contains("against the expert's"), qPrintable(tip));
    const QString left = QStringLiteral("left "), right = QStringLiteral("right ");
    if (name.startsWith(left)) QVERIFY(tip.contains("against the expert's R"));
    if (name.startsWith(right)) QVERIFY(tip.contains("against the expert's L"));
    // Byte for byte: File > Export difference table and `align --csv`.
    const QString gui = dir_.filePath(QStringLiteral("gui.csv"));
    const QString cli = dir_.filePath(QStringLiteral("cli.csv"));
    QString error;
    QVERIFY2(w_->differencePlot()->exportTable(gui, &error), qPrintable(error));
    QProcess p;
    p.start(QStringLiteral(MD_CLI),
            {"align", md::test::demoPath("15.c3d"), "--segment",
             QStringLiteral("%1..%2").arg(a.reference.start).arg(a.reference.end),
             md::test::demoPath("ll_qq_02_2.c3d"), "--segment",
             QStringLiteral("%1..%2").arg(a.target.start).arg(a.target.end), "--criterion",
             "distance", "--mirror", "on", "--csv", cli});
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 0);
    const QByteArray g = readAll(gui), c = readAll(cli);
    QVERIFY(!g.isEmpty());
    QVERIFY2(g == c, "the GUI's difference table and align --csv differ");
    QVERIFY(g.contains("against the expert's"));
  }

  // 7: a searched target: the ranking's cost is the message's, named the same.
  void aSearchedTargetShowsOneCost() {
    QTemporaryDir d;
    const QString plain = d.filePath(QStringLiteral("plain.c3d"));
    QVERIFY(QFile::copy(md::test::demoPath("ll_qq_02_2.c3d"), plain));
    QSignalSpy idle(w_->loader(), &md::ui::TakeLoader::idle);
    w_->openTake(Role::Target, plain);
    QVERIFY(idle.wait(60000));
    QVERIFY(w_->document()->segments(Role::Target).empty());
    QVERIFY(w_->selectReferenceSegment(QStringLiteral("C-10")));
    QVERIFY(match());
    const auto m = w_->lastMatch();
    QVERIFY(m->searched());
    auto* ranking = w_->comparePanel()->rankingTable();
    QCOMPARE(ranking->horizontalHeaderItem(2)->text(), QStringLiteral("Search cost"));
    const double shown = ranking->item(0, 2)->text().toDouble();
    QVERIFY(std::abs(shown - m->cost) <= 0.5 + 0.01 * m->cost);  // rounded in the table
    const QString status = w_->comparePanel()->findChild<QLabel*>("matchStatus")->text();
    QVERIFY2(status.contains(QStringLiteral("search cost %1").arg(m->cost, 0, 'f', 2)),
             qPrintable(status));
    QVERIFY(!status.contains(QStringLiteral("%1").arg(m->alignment.normalized, 0, 'f', 2)) ||
            std::abs(m->alignment.normalized - m->cost) < 0.005);
    // Back to the demo novice with its segments.
    w_->openTake(Role::Target, md::test::demoPath("ll_qq_02_2.c3d"));
    QVERIFY(idle.wait(60000));
  }

  // 4: a long message is kept whole in the message log and the tooltip.
  void messagesAreReadableInFull() {
    const QString text = QStringLiteral(
        "no marker set fits take 'Vicon' (5 sets tried): dance41 lacks the waist markers "
        "LFWT, RFWT, LBWT, RBWT; plugingait lacks LASI, RASI, LPSI, RPSI; opensim lacks R.ASIS");
    w_->say(text, 2000);
    QCOMPARE(w_->statusBar()->toolTip(), text);
    auto* log = w_->findChild<QPlainTextEdit*>(QStringLiteral("messageLog"));
    QVERIFY(log);
    QVERIFY(log->toPlainText().contains(text));
  }

  // 8: every export gets the user's normal permissions (umask 022: 0644).
  void exportsHaveNormalPermissions() {
    QVERIFY(w_->selectReferenceSegment(QStringLiteral("C-10")));
    QVERIFY(match());
    QString error;
    const QString csv = dir_.filePath(QStringLiteral("table.csv"));
    const QString png = dir_.filePath(QStringLiteral("plot.png"));
    QVERIFY(w_->differencePlot()->exportTable(csv, &error));
    QVERIFY(w_->differencePlot()->exportImage(png, &error));
    auto* exporter = w_->videoExporter();
    QSignalSpy finished(exporter, &md::ui::VideoExporter::finished);
    const QString avi = dir_.filePath(QStringLiteral("pair.avi"));
    QVERIFY2(exporter->start(avi, 10.0, nullptr, &error, 1.0), qPrintable(error));
    QVERIFY(finished.wait(120000));
    QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(1).toString()));
    for (const QString& f : {csv, png, avi})
      QVERIFY2(modeOf(f) == 0644, qPrintable(QStringLiteral("%1: %2").arg(f).arg(modeOf(f), 0, 8)));
  }

  // The video export can be slowed down (more frames for the same motion).
  void aSlowedVideoHasMoreFrames() {
    const auto* cursor = w_->cursor();
    const auto real = md::ui::VideoExporter::plan(*cursor, 25.0, 1.0);
    const auto slow = md::ui::VideoExporter::plan(*cursor, 25.0, 0.25);
    QVERIFY(real.frames > 0);
    const double span = real.endTime_s - real.startTime_s;
    QCOMPARE(slow.frames, static_cast<int>(std::floor(span * 25.0 / 0.25 + 1e-9)) + 1);
    QVERIFY(slow.frames > 3 * real.frames);
    QCOMPARE(md::ui::VideoExporter::plan(*cursor, 25.0, 2.0).frames, 0);  // out of range
  }

  // 10: the video panels' text never covers the picture, however short the dock.
  void videoPanelTextStaysBelowThePicture() {
    for (Role r : md::ui::kRoles) w_->videoDock(r)->show();
    w_->resize(1280, 700);
    QTest::qWait(100);
    for (Role r : md::ui::kRoles) {
      md::ui::VideoPanel* panel = w_->videoPanel(r);
      // The picture: the largest child that is not a label.
      QWidget* picture = nullptr;
      for (auto* c : panel->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        if (!qobject_cast<QLabel*>(c) && c->isVisible() &&
            (!picture || c->width() * c->height() > picture->width() * picture->height()))
          picture = c;
      QVERIFY(picture);
      const auto labels = panel->findChildren<QLabel*>();
      for (QLabel* l : labels) {
        if (!l->isVisible() || l->text().isEmpty() || l == picture) continue;
        const QRect lr(l->mapTo(panel, QPoint(0, 0)), l->size());
        const QRect pr(picture->mapTo(panel, QPoint(0, 0)), picture->size());
        QVERIFY2(!lr.intersects(pr) || l->parentWidget() == picture,
                 qPrintable(QStringLiteral("%1 covers the picture").arg(l->text())));
        QVERIFY(panel->rect().contains(lr));
      }
    }
    for (Role r : md::ui::kRoles) w_->videoDock(r)->hide();
  }
};

MD_UI_TEST_MAIN(TestCoachConsistency)
#include "test_coach_consistency.moc"
