// The GUI's command line, parsed apart from running it so it can be tested:
//   motiondiff [REFERENCE [TARGET] | PROJECT.motiondiff] [--demo] [--reference-segments CSV]
//              [--target-segments CSV] [--segment LABEL] [--mirror MODE] [--bvh-unit U]
//              [--no-match] [--frame N] [--size WxH] [--screenshot PATH]
//              [--layout side|overlay|ghost] [--camera front|side|top|follow]
//              [--export-video PATH] [--quit]
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

namespace md::ui {

struct GuiOptions {
  QString reference;          // expert's take
  QString target;             // novice's take
  QString project;            // a .motiondiff project (instead of REFERENCE TARGET)
  bool demo = false;          // load the bundled demo takes (MOTIONDIFF_DEMO_DIR)
  QString referenceSegments;  // segment files (empty: TAKE.csv beside the take)
  QString targetSegments;
  QString segment;                            // reference motion to match (first with this label)
  QString mirror = QStringLiteral("either");  // off, on, either
  QString criterion;                          // empty: the engine's default (MatchSettings{})
  int markers = 0;                            // 0: the engine's default
  double bvhUnitMm = 0;                       // millimetres per BVH unit; 0: the engine's default
  bool match = true;                          // match once both takes are loaded
  QString screenshot;       // PNG of the whole window, written once loading and matching are done
  QString exportVideo;      // AVI of the 3D view (aligned part), written after the screenshot
  double videoSpeed = 1.0;  // 0.25-1: the exported dance slowed down
  bool quit = false;        // exit once loading (and the screenshot, the video) is done
  qint64 frame = -1;        // the reference frame (0-based) to show after loading; -1: the start
  QSize size{1280, 800};
  QString layout = QStringLiteral("side");   // 3D layout: side, overlay, ghost
  QString camera = QStringLiteral("front");  // camera preset: front, side, top, follow
};

struct ParsedCommandLine {
  enum class Action { Run, Help, Version, Error } action = Action::Run;
  GuiOptions options;
  QString message;  // help text, version or error
};

ParsedCommandLine parseCommandLine(const QStringList& arguments);

// The demo takes: 15.c3d (expert) and ll_qq_02_2.c3d (novice), Cha-cha.
QString demoReferencePath();
QString demoTargetPath();

}  // namespace md::ui
