#include "startup/GuiSession.h"

#include "analysis/Comparison.h"
#include "analysis/SettingNames.h"
#include "features/Criterion.h"

#include "model/AlignedCursor.h"
#include "view/SceneView.h"
#include "widgets/ComparePanel.h"
#include "widgets/MainWindow.h"
#include "widgets/VideoExport.h"

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QTimer>

#include <cstdio>
#include <memory>

namespace md::ui {

int runGui(const GuiOptions& o) {
  MainWindow window;
  const bool unattended = o.quit || !o.screenshot.isEmpty() || !o.exportVideo.isEmpty();
  int exitCode = kExitOk;
  if (unattended) {
    // Nobody is there to close a modal box: say it on stderr and remember.
    window.setErrorReporter([&exitCode](const QString&, const QString& text) {
      std::fprintf(stderr, "motiondiff: %s\n", qUtf8Printable(text));
      exitCode = kExitRefused;
    });
  }
  window.resize(o.size);
  // Remembered geometry, folder, recent files (deterministic when unattended).
  if (!unattended) window.restoreSettings();
  window.show();
  // After a crash, the last session first (asked; nothing given on the
  // command line is lost: it loads after, replacing the restored takes).
  if (!unattended && o.reference.isEmpty() && o.target.isEmpty() && o.project.isEmpty())
    window.offerRecovery();

  // The command line's words were checked by parseCommandLine (core's vocabulary).
  Session* session = window.session();
  if (const auto m =
          analysis::tryParseWord<analysis::MatchSettings::Mirror>(o.mirror.toStdString()))
    session->setMirror(*m);
  if (const auto c = analysis::tryParseWord<features::Criterion>(o.criterion.toStdString()))
    session->setCriterion(*c);
  if (o.markers > 0) session->setMarkers(o.markers);
  if (o.bvhUnitMm > 0) session->setBvhUnit(o.bvhUnitMm);
  // Through the View menu's actions, so the menu shows what the view does.
  const QString layoutAction = o.layout == "overlay" ? QStringLiteral("layoutOverlay")
                               : o.layout == "ghost" ? QStringLiteral("layoutGhost")
                                                     : QStringLiteral("layoutSideBySide");
  const QString cameraAction =
      QStringLiteral("camera%1")
          .arg(o.camera.left(1).toUpper() + o.camera.mid(1));  // cameraFront, cameraSide, ...
  for (const QString& name : {layoutAction, cameraAction})
    if (auto* a = window.findChild<QAction*>(name)) a->trigger();

  // The screenshot waits for three things: loading finished, the match (if
  // one runs) finished, and the GL view initialised and drawn once (before
  // that there is no framebuffer to grab).
  struct State {
    bool loaded = false;
    bool matched = false;
    bool started = false;  // the start-up match runs once, not after later loads
    bool drawn = false;
    bool done = false;
  };
  auto st = std::make_shared<State>();
  auto finish = [&window, &o, &exitCode, st] {
    if (st->done || !st->loaded || !st->matched || !st->drawn) return;
    st->done = true;
    if (o.frame >= 0) {
      window.cursor()->setStep(window.cursor()->stepOfFrame(Role::Reference, o.frame));
      window.sceneView()->resetCamera();  // fit the dancers where they are now
    }
    if (!o.screenshot.isEmpty()) {
      QString error;
      if (window.saveScreenshot(o.screenshot, &error)) {
        const auto t = window.sceneView()->lastTiming();
        // The summary line `motiondiff-cli compare` prints (core's), then the time.
        if (const auto m = window.lastMatch())
          std::printf("motiondiff: %s\nmotiondiff: matched in %.2f s\n",
                      analysis::summaryLine(*m).c_str(), m->elapsed_ms / 1000.0);
        std::printf("motiondiff: wrote %s (render %.1f ms, paint %.1f ms)\n",
                    qUtf8Printable(QFileInfo(o.screenshot).absoluteFilePath()), t.render_ms,
                    t.paint_ms);
      } else {
        std::fprintf(stderr, "motiondiff: could not write %s: %s\n", qUtf8Printable(o.screenshot),
                     qUtf8Printable(error));
        if (exitCode == kExitOk) exitCode = kExitScreenshotFailed;
      }
    }
    if (!o.exportVideo.isEmpty()) {
      // Runs on the event loop (one frame per tick); quits when it ends.
      VideoExporter* exporter = window.videoExporter();
      QObject::connect(exporter, &VideoExporter::finished, &window,
                       [&o, &exitCode](bool ok, const QString& message) {
                         if (ok) {
                           std::printf("motiondiff: %s\n", qUtf8Printable(message));
                         } else {
                           std::fprintf(stderr, "motiondiff: could not export %s: %s\n",
                                        qUtf8Printable(o.exportVideo), qUtf8Printable(message));
                           if (exitCode == kExitOk) exitCode = kExitVideoFailed;
                         }
                         if (o.quit) QCoreApplication::exit(exitCode);
                       });
      QString error;
      if (exporter->start(o.exportVideo, 25.0, &window, &error, o.videoSpeed)) return;
      std::fprintf(stderr, "motiondiff: could not export %s: %s\n", qUtf8Printable(o.exportVideo),
                   qUtf8Printable(error));
      if (exitCode == kExitOk) exitCode = kExitVideoFailed;
    }
    if (o.quit) QCoreApplication::exit(exitCode);
  };
  QObject::connect(window.sceneView(), &SceneView::frameRendered, &window, [st, finish] {
    st->drawn = true;
    // Queued: never grab from inside paintGL.
    QTimer::singleShot(0, finish);
  });
  QObject::connect(&window, &MainWindow::matchDone, &window, [&window, st, finish](bool) {
    // A project may follow its match with the target motion it picked.
    st->matched = !window.matcher()->isRunning();
    QTimer::singleShot(0, finish);
  });
  QObject::connect(window.loader(), &TakeLoader::idle, &window, [&window, &o, st, finish] {
    if (st->started) return;
    st->started = true;
    st->loaded = true;
    // Matching starts once both takes are in, so a new user sees the
    // comparison at once.
    if (o.match && o.project.isEmpty() && window.matchAction()->isEnabled()) {
      if (!o.segment.isEmpty() && !window.selectReferenceSegment(o.segment))
        std::fprintf(stderr, "motiondiff: no reference segment labelled %s; matching %s\n",
                     qUtf8Printable(o.segment), "the selected one");
      window.startMatch();
    } else {
      st->matched = !window.matcher()->isRunning();  // a project matches by itself
    }
    QTimer::singleShot(0, finish);
  });

  if (!o.reference.isEmpty()) window.openTake(Role::Reference, o.reference, o.referenceSegments);
  if (!o.target.isEmpty()) window.openTake(Role::Target, o.target, o.targetSegments);
  if (!o.project.isEmpty() && !window.openProject(o.project)) st->loaded = st->matched = true;
  if (o.reference.isEmpty() && o.target.isEmpty() && o.project.isEmpty())
    st->loaded = st->matched = true;

  const int rc = QApplication::exec();
  return rc != 0 ? rc : exitCode;
}

}  // namespace md::ui
