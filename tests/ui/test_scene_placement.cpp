// The 3D view's placement geometry without a GL context (view/ScenePlacement):
// the overlay shows exactly core's waist-frame coordinates p'', the display
// mirror is a reflection that keeps the dancer in place, two takes of one lab
// share a floor and partners a few metres apart do not.
#include "view/ScenePlacement.h"

#include "analysis/PreparedTake.h"
#include "body/WaistFrame.h"

#include <Eigen/LU>
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace md::ui::placement;

namespace {

Bounds box(double x0, double y0, double x1, double y1) {
  Bounds b;
  b.addPoint({x0, y0, 0.0});
  b.addPoint({x1, y1, 1800.0});
  return b;
}

const md::analysis::PreparedTake& expert() {
  static const md::analysis::PreparedTake t = md::analysis::loadPreparedTake(
      QStringLiteral(MOTIONDIFF_DEMO_DIR "/15.c3d").toStdString(), std::nullopt, {});
  return t;
}

}  // namespace

class TestScenePlacement : public QObject {
  Q_OBJECT

 private slots:
  void takesOfOneLabShareAFloorAndPartnersApartDoNot() {
    QVERIFY(shareFloor(box(0, 0, 4000, 3000), box(500, 200, 4200, 3100)));
    QVERIFY(!shareFloor(box(0, 0, 1000, 1000), box(3000, 0, 4000, 1000)));
    // Overlapping, but by less than half of the smaller floor.
    QVERIFY(!shareFloor(box(0, 0, 2000, 2000), box(1500, 0, 3500, 2000)));
    QVERIFY(!shareFloor(Bounds{}, box(0, 0, 1, 1)));
  }

  void sideBySideStepsAsideBringsBesideOrLeavesAsDanced() {
    const Vec3 right(1, 0, 0);
    // One lab's floor: the target steps 1.5 m aside.
    auto p = sideBySide(box(0, 0, 4000, 3000), box(500, 200, 4200, 3100), right, 1500);
    QCOMPARE(p.how, SideBySide::SteppedAside);
    QVERIFY((p.offset - Vec3(-1500, 0, 0)).norm() < 1e-9);
    // Partners 1 m apart: where they danced.
    p = sideBySide(box(0, 0, 1000, 1000), box(2000, 0, 3000, 1000), right, 1500);
    QCOMPARE(p.how, SideBySide::AsRecorded);
    QVERIFY(p.offset.norm() == 0.0);
    // Another lab's origin, 6.4 m between the floors: its floor's centre is brought to the
    // reference's, then 1.5 m aside.
    const Bounds ref = box(0, 0, 1000, 1000), far = box(-6000, -5000, -5000, -4000);
    p = sideBySide(ref, far, right, 1500);
    QCOMPARE(p.how, SideBySide::BroughtBeside);
    QVERIFY(std::abs(p.apart_mm - std::hypot(6000.0, 5000.0)) < 1e-9);
    const Bounds moved = transformed(far, Placement{Mat3::Identity(), p.offset});
    QVERIFY(std::abs((moved.lo[0] + moved.hi[0]) / 2 - (500 - 1500)) < 1e-9);
    QVERIFY(std::abs((moved.lo[1] + moved.hi[1]) / 2 - 500) < 1e-9);
    // A take whose floor is 0.75 m up (a BVH root above the ground) stands on
    // the reference's floor.
    Bounds high;
    high.addPoint({2000, 0, 750});
    high.addPoint({3000, 1000, 2500});
    p = sideBySide(ref, high, right, 1500);
    QCOMPARE(p.how, SideBySide::BroughtBeside);
    QVERIFY(std::abs(transformed(high, Placement{Mat3::Identity(), p.offset}).lo[2]) < 1e-9);
    QCOMPARE(sideBySide(Bounds{}, ref, right, 1500).how, SideBySide::AsRecorded);
    // With where each starts: the target's start lands 1.5 m beside the reference's.
    p = sideBySide(ref, far, right, 1500, Vec3(100, 200, 0), Vec3(-5900, -4900, 0));
    QVERIFY((Vec3(-5900, -4900, 0) + p.offset - Vec3(100 - 1500, 200, 0)).norm() < 1e-9);
  }

  void yUpTakesStandUpRightHanded() {
    md::Take t;
    t.resize(1, 1);
    t.positions.row(0) << 1.0, 2.0, 3.0;
    t.valid(0, 0) = true;
    t.vertical = md::Axis::Y;
    const Vec3 p = toZUp(t, 0, 0);
    QCOMPARE(p, Vec3(1.0, -3.0, 2.0));  // height (y) becomes z, depth flips sign
    const Bounds b = takeBounds(t);
    QCOMPARE(b.hi[2], 2.0);
  }

