#include "../body/Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/MarkerSet.h"
#include "body/WaistFrame.h"
#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace md::features;
using Eigen::Vector3d;

namespace {

using md::test::dance41;

void setMarker(md::Take& t, int m, int f, const Vector3d& p) {
  t.positions.row(f).segment<3>(3 * m) = p.transpose();
  t.valid(f, m) = true;
}

// A still, upright template body (pelvis level in heading, facing +y) whose
// left hand follows p(t) = c + (a t^2 / 2, w t, 0): p'' = p - G exactly.
md::Take accelerating(double a, double w, int frames = 40) {
  md::Take t =
      md::test::syntheticDance({.frames = frames, .limb_amplitude = 0.0, .pelvis_moves = false});
  const int fin = t.find("LFIN");
  for (int f = 0; f < frames; ++f) {
    const double s = f / t.rate_hz;
    setMarker(t, fin, f, Vector3d(-230 + 0.5 * a * s * s, 30 + w * s, 890));
  }
  return t;
}

double maxAbsDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(FeaturesSegment, JointAngleOfARightAngleIs90) {
  EXPECT_NEAR(jointAngleDeg(Vector3d(5, 0, 0), Vector3d(0, 0, 0), Vector3d(0, 3, 0)), 90.0, 1e-12);
  EXPECT_NEAR(jointAngleDeg(Vector3d(1, 1, 0), Vector3d(0, 0, 0), Vector3d(2, 0, 0)), 45.0, 1e-12);
  EXPECT_NEAR(jointAngleDeg(Vector3d(1, 0, 0), Vector3d(0, 0, 0), Vector3d(-1, 1e-9, 0)), 180.0,
              1e-6);
}

TEST(FeaturesSegment, ElbowHeldAtARightAngleWhileTheDancerMoves) {
  md::Take t = md::test::syntheticDance({.frames = 60});
  const int sho = t.find("LSHO"), elb = t.find("LELB"), wra = t.find("LWRA"), wrb = t.find("LWRB");
  for (int f = 0; f < 60; ++f) {
    // Upper arm along the lab's -z from the shoulder, forearm along a turning horizontal.
    const Vector3d e = t.positions.row(f).segment<3>(3 * elb).transpose();
    setMarker(t, sho, f, e + Vector3d(0, 0, 250));
    const Vector3d dir(std::cos(0.1 * f), std::sin(0.1 * f), 0);
    const Vector3d side(-dir.y(), dir.x(), 0);
    setMarker(t, wra, f, e + 240 * dir + 20 * side);
    setMarker(t, wrb, f, e + 240 * dir - 20 * side);
  }
  const auto model = md::body::bind(dance41(), t);
  const SegmentFeatures s = computeFeatures(t, model, 0, 59);
  const int j = s.jointIndex("left elbow");
  ASSERT_GE(j, 0);
  EXPECT_EQ(s.joints, 13);
  EXPECT_LE((s.angle.col(j).array() - 90.0).abs().maxCoeff(), 1e-9);
}

TEST(FeaturesSegment, SpeedAndAccelerationOfAKnownTrajectory) {
  const double a = 2000.0, w = 300.0;
  md::Take t = accelerating(a, w);
  const auto model = md::body::bind(dance41(), t);
  const SegmentFeatures s = computeFeatures(t, model, 0, 39);
  ASSERT_EQ(s.frames, 40);
  ASSERT_EQ(s.markers, 41);
  const int k = s.markerIndex("LFIN");
  const double dt = 1.0 / 80.0;
  for (int f = 1; f < 39; ++f) {
    EXPECT_NEAR(s.speed(f, k), std::hypot(a * f * dt, w), 1e-6) << f;  // central: exact
    EXPECT_NEAR(s.accel(f, k), a, 1e-6) << f;
  }
  EXPECT_NEAR(s.speed(0, k), std::hypot(a * dt / 2, w), 1e-6);  // one-sided
  EXPECT_NEAR(s.speed(39, k), std::hypot(a * (39 - 0.5) * dt, w), 1e-6);
  EXPECT_NEAR(s.accel(0, k), a, 1e-6);
  EXPECT_NEAR(s.accel(39, k), a, 1e-6);
  // A marker that does not move in the waist frame.
  EXPECT_NEAR(s.speed.col(s.markerIndex("C7")).maxCoeff(), 0.0, 1e-6);
  // The waist coordinates are p - G for this level, +y facing pelvis.
  const auto pose = md::body::waistPose(t, model.waist, 7);
  ASSERT_TRUE(pose);
  const Vector3d p = t.positions.row(7).segment<3>(3 * t.find("LFIN")).transpose() - pose->G;
  EXPECT_TRUE(s.pos.row(7).segment<3>(3 * k).transpose().isApprox(p, 1e-12));
}

TEST(FeaturesSegment, LevelsAtTheFirstValidFrameOfTheSegment) {
  md::Take t = md::test::syntheticDance();
  const auto model = md::body::bind(dance41(), t);
  const SegmentFeatures s = computeFeatures(t, model, 100, 149);
  EXPECT_EQ(s.reference_frame, 100);
  EXPECT_EQ(s.first, 100);
  EXPECT_EQ(s.last, 149);
  const auto w = md::body::toWaistFrame(t, model, 100, 149);
  for (int k = 0; k < s.markers; ++k)
    EXPECT_LE(maxAbsDiff(s.pos.middleCols<3>(3 * k), w.pos.middleCols<3>(3 * s.take_markers[k])),
              1e-12);
  // Turning the dancer's whole take leaves every feature unchanged.
  md::Take u = t;
  md::test::transformTake(u, Eigen::AngleAxisd(2.0, Vector3d::UnitZ()).toRotationMatrix(),
                          Vector3d(100, 200, 0));
  const SegmentFeatures su = computeFeatures(u, model, 100, 149);
  EXPECT_LE(maxAbsDiff(su.pos, s.pos), 1e-9 * 1000);
  EXPECT_LE(maxAbsDiff(su.speed, s.speed), 1e-9 * s.speed.maxCoeff());
  EXPECT_LE(maxAbsDiff(su.angle, s.angle), 1e-9);
}

TEST(FeaturesSegment, BridgesGapsLinearlyAndHoldsAtTheEnds) {
  const double w = 400.0;
  md::Take t = accelerating(0.0, w);  // uniform motion: the bridge reproduces it exactly
  const auto model = md::body::bind(dance41(), t);
  const SegmentFeatures clean = computeFeatures(t, model, 0, 39);
  const int fin = t.find("LFIN");
  md::Take g = t;
  for (int f : {0, 1, 10, 11, 12, 13, 14}) {
    g.valid(f, fin) = false;
    g.positions.row(f).segment<3>(3 * fin).setConstant(NAN);
  }
  const SegmentFeatures s = computeFeatures(g, model, 0, 39);
  EXPECT_EQ(s.bridged, 7);
  const int k = s.markerIndex("LFIN");
  EXPECT_LE(maxAbsDiff(s.pos.middleRows(2, 38).middleCols<3>(3 * k),
                       clean.pos.middleRows(2, 38).middleCols<3>(3 * k)),
            1e-9);
  EXPECT_EQ(s.pos.row(0).segment<3>(3 * k), s.pos.row(2).segment<3>(3 * k));  // held
  EXPECT_TRUE(s.speed.allFinite());
  EXPECT_TRUE(s.accel.allFinite());
  EXPECT_TRUE(s.angle.allFinite());
  EXPECT_NEAR(s.speed(12, k), w, 1e-9);
  // Without bridging the gaps stay NaN.
  FeatureOptions nobridge;
  nobridge.bridge_gaps = false;
  const SegmentFeatures raw = computeFeatures(g, model, 0, 39, nobridge);
  EXPECT_TRUE(std::isnan(raw.pos(12, 3 * k)));
  EXPECT_TRUE(std::isnan(raw.speed(12, k)));
  EXPECT_EQ(raw.bridged, 0);
}

TEST(FeaturesSegment, SizeNormalisationMakesAScaledDancerEqual) {
  md::Take t = md::test::syntheticDance();
  const auto model = md::body::bind(dance41(), t);
  md::Take big = t;
  big.positions *= 1.2;
  FeatureOptions norm;
  norm.normalise_size = true;
  const SegmentFeatures a = computeFeatures(t, model, 20, 120, norm);
  const SegmentFeatures b = computeFeatures(big, model, 20, 120, norm);
  EXPECT_NEAR(a.scale / b.scale, 1.2, 1e-9);
  EXPECT_LE(maxAbsDiff(a.pos, b.pos), 1e-9 * a.pos.cwiseAbs().maxCoeff());
  EXPECT_LE(maxAbsDiff(a.speed, b.speed), 1e-9 * a.speed.maxCoeff());
  EXPECT_LE(maxAbsDiff(a.accel, b.accel), 1e-9 * a.accel.maxCoeff());
  // Not normalised, the bigger dancer's waist coordinates are 1.2 times larger.
  const SegmentFeatures c = computeFeatures(t, model, 20, 120);
  const SegmentFeatures d = computeFeatures(big, model, 20, 120);
  EXPECT_EQ(c.scale, 1.0);
  EXPECT_LE(maxAbsDiff(1.2 * c.pos, d.pos), 1e-9 * d.pos.cwiseAbs().maxCoeff());
  // A given standard: the normalised leg is that long.
  FeatureOptions given = norm;
  given.standard_size_mm = 1000.0;
  given.body_size_mm = 500.0;
  const SegmentFeatures e = computeFeatures(t, model, 20, 120, given);
  EXPECT_DOUBLE_EQ(e.scale, 2.0);
}

TEST(FeaturesSegment, OnlyTheSetsMarkersAndClearErrors) {
  md::Take t = md::test::syntheticDance({.frames = 10});
  // A model output stored as a point (Plug-in Gait style) is not a feature marker.
  md::Take u;
  u.name = t.name;
  u.rate_hz = t.rate_hz;
  u.names = t.names;
  u.names.push_back("LHipAngles");
  u.labels = u.names;
  u.resize(10, 42);
  u.positions.leftCols(123) = t.positions;
  u.valid.leftCols(41) = t.valid;
  u.positions.col(123).setConstant(45.0);
  const auto model = md::body::bind(dance41(), u);
  const SegmentFeatures s = computeFeatures(u, model, 0, 9);
  EXPECT_EQ(s.markers, 41);
  EXPECT_EQ(s.markerIndex("LHipAngles"), -1);
  EXPECT_THROW(computeFeatures(u, model, 5, 10), std::out_of_range);
  u.rate_hz = 0;
  EXPECT_THROW(computeFeatures(u, model, 0, 9), std::runtime_error);
}

// The attention ranking on a real waist-frame segment: the one marker that
// clearly moves most (the left hand waving) comes first.
TEST(FeaturesSegment, AttentionFindsTheMarkerThatMovesMost) {
  md::Take t = md::test::syntheticDance({.frames = 120, .limb_amplitude = 0.2});
  const int fin = t.find("RFIN");
  for (int f = 0; f < 120; ++f)
    t.positions.row(f).segment<3>(3 * fin) +=
        Eigen::RowVector3d(0, 0, 400 * std::sin(0.2 * f));  // lab z: the waist tilt is small
  const auto model = md::body::bind(dance41(), t);
  const SegmentFeatures s = computeFeatures(t, model, 0, 119);
  const auto rank = ranking(s, Criterion::Distance);
  EXPECT_EQ(s.marker_names[rank[0]], "RFIN");
  const Eigen::VectorXd len = pathLengths(s);
  EXPECT_GT(len(rank[0]), 2.0 * len(rank[1]));
  const auto jr = ranking(s, Criterion::Angle);
  EXPECT_TRUE(s.joint_names[jr[0]] == "right wrist" || s.joint_names[jr[0]] == "right elbow")
      << s.joint_names[jr[0]];
}

namespace {

struct Clip {
  std::string label;
  int64_t first, last;
};

std::vector<Clip> readClips(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // label,start_frame,end_frame,take
  std::vector<Clip> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string label, a, b;
    std::getline(ss, label, ',');
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    if (!label.empty()) out.push_back({label, std::stoll(a), std::stoll(b)});
  }
  return out;
}

}  // namespace

