#include "SignalTestUtil.h"
#include "signal/GapFill.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>

namespace md::signal {
namespace {

using test::makeGap;
using test::makeTake;

double cubicPath(int64_t f, int m, int a) {
  const double t = static_cast<double>(f) / 100.0;
  return 100.0 * m + (a + 1) * (3.0 + 40.0 * t - 25.0 * t * t + 7.0 * t * t * t);
}

TEST(SignalGapFill, ShortGapIsBridgedBySplineExactlyForCubics) {
  Take t = makeTake(100, 2, 100.0, cubicPath);
  const Take truth = t;
  makeGap(t, 1, 40, 55);  // 15 samples = 0.15 s <= 0.2 s
  const GapFillReport r = fillGaps(t);
  ASSERT_EQ(r.filled.size(), 1u);
  EXPECT_EQ(r.filled[0].marker, 1);
  EXPECT_EQ(r.filled[0].frames, (FrameRange{40, 55}));
  EXPECT_EQ(r.filled[0].method, FillMethod::Spline);
  EXPECT_TRUE(r.unfilled.empty());
  EXPECT_EQ(r.filledSamples(), 15);
  for (int64_t f = 0; f < 100; ++f) {
    EXPECT_EQ(r.filled_mask(f, 1), f >= 40 && f < 55);
    EXPECT_FALSE(r.filled_mask(f, 0));
    EXPECT_TRUE(t.valid(f, 1));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(t.positions(f, 3 + a), truth.positions(f, 3 + a), 1e-9);
  }
}

TEST(SignalGapFill, SplineUsesOnlyTheConfiguredSupportAndLengthLimit) {
  // Max gap exactly 0.2 s at 100 Hz = 20 samples; 21 is too long.
  Take t = makeTake(200, 1, 100.0, cubicPath);
  makeGap(t, 0, 20, 40);    // 20 samples: filled
  makeGap(t, 0, 100, 121);  // 21 samples: left
  const GapFillReport r = fillGaps(t);
  ASSERT_EQ(r.filled.size(), 1u);
  EXPECT_EQ(r.filled[0].frames, (FrameRange{20, 40}));
  ASSERT_EQ(r.unfilled.size(), 1u);
  EXPECT_EQ(r.unfilled[0], (MarkerRange{0, {100, 121}}));
  EXPECT_EQ(r.unfilledSamples(), 21);
  EXPECT_FALSE(t.valid(110, 0));
  // A smooth non-polynomial path: error small, and natural ends differ from not-a-knot.
  auto sine = [](int64_t f, int, int a) { return 200.0 * std::sin(0.05 * f + a); };
  Take s = makeTake(100, 1, 100.0, sine);
  makeGap(s, 0, 50, 58);
  Take n = s;
  fillGaps(s);
  GapFillOptions natural;
  natural.spline_end = SplineEnd::Natural;
  fillGaps(n, natural);
  double worst = 0.0, diff = 0.0;
  for (int64_t f = 50; f < 58; ++f) {
    worst = std::max(worst, std::abs(s.positions(f, 0) - sine(f, 0, 0)));
    diff = std::max(diff, std::abs(s.positions(f, 0) - n.positions(f, 0)));
  }
  EXPECT_LT(worst, 0.05);  // 200 mm amplitude, 0.08 s gap
  EXPECT_GT(diff, 1e-6);
}

TEST(SignalGapFill, OpenEndedGapsWithoutGroupsStayGaps) {
  Take t = makeTake(50, 1, 100.0, cubicPath);
  makeGap(t, 0, 0, 5);
  makeGap(t, 0, 45, 50);
  const GapFillReport r = fillGaps(t);
  EXPECT_TRUE(r.filled.empty());
  ASSERT_EQ(r.unfilled.size(), 2u);
  EXPECT_EQ(r.unfilled[0], (MarkerRange{0, {0, 5}}));
  EXPECT_EQ(r.unfilled[1], (MarkerRange{0, {45, 50}}));
}

// Five markers on one rigid body moving and turning over time.
Take rigidBody(int64_t frames) {
  const std::vector<Eigen::Vector3d> body{
      {0, 0, 0}, {150, 0, 0}, {0, 120, 0}, {40, 30, 90}, {-60, 80, 20}};
  Take t = makeTake(frames, 5, 100.0, [](int64_t, int, int) { return 0.0; });
  for (int64_t f = 0; f < frames; ++f) {
    const double s = static_cast<double>(f) / 100.0;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(1.5 * s, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.3 * std::sin(2 * s), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Vector3d c(500.0 * s, 200.0 * std::sin(s), 1000.0 + 50.0 * s * s);
    for (int m = 0; m < 5; ++m) t.positions.block<1, 3>(f, 3 * m) = (R * body[m] + c).transpose();
  }
  return t;
}

TEST(SignalGapFill, LongGapIsFilledFromTheRigidGroup) {
  Take t = rigidBody(300);
  const Take truth = t;
  makeGap(t, 0, 100, 200);  // 1 s: far too long for the spline
  makeGap(t, 4, 150, 160);  // a donor missing for a while: the others (3) still suffice
  const RigidGroups groups{{0, 1, 2, 3, 4}};
  GapFillOptions o;
  o.rigid_from_s = o.max_gap_s;  // spline first for every gap it may bridge
  const GapFillReport r = fillGaps(t, o, groups);
  // Marker 4's short gap goes by spline (first stage), marker 0's long one by rigid body.
  ASSERT_EQ(r.filled.size(), 2u);
  EXPECT_EQ(r.filled[0].marker, 4);
  EXPECT_EQ(r.filled[0].frames, (FrameRange{150, 160}));
  EXPECT_EQ(r.filled[0].method, FillMethod::Spline);
  EXPECT_EQ(r.filled[1].marker, 0);
  EXPECT_EQ(r.filled[1].frames, (FrameRange{100, 200}));
  EXPECT_EQ(r.filled[1].method, FillMethod::RigidBody);
  EXPECT_TRUE(r.unfilled.empty());
  for (int64_t f = 100; f < 200; ++f) {
    EXPECT_TRUE(r.filled_mask(f, 0));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(t.positions(f, a), truth.positions(f, a), 1e-8) << f;
  }
}

TEST(SignalGapFill, DefaultPrefersTheRigidFitFromATenthOfASecond) {
  Take t = rigidBody(300);
  ASSERT_DOUBLE_EQ(t.rate_hz, 100.0);
  makeGap(t, 0, 100, 110);  // 0.1 s: rigid fit first (GapFillOptions::rigid_from_s)
  makeGap(t, 1, 150, 155);  // 0.05 s: spline
  const GapFillReport r = fillGaps(t, GapFillOptions{}, RigidGroups{{0, 1, 2, 3, 4}});
  ASSERT_EQ(r.filled.size(), 2u);
  for (const auto& f : r.filled)
    EXPECT_EQ(f.method, f.marker == 0 ? FillMethod::RigidBody : FillMethod::Spline) << f.marker;
  EXPECT_TRUE(r.unfilled.empty());
}

TEST(SignalGapFill, RigidFillNeedsThreeNonCollinearDonorsAndReportsTheRest) {
  Take t = rigidBody(300);
  makeGap(t, 0, 100, 200);
  makeGap(t, 1, 120, 140);  // donors 1 and 2 both missing in [120,140): only 2 remain
  makeGap(t, 2, 120, 140);
  GapFillOptions o;
  o.max_gap_s = 0.1;  // donors' own 20-sample gaps stay gaps
  const GapFillReport r = fillGaps(t, o, RigidGroups{{0, 1, 2, 3, 4}});
  std::vector<MarkerRange> left;
  for (const MarkerRange& u : r.unfilled)
    if (u.marker == 0) left.push_back(u);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].frames, (FrameRange{120, 140}));
  EXPECT_TRUE(t.valid(119, 0));
  EXPECT_FALSE(t.valid(120, 0));
  EXPECT_TRUE(t.valid(140, 0));
  // A group of three markers only has two donors: nothing is filled.
  Take u = rigidBody(300);
  makeGap(u, 0, 100, 200);
  const GapFillReport r2 = fillGaps(u, GapFillOptions{}, RigidGroups{{0, 1, 2}});
  ASSERT_EQ(r2.unfilled.size(), 1u);
  EXPECT_EQ(r2.unfilled[0], (MarkerRange{0, {100, 200}}));
  // Disabled rigid filling leaves it too.
  Take w = rigidBody(300);
  makeGap(w, 0, 100, 200);
  o.rigid_body = false;
  EXPECT_EQ(fillGaps(w, o, RigidGroups{{0, 1, 2, 3, 4}}).unfilledSamples(), 100);
}

TEST(SignalGapFill, GapAtTheStartIsFilledFromTheRigidGroup) {
  Take t = rigidBody(100);
  const Take truth = t;
  makeGap(t, 3, 0, 10);
  const GapFillReport r = fillGaps(t, GapFillOptions{}, RigidGroups{{0, 1, 2, 3}});
  ASSERT_EQ(r.filled.size(), 1u);
  EXPECT_EQ(r.filled[0].method, FillMethod::RigidBody);
  for (int64_t f = 0; f < 10; ++f)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(t.positions(f, 9 + a), truth.positions(f, 9 + a), 1e-8);
}

}  // namespace
}  // namespace md::signal
