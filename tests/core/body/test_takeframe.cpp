// The body frame made from a take without a pelvis (body/TakeFrame.h).
#include "Synthetic.h"
#include "body/BodyModel.h"
#include "body/TakeFrame.h"
#include "body/WaistFrame.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace md::body;
using Eigen::Vector3d;

namespace {

// An upper-limb study: shoulders, elbows, wrists and C7, no pelvis. Body
// coordinates x right, y forward, z up; the body walks and turns about the
// vertical only (a rigid cloud), so p'' must stay constant.
const std::vector<std::pair<std::string, Vector3d>> kCloud = {
    {"LSHO", {-180, 0, 1450}}, {"RSHO", {180, 0, 1450}},   {"LELB", {-230, 20, 1180}},
    {"RELB", {230, 20, 1180}}, {"LWRI", {-240, 120, 950}}, {"RWRI", {250, 110, 960}},
    {"C7", {0, -60, 1500}}};

md::Take cloudTake(int frames, bool named = true) {
  md::Take t;
  t.name = "cloud";
  t.rate_hz = 100;
  for (size_t k = 0; k < kCloud.size(); ++k) {
    std::string n = named ? kCloud[k].first : "NewMarker";
    if (!named) n += std::to_string(k + 1);
    t.labels.push_back(n);
    t.names.push_back(n);
  }
  t.resize(frames, static_cast<int>(kCloud.size()));
  for (int f = 0; f < frames; ++f) {
    const double s = f / t.rate_hz;
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7 + 2.0 * std::sin(0.8 * s), Vector3d::UnitZ()).toRotationMatrix();
    const Vector3d shift(800 * std::sin(0.5 * s), 400 * s, 0);
    for (size_t k = 0; k < kCloud.size(); ++k) {
      t.positions.row(f).segment<3>(3 * static_cast<Eigen::Index>(k)) =
          (R * kCloud[k].second + shift).transpose();
      t.valid(f, static_cast<Eigen::Index>(k)) = true;
    }
  }
  return t;
}

BodyModel cloudModel(const md::Take& t) {
  BodyModel m;
  m.take_markers = t.markerCount();
  for (int k = 0; k < t.markerCount(); ++k) m.markers.push_back(k);
  m.waist = takeFrame(t, m.markers);
  return m;
}

double maxSpread(const WaistCoordinates& w) {
  double d = 0;
  for (Eigen::Index f = 1; f < w.pos.rows(); ++f)
    d = std::max(d, (w.pos.row(f) - w.pos.row(0)).cwiseAbs().maxCoeff());
  return d;
}

}  // namespace

TEST(BodyTakeFrame, FollowsARigidBodyTurningAboutTheVertical) {
  const md::Take t = cloudTake(300);
  const BodyModel m = cloudModel(t);
  EXPECT_TRUE(m.takeFrame());
  const WaistCoordinates w = toWaistFrame(t, m, 0, t.frameCount() - 1);
  EXPECT_TRUE(w.waist_valid.all());
  EXPECT_LT(maxSpread(w), 1e-6);        // every marker fixed in the body frame
  EXPECT_TRUE(w.T0.isIdentity(1e-12));  // the frame is level: nothing to level
  // x points from the left-labelled markers to the right-labelled ones.
  for (size_t k = 0; k < kCloud.size(); ++k) {
    const double x = w.pos(0, 3 * static_cast<Eigen::Index>(k));
    if (kCloud[k].first[0] == 'L') {
      EXPECT_LT(x, -100) << kCloud[k].first;
    } else if (kCloud[k].first[0] == 'R') {
      EXPECT_GT(x, 100) << kCloud[k].first;
    }
  }
  // Heights are the lab heights about the cloud's centroid.
  EXPECT_NEAR(w.pos(0, 3 * 6 + 2) - w.pos(0, 2), 1500.0 - 1450.0, 1e-9);
}

TEST(BodyTakeFrame, TurningAndMovingTheTakeLeavesTheCoordinatesUnchanged) {
  const md::Take t = cloudTake(120);
  md::Take u = t;
  md::test::transformTake(u, Eigen::AngleAxisd(2.5, Vector3d::UnitZ()).toRotationMatrix(),
                          Vector3d(3000, -700, 40));
  const auto a = toWaistFrame(t, cloudModel(t), 0, 119);
  const auto b = toWaistFrame(u, cloudModel(u), 0, 119);
  EXPECT_LT((a.pos - b.pos).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(BodyTakeFrame, WithoutSidesTheAxisPointsTowardsLabX) {
  const md::Take t = cloudTake(60, false);
  const BodyModel m = cloudModel(t);
  const auto pose = waistPose(t, m.waist, 0);
  ASSERT_TRUE(pose);
  EXPECT_GE(pose->R(0, 0), 0.0);
  // Still rigid: the sign is fixed once, at the reference posture.
  EXPECT_LT(maxSpread(toWaistFrame(t, m, 0, 59)), 1e-6);
}

TEST(BodyTakeFrame, GapsLeaveTheFrameWhereTheOthersPutIt) {
  md::Take t = cloudTake(50);
  const BodyModel m = cloudModel(t);
  const auto full = waistPose(t, m.waist, 20);
  for (int k : {0, 3, 5}) t.valid(20, k) = false;
  const auto gappy = waistPose(t, m.waist, 20);
  ASSERT_TRUE(full && gappy);
  EXPECT_TRUE(full->R.isApprox(gappy->R, 1e-9));
  EXPECT_LT((full->G - gappy->G).norm(), 1e-6);
  // One marker left: no heading, no frame.
  for (int k = 0; k < t.markerCount(); ++k) t.valid(30, k) = k == 2;
  EXPECT_FALSE(waistPose(t, m.waist, 30));
}

TEST(BodyTakeFrame, OneMarkerGetsTheLabAxesAndNoTrackingIsAnError) {
  md::Take t = cloudTake(10);
  BodyModel m;
  m.markers = {4};
  m.waist = takeFrame(t, m.markers);
  const auto pose = waistPose(t, m.waist, 3);
  ASSERT_TRUE(pose);
  EXPECT_TRUE(pose->R.isIdentity(1e-12));
  EXPECT_TRUE(pose->G.isApprox(t.positions.row(3).segment<3>(12).transpose()));
  t.valid.setConstant(false);
  EXPECT_THROW(takeFrame(t, {0, 1, 2}), std::runtime_error);
}
