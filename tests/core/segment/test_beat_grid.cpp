#include "segment/BeatGrid.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

using namespace md;
using namespace md::segment;

TEST(BeatGrid, FindsTheNearestBeatFrameBeforeAndAfterTheFirstBeat) {
  const BeatGrid g{120.0, 0.3};  // a beat every 0.5 s: 0.3, 0.8, 1.3, ... and -0.2
  const double rate = 100;
  EXPECT_EQ(nearestBeatFrame(g, rate, 30), 30);
  EXPECT_EQ(nearestBeatFrame(g, rate, 56), 80);     // 0.56 s: nearer 0.8 than 0.3
  EXPECT_EQ(nearestBeatFrame(g, rate, 50), 30);     // 0.50 s: nearer 0.3
  EXPECT_EQ(nearestBeatFrame(g, rate, 0), -20);     // the beat before the first
  EXPECT_EQ(nearestBeatFrame(g, rate, 1000), 980);  // 10 s: nearer 9.8 than 10.3
}

TEST(BeatGrid, SnapsBothEndsKeepsTouchingSegmentsTouchingAndDropsCollapsedOnes) {
  const BeatGrid g{60.0, 0.0};  // one beat per second
  const double rate = 10;
  const std::vector<Segment> in{
      {"A", 2, 18, {}}, {"B", 19, 38, {}}, {"C", 41, 43, {}}, {"D", 61, 88, {}}};
  const auto out = snapToBeats(in, g, rate, 85);
  ASSERT_EQ(out.size(), 3u);  // C (4.1..4.4 s) collapses onto the beat at 4 s
  EXPECT_EQ(out[0], (Segment{"A", 0, 19, {}}));
  EXPECT_EQ(out[1], (Segment{"B", 20, 39, {}}));
  EXPECT_EQ(out[2], (Segment{"D", 60, 84, {}}));  // end clipped to the take
}

TEST(BeatGrid, RefusesAMeaninglessTempoOrRate) {
  EXPECT_THROW(requireValid({0.0, 0.0}, 100), std::invalid_argument);
  EXPECT_THROW(requireValid({-90.0, 0.0}, 100), std::invalid_argument);
  EXPECT_THROW(requireValid({std::numeric_limits<double>::infinity(), 0.0}, 100),
               std::invalid_argument);
  EXPECT_THROW(requireValid({120.0, std::numeric_limits<double>::quiet_NaN()}, 100),
               std::invalid_argument);
  EXPECT_THROW(requireValid({120.0, 0.0}, 0), std::invalid_argument);
  EXPECT_NO_THROW(requireValid({120.0, -3.0}, 80));
}
