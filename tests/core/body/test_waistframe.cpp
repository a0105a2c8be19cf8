#include "Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/MarkerSet.h"
#include "body/WaistFrame.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace md::body;
using Eigen::Vector3d;

namespace {

using md::test::dance41;

// Max |a - b| relative to max |a| over finite entries; NaN positions must match.
double relDiff(const md::Positions& a, const md::Positions& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  double scale = 0, diff = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.data()[i], y = b.data()[i];
    EXPECT_EQ(std::isnan(x), std::isnan(y)) << "at " << i;
    if (std::isnan(x) || std::isnan(y)) continue;
    scale = std::max(scale, std::abs(x));
    diff = std::max(diff, std::abs(x - y));
  }
  return diff / std::max(scale, 1e-300);
}

// Five markers: the four waist markers and one probe P.
md::Take waistTake(const std::vector<std::array<Vector3d, 5>>& frames) {
  md::Take t;
  t.name = "hand";
  t.rate_hz = 100;
  t.names = {"RFWT", "LFWT", "RBWT", "LBWT", "P"};
  t.labels = t.names;
  t.resize(static_cast<int64_t>(frames.size()), 5);
  for (size_t f = 0; f < frames.size(); ++f)
    for (int m = 0; m < 5; ++m) {
      t.positions.row(static_cast<Eigen::Index>(f)).segment<3>(3 * m) = frames[f][m].transpose();
      t.valid(static_cast<Eigen::Index>(f), m) = true;
    }
  return t;
}

md::Take transformed(md::Take t, const Eigen::Matrix3d& R, const Vector3d& s) {
  md::test::transformTake(t, R, s);
  return t;
}

}  // namespace

// Pelvis facing +y, back markers 50 mm higher than the front ones.
TEST(BodyWaistFrame, HandConstructedTiltedPelvis) {
  const std::array<Vector3d, 5> f0 = {Vector3d(100, 200, 0), Vector3d(-100, 200, 0),
                                      Vector3d(100, 0, 50), Vector3d(-100, 0, 50),
                                      Vector3d(0, 100, 525)};
  md::Take t = waistTake({f0});
  BodyModel m = bind(dance41(), t);
  auto pose = waistPose(t, m.waist, 0);
  ASSERT_TRUE(pose);
  // x = (200,0,0), z = x × (0,200,-50) = (0, 10000, 40000): nz = (0,1,4)/sqrt(17).
  const double r17 = std::sqrt(17.0);
  EXPECT_TRUE(pose->R.col(0).isApprox(Vector3d(1, 0, 0)));
  EXPECT_TRUE(pose->R.col(2).isApprox(Vector3d(0, 1, 4) / r17));
  EXPECT_TRUE(pose->R.col(1).isApprox(Vector3d(0, 4, -1) / r17));
  EXPECT_TRUE(pose->G.isApprox(Vector3d(0, 100, 25)));

  // First transform only: p' = R^T (p - G) = R^T (0, 0, 500).
  auto p1 = toWaistFrame(t, m, 0, 0, {.level = false});
  EXPECT_NEAR(p1.pos(0, 12), 0.0, 1e-12);
  EXPECT_NEAR(p1.pos(0, 13), -500.0 / r17, 1e-9);
  EXPECT_NEAR(p1.pos(0, 14), 2000.0 / r17, 1e-9);

  // Levelled at this frame: B = I (facing +y), T0 = A, so p'' = p - G.
  auto p2 = toWaistFrame(t, m, 0, 0);
  EXPECT_NEAR(p2.pos(0, 12), 0.0, 1e-9);
  EXPECT_NEAR(p2.pos(0, 13), 0.0, 1e-9);
  EXPECT_NEAR(p2.pos(0, 14), 500.0, 1e-9);
  // And the pelvis markers: RFWT at (100, 100, -25).
  EXPECT_NEAR(p2.pos(0, 0), 100.0, 1e-9);
  EXPECT_NEAR(p2.pos(0, 1), 100.0, 1e-9);
  EXPECT_NEAR(p2.pos(0, 2), -25.0, 1e-9);
}

