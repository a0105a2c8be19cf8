// The main window's plot docks ("Differences over time" and "Cost matrix") and
// their File > Export items, kept out of MainWindow.cpp. Both widgets observe
// the cursor themselves; the window only feeds them each finished match and
// clears them when a take changes.
#include "widgets/MainWindow.h"

#include "widgets/CostMatrixView.h"
#include "widgets/DifferencePlot.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

namespace md::ui {

void MainWindow::buildPlots() {
  plot_ = new DifferencePlot(cursor_, this);
  costView_ = new CostMatrixView(cursor_, this);
  auto* plotDock = new QDockWidget(tr("Differences over time"), this);
  plotDock->setObjectName(QStringLiteral("differencesDock"));
  plotDock->setWidget(plot_);
  auto* costDock = new QDockWidget(tr("Cost matrix"), this);
  costDock->setObjectName(QStringLiteral("costMatrixDock"));
  costDock->setWidget(costView_);
  addDockWidget(Qt::BottomDockWidgetArea, plotDock);
  tabifyDockWidget(plotDock, costDock);
  plotDock->raise();
  // The 3D view stays the largest thing on screen; the coach drags for more.
  resizeDocks({plotDock}, {210}, Qt::Vertical);

  QMenu* menu = exportMenu_;
  QAction* table = menu->addAction(tr("Export difference &table\u2026"));
  table->setObjectName(QStringLiteral("exportDifferenceTable"));
  table->setStatusTip(tr("Every marker's difference along the aligned pair, as CSV"));
  QAction* plotImage = menu->addAction(tr("Export difference &plot\u2026"));
  plotImage->setObjectName(QStringLiteral("exportDifferencePlot"));
  plotImage->setStatusTip(tr("The differences-over-time plot as PNG or SVG"));
  QAction* costImage = menu->addAction(tr("Export &cost matrix\u2026"));
  costImage->setObjectName(QStringLiteral("exportCostMatrix"));
  costImage->setStatusTip(tr("The cost-matrix heat map with the path, as PNG"));
  auto enable = [table, plotImage, costImage](bool on) {
    for (QAction* a : {table, plotImage, costImage}) a->setEnabled(on);
  };
  enable(false);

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
  connect(table, &QAction::triggered, this, [this, exportWith] {
    exportWith(tr("Export difference table"), QStringLiteral("differences.csv"),
               tr("CSV table (*.csv)"),
               [this](const QString& p, QString* e) { return plot_->exportTable(p, e); });
  });
  connect(plotImage, &QAction::triggered, this, [this, exportWith] {
    exportWith(tr("Export difference plot"), QStringLiteral("differences.png"),
               tr("PNG image (*.png);;SVG drawing (*.svg)"),
               [this](const QString& p, QString* e) { return plot_->exportImage(p, e); });
  });
  connect(costImage, &QAction::triggered, this, [this, exportWith] {
    exportWith(tr("Export cost matrix"), QStringLiteral("cost-matrix.png"), tr("PNG image (*.png)"),
               [this](const QString& p, QString* e) { return costView_->exportImage(p, e); });
  });

  // A new result, or none (a take changed: the old match no longer applies).
  connect(session_, &Session::resultChanged, this, [this, enable](const MatchResultPtr& r) {
    plot_->setResult(r);
    costView_->setResult(r);
    enable(r != nullptr);
  });
}

}  // namespace md::ui
