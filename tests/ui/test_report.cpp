// Findings and the report in the GUI, on the demo pair (C-10 matched as the
// coach's Match does): the Findings panel lists the findings ranked and a
// click moves the cursor, the plots and the 3D view's rings to one; the
// joint-angle plot draws both dancers and the expert corridor; File > Export
// report… and Export > Everything run on the worker (the GUI thread keeps
// turning); every exported file parses and reads back to the analysis'
// numbers; and the GUI's export equals `motiondiff-cli report`'s file for file.
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "analysis/AlignedMotions.h"
#include "analysis/ComparisonFindings.h"
#include "io/C3dReader.h"
#include "io/Json.h"
#include "io/TrcReader.h"
#include "model/AlignedCursor.h"
#include "report/AlignedVideo.h"
#include "report/Colors.h"
#include "report/Describe.h"
#include "report/PdfReport.h"
#include "report/Plots.h"
#include "widgets/AnglePlot.h"
#include "widgets/CostMatrixView.h"
#include "widgets/DifferencePlot.h"
#include "widgets/FindingsPanel.h"
#include "widgets/ReportExport.h"

#include <QComboBox>
#include <QDate>
#include <QDockWidget>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QProgressDialog>
#include <QSet>
#include <QSvgRenderer>
#include <QTimer>
#include <QToolTip>

#include <opencv2/videoio.hpp>

#include <fstream>
#include <sstream>

using md::ui::MainWindow;
using md::ui::Role;

namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A PDF's pages, or -1 when it does not parse: the header, the trailer's
// startxref pointing at the cross-reference table, and as many page objects
// as the page tree counts.
int pdfPages(const QString& path) {
  const QByteArray pdf = readAll(path);
  if (!pdf.startsWith("%PDF-") || !pdf.trimmed().endsWith("%%EOF")) return -1;
  const qsizetype sx = pdf.lastIndexOf("startxref");
  if (sx < 0) return -1;
  bool ok = false;
  const qsizetype xref = pdf.mid(sx + 9, 24).trimmed().split('\n').first().toLongLong(&ok);
  if (!ok || pdf.mid(xref, 4) != "xref") return -1;
  const int pages = static_cast<int>(pdf.count("/Type /Page\n"));
  const qsizetype tree = pdf.indexOf("/Type /Pages");
  const qsizetype count = pdf.indexOf("/Count ", tree);
  if (tree < 0 || count < 0) return -1;
  const int counted = pdf.mid(count + 7, 12).trimmed().split('\n').first().toInt(&ok);
  return ok && counted == pages ? pages : -1;
}

// CSV rows split into fields (the report's CSV has no quoted commas in numbers).
std::vector<QStringList> readCsv(const QString& path) {
  std::vector<QStringList> rows;
  for (const QByteArray& line : readAll(path).split('\n'))
    if (!line.isEmpty()) rows.push_back(QString::fromUtf8(line).split(QLatin1Char(',')));
  return rows;
}

bool sameNumber(const QString& field, double value) {
  if (!std::isfinite(value)) return field.isEmpty();
  bool ok = false;
  return field.toDouble(&ok) == value && ok;
}

}  // namespace

