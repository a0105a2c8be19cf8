// The plot docks of the main window after a match of the demo takes: the
// differences-over-time plot (top markers + mean, the cursor line, click to
// seek), the cost-matrix heat map (path drawn over high and low costs, click
// to seek), their exports (CSV, PNG, SVG) and the File > Export menu.
#include "widgets/MainWindow.h"

#include "UiTestSupport.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "widgets/ComparePanel.h"
#include "widgets/CostMatrixView.h"
#include "widgets/DifferencePlot.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QGraphicsLineItem>
#include <QLineSeries>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTextStream>

#include <algorithm>
#include <cmath>

using md::ui::AlignedCursor;
using md::ui::CostMatrixView;
using md::ui::DifferencePlot;
using md::ui::MainWindow;
using md::ui::Role;
using md::ui::TakeLoader;

class TestPlots : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  QStringList reported_;
  QTemporaryDir dir_;

  void raise(const char* dock) {
    auto* d = w_->findChild<QDockWidget*>(QString::fromLatin1(dock));
    QVERIFY(d);
    d->raise();
    QTest::qWait(50);
  }

  void seek(qint64 p) { w_->cursor()->setStep(w_->cursor()->stepOfPathIndex(p)); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // For a look at the exported files: MD_KEEP_TEST_OUTPUT=1 keeps them.
    if (qEnvironmentVariableIsSet("MD_KEEP_TEST_OUTPUT")) {
      dir_.setAutoRemove(false);
      qInfo("exports kept in %s", qPrintable(dir_.path()));
    }
    w_ = std::make_unique<MainWindow>();
    w_->setErrorReporter([this](const QString&, const QString& text) { reported_ << text; });
    w_->resize(1400, 1000);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    QVERIFY(w_->differencePlot() && w_->costMatrixView());
    QVERIFY(!w_->differencePlot()->result());
    QVERIFY2(md::test::loadDemoTakes(*w_), qPrintable(reported_.join('\n')));
    QVERIFY(w_->selectReferenceSegment("C-10"));
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    w_->startMatch();
    QVERIFY(done.wait(120000));
    QVERIFY(done.first().at(0).toBool());
    QVERIFY(w_->lastMatch());
  }

  void docksAndExportMenuExist() {
    auto* plotDock = w_->findChild<QDockWidget*>(QStringLiteral("differencesDock"));
    auto* costDock = w_->findChild<QDockWidget*>(QStringLiteral("costMatrixDock"));
    QVERIFY(plotDock && costDock);
    QCOMPARE(plotDock->windowTitle(), QStringLiteral("Differences over time"));
    QCOMPARE(costDock->windowTitle(), QStringLiteral("Cost matrix"));
    QCOMPARE(w_->dockWidgetArea(plotDock), Qt::BottomDockWidgetArea);
    QVERIFY(w_->tabifiedDockWidgets(plotDock).contains(costDock));
    auto* menu = w_->menuBar()->findChild<QMenu*>(QStringLiteral("exportMenu"));
    QVERIFY(menu);
    for (const char* name : {"exportDifferenceTable", "exportDifferencePlot", "exportCostMatrix"}) {
      auto* a = menu->findChild<QAction*>(QString::fromLatin1(name));
      if (!a)  // QMenu::addAction does not parent the action to the menu in every version
        for (QAction* x : menu->actions())
          if (x->objectName() == QLatin1String(name)) a = x;
      QVERIFY2(a, name);
      QVERIFY2(a->isEnabled(), name);  // a match is on show
    }
  }

  void plotShowsTheTopMarkersAndTheMean() {
    const auto m = w_->lastMatch();
    auto* plot = w_->differencePlot();
    QVERIFY(plot->result());
    QCOMPARE(plot->result()->alignment.path.size(), m->alignment.path.size());
    const auto& d = m->differences;
    const size_t n = m->alignment.path.size();
    QCOMPARE(d.points(), n);
    // The five largest mean differences, computed here independently.
    std::vector<std::pair<double, int>> means;
    for (int k = 0; k < d.markers; ++k) {
      double s = 0;
      int c = 0;
      for (size_t p = 0; p < n; ++p)
        if (std::isfinite(d.at(p, k))) s += d.at(p, k), ++c;
      if (c) means.emplace_back(s / c, k);
    }
    std::stable_sort(means.begin(), means.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    QVERIFY(means.size() >= 5);
    const auto series = plot->chart()->series();
    QCOMPARE(series.size(), 6);
    QList<int> want{DifferencePlot::kMean};
    for (int k = 0; k < 5; ++k) want << means[static_cast<size_t>(k)].second;
    QCOMPARE(plot->shownMarkers(), want);
    QCOMPARE(series[0]->name(), QStringLiteral("mean of all markers"));
    for (int k = 0; k < 6; ++k) {
      auto* s = qobject_cast<QLineSeries*>(series[k]);
      QVERIFY(s);
      size_t finite = n;
      if (k > 0) {
        const int marker = want[k];
        QCOMPARE(s->name(), QString::fromStdString(d.names[static_cast<size_t>(marker)]));
        finite = 0;
        for (size_t p = 0; p < n; ++p) finite += std::isfinite(d.at(p, marker));
      }
      QCOMPARE(static_cast<size_t>(s->count()), finite);
      QVERIFY(finite > n / 2);
    }
    // The mean curve is the mean over markers at each point.
    auto* mean = qobject_cast<QLineSeries*>(series[0]);
    QCOMPARE(mean->at(static_cast<int>(n / 2)).y(), d.mean(n / 2));
    // x: the reference's clock (80 Hz), starting at the aligned motion's first frame.
    QCOMPARE(mean->at(0).x(), (m->alignment.reference.start + m->alignment.path[0].first) / 80.0);
    for (int p = 1; p < mean->count(); ++p) QVERIFY(mean->at(p).x() > mean->at(p - 1).x());
    // The list picks other markers: one unticked, one more ticked.
    auto* list = plot->markerList();
    QCOMPARE(list->count(), 1 + static_cast<int>(means.size()));
    list->item(1)->setCheckState(Qt::Unchecked);  // the largest
    list->item(6)->setCheckState(Qt::Checked);    // the sixth largest
    QCOMPARE(plot->chart()->series().size(), 6);
    QVERIFY(!plot->shownMarkers().contains(means[0].second));
    QVERIFY(plot->shownMarkers().contains(means[5].second));
    plot->setShownMarkers(want);
    QCOMPARE(plot->shownMarkers(), want);
  }

  void theListIsTheKeyWhenTheLegendWouldBeCut() {
    auto* dock = w_->findChild<QDockWidget*>(QStringLiteral("differencesDock"));
    QVERIFY(dock);
    auto* plot = w_->differencePlot();
    dock->setFloating(true);
    // Narrow, as the dock is in a 1280 x 800 window: six names do not fit in
    // one row, so the chart's legend would shorten them to "ri...".
    dock->resize(520, 260);
    QTest::qWait(100);
    QVERIFY(!plot->legendShown());
    const auto series = plot->chart()->series();
    const QList<int> shown = plot->shownMarkers();
    QCOMPARE(series.size(), shown.size());
    auto* list = plot->markerList();
    int coloured = 0;
    for (int r = 0; r < list->count(); ++r) {
      QListWidgetItem* it = list->item(r);
      const auto k = shown.indexOf(it->data(Qt::UserRole).toInt());
      const QVariant colour = it->data(DifferencePlot::kCurveColourRole);
      if (k < 0) {
        QVERIFY(!colour.isValid());
        QVERIFY(it->icon().isNull());
        continue;
      }
      ++coloured;
      QCOMPARE(colour.value<QColor>(), qobject_cast<QLineSeries*>(series[k])->pen().color());
      QVERIFY(!it->icon().isNull());
    }
    QCOMPARE(coloured, static_cast<int>(shown.size()));
    // A ticked entry gets its curve's colour, an unticked one loses it.
    list->item(1)->setCheckState(Qt::Unchecked);
    QVERIFY(!list->item(1)->data(DifferencePlot::kCurveColourRole).isValid());
    list->item(1)->setCheckState(Qt::Checked);
    QVERIFY(list->item(1)->data(DifferencePlot::kCurveColourRole).isValid());
    // Wide: the names fit, the legend is back.
    dock->resize(1800, 300);
    QTest::qWait(100);
    QVERIFY(plot->legendShown());
    dock->setFloating(false);
    QTest::qWait(50);
  }

  void cursorLineFollowsTheCursorWithoutRebuilding() {
    raise("differencesDock");
    auto* plot = w_->differencePlot();
    const auto n = static_cast<qint64>(w_->lastMatch()->alignment.path.size());
    const auto before = plot->chart()->series();
    QGraphicsLineItem* line = nullptr;
    for (auto* item : plot->chart()->childItems())
      if (auto* l = dynamic_cast<QGraphicsLineItem*>(item)) line = l;
    QVERIFY(line);
    seek(n / 4);
    QVERIFY(plot->cursorLineVisible());
    QCOMPARE(plot->cursorLineTime(), plot->timeOfPathIndex(n / 4));
    const double x1 = line->line().x1();
    seek(3 * n / 4);
    QCOMPARE(plot->cursorLineTime(), plot->timeOfPathIndex(3 * n / 4));
    const double x2 = line->line().x1();
    QVERIFY2(x2 > x1 + 50, qPrintable(QStringLiteral("line at %1 then %2").arg(x1).arg(x2)));
    // The line sits where the plot shows that time.
    const QPoint at = plot->viewportPosition(plot->timeOfPathIndex(3 * n / 4), 0);
    const QPointF lineInView = plot->chartView()->mapFromScene(line->mapToScene(line->line().p1()));
    QVERIFY(std::abs(lineInView.x() - at.x()) <= 1.0);
    QVERIFY(plot->chart()->series() == before);  // moved, not rebuilt
    // Outside the aligned pair the line goes.
    w_->cursor()->setStep(0);
    QVERIFY(!plot->cursorLineVisible());
  }

  void clickOnThePlotMovesTheCursor() {
    raise("differencesDock");
    auto* plot = w_->differencePlot();
    const auto n = static_cast<qint64>(w_->lastMatch()->alignment.path.size());
    seek(0);
    const qint64 target = 2 * n / 3;
    const double t = plot->timeOfPathIndex(target);
    const QPoint pos = plot->viewportPosition(t, 10.0);
    QVERIFY(plot->chartView()->viewport()->rect().contains(pos));
    QTest::mouseClick(plot->chartView()->viewport(), Qt::LeftButton, {}, pos);
    const qint64 p = w_->cursor()->pathIndex();
    QVERIFY(p >= 0);
    // Within the time one pixel spans.
    const double perPixel = (plot->timeOfPathIndex(n - 1) - plot->timeOfPathIndex(0)) /
                            plot->chart()->plotArea().width();
    QVERIFY2(std::abs(plot->timeOfPathIndex(p) - t) <= perPixel + 1e-9,
             qPrintable(QStringLiteral("clicked %1 s, cursor at %2 s (path point %3, wanted %4)")
                            .arg(t)
                            .arg(plot->timeOfPathIndex(p))
                            .arg(p)
                            .arg(target)));
    QCOMPARE(plot->pathIndexAtTime(plot->timeOfPathIndex(target)), target);
  }

  void heatMapDrawsCostsAndPathAndSeeksOnClick() {
    raise("costMatrixDock");
    auto* view = w_->costMatrixView();
    QVERIFY(view->isVisible());
    const auto m = w_->lastMatch();
    const auto& c = m->cost_matrix;
    QVERIFY(!c.empty());
    QCOMPARE(c.ref_frames, m->alignment.reference.length());
    QCOMPARE(c.tgt_frames, m->alignment.target.length());
    QVERIFY(c.rows <= md::ui::kCostMatrixSide && c.cols <= md::ui::kCostMatrixSide);
    const auto& path = m->alignment.path;
    const auto n = static_cast<qint64>(path.size());

    // Click: the cursor jumps to the path point drawn under the mouse.
    seek(0);
    const qint64 target = n / 2;
    const QPointF at = view->pointOfPathIndex(target);
    QTest::mouseClick(view, Qt::LeftButton, {}, at.toPoint());
    const qint64 p = w_->cursor()->pathIndex();
    QVERIFY(p >= 0);
    const QPointF got = view->pointOfPathIndex(p);
    QVERIFY2(std::hypot(got.x() - at.x(), got.y() - at.y()) <= 1.0,
             qPrintable(QStringLiteral("clicked point %1, cursor at %2").arg(target).arg(p)));
    QCOMPARE(view->markedPathIndex(), p);
    if (qEnvironmentVariableIsSet("MD_KEEP_TEST_OUTPUT"))
      w_->saveScreenshot(QDir::temp().filePath(QStringLiteral("test_plots-window.png")));
    QCOMPARE(view->nearestPathIndex(QPointF(at.toPoint())), p);  // where the click landed

    // The highest-cost cell well away from the path, against a path pixel.
    seek(0);
    QTest::qWait(50);
    const QImage img = view->grab().toImage().convertToFormat(QImage::Format_RGB32);
    auto farFromPath = [&](const QPointF& q) {
      for (qint64 k = 0; k < n; ++k) {
        const QPointF d = view->pointOfPathIndex(k) - q;
        if (std::hypot(d.x(), d.y()) < 8) return false;
      }
      return true;
    };
    int br = -1, bc = -1;
    for (int r = 0; r < c.rows; ++r)
      for (int col = 0; col < c.cols; ++col)
        if (std::isfinite(c.at(r, col)) && (br < 0 || c.at(r, col) > c.at(br, bc)) &&
            farFromPath(view->cellCentre(r, col))) {
          br = r;
          bc = col;
        }
    QVERIFY(br >= 0);
    const QPoint hot = view->cellCentre(br, bc).toPoint();
    const QPoint onPath = view->pointOfPathIndex(n / 3).toPoint();
    const QColor hotColor = img.pixelColor(hot * img.devicePixelRatio());
    const QColor pathColor = img.pixelColor(onPath * img.devicePixelRatio());
    const QColor want = view->colorOf(c.at(br, bc));
    qInfo("hot cell (%d, %d) cost %.0f: pixel %s (scale colour %s); path pixel %s", br, bc,
          c.at(br, bc), qPrintable(hotColor.name()), qPrintable(want.name()),
          qPrintable(pathColor.name()));
    auto dist = [](const QColor& a, const QColor& b) {
      return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
             std::abs(a.blue() - b.blue());
    };
    QVERIFY(dist(hotColor, want) < 12);
    QVERIFY(dist(hotColor, pathColor) > 60);
    // And a low-cost cell differs from the high one: the scale carries information.
    QVERIFY(dist(view->colorOf(c.min), hotColor) > 100);
  }

  void exportsAreWrittenAndParse() {
    auto* plot = w_->differencePlot();
    auto* view = w_->costMatrixView();
    const auto m = w_->lastMatch();
    const QString csv = dir_.filePath(QStringLiteral("table.csv"));
    QString error;
    QVERIFY2(plot->exportTable(csv, &error), qPrintable(error));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
    QTextStream in(&f);
    QStringList lines;
    while (!in.atEnd()) lines << in.readLine();
    QCOMPARE(lines.size(), static_cast<int>(m->alignment.path.size()) + 1);
    const QStringList header = lines[0].split(',');
    QCOMPARE(header.size(), 4 + m->differences.markers);
    QCOMPARE(header[0], QStringLiteral("path_index"));
    const QStringList mid = lines[1 + lines.size() / 2].split(',');
    QCOMPARE(mid.size(), header.size());
    const qint64 p = lines.size() / 2;
    QCOMPARE(mid[1].toLongLong(), m->alignment.reference.start + m->alignment.path[p].first);
    QCOMPARE(mid[2].toLongLong(), m->alignment.target.start + m->alignment.path[p].second);

    const QString png = dir_.filePath(QStringLiteral("plot.png"));
    QVERIFY2(plot->exportImage(png, &error), qPrintable(error));
    const QImage plotImg(png);
    QVERIFY(!plotImg.isNull());
    QVERIFY(plotImg.width() >= 800);
    const QString svg = dir_.filePath(QStringLiteral("plot.svg"));
    QVERIFY2(plot->exportImage(svg, &error), qPrintable(error));
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QVERIFY(renderer.defaultSize().width() > 0);
    const QString heat = dir_.filePath(QStringLiteral("cost.png"));
    QVERIFY2(view->exportImage(heat, &error), qPrintable(error));
    const QImage heatImg(heat);
    QVERIFY(heatImg.width() >= 800 && heatImg.height() >= 600);
    // PDF for every plot, SVG for the cost matrix too.
    for (const char* name : {"plot.pdf", "cost.svg", "cost.pdf"}) {
      const QString path = dir_.filePath(QString::fromLatin1(name));
      const bool ok = QString::fromLatin1(name).startsWith(QLatin1String("plot"))
                          ? plot->exportImage(path, &error)
                          : view->exportImage(path, &error);
      QVERIFY2(ok, qPrintable(error));
      QFile f(path);
      QVERIFY(f.open(QIODevice::ReadOnly));
      const QByteArray bytes = f.readAll();
      if (path.endsWith(QLatin1String(".pdf")))
        QVERIFY(bytes.startsWith("%PDF-") && bytes.trimmed().endsWith("%%EOF") &&
                bytes.count("/Type /Page\n") == 1);
      else
        QVERIFY(QSvgRenderer(path).isValid());
    }

    // Refusals: a clear message, no file.
    QVERIFY(!plot->exportImage(dir_.filePath(QStringLiteral("plot.bmp")), &error));
    QVERIFY(error.contains(QLatin1String(".png")));
    QVERIFY(!view->exportImage(dir_.filePath(QStringLiteral("cost.bmp")), &error));
    QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("cost.bmp"))));
    QVERIFY(!plot->exportTable(QStringLiteral("/nonexistent/dir/t.csv"), &error));
    QVERIFY2(error.contains(QLatin1String("/nonexistent/dir/t.csv")), qPrintable(error));
    // Only the files asked for: no temporaries left behind.
    QCOMPARE(QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden).size(), 7);
  }

  void aWholeTakeMatchIsReducedForDrawing() {
    w_->comparePanel()->segmentCombo()->setCurrentIndex(0);  // whole takes
    w_->setWholeTakeBand(10.0);
    QSignalSpy done(w_.get(), &MainWindow::matchDone);
    w_->startMatch();
    QVERIFY(done.wait(180000));
    QVERIFY(done.first().at(0).toBool());
    const auto m = w_->lastMatch();
    QVERIFY(m->wholeTakes());
    const auto& c = m->cost_matrix;
    QCOMPARE(c.ref_frames, m->alignment.reference.length());
    QVERIFY(c.ref_frames > md::ui::kCostMatrixSide && c.tgt_frames > md::ui::kCostMatrixSide);
    QCOMPARE(c.rows, md::ui::kCostMatrixSide);  // 5128 x 4385 frames in 512 x 512 blocks
    QCOMPARE(c.cols, md::ui::kCostMatrixSide);
    auto* plot = w_->differencePlot();
    QCOMPARE(plot->result(), m);
    const size_t n = m->alignment.path.size();
    QVERIFY(n > 2000);
    // Each curve thinned for drawing, its peak kept.
    const auto series = plot->chart()->series();
    QCOMPARE(series.size(), 6);
    auto* s = qobject_cast<QLineSeries*>(series[1]);
    QVERIFY(s->count() <= 2000 && s->count() > 1000);
    const int marker = plot->shownMarkers()[1];
    double peak = 0, drawn = 0;
    for (size_t p = 0; p < n; ++p)
      if (std::isfinite(m->differences.at(p, marker)))
        peak = std::max(peak, double(m->differences.at(p, marker)));
    for (int k = 0; k < s->count(); ++k) drawn = std::max(drawn, s->at(k).y());
    QCOMPARE(drawn, peak);
    // Showing it is quick on the GUI thread (the costs were computed on the worker).
    QElapsedTimer t;
    t.start();
    plot->setResult(m);
    const qint64 plotMs = t.elapsed();
    w_->costMatrixView()->setResult(m);
    const qint64 ms = t.elapsed();
    qInfo("whole takes: path of %zu points, cost matrix %d x %d; shown in %lld ms (plot %lld)", n,
          c.rows, c.cols, static_cast<long long>(ms), static_cast<long long>(plotMs));
    QVERIFY2(ms < 150, "showing a whole-take result blocks the GUI thread");
    seek(static_cast<qint64>(n / 2));
    QVERIFY(plot->cursorLineVisible());
    QCOMPARE(w_->costMatrixView()->markedPathIndex(), static_cast<qint64>(n / 2));
    // Playing: each step moves the line; the plot repaints in a few ms.
    raise("differencesDock");
    QTest::qWait(100);
    t.restart();
    for (int k = 0; k < 40; ++k) {
      seek(static_cast<qint64>(n / 2) + 5 * k);
      plot->chartView()->viewport()->repaint();  // the whole plot, at once
    }
    const double perStep = t.elapsed() / 40.0;
    qInfo("a step repaints the long plot in %.1f ms", perStep);
    QVERIFY2(perStep < 40, "moving the cursor line repaints too much");
  }

  void aChangedTakeClearsThePlots() {
    auto* doc = w_->document();
    doc->setTake(Role::Target, doc->prepared(Role::Target));
    QVERIFY(!w_->differencePlot()->result());
    QVERIFY(w_->differencePlot()->chart()->series().isEmpty());
    QVERIFY(!w_->costMatrixView()->result());
    QString error;
    QVERIFY(!w_->differencePlot()->exportTable(dir_.filePath(QStringLiteral("x.csv")), &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!w_->costMatrixView()->exportImage(dir_.filePath(QStringLiteral("x.png")), &error));
  }
};

MD_UI_TEST_MAIN(TestPlots)
#include "test_plots.moc"