  void takeBoundsEqualPointByPointBounds() {
    // The one-pass bounds against toZUp point by point, for every vertical
    // axis, with gaps, NaN flagged valid and infinities in the take.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2000.0, 2000.0);
    for (const md::Axis axis : {md::Axis::X, md::Axis::Y, md::Axis::Z}) {
      md::Take t;
      t.resize(300, 7);
      t.vertical = axis;
      for (Eigen::Index f = 0; f < 300; ++f)
        for (int m = 0; m < 7; ++m) {
          for (int c = 0; c < 3; ++c) t.positions(f, 3 * m + c) = u(rng);
          t.valid(f, m) = (f + m) % 11 != 0;
        }
      t.positions(5, 4) = std::nan("");
      t.valid(5, 1) = true;
      t.positions(9, 0) = std::numeric_limits<double>::infinity();
      t.valid(9, 0) = true;
      Bounds brute;
      for (Eigen::Index f = 0; f < 300; ++f)
        for (int m = 0; m < 7; ++m)
          if (shown(t, f, m)) brute.addPoint(arr(toZUp(t, f, m)));
      const Bounds b = takeBounds(t);
      for (int i = 0; i < 3; ++i) {
        QCOMPARE(b.lo[i], brute.lo[i]);
        QCOMPARE(b.hi[i], brute.hi[i]);
      }
    }
    QVERIFY(takeBounds(md::Take{}).empty());
  }

  void theOverlayShowsCoresWaistFrameCoordinates() {
    const auto& p = expert();
    const DancerGeometry g = dancerGeometry(p.take, p.model.waist, takeBounds(p.take));
    QVERIFY(g.waistOk);
    QVERIFY(g.heading.has_value());
    const int64_t last = p.take.frameCount() - 1;
    const auto wc = md::body::toWaistFrame(p.take, p.model, 0, last);
    for (int64_t f : {int64_t{100}, last / 2, last - 10}) {
      const auto pose = md::body::waistPose(p.take, p.model.waist, f);
      QVERIFY(pose.has_value());
      const Placement pl = overlayPlacement(*pose, g.T0, false, 1000.0);
      for (int m : {0, 10, 30}) {
        if (!shown(p.take, f, m)) continue;
        const Vec3 scene = pl.apply(toZUp(p.take, f, m));
        const Vec3 core = wc.pos.block<1, 3>(f, 3 * m).transpose();
        QVERIFY2((scene - Vec3(0, 0, 1000.0) - core).norm() < 1e-6,
                 qPrintable(QStringLiteral("frame %1 marker %2").arg(f).arg(m)));
      }
      // The pelvis stands at the common spot; mirrored, x flips about it.
      const Vec3 pelvis = pl.apply(pose->G);
      QVERIFY((pelvis - Vec3(0, 0, 1000.0)).norm() < 1e-9);
      const Placement mirrored = overlayPlacement(*pose, g.T0, true, 1000.0);
      const Vec3 a = pl.apply(toZUp(p.take, f, 0)), b = mirrored.apply(toZUp(p.take, f, 0));
      QVERIFY(std::abs(a.x() + b.x()) < 1e-9 && std::abs(a.y() - b.y()) < 1e-9);
    }
  }

  void theLabMirrorIsAReflectionThatKeepsTheDancerInPlace() {
    DancerGeometry g;
    g.centre = Vec3(2000, 500, 0);
    g.heading = Vec3(0, 1, 0);
    const Placement pl = labPlacement(g, true, Vec3::Zero());
    QVERIFY(std::abs(pl.M.determinant() + 1.0) < 1e-12);
    // The centre and the heading line through it stay; twice is nothing.
    QVERIFY((pl.apply(g.centre) - g.centre).norm() < 1e-9);
    QVERIFY((pl.apply(g.centre + 700 * *g.heading) - (g.centre + 700 * *g.heading)).norm() < 1e-9);
    const Vec3 q(2300, 900, 1200);
    QVERIFY((pl.apply(pl.apply(q)) - q).norm() < 1e-9);
    QVERIFY(std::abs(pl.apply(q).x() - 1700) < 1e-9);
    // The side-by-side shift comes after the reflection.
    const Placement shifted = labPlacement(g, false, Vec3(-1500, 0, 0));
    QVERIFY((shifted.apply(q) - (q + Vec3(-1500, 0, 0))).norm() < 1e-12);
    const Bounds b = transformed(box(0, 0, 100, 100), shifted);
    QCOMPARE(b.lo[0], -1500.0);
  }
};

QTEST_GUILESS_MAIN(TestScenePlacement)
#include "test_scene_placement.moc"