class TestReport : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  QStringList reported_;
  QTemporaryDir dir_;
  // The window grabbed as --screenshot grabs it: at once after the match,
  // before the event loop has run again.
  QImage grabAfterMatch_;
  QRect findingsRect_;  // the findings list's viewport in that grab
  QString guiDir_;

  md::report::ReportInput input() const { return md::ui::reportInput(w_->lastMatch()); }

  // Waits for the exporter, counting the GUI thread's timer ticks meanwhile
  // and noting the largest total its progress dialog showed.
  bool waitForExport(int* ticks, QList<QVariant>* result, int* progressTotal = nullptr) {
    auto* ex = w_->reportExporter();
    QSignalSpy done(ex, &md::ui::ReportExporter::finished);
    QTimer timer;
    *ticks = 0;
    int total = 0;
    connect(&timer, &QTimer::timeout, this, [this, ticks, &total] {
      ++*ticks;
      for (auto* d : w_->findChildren<QProgressDialog*>()) total = std::max(total, d->maximum());
    });
    if (progressTotal) *progressTotal = 0;
    QObject::connect(ex, &md::ui::ReportExporter::finished, &timer, [&total, progressTotal] {
      if (progressTotal) *progressTotal = total;
    });
    timer.start(10);
    if (!done.wait(120000)) return false;
    *result = done.first();
    return true;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // For a look at the window and the exported files: MD_KEEP_TEST_OUTPUT=1 keeps them.
    if (qEnvironmentVariableIsSet("MD_KEEP_TEST_OUTPUT")) {
      dir_.setAutoRemove(false);
      qInfo("output kept in %s", qPrintable(dir_.path()));
    }
    w_ = std::make_unique<MainWindow>();
    w_->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    w_->resize(1400, 900);
    w_->show();
    QSignalSpy idle(w_->loader(), &md::ui::TakeLoader::idle);
    w_->openTake(Role::Reference, md::test::demoPath("15.c3d"));
    w_->openTake(Role::Target, md::test::demoPath("ll_qq_02_2.c3d"));
    if (w_->loader()->pending() > 0) QVERIFY(idle.wait(120000));
    QVERIFY2(w_->document()->hasBoth(), qPrintable(reported_.join('\n')));
    QVERIFY(w_->selectReferenceSegment(QStringLiteral("C-10")));
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    w_->startMatch();
    QVERIFY(done.wait(180000));
    grabAfterMatch_ = w_->renderWindow();
    {
      QWidget* vp = w_->findingsPanel()->list()->viewport();
      findingsRect_ = QRect(vp->mapTo(w_.get(), QPoint(0, 0)), vp->size());
    }
    QVERIFY(done.first().at(0).toBool());
    const auto m = w_->lastMatch();
    QVERIFY(m);
    QVERIFY2(m->findings, m->findings_error.c_str());
    QVERIFY(!m->findings->findings.empty());
  }

  void screenshotRightAfterTheMatchShowsTheFindings() {
    // Rows of text: many shades (anti-aliased glyphs); an empty list has its
    // base colour only.
    QVERIFY(!grabAfterMatch_.isNull());
    const qreal dpr = grabAfterMatch_.devicePixelRatio();
    const QRect r(findingsRect_.topLeft() * dpr, findingsRect_.size() * dpr);
    QVERIFY2(grabAfterMatch_.rect().contains(r), "the findings list is inside the window");
    QSet<QRgb> shades;
    for (int y = r.top(); y < r.top() + std::min(r.height(), 60); ++y)
      for (int x = r.left(); x < r.right(); ++x) shades.insert(grabAfterMatch_.pixel(x, y));
    QVERIFY2(shades.size() > 10, qPrintable(QStringLiteral("%1 shades").arg(shades.size())));
  }

  void findingsPanelListsTheFindingsRanked() {
    const auto m = w_->lastMatch();
    auto* panel = w_->findingsPanel();
    QCOMPARE(panel->result(), m);
    const auto& F = m->findings->findings;
    QCOMPARE(panel->list()->count(), static_cast<int>(F.size()));
    for (size_t k = 0; k < F.size(); ++k) {
      QVERIFY(panel->list()
                  ->item(static_cast<int>(k))
                  ->text()
                  .contains(QString::fromStdString(F[k].text)));
      if (k > 0) QVERIFY(F[k - 1].severity >= F[k].severity);
    }
    // A row's tooltip: its numbers, frames and times.
    // Rows are laid out in batches between events (FindingsPanel.cpp): all of them soon.
    auto* list = panel->list();
    QTRY_VERIFY(list->visualItemRect(list->item(list->count() - 1)).height() > 0);
    QTRY_VERIFY(list->visualItemRect(list->item(0)).height() > 0);
    const auto& f0 = F.front();
    QVERIFY(
        panel->rowDetails(0).contains(QStringLiteral("Expert frames %1").arg(f0.reference_first)));
    const QRect r0 = panel->list()->visualItemRect(panel->list()->item(0));
    QHelpEvent help(QEvent::ToolTip, r0.center(),
                    panel->list()->viewport()->mapToGlobal(r0.center()));
    QCoreApplication::sendEvent(panel->list()->viewport(), &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QCOMPARE(QToolTip::text(), panel->rowDetails(0));
    QToolTip::hideText();
    // The heading keeps all its lines above the list in the low dock.
    auto* heading = panel->findChild<QLabel*>();
    QVERIFY(heading);
    QVERIFY(heading->height() >= heading->heightForWidth(heading->width()));
    QVERIFY(panel->list()->y() >= heading->geometry().bottom());
    // The heading says how the pair was judged (mirrored here).
    QVERIFY2(panel->heading().contains(QLatin1String("mirror"), Qt::CaseInsensitive),
             qPrintable(panel->heading()));
  }

  void clickingAFindingJumpsToIt() {
    const auto m = w_->lastMatch();
    const auto& F = m->findings->findings;
    const std::vector<double> t = md::report::pathTimes(m->alignment, m->reference_rate_hz);
    auto* panel = w_->findingsPanel();
    // One finding of a joint and one of a marker, each clicked as the coach does.
    for (auto q : {md::analysis::Quantity::Angle, md::analysis::Quantity::Position}) {
      int row = -1;
      for (size_t k = 0; k < F.size() && row < 0; ++k)
        if (F[k].quantity == q && (q != md::analysis::Quantity::Position || k > 0))
          row = static_cast<int>(k);
      if (row < 0) continue;  // the demo pair has both; a changed pair may not
      const auto& f = F[static_cast<size_t>(row)];
      auto* list = panel->list();
      list->scrollToItem(list->item(row));
      QTRY_VERIFY(list->visualItemRect(list->item(row)).height() > 0);
      QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                        list->visualItemRect(list->item(row)).center());
      QCOMPARE(w_->cursor()->pathIndex(), static_cast<qint64>(f.first_point));
      const auto span = w_->differencePlot()->highlight();
      QVERIFY(span);
      QCOMPARE(span->first, t[f.first_point]);
      QCOMPARE(span->second, t[f.last_point]);
      QVERIFY(w_->anglePlot()->highlight());
      QCOMPARE(w_->anglePlot()->highlight()->x0, t[f.first_point]);
      const auto marks = md::analysis::findingMarkers(*m->findings, f, *m->reference, *m->compared);
      QVERIFY(!marks.reference.empty() && !marks.novice.empty());
      QCOMPARE(w_->sceneView()->highlightedMarkers(Role::Reference), marks.reference);
      QCOMPARE(w_->sceneView()->highlightedMarkers(Role::Target), marks.novice);
      QVERIFY(w_->sceneView()->visibleHighlightCount(Role::Reference) > 0);
      if (q == md::analysis::Quantity::Angle) {
        QCOMPARE(w_->anglePlot()->joint(), f.item);
      } else {
        const int nm = m->findings->quantities.markers[static_cast<size_t>(f.item)].novice_marker;
        QVERIFY(w_->differencePlot()->shownMarkers().contains(nm));
      }
    }
    // The rings are drawn in the 3D view: its yellow is there.
    const QImage shot = w_->sceneView()->grabFramebuffer();
    if (!dir_.autoRemove()) w_->grab().save(dir_.filePath(QStringLiteral("window.png")));
    QVERIFY(md::test::countHue(shot, md::ui::SceneView::highlightColor()) > 20);
  }

  void anglePlotDrawsBothDancersAndTheCorridor() {
    const auto m = w_->lastMatch();
    auto* plot = w_->anglePlot();
    QCOMPARE(plot->result(), m);
    const auto& q = m->findings->quantities;
    QCOMPARE(plot->jointCombo()->count(), static_cast<int>(q.joints.size()));
    const int joint = plot->joint();
    QVERIFY(joint >= 0);
    // The plot the widget draws is the export's: both dancers' angles on
    // the expert's clock, and the corridor around the expert.
    const md::report::LinePlot lp = md::report::anglePlot(input(), joint);
    QCOMPARE(lp.curves.size(), size_t(2));
    QCOMPARE(lp.bands.size(), size_t(1));
    const std::vector<double> t = md::report::pathTimes(m->alignment, m->reference_rate_hz);
    QCOMPARE(lp.curves[0].points.size(), t.size());
    const size_t mid = t.size() / 2;
    QCOMPARE(lp.curves[0].points[mid].x(), t[mid]);
    QCOMPARE(lp.curves[0].points[mid].y(),
             q.reference_angle(static_cast<Eigen::Index>(mid), joint));
    QCOMPARE(lp.curves[1].points[mid].y(), q.target_angle(static_cast<Eigen::Index>(mid), joint));
    // On screen: the corridor's shade inside the data area.
    QDockWidget* dock = w_->findChild<QDockWidget*>(QStringLiteral("anglesDock"));
    QVERIFY(dock);
    dock->raise();
    QTest::qWait(50);
    const QImage img = plot->grab().toImage();
    const QColor band = md::report::corridorColor();
    // Translucent over white: the composed colour.
    const double a = band.alphaF();
    const QColor shade = QColor::fromRgbF(static_cast<float>(band.redF() * a + (1 - a)),
                                          static_cast<float>(band.greenF() * a + (1 - a)),
                                          static_cast<float>(band.blueF() * a + (1 - a)));
    int shaded = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QColor c = img.pixelColor(x, y);
        if (std::abs(c.red() - shade.red()) <= 3 && std::abs(c.green() - shade.green()) <= 3 &&
            std::abs(c.blue() - shade.blue()) <= 3)
          ++shaded;
      }
    QVERIFY2(shaded > 200, qPrintable(QStringLiteral("%1 corridor pixels").arg(shaded)));
    // Its exports are for handing over: no playback cursor in them (the same
    // file wherever the cursor is), in every image format.
    QString error;
    for (const char* suffix : {"png", "svg", "pdf"}) {
      const QString a = dir_.filePath(QStringLiteral("angle-a.") + QLatin1String(suffix));
      const QString b = dir_.filePath(QStringLiteral("angle-b.") + QLatin1String(suffix));
      w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(2));
      QVERIFY2(plot->exportImage(a, &error), qPrintable(error));
      w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(static_cast<qint64>(mid)));
      QVERIFY(plot->cursorLineVisible());
      QVERIFY2(plot->exportImage(b, &error), qPrintable(error));
      if (QLatin1String(suffix) == QLatin1String("pdf"))
        QCOMPARE(pdfPages(a), 1);
      else
        QCOMPARE(readAll(a), readAll(b));
    }
    QCOMPARE(QImage(dir_.filePath(QStringLiteral("angle-a.png"))),
             QImage(dir_.filePath(QStringLiteral("angle-b.png"))));
    // And so the differences plot and the cost matrix.
    for (const char* stem : {"diff", "cost"}) {
      const QString a = dir_.filePath(QLatin1String(stem) + QStringLiteral("-a.png"));
      const QString b = dir_.filePath(QLatin1String(stem) + QStringLiteral("-b.png"));
      auto write = [&](const QString& path) {
        return QLatin1String(stem) == QLatin1String("diff")
                   ? w_->differencePlot()->exportImage(path, &error)
                   : w_->costMatrixView()->exportImage(path, &error);
      };
      w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(2));
      QVERIFY2(write(a), qPrintable(error));
      w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(static_cast<qint64>(mid)));
      QVERIFY2(write(b), qPrintable(error));
      QCOMPARE(readAll(a), readAll(b));
    }
  }

  void exportReportRunsOnTheWorker() {
    const QString file = dir_.filePath(QStringLiteral("dancer.pdf"));
    QString error;
    QVERIFY2(w_->exportReport(file, &error), qPrintable(error));
    QVERIFY(w_->reportExporter()->isRunning());  // returned at once: the worker writes
    // A second export waits for the first.
    QVERIFY(!w_->exportReport(dir_.filePath(QStringLiteral("again.pdf")), &error));
    int ticks = 0;
    QList<QVariant> result;
    QVERIFY(waitForExport(&ticks, &result));
    QVERIFY2(result.at(0).toBool(), qPrintable(result.at(1).toString()));
    QCOMPARE(result.at(2).toStringList(), QStringList{file});
    QVERIFY(ticks > 0);
    // The page count the writer reports for this input.
    const QString again = dir_.filePath(QStringLiteral("direct.pdf"));
    const int pages =
        md::report::writeReportPdf(QFile::encodeName(again).toStdString(), input(), {});
    QVERIFY(pages >= 2);
    QCOMPARE(pdfPages(file), pages);
  }

  void exportEverythingRunsOnTheWorker() {
    guiDir_ = dir_.filePath(QStringLiteral("gui"));
    QString error;
    QVERIFY2(w_->exportEverything(guiDir_, &error), qPrintable(error));
    QVERIFY(w_->reportExporter()->isRunning());
    int ticks = 0, total = 0;
    QList<QVariant> result;
    QVERIFY(waitForExport(&ticks, &result, &total));
    QVERIFY2(result.at(0).toBool(), qPrintable(result.at(1).toString()));
    // The GUI thread kept turning while the video was encoded (10 ms timer),
    // and the progress dialog counted the video's frames.
    QVERIFY2(ticks > 10, qPrintable(QStringLiteral("%1 ticks").arg(ticks)));
    QCOMPARE(total, static_cast<int>(md::report::videoFrames(input(), 30.0).size()));
    QVERIFY(result.at(2).toStringList().size() >= 10);
  }

  void cancelStopsTheVideoAndLeavesNoPart() {
    const QString dir = dir_.filePath(QStringLiteral("cancelled"));
    QString error;
    QVERIFY2(w_->exportEverything(dir, &error), qPrintable(error));
    w_->reportExporter()->cancel();
    int ticks = 0;
    QList<QVariant> result;
    QVERIFY(waitForExport(&ticks, &result));
    QVERIFY(!result.at(0).toBool());
    QCOMPARE(result.at(1).toString(), QStringLiteral("cancelled"));
    // What was written before the video stays; no video, no temporary file.
    const QStringList left = QDir(dir).entryList(QDir::Files | QDir::Hidden);
    QVERIFY(!left.isEmpty());
    for (const QString& name : left)
      QVERIFY2(!name.contains(QLatin1String("video")) && !name.startsWith(QLatin1Char('.')),
               qPrintable(name));
    QVERIFY(!w_->reportExporter()->isRunning());
  }

  void everyExportedFileIsChecked() {
    QVERIFY(!guiDir_.isEmpty());
    const QDir dir(guiDir_);
    const auto in = input();
    const auto& F = *in.findings;
    const QStringList files = dir.entryList(QDir::Files, QDir::Name);
    QVERIFY(files.contains(QStringLiteral("report.pdf")));
    int pngs = 0, svgs = 0, pdfs = 0;
    for (const QString& name : files) {
      const QString path = dir.filePath(name);
      if (name.endsWith(QLatin1String(".png"))) {
        const QImage img(path);
        QVERIFY2(!img.isNull() && img.width() >= 800, qPrintable(name));
        ++pngs;
      } else if (name.endsWith(QLatin1String(".svg"))) {
        QSvgRenderer svg(path);
        QVERIFY2(svg.isValid() && svg.defaultSize().width() > 0, qPrintable(name));
        // Ready for a coach: the takes and the motion in the title, axes
        // with their units, a legend, the date.
        const QString text = QString::fromUtf8(readAll(path));
        const QString today = QDate::currentDate().toString(Qt::ISODate);
        for (const QString& want : {QStringLiteral("15.c3d"), QStringLiteral("ll_qq_02_2.c3d"),
                                    QStringLiteral("motion C-10"), QStringLiteral("Made ") + today})
          QVERIFY2(text.contains(want), qPrintable(name + QStringLiteral(": no ") + want));
        const QString unit = name.startsWith(QLatin1String("angles")) ? QStringLiteral("degrees")
                             : name.startsWith(QLatin1String("cost")) ? QStringLiteral("mm/s")
                                                                      : QStringLiteral(", mm");
        QVERIFY2(text.contains(unit), qPrintable(name + QStringLiteral(": no unit ") + unit));
        const QString legend = name.startsWith(QLatin1String("angles")) ? QStringLiteral(">expert<")
                               : name.startsWith(QLatin1String("cost"))
                                   ? QStringLiteral(">warping path")
                                   : QStringLiteral(">mean of all markers<");
        QVERIFY2(text.contains(legend), qPrintable(name + QStringLiteral(": no legend")));
        ++svgs;
      } else if (name.endsWith(QLatin1String(".pdf"))) {
        const int pages = pdfPages(path);
        QVERIFY2(name == QLatin1String("report.pdf") ? pages >= 2 : pages == 1, qPrintable(name));
        ++pdfs;
      }
    }
    // Every plot in the three image formats (differences, angles, cost matrix).
    QVERIFY(pngs >= 3);
    QCOMPARE(svgs, pngs);
    QCOMPARE(pdfs, pngs + 1);

    // The video decodes to one frame per video time step along the path.
    cv::VideoCapture video(dir.filePath(QStringLiteral("video.mp4")).toStdString());
    QVERIFY(video.isOpened());
    int frames = 0;
    cv::Mat frame;
    while (video.read(frame)) {
      if (frames == 0) {
        QCOMPARE(frame.cols, 1280);
        QCOMPARE(frame.rows, 720);
      }
      ++frames;
    }
    QCOMPARE(frames, static_cast<int>(md::report::videoFrames(in, 30.0).size()));

    // The aligned motions read back to the numbers they were made of.
    const md::Take made = md::analysis::alignedMotions(
        *in.reference, *in.compared, in.comparison->alignment, in.comparison->mirrored);
    for (const char* name : {"aligned.c3d", "aligned.trc"}) {
      const std::string path = dir.filePath(QString::fromLatin1(name)).toStdString();
      const md::Take back =
          std::string(name).ends_with(".c3d") ? md::io::readC3d(path) : md::io::readTrc(path);
      QCOMPARE(back.labels, made.labels);
      QCOMPARE(back.frameCount(), made.frameCount());
      QCOMPARE(back.rate_hz, made.rate_hz);
      double worst = 0.0;
      for (Eigen::Index r = 0; r < made.positions.rows(); ++r)
        for (Eigen::Index c = 0; c < made.positions.cols(); ++c) {
          const double a = made.positions(r, c), b = back.positions(r, c);
          QCOMPARE(std::isfinite(a), std::isfinite(b));
          if (std::isfinite(a)) worst = std::max(worst, std::abs(a - b));
        }
      // C3D stores 32-bit floats; TRC the writer's decimals (of a millimetre).
      QVERIFY2(worst < 1e-2, qPrintable(QStringLiteral("%1: %2 mm").arg(name).arg(worst)));
    }

    // The CSV holds the analysis' values to the last bit.
    const auto rows = readCsv(dir.filePath(QStringLiteral("values.csv")));
    const auto& q = F.quantities;
    QCOMPARE(rows.size(), q.points() + 1);
    const QStringList& head = rows[0];
    QCOMPARE(head[1], QStringLiteral("reference_frame"));
    const qsizetype dist =
        head.indexOf(QString::fromStdString(q.markers[0].name + " distance (mm)"));
    const qsizetype ang =
        head.indexOf(QString::fromStdString(q.joints[0].name + " difference (deg)"));
    QVERIFY(dist > 0 && ang > 0);
    for (size_t p = 0; p < q.points(); p += 7) {
      const QStringList& r = rows[p + 1];
      QCOMPARE(r[1].toLongLong(), static_cast<qlonglong>(q.reference_frame[p]));
      QCOMPARE(r[2].toLongLong(), static_cast<qlonglong>(q.target_frame[p]));
      QVERIFY(sameNumber(r[dist], q.distance(static_cast<Eigen::Index>(p), 0)));
      QVERIFY(sameNumber(r[ang], q.angle(static_cast<Eigen::Index>(p), 0)));
    }
    // The JSON: the same findings, in the same order.
    const auto doc =
        md::json::parse(readAll(dir.filePath(QStringLiteral("findings.json"))).toStdString());
    const auto& listed = doc.at("findings").asArray();
    QCOMPARE(listed.size(), F.findings.size());
    for (size_t k = 0; k < listed.size(); ++k)
      QCOMPARE(listed[k].at("text").asString(), F.findings[k].text);
  }

  void guiAndCliExportsAreTheSame() {
    QVERIFY(!guiDir_.isEmpty());
    const QString cliDir = dir_.filePath(QStringLiteral("cli"));
    QProcess p;
    p.start(QStringLiteral(MD_CLI),
            {"report", md::test::demoPath("15.c3d"), md::test::demoPath("ll_qq_02_2.c3d"),
             "--segment", "C-10", "--out", cliDir});
    QVERIFY(p.waitForFinished(180000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const QStringList gui = QDir(guiDir_).entryList(QDir::Files, QDir::Name);
    const QStringList cli = QDir(cliDir).entryList(QDir::Files, QDir::Name);
    QCOMPARE(gui, cli);
    for (const QString& name : gui) {
      const QString a = QDir(guiDir_).filePath(name), b = QDir(cliDir).filePath(name);
      if (name.endsWith(QLatin1String(".pdf"))) {
        // Qt stamps a PDF with the time of writing and orders its font
        // subsets by hash: the pages are compared, and the report's text in
        // the other formats.
        QCOMPARE(pdfPages(a), pdfPages(b));
        QVERIFY(pdfPages(a) > 0);
      } else {
        QVERIFY2(readAll(a) == readAll(b), qPrintable(name + QStringLiteral(" differs")));
      }
    }
  }

  void cleanupTestCase() { w_.reset(); }
};

MD_UI_TEST_MAIN(TestReport)
#include "test_report.moc"
