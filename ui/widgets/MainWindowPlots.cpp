// The main window's plot docks ("Differences over time", "Joint angles",
// "Cost matrix", and beside them "Findings") and their exports, kept out of
// MainWindow.cpp. The plots observe the cursor themselves; the window feeds
// them each finished match, clears them when a take changes, and turns a
// click on a finding into the cursor at its span, its curve and span in the
// plots and its markers ringed in the 3D view. Every export goes through
// ui/report, the code `motiondiff-cli report` runs, so both write the same.
#include "widgets/MainWindow.h"

#include "analysis/ComparisonFindings.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "report/Describe.h"
#include "report/PdfReport.h"
#include "view/SceneView.h"
#include "widgets/AnglePlot.h"
#include "widgets/CostMatrixView.h"
#include "widgets/DifferencePlot.h"
#include "widgets/DisplayText.h"
#include "widgets/FindingsPanel.h"
#include "widgets/ReportExport.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

namespace md::ui {

namespace {

// The coach's notes for the report: those pinned inside the aligned motion
// of either take, with whose and when.
std::vector<std::string> coachNotes(const TakeDocument& doc, const MatchResult& r) {
  std::vector<std::string> out;
  for (Role role : kRoles) {
    const Segment& range = role == Role::Reference ? r.alignment.reference : r.alignment.target;
    const double rate = role == Role::Reference ? r.reference_rate_hz
                        : r.findings            ? r.findings->quantities.target_rate_hz
                                                : 0.0;
    for (const Note& n : doc.notes(role))
      if (n.frame >= range.start && n.frame <= range.end)
        out.push_back((role == Role::Reference ? "Expert, " : "Novice, ") +
                      frameText(n.frame, rate).toStdString() + ": " + n.text);
  }
  return out;
}

}  // namespace

void MainWindow::buildPlots() {
  plot_ = new DifferencePlot(cursor_, this);
  costView_ = new CostMatrixView(cursor_, this);
  auto* angles = angles_ = new AnglePlot(cursor_, this);
  angles->setObjectName(QStringLiteral("anglePlot"));
  auto* findings = findings_ = new FindingsPanel(this);
  findings->setObjectName(QStringLiteral("findingsPanel"));
  auto* plotDock = new QDockWidget(tr("Differences over time"), this);
  plotDock->setObjectName(QStringLiteral("differencesDock"));
  plotDock->setWidget(plot_);
  auto* angleDock = new QDockWidget(tr("Joint angles"), this);
  angleDock->setObjectName(QStringLiteral("anglesDock"));
  angleDock->setWidget(angles);
  auto* costDock = new QDockWidget(tr("Cost matrix"), this);
  costDock->setObjectName(QStringLiteral("costMatrixDock"));
  costDock->setWidget(costView_);
  auto* findingsDock = new QDockWidget(tr("Findings"), this);
  findingsDock->setObjectName(QStringLiteral("findingsDock"));
  findingsDock->setWidget(findings);
  addDockWidget(Qt::BottomDockWidgetArea, plotDock);
  // Findings beside the plots (split before tabifying: a tabbed dock cannot split).
  splitDockWidget(plotDock, findingsDock, Qt::Horizontal);
  tabifyDockWidget(plotDock, angleDock);
  tabifyDockWidget(plotDock, costDock);
  plotDock->raise();
  // The 3D view stays the largest thing on screen; the coach drags for more.
  resizeDocks({plotDock}, {210}, Qt::Vertical);
  resizeDocks({plotDock, findingsDock}, {640, 360}, Qt::Horizontal);

  QMenu* menu = exportMenu_;
  auto add = [menu](const QString& text, const char* name, const QString& tip) {
    QAction* a = menu->addAction(text);
    a->setObjectName(QString::fromLatin1(name));
    a->setStatusTip(tip);
    return a;
  };
  QAction* table = add(tr("Export difference &table\u2026"), "exportDifferenceTable",
                       tr("Every marker's difference along the aligned pair, as CSV"));
  QAction* plotImage = add(tr("Export difference &plot\u2026"), "exportDifferencePlot",
                           tr("The differences-over-time plot as PNG, SVG or PDF"));
  QAction* angleImage = add(tr("Export &joint-angle plot\u2026"), "exportAnglePlot",
                            tr("Both dancers' angle of the joint shown, with the expert "
                               "corridor, as PNG, SVG or PDF"));
  QAction* costImage = add(tr("Export &cost matrix\u2026"), "exportCostMatrix",
                           tr("The cost-matrix heat map with the path, as PNG, SVG or PDF"));
  QAction* everything =
      add(tr("Export &everything\u2026"), "exportEverything",
          tr("Plots, values, findings, aligned motions, video and report into one folder, as "
             "motiondiff-cli report writes them"));
  // File > Export report… (PDF), right after the Export menu.
  auto* reportAction = new QAction(tr("Export &report\u2026 (PDF)"), this);
  reportAction->setObjectName(QStringLiteral("exportReport"));
  reportAction->setStatusTip(
      tr("The A4 report for the dancer: the takes, a key frame, the top "
         "findings with their plots, your notes"));
  {
    const QList<QAction*> file = fileMenu_->actions();
    const qsizetype at = file.indexOf(exportMenu_->menuAction());
    fileMenu_->insertAction(at >= 0 && at + 1 < file.size() ? file[at + 1] : nullptr, reportAction);
  }
  const QList<QAction*> all = {table, plotImage, angleImage, costImage, everything, reportAction};
  auto enable = [all](const MatchResultPtr& r) {
    for (QAction* a : all) a->setEnabled(r != nullptr);
    // What needs the findings waits for them.
    for (QAction* a : {all[2], all[4], all[5]}) a->setEnabled(r && r->findings);
  };
  enable(nullptr);

  // Asks for a file name, then writes with `write` (bool(path, error*)).
  auto exportWith = [this](const QString& title, const QString& name, const QString& filter,
                           auto write) {
    QString chosen;
    QString path =
        QFileDialog::getSaveFileName(this, title, QDir(lastDir_).filePath(name), filter, &chosen);
    if (path.isEmpty()) return;
    // No suffix typed: the one of the chosen filter ("PNG image (*.png)").
    if (QFileInfo(path).suffix().isEmpty()) {
      const int star = chosen.indexOf(QLatin1String("*."));
      if (star >= 0)
        path += chosen.mid(star + 1, chosen.indexOf(QLatin1Char(')'), star) - star - 1);
    }
    lastDir_ = QFileInfo(path).absolutePath();
    QString error;
    if (write(path, &error))
      say(tr("Saved %1").arg(QFileInfo(path).fileName()), 6000);
    else
      reporter_(title, error);
  };
  const QString images = tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
  connect(table, &QAction::triggered, this, [this, exportWith] {
    exportWith(tr("Export difference table"), QStringLiteral("differences.csv"),
               tr("CSV table (*.csv)"),
               [this](const QString& p, QString* e) { return plot_->exportTable(p, e); });
  });
  connect(plotImage, &QAction::triggered, this, [this, exportWith, images] {
    exportWith(tr("Export difference plot"), QStringLiteral("differences.png"), images,
               [this](const QString& p, QString* e) { return plot_->exportImage(p, e); });
  });
  connect(angleImage, &QAction::triggered, this, [exportWith, images, angles] {
    exportWith(tr("Export joint-angle plot"), QStringLiteral("angles.png"), images,
               [angles](const QString& p, QString* e) { return angles->exportImage(p, e); });
  });
  connect(costImage, &QAction::triggered, this, [this, exportWith, images] {
    exportWith(tr("Export cost matrix"), QStringLiteral("cost-matrix.png"), images,
               [this](const QString& p, QString* e) { return costView_->exportImage(p, e); });
  });
  auto* exporter = exporter_ = new ReportExporter(this);
  exporter->setObjectName(QStringLiteral("reportExporter"));
  connect(everything, &QAction::triggered, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Export everything into a folder"), lastDir_);
    if (dir.isEmpty()) return;
    lastDir_ = dir;
    QString error;
    if (!exportEverything(dir, &error)) reporter_(tr("Export everything"), error);
  });
  connect(reportAction, &QAction::triggered, this, [this] {
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export report"), QDir(lastDir_).filePath(QStringLiteral("report.pdf")),
        tr("PDF document (*.pdf)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
    lastDir_ = QFileInfo(path).absolutePath();
    QString error;
    if (!exportReport(path, &error)) reporter_(tr("Export report"), error);
  });
  connect(exporter, &ReportExporter::finished, this,
          [this](bool ok, const QString& message, const QStringList& files) {
            if (ok)
              say(tr("Saved %n file(s)", nullptr, static_cast<int>(files.size())) +
                      (message.isEmpty() ? QString() : QStringLiteral(" \u2014 ") + message),
                  8000);
            else if (message != tr("cancelled"))
              reporter_(tr("Export"), message);
          });

  // A finding picked: the cursor to its span, its curve and span in the
  // plots, its markers ringed on both dancers.
  connect(findings, &FindingsPanel::findingActivated, this,
          [this, findings, angles, plotDock, angleDock](int k) {
            const MatchResultPtr r = findings->result();
            const analysis::Finding* f = findings->finding(k);
            if (!r || !f || r != session_->result()) return;
            const std::vector<double> t = report::pathTimes(r->alignment, r->reference_rate_hz);
            if (t.empty()) return;
            const size_t a = std::min(f->first_point, t.size() - 1);
            const size_t b = std::min(f->last_point, t.size() - 1);
            plot_->setHighlight(std::pair{t[a], t[b]});
            angles->setHighlight(report::Span{t[a], t[b]});
            using analysis::Quantity;
            if (f->quantity == Quantity::Angle) {
              angles->setJoint(f->item);
              angleDock->raise();
            } else {
              if (f->quantity == Quantity::Position || f->quantity == Quantity::Speed) {
                const int m =
                    r->findings->quantities.markers[static_cast<size_t>(f->item)].novice_marker;
                QList<int> shown = plot_->shownMarkers();
                if (m >= 0 && !shown.contains(m)) plot_->setShownMarkers(shown << m);
              }
              plotDock->raise();
            }
            const analysis::FindingMarkers hl =
                analysis::findingMarkers(*r->findings, *f, *r->reference, *r->compared);
            view_->setHighlightedMarkers(Role::Reference, hl.reference);
            view_->setHighlightedMarkers(Role::Target, hl.novice);
            cursor_->setStep(cursor_->stepOfPathIndex(static_cast<qint64>(a)));
            say(QString::fromStdString(f->text), 0);
          });

  // A new result, or none (a take changed: the old match no longer applies).
  connect(session_, &Session::resultChanged, this,
          [this, enable, angles, findings](const MatchResultPtr& r) {
            plot_->setResult(r);
            costView_->setResult(r);
            angles->setResult(r);
            findings->setResult(r);
            view_->setHighlightedMarkers(Role::Reference, {});
            view_->setHighlightedMarkers(Role::Target, {});
            enable(r);
          });
}

// The input of every report export: the last match and the coach's notes.
static report::ReportInput exportInput(const Session& session, const TakeDocument& doc) {
  report::ReportInput in = reportInput(session.result());
  if (const auto r = session.result()) in.notes = coachNotes(doc, *r);
  return in;
}

bool MainWindow::exportEverything(const QString& dir, QString* error) {
  return exporter_->start(exportInput(*session_, *document_), dir, {}, this, error);
}

bool MainWindow::exportReport(const QString& file, QString* error) {
  return exporter_->startPdf(exportInput(*session_, *document_), file, {}, this, error);
}

}  // namespace md::ui
