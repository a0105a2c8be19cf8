// motiondiff: the desktop face of MotionDiff. Everything lives in ui/; this
// only sets up Qt in the order VTK needs and hands over.
#include "startup/CommandLine.h"
#include "startup/GuiSession.h"
#include "view/SceneView.h"

#include <QApplication>

#include <cstdio>

int main(int argc, char** argv) {
  // Before QApplication: the GL format every QOpenGLWidget context gets
  // (VTK needs OpenGL 3.2 core; platform.md).
  md::ui::SceneView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("MotionDiff"));
  QApplication::setApplicationVersion(QStringLiteral(MOTIONDIFF_VERSION));
  QApplication::setOrganizationName(QStringLiteral("MotionDiff"));

  const auto parsed = md::ui::parseCommandLine(QApplication::arguments());
  using Action = md::ui::ParsedCommandLine::Action;
  switch (parsed.action) {
    case Action::Help:
      std::printf("%s", qUtf8Printable(parsed.message));
      return md::ui::kExitOk;
    case Action::Version:
      std::printf("motiondiff %s\n", MOTIONDIFF_VERSION);
      return md::ui::kExitOk;
    case Action::Error:
      std::fprintf(stderr, "motiondiff: %s", qUtf8Printable(parsed.message));
      return md::ui::kExitBadArguments;
    case Action::Run:
      break;
  }
  return md::ui::runGui(parsed.options);
}
