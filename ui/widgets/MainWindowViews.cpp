// The main window's view controls: 3D layouts, camera presets, the display
// mirror, the video panels and the video export. Kept apart from
// MainWindow.cpp so those features wire themselves in one call.
#include "model/AlignedCursor.h"
#include "model/Playback.h"
#include "model/TakeDocument.h"
#include "view/SceneView.h"
#include "widgets/MainWindow.h"
#include "widgets/VideoExport.h"
#include "widgets/VideoPanel.h"

#include <QAction>
#include <QActionGroup>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMenuBar>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QToolBar>

#include <memory>

namespace md::ui {

void MainWindow::buildViews() {
  QMenu* menu = viewMenu_;
  QToolBar* bar = addToolBar(tr("View"));
  bar->setObjectName(QStringLiteral("viewToolBar"));
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);

  // Layouts: one checked at a time.
  menu->addSeparator();
  auto* layouts = new QActionGroup(this);
  struct LayoutItem {
    SceneView::Layout layout;
    const char* name;
    QString text, tip;
  };
  const LayoutItem layoutItems[] = {
      {SceneView::Layout::SideBySide, "layoutSideBySide", tr("Side &by side"),
       tr("Both dancers where they were recorded: travel and turns show")},
      {SceneView::Layout::Overlay, "layoutOverlay", tr("&Overlay"),
       tr("Both dancers in their waist frame at one spot: posture only")},
      {SceneView::Layout::Ghost, "layoutGhost", tr("&Ghost"),
       tr("Overlay with the reference see-through over the target")},
  };
  for (const LayoutItem& it : layoutItems) {
    QAction* a = menu->addAction(it.text);
    a->setObjectName(QString::fromLatin1(it.name));
    a->setStatusTip(it.tip);
    a->setToolTip(it.tip);
    a->setCheckable(true);
    a->setChecked(view_->layout() == it.layout);
    layouts->addAction(a);
    const SceneView::Layout l = it.layout;
    connect(a, &QAction::triggered, view_, [this, l] { view_->setLayout(l); });
    bar->addAction(a);
  }

  // Camera presets, keys 1-4; the checked one is what Reset camera returns to.
  menu->addSeparator();
  bar->addSeparator();
  auto* cameras = new QActionGroup(this);
  struct CameraItem {
    SceneView::CameraPreset preset;
    const char* name;
    QString text, tip;
    Qt::Key key;
  };
  const CameraItem cameraItems[] = {
      {SceneView::CameraPreset::Front, "cameraFront", tr("&Front view"),
       tr("Look at both dancers from the front (the reference's heading)"), Qt::Key_1},
      {SceneView::CameraPreset::Side, "cameraSide", tr("&Side view"),
       tr("Look at both dancers from their right"), Qt::Key_2},
      {SceneView::CameraPreset::Top, "cameraTop", tr("&Top view"), tr("Look down on both dancers"),
       Qt::Key_3},
      {SceneView::CameraPreset::Follow, "cameraFollow", tr("F&ollow"),
       tr("Keep the current view and move it with the dancers"), Qt::Key_4},
  };
  for (const CameraItem& it : cameraItems) {
    QAction* a = menu->addAction(it.text);
    a->setObjectName(QString::fromLatin1(it.name));
    a->setShortcut(QKeySequence(it.key));
    a->setStatusTip(it.tip);
    a->setToolTip(QStringLiteral("%1 (%2)").arg(it.tip, QKeySequence(it.key).toString()));
    a->setCheckable(true);
    a->setChecked(view_->cameraPreset() == it.preset);
    cameras->addAction(a);
    const SceneView::CameraPreset p = it.preset;
    connect(a, &QAction::triggered, view_, [this, p] { view_->setCameraPreset(p); });
    bar->addAction(a);
  }

  // Display mirror of the target: checked by a mirrored match, so the
  // novice's reflected figure reads the same way round as the expert's.
  menu->addSeparator();
  bar->addSeparator();
  QAction* mirror = menu->addAction(tr("&Mirror the target"));
  mirror->setObjectName(QStringLiteral("mirrorTargetAction"));
  mirror->setCheckable(true);
  mirror->setStatusTip(tr("Show the novice reflected left/right (display only)"));
  mirror->setToolTip(mirror->statusTip());
  connect(mirror, &QAction::toggled, view_,
          [this](bool on) { view_->setMirrored(Role::Target, on); });
  connect(session_, &Session::resultChanged, mirror, [mirror](const MatchResultPtr& result) {
    if (result) mirror->setChecked(result->mirrored);
  });
  bar->addAction(mirror);