TEST(FeaturesRealData, ChaChaTake15) {
  MD_REQUIRE_SHARED_DATA();
  const auto file = md::test::sharedData("choreonet/c3d/15.c3d");
  const md::Take take = md::io::readTake(file);
  const auto sets = md::body::loadMarkerSets(md::test::sourceDir() / "resources" / "markersets");
  const auto rec = md::body::recognise(sets, take);
  EXPECT_EQ(sets[rec.set_index].name, "dance41");
  EXPECT_EQ(rec.matched, 41);
  EXPECT_EQ(rec.model.joints.size(), 13u);
  EXPECT_GT(md::body::headAboveFeet(take, rec.model), 1000.0);

  const auto clips = readClips(md::test::sharedData("choreonet/segments/15.csv"));
  ASSERT_GE(clips.size(), 3u);
  std::vector<SegmentFeatures> segs;
  for (size_t k = 0; k < 3; ++k)
    segs.push_back(computeFeatures(take, rec.model, clips[k].first, clips[k].last));
  for (const auto& s : segs) {
    EXPECT_EQ(s.markers, 41);
    EXPECT_TRUE(s.pos.allFinite());
    EXPECT_TRUE(s.speed.allFinite());
    EXPECT_TRUE(s.angle.allFinite());
    // Plausible human motion in the waist frame: hands within 1.5 m of the pelvis,
    // joint angles inside [0, 180], hand speeds under 10 m/s.
    const int fin = s.markerIndex("LFIN");
    EXPECT_LT(s.pos.middleCols<3>(3 * fin).rowwise().norm().maxCoeff(), 1500.0);
    EXPECT_GE(s.angle.minCoeff(), 0.0);
    EXPECT_LE(s.angle.maxCoeff(), 180.0);
    EXPECT_LT(s.speed.col(fin).maxCoeff(), 10000.0);
    // The head is above the pelvis in the levelled waist frame.
    EXPECT_GT(s.pos.col(3 * s.markerIndex("LFHD") + 2).minCoeff(), 300.0);
  }
  // Every criterion gives a finite, non-negative cost matrix of the right shape.
  for (Criterion c : kBaseCriteria) {
    const auto att = topN(ranking(segs[0], c), 4);
    const Eigen::MatrixXd d = localCost(segs[0], segs[1], c, att);
    EXPECT_EQ(d.rows(), segs[0].frames);
    EXPECT_EQ(d.cols(), segs[1].frames);
    EXPECT_TRUE(d.allFinite()) << criterionName(c);
    EXPECT_GE(d.minCoeff(), 0.0);
  }
  CriterionOptions o;
  o.criterion = Criterion::Combined;
  const CriterionScales sc = estimateScales(segs, o);
  const Eigen::MatrixXd comb = segmentCost(segs[0], segs[2], o, &sc);
  EXPECT_TRUE(comb.allFinite());
  // Each term is about 1 at its median, so the combined median is of the order of the weights.
  std::vector<double> v(comb.data(), comb.data() + comb.size());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  EXPECT_GT(v[v.size() / 2], 0.5);
  EXPECT_LT(v[v.size() / 2], 20.0);
}
