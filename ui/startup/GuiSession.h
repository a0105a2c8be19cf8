// Runs the GUI for parsed options: shows the main window, loads the takes
// and, in screenshot / export / quit mode, writes the PNG and the video and
// leaves once loading is done. Needs a QApplication (created after
// SceneView::setDefaultSurfaceFormat).
#pragma once

#include "startup/CommandLine.h"

namespace md::ui {

// Exit codes, as the CLI's: 0 ok, 2 a take was refused, 3 the screenshot
// could not be written, 4 the video could not be exported.
constexpr int kExitOk = 0;
constexpr int kExitBadArguments = 1;
constexpr int kExitRefused = 2;
constexpr int kExitScreenshotFailed = 3;
constexpr int kExitVideoFailed = 4;

int runGui(const GuiOptions& options);

}  // namespace md::ui