// The same tilted pelvis turned to face -x and moved: p'' is unchanged; a later
// frame where the dancer has turned again keeps the same waist coordinates.
TEST(BodyWaistFrame, HeadingAndPositionDropOut) {
  const std::array<Vector3d, 5> f0 = {Vector3d(100, 200, 0), Vector3d(-100, 200, 0),
                                      Vector3d(100, 0, 50), Vector3d(-100, 0, 50),
                                      Vector3d(30, 120, 525)};
  auto move = [](const std::array<Vector3d, 5>& a, double yaw, const Vector3d& s) {
    std::array<Vector3d, 5> b;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
    for (int k = 0; k < 5; ++k) b[k] = R * a[k] + s;
    return b;
  };
  md::Take t = waistTake(
      {move(f0, M_PI / 2, Vector3d(1000, -300, 7)), move(f0, -2.0, Vector3d(-50, 800, 7))});
  BodyModel m = bind(dance41(), t);
  auto w = toWaistFrame(t, m, 0, 1);
  for (int f = 0; f < 2; ++f) {
    EXPECT_NEAR(w.pos(f, 12), 30.0, 1e-9);
    EXPECT_NEAR(w.pos(f, 13), 20.0, 1e-9);
    EXPECT_NEAR(w.pos(f, 14), 500.0, 1e-9);
  }
}

TEST(BodyWaistFrame, InvariantToTurningAndMovingTheWholeTake) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  const auto ref = toWaistFrame(t, m, 10, 200);
  for (double yaw : {0.3, -2.5, M_PI}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
    md::Take u = transformed(t, R, Vector3d(1234.5, -987.0, 12.0));
    EXPECT_LT(relDiff(toWaistFrame(u, m, 10, 200).pos, ref.pos), 1e-9) << yaw;
  }
  md::Take shifted = transformed(t, Eigen::Matrix3d::Identity(), Vector3d(-4000, 2500, 300));
  EXPECT_LT(relDiff(toWaistFrame(shifted, m, 10, 200).pos, ref.pos), 1e-9);
  // Levelling at the same user-chosen frame: still invariant.
  const auto ref50 = toWaistFrame(t, m, 10, 200, {.reference_frame = 50});
  md::Take u = transformed(t, Eigen::AngleAxisd(1.1, Vector3d::UnitZ()).toRotationMatrix(),
                           Vector3d(5, 6, 7));
  EXPECT_LT(relDiff(toWaistFrame(u, m, 10, 200, {.reference_frame = 50}).pos, ref50.pos), 1e-9);
  EXPECT_GT(relDiff(ref50.pos, ref.pos), 1e-6);  // the reference frame matters
}

// A general 3-D rotation of the whole take: p' (the moving frame alone) is
// unchanged; p'' is unchanged when the lab vertical it levels to turns with the
// take (levelling refers to gravity, so turning the data but not the vertical
// is a different posture relative to gravity).
TEST(BodyWaistFrame, InvariantToAGeneral3DRotation) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  const Eigen::Matrix3d Q = (Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(-1.9, Vector3d(-2, 0.5, 1).normalized()))
                                .toRotationMatrix();
  md::Take u = transformed(t, Q, Vector3d(300, -200, 100));
  EXPECT_LT(relDiff(toWaistFrame(u, m, 0, 239, {.level = false}).pos,
                    toWaistFrame(t, m, 0, 239, {.level = false}).pos),
            1e-9);
  EXPECT_LT(relDiff(toWaistFrame(u, m, 0, 239, {.up = Q * Vector3d::UnitZ()}).pos,
                    toWaistFrame(t, m, 0, 239).pos),
            1e-9);
}

// At the reference frame p'' = B^T (p - G): heights above the pelvis centre are lab heights.
TEST(BodyWaistFrame, ReferenceFrameIsLevel) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  const int64_t ref = 77;
  auto w = toWaistFrame(t, m, 0, 239, {.reference_frame = ref});
  auto pose = waistPose(t, m.waist, ref);
  ASSERT_TRUE(pose);
  for (int k = 0; k < t.markerCount(); ++k)
    EXPECT_NEAR(w.pos(ref, 3 * k + 2), t.positions(ref, 3 * k + 2) - pose->G.z(), 1e-9);
  // ... and the tilt is real: without levelling the heights differ.
  auto raw = toWaistFrame(t, m, 0, 239, {.reference_frame = ref, .level = false});
  EXPECT_GT(std::abs(raw.pos(ref, 3 * t.find("LFHD") + 2) - w.pos(ref, 3 * t.find("LFHD") + 2)),
            1.0);
}