  // Video panels: one dock per take, hidden until a video is opened or the
  // menu item asks for them.
  QAction* videos = menu->addAction(tr("&Video panels"));
  videos->setObjectName(QStringLiteral("videoPanelsAction"));
  videos->setCheckable(true);
  videos->setStatusTip(tr("Show the videos recorded with the takes"));
  auto syncVideos = [this, videos] {
    const QSignalBlocker block(videos);
    videos->setChecked(videoDocks_[0]->isVisibleTo(this) || videoDocks_[1]->isVisibleTo(this));
  };
  for (Role r : kRoles) {
    auto* panel = new VideoPanel(r, document_, cursor_, this);
    auto* dock = new QDockWidget(tr("%1 video (%2)").arg(roleTitle(r), roleSubject(r)), this);
    dock->setObjectName(QStringLiteral("videoDock%1").arg(roleTitle(r)));
    dock->setWidget(panel);
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    dock->hide();
    videoPanels_[index(r)] = panel;
    videoDocks_[index(r)] = dock;
    connect(panel, &VideoPanel::videoOpened, dock, [dock, syncVideos] {
      dock->show();
      syncVideos();
    });
    connect(panel, &VideoPanel::videoFailed, this,
            [this](const QString& message) { say(message, 8000); });
    connect(dock, &QDockWidget::visibilityChanged, videos, syncVideos);
  }
  connect(videos, &QAction::toggled, this, [this](bool on) {
    for (QDockWidget* dock : videoDocks_) dock->setVisible(on);
  });
  bar->addAction(videos);

  // File > Export > Export video...
  videoExporter_ = new VideoExporter(view_, cursor_, this);
  QAction* exportVideo = exportMenu_->addAction(tr("Export &video\u2026"));
  exportVideo->setObjectName(QStringLiteral("exportVideoAction"));
  exportVideo->setStatusTip(
      tr("Write the 3D view over the aligned part (or the whole timeline) as an AVI video"));
  exportVideo->setEnabled(false);
  connect(cursor_, &AlignedCursor::timelineChanged, exportVideo, [this, exportVideo](qint64 steps) {
    exportVideo->setEnabled(steps > 0 && !videoExporter_->isRunning());
  });
  // Only an export the user started from the menu gets a message box; the
  // command line reports its own.
  auto fromMenu = std::make_shared<bool>(false);
  connect(exportVideo, &QAction::triggered, this, [this, exportVideo, fromMenu] {
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export video"), QDir(lastDir_).filePath(QStringLiteral("motiondiff.avi")),
        tr("AVI video (*.avi)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".avi");
    // Slow motion shows a dancer what real time hides.
    bool chosen = false;
    const QStringList speeds = {tr("1\u00D7 (real time)"), tr("0.75\u00D7"), tr("0.5\u00D7"),
                                tr("0.25\u00D7")};
    const QString pick =
        QInputDialog::getItem(this, tr("Export video"), tr("Speed:"), speeds, 0, false, &chosen);
    if (!chosen) return;
    const double speed = 1.0 - 0.25 * speeds.indexOf(pick);
    session_->playback()->stop();  // playback would move the cursor under the export
    QString error;
    if (!videoExporter_->start(path, 25.0, this, &error, speed)) {
      if (reporter_) reporter_(tr("Could not export the video"), error);
      return;
    }
    *fromMenu = true;
    exportVideo->setEnabled(false);
    say(tr("Exporting %1\u2026").arg(QFileInfo(path).fileName()));
  });
  // A new take or a new match changes the timeline under the export: stop it.
  connect(document_, &TakeDocument::takeChanged, videoExporter_, [this] {
    if (videoExporter_->isRunning()) videoExporter_->cancel();
  });
  connect(cursor_, &AlignedCursor::alignmentChanged, videoExporter_, [this] {
    if (videoExporter_->isRunning()) videoExporter_->cancel();
  });
  connect(videoExporter_, &VideoExporter::finished, this,
          [this, exportVideo, fromMenu](bool ok, const QString& message) {
            const bool tell = *fromMenu;
            *fromMenu = false;
            exportVideo->setEnabled(cursor_->stepCount() > 0);
            if (ok) {
              say(tr("Video export: %1").arg(message), 8000);
            } else if (videoExporter_->wasCancelled()) {
              say(tr("Video export cancelled"), 4000);
            } else {
              say(tr("Video export failed: %1").arg(message), 8000);
              if (tell && reporter_) reporter_(tr("Could not export the video"), message);
            }
          });
}

}  // namespace md::ui
