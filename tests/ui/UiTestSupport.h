// Shared helpers of the GUI tests (header only: every tests/ui/*.cpp is its
// own executable).
#pragma once

#include "io/Take.h"
#include "model/TakeDocument.h"
#include "view/SceneView.h"
#include "widgets/MainWindow.h"

#include <QApplication>
#include <QColor>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>

// QTEST_MAIN creates the QApplication itself, too early for the GL format VTK
// needs; this main sets it first.
#define MD_UI_TEST_MAIN(TestClass)                \
  int main(int argc, char** argv) {               \
    md::ui::SceneView::setDefaultSurfaceFormat(); \
    QApplication app(argc, argv);                 \
    app.setAttribute(Qt::AA_Use96Dpi, true);      \
    TestClass tc;                                 \
    QTEST_SET_MAIN_SOURCE_PATH                    \
    return QTest::qExec(&tc, argc, argv);         \
  }

namespace md::test {

// A standing "dancer": `markers` markers on a 1.7 m column around (x0, y0),
// swaying along x over time so every frame differs. Marker 0 is a gap in
// every 10th frame, marker 1 is NaN-but-flagged-valid in frame 0 (a reader
// bug the view must survive).
inline std::shared_ptr<md::Take> syntheticTake(const std::string& name, int64_t frames, int markers,
                                               double rate_hz, double x0, double y0 = 0.0) {
  auto t = std::make_shared<md::Take>();
  t->name = name;
  t->format = "synthetic";
  t->rate_hz = rate_hz;
  for (int m = 0; m < markers; ++m) {
    std::string label = "M";  // not "M" + to_string(): GCC 12 warns falsely (-Wrestrict)
    label += std::to_string(m);
    t->labels.push_back(label);
    t->names.push_back(label);
  }
  t->resize(frames, markers);
  for (int64_t f = 0; f < frames; ++f) {
    const double sway = 100.0 * std::sin(static_cast<double>(f) / rate_hz);
    for (int m = 0; m < markers; ++m) {
      const double a = 2.0 * std::numbers::pi * m / 5.0;
      t->positions(f, 3 * m + 0) = x0 + sway + 150.0 * std::cos(a);
      t->positions(f, 3 * m + 1) = y0 + 150.0 * std::sin(a);
      t->positions(f, 3 * m + 2) = 100.0 + 1600.0 * m / std::max(1, markers - 1);
      t->valid(f, m) = true;
    }
    if (f % 10 == 0 && markers > 0) {
      t->valid(f, 0) = false;
      t->positions.block(f, 0, 1, 3).setConstant(std::nan(""));
    }
  }
  if (frames > 0 && markers > 1) t->positions(0, 3 + 2) = std::nan("");
  return t;
}

// Pixels in `region` whose hue is within `hueTol` degrees of `ref`'s, and
// saturated and bright enough to be a lit marker (not the grey grid, the
// dark background or a white highlight).
inline int countHue(const QImage& image, const QColor& ref, QRect region = {}, int hueTol = 14) {
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  if (region.isNull()) region = img.rect();
  region &= img.rect();
  const int h0 = ref.hsvHue();
  int n = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = region.left(); x <= region.right(); ++x) {
      const QColor c(line[x]);
      if (c.hsvSaturationF() < 0.45f || c.valueF() < 0.25f) continue;
      int dh = std::abs(c.hsvHue() - h0);
      dh = std::min(dh, 360 - dh);
      if (dh <= hueTol) ++n;
    }
  }
  return n;
}

// The longest gap between the ticks of a 10 ms timer on the GUI thread while
// it lives: how long the window could not respond.
struct LatencyProbe {
  QTimer timer;
  QElapsedTimer clock;
  qint64 last = 0, maxGap = 0;
  int ticks = 0;
  LatencyProbe() {
    timer.setInterval(10);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = clock.elapsed();
      maxGap = std::max(maxGap, now - last);
      last = now;
      ++ticks;
    });
    clock.start();
    timer.start();
  }
  // The longest gap so far, counting the one still open.
  qint64 block() const { return std::max(maxGap, clock.elapsed() - last); }
};

// MB of a /proc/self/status line ("VmRSS", "VmHWM"); -1 when absent.
inline double statusMB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k = std::string(key) + ":";
  while (std::getline(in, line))
    if (line.rfind(k, 0) == 0) return std::stod(line.substr(k.size())) / 1024.0;
  return -1;
}

inline QString demoPath(const char* file) {
  return QDir(QStringLiteral(MOTIONDIFF_DEMO_DIR)).filePath(QString::fromLatin1(file));
}

// Loads the two demo takes (expert 15.c3d, novice ll_qq_02_2.c3d) into `w`
// on its worker and waits until both are in; false when loading timed out or
// a take was refused (the window's error reporter has the message).
inline bool loadDemoTakes(md::ui::MainWindow& w) {
  QSignalSpy idle(w.loader(), &md::ui::TakeLoader::idle);
  w.openTake(md::ui::Role::Reference, demoPath("15.c3d"));
  w.openTake(md::ui::Role::Target, demoPath("ll_qq_02_2.c3d"));
  return (w.loader()->pending() == 0 || idle.wait(120000)) && w.document()->hasBoth();
}

}  // namespace md::test
