// SceneView: VTK embedded in a QOpenGLWidget draws both dancers' markers in
// their colours, hides gaps, follows the frames it is given; and what one
// frame costs at 1280x720.
#include "view/SceneView.h"

#include "Theme.h"
#include "UiTestSupport.h"

#include <QElapsedTimer>
#include <QSignalSpy>

#include <algorithm>
#include <vector>

using md::ui::Role;
using md::ui::SceneView;

namespace {

struct Blob {
  int count = 0;
  double meanX = 0.0;
};

Blob blob(const QImage& img, const QColor& c) {
  const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
  Blob b;
  double sx = 0;
  for (int x = 0; x < rgb.width(); ++x) {
    const int n = md::test::countHue(rgb, c, QRect(x, 0, 1, rgb.height()));
    b.count += n;
    sx += static_cast<double>(x) * n;
  }
  if (b.count) b.meanX = sx / b.count;
  return b;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

class TestSceneView : public QObject {
  Q_OBJECT

  std::shared_ptr<md::Take> ref_ = md::test::syntheticTake("expert", 200, 41, 80.0, -600.0);
  std::shared_ptr<md::Take> tgt_ = md::test::syntheticTake("novice", 200, 41, 80.0, 600.0);

  void showView(SceneView& v, QSize size = {800, 600}) {
    v.resize(size);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
  }

 private slots:
  void hidesGapsAndNaN() {
    SceneView v;
    v.setTake(Role::Reference, ref_);
    v.showFrames(0, -1);
    QCOMPARE(v.displayedFrame(Role::Reference), 0);
    QCOMPARE(v.visibleMarkerCount(Role::Reference), 41 - 2);  // gap + NaN
    v.showFrames(1, -1);
    QCOMPARE(v.visibleMarkerCount(Role::Reference), 41);
    v.showFrames(10, -1);
    QCOMPARE(v.visibleMarkerCount(Role::Reference), 40);
    v.showFrames(200, -1);  // past the end: nothing, and says so
    QCOMPARE(v.displayedFrame(Role::Reference), -1);
    QCOMPARE(v.visibleMarkerCount(Role::Reference), 0);
    QCOMPARE(v.displayedFrame(Role::Target), -1);  // no take in that role
  }

  void drawsBothDancersInTheirColours() {
    SceneView v;
    showView(v);
    v.setTake(Role::Reference, ref_);
    v.setTake(Role::Target, tgt_);
    v.showFrames(5, 5);
    const QImage img = v.grabFramebuffer();
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), v.size() * v.devicePixelRatioF());
    const Blob blue = blob(img, md::ui::dancerColor(Role::Reference));
    const Blob orange = blob(img, md::ui::dancerColor(Role::Target));
    qInfo("reference pixels %d at x %.0f, target pixels %d at x %.0f", blue.count, blue.meanX,
          orange.count, orange.meanX);
    QVERIFY2(blue.count > 300, "the reference dancer's colour is missing");
    QVERIFY2(orange.count > 300, "the target dancer's colour is missing");
    // Reference stands at x = -600, target at +600; the camera looks along +y.
    QVERIFY(blue.meanX < orange.meanX);
    // Alpha was reset to opaque (else Qt blends the view with the window).
    QCOMPARE(qAlpha(img.pixel(img.width() / 2, 2)), 255);
  }

  void drawsBonesInOneActorPerDancer() {
    SceneView v;
    showView(v);
    v.setTake(Role::Reference, ref_);
    v.showFrames(1, -1);
    const int markersOnly =
        md::test::countHue(v.grabFramebuffer(), md::ui::dancerColor(Role::Reference));
    v.setBones(Role::Reference, {{0, 1}, {1, 2}, {2, 3}, {5, 40}, {3, 99}, {-1, 2}});
    QCOMPARE(v.boneCount(Role::Reference), 4);  // out-of-range links are skipped
    const int withBones =
        md::test::countHue(v.grabFramebuffer(), md::ui::dancerColor(Role::Reference));
    qInfo("reference pixels: markers %d, with 4 bones %d", markersOnly, withBones);
    QVERIFY(withBones > markersOnly + 100);
    v.showFrames(10, -1);  // marker 0 is a gap there: the bone 0-1 is not drawn
    QCOMPARE(v.boneCount(Role::Reference), 3);
    v.setTake(Role::Reference, tgt_);  // bones belong to a take
    QCOMPARE(v.boneCount(Role::Reference), 0);
  }

  void nothingDrawnWithoutFrames() {
    SceneView v;
    showView(v);
    v.setTake(Role::Reference, ref_);
    v.setTake(Role::Target, tgt_);
    v.showFrames(-1, -1);
    const QImage img = v.grabFramebuffer();
    QCOMPARE(md::test::countHue(img, md::ui::dancerColor(Role::Reference)), 0);
    QCOMPARE(md::test::countHue(img, md::ui::dancerColor(Role::Target)), 0);
  }

  void followsColourChange() {
    SceneView v;
    showView(v);
    v.setTake(Role::Target, tgt_);
    v.showFrames(-1, 3);
    const QColor green(0x30, 0xd0, 0x50);
    v.setColor(Role::Target, green);
    QCOMPARE(v.color(Role::Target), green);
    const QImage img = v.grabFramebuffer();
    QVERIFY(md::test::countHue(img, green) > 300);
    QCOMPARE(md::test::countHue(img, md::ui::dancerColor(Role::Target)), 0);
  }

  void frameCostAt1280x720() {
    SceneView v;
    showView(v, {1280, 720});
    v.setTake(Role::Reference, ref_);
    v.setTake(Role::Target, tgt_);
    // Two skeletons as the GUI draws them: 40 bones each, one tube actor per dancer.
    std::vector<std::pair<int, int>> chain;
    for (int m = 0; m + 1 < 41; ++m) chain.emplace_back(m, m + 1);
    v.setBones(Role::Reference, chain);
    v.setBones(Role::Target, chain);
    v.setFinishForTiming(true);  // wait for llvmpipe, so the numbers are the real cost
    QTest::qWait(200);           // let the first frame (shader compilation) pass
    // Play: each rendered frame asks for the next, as playback does, so the
    // period between frames includes Qt's composition and buffer swap.
    constexpr int kFrames = 40;
    std::vector<double> render, paint;
    int n = 0;
    connect(&v, &SceneView::frameRendered, this, [&] {
      render.push_back(v.lastTiming().render_ms);
      paint.push_back(v.lastTiming().paint_ms);
      if (++n < kFrames) v.showFrames(n, n);
    });
    QElapsedTimer period;
    period.start();
    v.showFrames(0, 0);
    QTRY_VERIFY_WITH_TIMEOUT(n >= kFrames, 60000);
    const double whole = period.nsecsElapsed() * 1e-6 / kFrames;
    qInfo(
        "1280x720, 2 x 41 markers + 2 x 40 bones, %d frames: Render() median %.1f ms (min %.1f), "
        "paintGL median %.1f ms (min %.1f), frame period with Qt %.1f ms",
        kFrames, median(render), *std::min_element(render.begin(), render.end()), median(paint),
        *std::min_element(paint.begin(), paint.end()), whole);
    QVERIFY(median(render) > 0.0);
    QVERIFY(median(paint) >= median(render));
    QVERIFY2(median(paint) < 500.0, "a frame takes longer than half a second");
  }
};

MD_UI_TEST_MAIN(TestSceneView)
#include "test_sceneview.moc"
