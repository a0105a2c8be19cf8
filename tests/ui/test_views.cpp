// SceneView's layouts, mirror and camera presets, and the View menu that
// drives them: Overlay puts both pelvises at one spot (core's waist frame),
// side by side keeps the lab and separates takes of the same floor space,
// Ghost blends the reference, presets look from the front, side and top,
// Follow keeps the dancers where they are on screen, mirroring flips left and
// right. Also what one frame of each layout costs at 1280x720.
#include "analysis/PreparedTake.h"
#include "body/BodyModel.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"
#include "view/SceneView.h"
#include "widgets/MainWindow.h"

#include "Theme.h"
#include "UiTestSupport.h"

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMenu>
#include <QMenuBar>
#include <QMetaEnum>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using md::ui::MainWindow;
using md::ui::Role;
using md::ui::SceneView;
using Layout = SceneView::Layout;
using Preset = SceneView::CameraPreset;
using Point = SceneView::Point;

namespace {

// A rigid "dancer": markers at fixed body coordinates (right, forward, up)
// around the pelvis, which stands 1 m high at (x0 + travel * s, y0) and
// faces `heading_deg` (0: +x, 90: +y), turning by `turn_deg` over the take
// (s runs 0..1 over the frames).
struct BodyMarker {
  const char* name;
  std::array<double, 3> at;
};
constexpr std::array<BodyMarker, 9> kBody{{{"RFWT", {120, 60, 0}},
                                           {"LFWT", {-120, 60, 0}},
                                           {"RBWT", {100, -80, 0}},
                                           {"LBWT", {-100, -80, 0}},
                                           {"LWRA", {-350, 100, -50}},
                                           {"RWRA", {350, 100, -50}},
                                           {"HEAD", {0, 0, 700}},
                                           {"LTOE", {-100, 80, -950}},
                                           {"RTOE", {100, 80, -950}}}};
constexpr int kLeftWrist = 4;
constexpr int kHead = 6;
// The waist centroid in body coordinates (mean of the four waist markers).
constexpr std::array<double, 3> kWaistCentre{0, -10, 0};

std::shared_ptr<md::Take> dancer(const std::string& name, double x0, double y0, double heading_deg,
                                 double travel_mm = 0.0, double turn_deg = 0.0,
                                 int64_t frames = 101, double headBack_mm = 0.0) {
  auto t = std::make_shared<md::Take>();
  t->name = name;
  t->format = "synthetic";
  t->rate_hz = 100.0;
  for (const auto& m : kBody) {
    t->labels.emplace_back(m.name);
    t->names.emplace_back(m.name);
  }
  t->resize(frames, static_cast<int>(kBody.size()));
  for (int64_t f = 0; f < frames; ++f) {
    const double s = frames > 1 ? static_cast<double>(f) / static_cast<double>(frames - 1) : 0.0;
    const double a = (heading_deg + turn_deg * s) * std::numbers::pi / 180.0;
    const Eigen::Vector3d fwd(std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d pelvis(x0 + travel_mm * s, y0, 1000.0);
    for (size_t m = 0; m < kBody.size(); ++m) {
      auto b = kBody[m].at;
      if (static_cast<int>(m) == kHead) b[1] -= headBack_mm;
      const Eigen::Vector3d p =
          pelvis + b[0] * right + b[1] * fwd + b[2] * Eigen::Vector3d::UnitZ();
      t->positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(m)) = p.transpose();
      t->valid(f, static_cast<Eigen::Index>(m)) = true;
    }
  }
  return t;
}

md::body::WaistPoints waist() {
  auto point = [](int m) {
    md::body::BodyPoint p;
    p.terms = {{m, 1.0}};
    p.text = kBody[static_cast<size_t>(m)].name;
    return p;
  };
  md::body::WaistPoints w;
  w.kind = md::body::WaistKind::Four;
  w.right_front = point(0);
  w.left_front = point(1);
  w.right_back = point(2);
  w.left_back = point(3);
  return w;
}

Point raw(const md::Take& t, int64_t f, int m) {
  return {t.positions(f, 3 * m), t.positions(f, 3 * m + 1), t.positions(f, 3 * m + 2)};
}

double dist(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }
double dist(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point horizontal(const Point& p) {
  const double n = std::hypot(p[0], p[1]);
  return n > 0 ? Point{p[0] / n, p[1] / n, 0.0} : Point{0, 0, 0};
}
Point headingVector(double deg) {
  const double a = deg * std::numbers::pi / 180.0;
  return {std::cos(a), std::sin(a), 0.0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

class TestViews : public QObject {
  Q_OBJECT

  static void showView(SceneView& v, QSize size = {800, 600}) {
    v.resize(size);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
  }
  static void load(SceneView& v, Role r, const std::shared_ptr<md::Take>& t,
                   bool withWaist = true) {
    v.setTake(r, t);
    if (withWaist) v.setWaist(r, waist());
  }

 private slots:
  void overlayPutsBothPelvisesAtOneSpot() {
    SceneView v;
    showView(v);
    const auto ref = dancer("expert", -1500, 0, 90, 0, 40);
    const auto tgt = dancer("novice", 1500, 2500, 30, 0, -60);
    load(v, Role::Reference, ref);
    load(v, Role::Target, tgt);
    QVERIFY(v.hasWaist(Role::Reference) && v.hasWaist(Role::Target));
    v.showFrames(50, 50);
    QCOMPARE(v.layout(), Layout::SideBySide);
    v.grabFramebuffer();
    // Side by side: where the lab recorded them, far apart on screen.
    QCOMPARE(*v.displayedMarker(Role::Reference, kHead), raw(*ref, 50, kHead));
    const double apart = dist(v.toWidget(*v.displayedPelvis(Role::Reference)),
                              v.toWidget(*v.displayedPelvis(Role::Target)));
    qInfo("side by side: pelvises %.0f px apart", apart);
    QVERIFY(apart > 150);

    v.setLayout(Layout::Overlay);
    v.grabFramebuffer();
    const Point pr = *v.displayedPelvis(Role::Reference);
    const Point pt = *v.displayedPelvis(Role::Target);
    const double together = dist(v.toWidget(pr), v.toWidget(pt));
    qInfo("overlay: pelvises %.2f px apart", together);
    QVERIFY(together < 2.0);
    // core's p'' (T0 = I for this level pelvis): the head sits straight over
    // the waist centre whatever the dancer's heading and position.
    for (Role r : md::ui::kRoles) {
      const Point head = *v.displayedMarker(r, kHead);
      QVERIFY2(
          dist(head, {0.0 - kWaistCentre[0], 0.0 - kWaistCentre[1], pr[2] + 700}) < 1e-6,
          qPrintable(QStringLiteral("head at %1 %2 %3").arg(head[0]).arg(head[1]).arg(head[2])));
    }
    // Both dancers are drawn where the pelvis projects.
    QVERIFY(v.visibleMarkerCount(Role::Reference) == 9 && v.visibleMarkerCount(Role::Target) == 9);
    QVERIFY(v.note().isEmpty());
  }

  void sideBySideSeparatesTakesOfTheSameSpace() {
    SceneView v;
    showView(v);
    const auto ref = dancer("expert", 0, 0, 90);
    load(v, Role::Reference, ref);
    load(v, Role::Target, dancer("novice", 100, 50, 90));
    v.showFrames(10, 10);
    QVERIFY2(v.note().contains(QStringLiteral("shifted")), qPrintable(v.note()));
    // Shifted 1.5 m to the reference's left (-x for a dancer facing +y).
    const Point a = *v.displayedPelvis(Role::Reference);
    const Point b = *v.displayedPelvis(Role::Target);
    QVERIFY(std::abs((b[0] - a[0]) - (100 - 1500)) < 1e-6);
    QVERIFY(std::abs((b[1] - a[1]) - 50) < 1e-6);
    // Recorded apart: nothing to shift, nothing to say.
    const auto far = dancer("novice", 4000, 0, 90);
    load(v, Role::Target, far);
    v.showFrames(10, 10);
    QVERIFY(v.note().isEmpty());
    QCOMPARE(*v.displayedMarker(Role::Target, kHead), raw(*far, 10, kHead));
    // Another lab's origin (30 m off): brought beside the reference, and said.
    load(v, Role::Target, dancer("novice", 30000, 0, 90));
    v.showFrames(10, 10);
    QVERIFY2(v.note().contains(QStringLiteral("moved beside the expert")), qPrintable(v.note()));
    const Point c = *v.displayedPelvis(Role::Target);
    QVERIFY2(std::abs(c[0] - a[0]) < 3000 && std::abs(c[1] - a[1]) < 3000,
             qPrintable(QStringLiteral("target pelvis at %1 %2").arg(c[0]).arg(c[1])));
  }

  void ghostDrawsTheReferenceSeeThrough() {
    SceneView v;
    showView(v);
    load(v, Role::Reference, dancer("expert", 0, 0, 90));
    v.setLayout(Layout::Overlay);
    v.showFrames(20, -1);
    v.grabFramebuffer();  // fits the camera
    const QPointF at = v.toWidget(*v.displayedMarker(Role::Reference, kHead));
    const qreal dpr = v.devicePixelRatioF();
    const QPoint px(qRound(at.x() * dpr), qRound(at.y() * dpr));
    const QColor solid = v.grabFramebuffer().pixelColor(px);
    QCOMPARE(v.opacity(Role::Reference), 1.0);
    v.setLayout(Layout::Ghost);
    QCOMPARE(v.opacity(Role::Reference), 0.35);
    QCOMPARE(v.opacity(Role::Target), 1.0);  // the target stays solid under the ghost
    v.grabFramebuffer();
    v.showFrames(21, -1);  // new frames must not change the blend (glyph colours rebuilt)
    v.showFrames(20, -1);
    const QColor ghost = v.grabFramebuffer().pixelColor(px);
    v.showFrames(-1, -1);
    const QColor behind = v.grabFramebuffer().pixelColor(px);
    qInfo("head pixel: solid %s, ghost %s, background %s", qPrintable(solid.name()),
          qPrintable(ghost.name()), qPrintable(behind.name()));
    auto blended = [](int s, int b) { return 0.35 * s + 0.65 * b; };
    QVERIFY(std::abs(ghost.red() - blended(solid.red(), behind.red())) <= 8);
    QVERIFY(std::abs(ghost.green() - blended(solid.green(), behind.green())) <= 8);
    QVERIFY(std::abs(ghost.blue() - blended(solid.blue(), behind.blue())) <= 8);
    QVERIFY2(std::abs(ghost.blue() - solid.blue()) > 40, "the ghost is as opaque as the solid");
    // Over the target: the same posture but the head 60 mm further back, so
    // in Overlay the heads overlap on screen with the target's behind; the
    // ghost's pixel mixes the two dancers' colours.
    load(v, Role::Target, dancer("novice", 3000, 0, 90, 0, 0, 101, 60));
    v.setLayout(Layout::Overlay);
    v.resetCamera();
    v.showFrames(20, 20);
    v.grabFramebuffer();
    const QPointF at2 = v.toWidget(*v.displayedMarker(Role::Target, kHead));
    const QPoint px2(qRound(at2.x() * dpr), qRound(at2.y() * dpr));
    QVERIFY(dist(v.toWidget(*v.displayedMarker(Role::Reference, kHead)), at2) < 3);
    v.showFrames(20, -1);
    const QColor ref = v.grabFramebuffer().pixelColor(px2);
    v.showFrames(-1, 20);
    const QColor tgt = v.grabFramebuffer().pixelColor(px2);
    v.setLayout(Layout::Ghost);
    v.showFrames(20, 20);
    const QColor mixed = v.grabFramebuffer().pixelColor(px2);
    qInfo("over the target: reference %s, target %s, ghost %s", qPrintable(ref.name()),
          qPrintable(tgt.name()), qPrintable(mixed.name()));
    QVERIFY(std::abs(mixed.red() - blended(ref.red(), tgt.red())) <= 8);
    QVERIFY(std::abs(mixed.green() - blended(ref.green(), tgt.green())) <= 8);
    QVERIFY(std::abs(mixed.blue() - blended(ref.blue(), tgt.blue())) <= 8);
    v.setLayout(Layout::Overlay);
    QCOMPARE(v.opacity(Role::Reference), 1.0);
  }

  void presetsLookFromFrontSideAndTop() {
    SceneView v;
    showView(v);
    constexpr double kHeading = 30.0;
    load(v, Role::Reference, dancer("expert", 0, 0, kHeading));
    load(v, Role::Target, dancer("novice", 3000, 0, 200));
    v.showFrames(0, 0);
    v.grabFramebuffer();
    const Point fwd = headingVector(kHeading);
    const Point right{fwd[1], -fwd[0], 0.0};
    v.setCameraPreset(Preset::Front);
    const Point front = v.cameraDirection();
    // The camera stands in front of the reference and looks back at it.
    QVERIFY(dot(horizontal(front), fwd) < -0.999);
    v.setCameraPreset(Preset::Side);
    const Point side = v.cameraDirection();
    QVERIFY(dot(horizontal(side), right) < -0.999);
    v.setCameraPreset(Preset::Top);
    const Point top = v.cameraDirection();
    QVERIFY(top[2] < -0.999);                     // straight down -z
    QVERIFY(dot(v.cameraViewUp(), fwd) > 0.999);  // the dancer's front up the screen
    QVERIFY(std::abs(dot(front, side)) < 0.5);
    QVERIFY(std::abs(dot(front, top)) < 0.5);
    QVERIFY(std::abs(dot(side, top)) < 0.5);
    QCOMPARE(v.cameraPreset(), Preset::Top);
    // In the waist frame the front is +y, whatever the lab heading.
    v.setLayout(Layout::Overlay);
    v.setCameraPreset(Preset::Front);
    QVERIFY(dot(horizontal(v.cameraDirection()), {0, 1, 0}) < -0.999);
  }

  void followKeepsTheDancersInPlaceOnScreen() {
    SceneView v;
    showView(v);
    load(v, Role::Reference, dancer("expert", -2000, 0, 90, 2500));
    load(v, Role::Target, dancer("novice", -2000, 1500, 90, 2500));
    auto midpoint = [&v] {
      const Point a = *v.displayedPelvis(Role::Reference);
      const Point b = *v.displayedPelvis(Role::Target);
      return v.toWidget({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
    };
    v.showFrames(0, 0);
    v.setCameraPreset(Preset::Front);
    v.grabFramebuffer();
    const QPointF fixed0 = midpoint();
    v.showFrames(100, 100);
    v.grabFramebuffer();
    const double fixedMoved = dist(midpoint(), fixed0);

    v.showFrames(0, 0);
    v.setCameraPreset(Preset::Front);
    v.setCameraPreset(Preset::Follow);
    const Point dir = v.cameraDirection();
    v.grabFramebuffer();
    const QPointF follow0 = midpoint();
    v.showFrames(100, 100);
    v.grabFramebuffer();
    const double followMoved = dist(midpoint(), follow0);
    qInfo("2.5 m of travel: the midpoint moves %.1f px with a fixed camera, %.2f px following",
          fixedMoved, followMoved);
    QVERIFY(fixedMoved > 50);
    QVERIFY(followMoved < 1.0);
    QVERIFY(dot(v.cameraDirection(), dir) > 0.9999);  // translated, not turned
  }

  void mirrorFlipsLeftAndRight() {
    SceneView v;
    showView(v);
    const auto ref = dancer("expert", 500, 800, 60);
    load(v, Role::Reference, ref);
    v.showFrames(30, -1);
    const Point fwd = headingVector(60);
    const Point right{fwd[1], -fwd[0], 0.0};
    auto lateral = [&](const Point& p, const Point& pelvis) {
      return dot({p[0] - pelvis[0], p[1] - pelvis[1], p[2] - pelvis[2]}, right);
    };
    // Lab: about the take's mean sagittal plane (through the mean pelvis).
    const Point pelvis = *v.displayedPelvis(Role::Reference);
    const Point before = *v.displayedMarker(Role::Reference, kLeftWrist);
    QVERIFY(std::abs(lateral(before, pelvis) - -350) < 1e-6);
    v.setMirrored(Role::Reference, true);
    QVERIFY(v.isMirrored(Role::Reference));
    const Point after = *v.displayedMarker(Role::Reference, kLeftWrist);
    QVERIFY(std::abs(lateral(after, pelvis) - 350) < 1e-6);
    QVERIFY(std::abs(after[2] - before[2]) < 1e-9);
    // Waist frame: x (the dancer's right) changes sign about the pelvis.
    v.setLayout(Layout::Overlay);
    const Point mirrored = *v.displayedMarker(Role::Reference, kLeftWrist);
    v.setMirrored(Role::Reference, false);
    const Point plain = *v.displayedMarker(Role::Reference, kLeftWrist);
    QVERIFY(std::abs(plain[0] - -350) < 1e-6);
    QVERIFY(std::abs(mirrored[0] - 350) < 1e-6);
    QVERIFY(std::abs(mirrored[1] - plain[1]) < 1e-9);
    QVERIFY(std::abs(mirrored[2] - plain[2]) < 1e-9);
  }

  void takeWithoutWaistStaysInTheLab() {
    SceneView v;
    showView(v);
    const auto ref = dancer("expert", 700, 300, 90);
    load(v, Role::Reference, ref, false);
    auto bad = waist();
    bad.left_back.terms = {{42, 1.0}};  // a marker the take does not have
    load(v, Role::Target, dancer("novice", 3000, 0, 90), false);
    v.setWaist(Role::Target, bad);
    QVERIFY(!v.hasWaist(Role::Reference));
    QVERIFY(!v.hasWaist(Role::Target));
    v.setLayout(Layout::Ghost);
    v.showFrames(5, 5);
    QCOMPARE(*v.displayedMarker(Role::Reference, kHead), raw(*ref, 5, kHead));
    QVERIFY2(v.note().contains(QStringLiteral("Reference: no recognised marker set")),
             qPrintable(v.note()));
    QVERIFY(v.note().contains(QStringLiteral("Target: no recognised marker set")));
    // A new take drops the old waist.
    load(v, Role::Target, dancer("novice", 3000, 0, 90));
    QVERIFY(v.hasWaist(Role::Target));
    v.setTake(Role::Target, dancer("novice", 3000, 0, 90));
    QVERIFY(!v.hasWaist(Role::Target));
  }

  void legendIsDrawnInTheView() {
    SceneView v;
    showView(v);
    const QRect corner(0, v.height() - 50, 260, 50);
    v.showFrames(-1, -1);
    const QImage empty = v.grabFramebuffer();
    load(v, Role::Reference, dancer("expert", 0, 0, 90));
    v.showFrames(-1, -1);
    const QImage img = v.grabFramebuffer();
    // The text changes ("not loaded" goes), in light tints of the colours.
    int changed = 0;
    for (int y = corner.top(); y <= corner.bottom(); ++y)
      for (int x = corner.left(); x <= corner.right(); ++x)
        if (empty.pixel(x, y) != img.pixel(x, y)) ++changed;
    QVERIFY(changed > 50);
    int bluish = 0;
    for (int y = corner.top(); y <= corner.bottom(); ++y)
      for (int x = corner.left(); x <= corner.right(); ++x) {
        const QColor c = img.pixelColor(x, y);
        if (c.blue() > 200 && c.blue() > c.red() + 40) ++bluish;
      }
    QVERIFY2(bluish > 20, "no reference-coloured legend text");
  }

  void viewMenuDrivesTheView() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* view = w.sceneView();
    auto action = [&w](const char* name) {
      return w.findChild<QAction*>(QString::fromLatin1(name));
    };
    for (const char* name : {"layoutSideBySide", "layoutOverlay", "layoutGhost", "cameraFront",
                             "cameraSide", "cameraTop", "cameraFollow", "mirrorTargetAction",
                             "videoPanelsAction", "exportVideoAction"})
      QVERIFY2(action(name), name);
    QVERIFY(action("layoutSideBySide")->isChecked());
    action("layoutGhost")->trigger();
    QCOMPARE(view->layout(), Layout::Ghost);
    action("layoutOverlay")->trigger();
    QCOMPARE(view->layout(), Layout::Overlay);
    QVERIFY(!action("layoutGhost")->isChecked());
    // Keys 1-4 pick the camera.
    QCOMPARE(action("cameraTop")->shortcut(), QKeySequence(Qt::Key_3));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    view->setFocus();
    QTest::keyClick(view, Qt::Key_3);
    QCOMPARE(view->cameraPreset(), Preset::Top);
    QTest::keyClick(view, Qt::Key_4);
    QCOMPARE(view->cameraPreset(), Preset::Follow);
    QTest::keyClick(view, Qt::Key_2);
    QCOMPARE(view->cameraPreset(), Preset::Side);
    QVERIFY(action("cameraSide")->isChecked());
    action("mirrorTargetAction")->setChecked(true);
    QVERIFY(view->isMirrored(Role::Target));
    // Video docks: hidden at first, shown by the menu item.
    for (Role r : md::ui::kRoles) QVERIFY(!w.videoDock(r)->isVisible());
    action("videoPanelsAction")->trigger();
    for (Role r : md::ui::kRoles) QVERIFY(w.videoDock(r)->isVisible());
    action("videoPanelsAction")->trigger();
    for (Role r : md::ui::kRoles) QVERIFY(!w.videoDock(r)->isVisible());
    // File > Export > Export video..., in the shared export menu.
    auto* exportMenu = w.menuBar()->findChild<QMenu*>(QStringLiteral("exportMenu"));
    QVERIFY(exportMenu);
    QVERIFY(exportMenu->actions().contains(action("exportVideoAction")));
    QVERIFY(!action("exportVideoAction")->isEnabled());  // nothing loaded yet
  }

  // The GUI's real load: both demo takes with their marker sets, at the
  // playback resolution; what each layout costs per frame.
  void frameCostOfEachLayout() {
    md::analysis::MatchSettings settings;
    const auto ref = std::make_shared<md::analysis::PreparedTake>(md::analysis::loadPreparedTake(
        md::test::demoPath("15.c3d").toStdString(), std::nullopt, settings));
    const auto tgt = std::make_shared<md::analysis::PreparedTake>(md::analysis::loadPreparedTake(
        md::test::demoPath("ll_qq_02_2.c3d").toStdString(), std::nullopt, settings));
    SceneView v;
    showView(v, {1280, 720});
    for (const auto& [role, p] : {std::pair{Role::Reference, ref}, std::pair{Role::Target, tgt}}) {
      v.setTake(role, md::ui::TakePtr(p, &p->take));
      v.setBones(role, p->model.links);
      v.setWaist(role, p->model.waist);
      QVERIFY(v.hasWaist(role));
    }
    v.setFinishForTiming(true);
    constexpr int kFrames = 30;
    const qint64 start = 1200;
    for (Layout layout : {Layout::SideBySide, Layout::Overlay, Layout::Ghost}) {
      v.setLayout(layout);
      v.showFrames(start, start);
      v.grabFramebuffer();
      QTest::qWait(100);
      std::vector<double> render, paint;
      int n = 0;
      auto conn = connect(&v, &SceneView::frameRendered, this, [&] {
        render.push_back(v.lastTiming().render_ms);
        paint.push_back(v.lastTiming().paint_ms);
        if (++n < kFrames) v.showFrames(start + n, start + n);
      });
      // Each rendered frame asks for the next, as playback does: the period
      // includes Qt's composition and buffer swap (the whole frame).
      QElapsedTimer period;
      period.start();
      v.showFrames(start, start);
      QTRY_VERIFY_WITH_TIMEOUT(n >= kFrames, 60000);
      const double whole = period.nsecsElapsed() * 1e-6 / kFrames;
      disconnect(conn);
      qInfo(
          "%s at 1280x720, demo takes (%d + %d markers, %d + %d bones): Render() median %.1f ms "
          "(min %.1f), paintGL median %.1f ms (min %.1f), frame period with Qt %.1f ms",
          QMetaEnum::fromType<Layout>().valueToKey(static_cast<int>(layout)),
          v.visibleMarkerCount(Role::Reference), v.visibleMarkerCount(Role::Target),
          v.boneCount(Role::Reference), v.boneCount(Role::Target), median(render),
          *std::min_element(render.begin(), render.end()), median(paint),
          *std::min_element(paint.begin(), paint.end()), whole);
      QVERIFY(v.visibleMarkerCount(Role::Reference) > 20 &&
              v.visibleMarkerCount(Role::Target) > 20);
      QVERIFY(median(paint) >= median(render));
      QVERIFY2(median(paint) < 500.0, "a frame takes longer than half a second");
    }
  }
};

MD_UI_TEST_MAIN(TestViews)
#include "test_views.moc"