TEST(BodyWaistFrame, InvalidWaistGivesNaNAndLevelsAtFirstValidFrame) {
  md::Take t = md::test::syntheticDance({.frames = 30});
  BodyModel m = bind(dance41(), t);
  const int lf = t.find("LFWT"), elb = t.find("LELB");
  for (int f : {0, 1, 12}) {
    t.valid(f, lf) = false;
    t.positions.row(f).segment<3>(3 * lf).setConstant(NAN);
  }
  t.valid(5, elb) = false;
  t.positions.row(5).segment<3>(3 * elb).setConstant(NAN);
  EXPECT_EQ(firstValidWaistFrame(t, m, 0, 29), 2);
  auto w = toWaistFrame(t, m, 0, 29);
  EXPECT_EQ(w.reference_frame, 2);
  EXPECT_FALSE(w.waist_valid(12));
  EXPECT_TRUE(w.pos.row(12).array().isNaN().all());
  EXPECT_TRUE(w.pos.row(13).allFinite());
  EXPECT_TRUE(w.pos.row(5).segment<3>(3 * elb).array().isNaN().all());
  EXPECT_TRUE(std::isfinite(w.pos(5, 0)));
  EXPECT_THROW(toWaistFrame(t, m, 0, 1), std::runtime_error);
  EXPECT_THROW(toWaistFrame(t, m, 0, 30), std::out_of_range);
  EXPECT_THROW(toWaistFrame(t, m, 0, 29, {.reference_frame = 12}), std::runtime_error);
}

TEST(BodyWaistFrame, SacralAndHipsKindsGiveARightHandedUpFrame) {
  // Sacral: front markers and one sacral marker, dancer facing +y.
  MarkerSet s = parseMarkerSet(R"({"name": "s", "markers": {"RA": "", "LA": "", "S": ""},
      "waist": {"right_front": "RA", "left_front": "LA", "sacral": "S"}})",
                               "s.json");
  md::Take t;
  t.names = t.labels = {"RA", "LA", "S"};
  t.resize(1, 3);
  t.positions.row(0) << 120, 100, 0, -120, 100, 0, 0, -60, 30;
  t.valid.setConstant(true);
  auto pose = waistPose(t, bind(s, t).waist, 0);
  ASSERT_TRUE(pose);
  EXPECT_TRUE(pose->R.col(0).isApprox(Vector3d(1, 0, 0)));
  EXPECT_GT(pose->R(2, 2), 0.9);
  EXPECT_GT(pose->R(1, 1), 0.9);
  EXPECT_NEAR(pose->R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(pose->G.isApprox(Vector3d(0, 20, 15)));
  // Hips: hip joints level with the root (as the walk-cycle BVH), spine above.
  MarkerSet h = parseMarkerSet(R"({"name": "h", "markers": {"L": "", "R": "", "Root": "", "Up": ""},
      "waist": {"left_hip": "L", "right_hip": "R", "root": "Root", "up": "Up"}})",
                               "h.json");
  md::Take b;
  b.names = b.labels = {"L", "R", "Root", "Up"};
  b.resize(1, 4);
  b.positions.row(0) << -100, 0, 900, 100, 0, 900, 0, 0, 900, 0, -10, 1100;
  b.valid.setConstant(true);
  pose = waistPose(b, bind(h, b).waist, 0);
  ASSERT_TRUE(pose);
  EXPECT_TRUE(pose->R.col(0).isApprox(Vector3d(1, 0, 0)));
  EXPECT_GT(pose->R(2, 2), 0.99);
  EXPECT_GT(pose->R(1, 1), 0.99);
  EXPECT_TRUE(pose->G.isApprox(Vector3d(0, 0, 900)));
}
