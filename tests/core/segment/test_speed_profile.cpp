#include "segment/SpeedProfile.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(SpeedProfile, AveragesMarkersSkippingNaNAndFindsTheLowestNearAFrame) {
  auto f = ramp(5, 3);
  f.speed(2, 1) = std::nan("");
  const Eigen::VectorXd s = wholeBodySpeed(f);
  EXPECT_DOUBLE_EQ(s(1), (1 + 2 + 3) / 3.0);
  EXPECT_DOUBLE_EQ(s(2), (2 + 6) / 2.0);

  Eigen::VectorXd x(9);
  x << 5, 3, 4, 4, 2, 2, 2, 6, 1;
  EXPECT_EQ(lowestNear(x, 3, 1), 4);
  EXPECT_EQ(lowestNear(x, 3, 3), 5 - 1);  // equals: the one closest to 3
  EXPECT_EQ(lowestNear(x, 7, 5), 8);      // clipped at the end
  const Eigen::VectorXd m = movingAverage(x, 3);
  EXPECT_DOUBLE_EQ(m(0), 4.0);  // shrinks at the ends
  EXPECT_DOUBLE_EQ(m(1), 4.0);
  EXPECT_DOUBLE_EQ(m(8), 3.5);
}
