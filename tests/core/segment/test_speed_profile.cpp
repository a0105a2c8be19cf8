#include "segment/FeatureRows.h"
#include "segment/SpeedProfile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace md;
using namespace md::segment;

namespace {

features::SegmentFeatures ramp(int frames, int markers) {
  features::SegmentFeatures f;
  f.frames = frames;
  f.markers = markers;
  f.rate_hz = 100;
  f.first = 1000;
  f.last = 1000 + frames - 1;
  f.pos.resize(frames, 3 * markers);
  f.speed.resize(frames, markers);
  f.accel.resize(frames, markers);
  f.angle.resize(frames, 1);
  for (int r = 0; r < frames; ++r) {
    f.pos.row(r).setConstant(r);
    for (int m = 0; m < markers; ++m) f.speed(r, m) = r * (m + 1);
    f.accel.row(r).setConstant(-r);
    f.angle(r, 0) = 2 * r;
  }
  return f;
}

}  // namespace

TEST(SpeedProfile, AveragesMarkersSkippingNaNAndFindsMinima) {
  auto f = ramp(5, 3);
  f.speed(2, 1) = std::nan("");
  const Eigen::VectorXd s = wholeBodySpeed(f);
  EXPECT_DOUBLE_EQ(s(1), (1 + 2 + 3) / 3.0);
  EXPECT_DOUBLE_EQ(s(2), (2 + 6) / 2.0);

  Eigen::VectorXd x(9);
  x << 5, 3, 4, 4, 2, 2, 2, 6, 1;
  EXPECT_EQ(localMinima(x), (std::vector<int64_t>{1, 5}));  // the plateau at its middle
  EXPECT_EQ(lowestNear(x, 3, 1), 4);
  EXPECT_EQ(lowestNear(x, 3, 3), 5 - 1);  // equals: the one closest to 3
  EXPECT_EQ(lowestNear(x, 7, 5), 8);      // clipped at the end
  const Eigen::VectorXd m = movingAverage(x, 3);
  EXPECT_DOUBLE_EQ(m(0), 4.0);  // shrinks at the ends
  EXPECT_DOUBLE_EQ(m(1), 4.0);
  EXPECT_DOUBLE_EQ(m(8), 3.5);
}

TEST(FeatureRows, ThinsEveryMatrixAndKeepsStoredFrameNumbers) {
  const auto f = ramp(20, 2);
  const auto g = featureRows(f, 3, 17, 5);  // means of rows 3..7, 8..12, 13..17
  EXPECT_EQ(g.frames, 3);
  EXPECT_EQ(g.first, 1003);
  EXPECT_EQ(g.last, 1013);
  EXPECT_DOUBLE_EQ(g.rate_hz, 20);
  EXPECT_DOUBLE_EQ(g.pos(2, 4), 15);
  EXPECT_DOUBLE_EQ(g.speed(1, 1), 2 * 10);
  EXPECT_DOUBLE_EQ(g.accel(1, 0), -10);
  EXPECT_DOUBLE_EQ(g.angle(2, 0), 2 * 15);
  EXPECT_DOUBLE_EQ(featureRows(f, 3, 15, 5).pos(2, 0), 14);  // the last box stops at `last`
  EXPECT_DOUBLE_EQ(featureRows(f, 4, 9).speed(0, 0), 4);     // step 1: the rows themselves
  EXPECT_EQ(g.markers, 2);
  EXPECT_THROW(featureRows(f, 5, 20), std::out_of_range);
  EXPECT_THROW(featureRows(f, 5, 4), std::out_of_range);
  EXPECT_THROW(featureRows(f, 0, 5, 0), std::out_of_range);
  EXPECT_EQ(decimationStep(80, 24), 3);
  EXPECT_EQ(decimationStep(200, 24), 8);
  EXPECT_EQ(decimationStep(20, 24), 1);
}
