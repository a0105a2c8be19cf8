#include "segment/SegmentScore.h"

#include <gtest/gtest.h>

using namespace md;
using namespace md::segment;

TEST(SegmentScore, CountsAProposalRightOnlyWithTheLabelAndBothEndsWithinTolerance) {
  const std::vector<Segment> truth{{"A", 0, 99, {}}, {"B", 100, 199, {}}, {"A", 200, 299, {}}};
  const std::vector<Segment> got{{"A", 5, 95, {}},     // right
                                 {"A", 100, 199, {}},  // wrong label
                                 {"A", 190, 310, {}},  // start 10 off but end 11 off
                                 {"A", 3, 97, {}}};    // a second claim on the first clip
  const auto m = scoreSegments(got, truth, 10);
  EXPECT_EQ(m.proposed, 4);
  EXPECT_EQ(m.truth, 3);
  EXPECT_EQ(m.correct, 1);
  EXPECT_DOUBLE_EQ(m.precision(), 0.25);
  EXPECT_DOUBLE_EQ(m.recall(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(m.f1(), 2 * 0.25 / 3 / (0.25 + 1.0 / 3));
  EXPECT_EQ(scoreSegments(got, truth, 10, false).correct, 2);  // boundaries only
  EXPECT_EQ(scoreSegments(got, truth, 11, true).correct, 2);
  EXPECT_DOUBLE_EQ(MatchCount{}.f1(), 0.0);
}

TEST(SegmentScore, BoundariesMergeSharedFramesAndLeaveTheTakeEndsOut) {
  // Adjacent clips that share a frame (as in the shared files) or touch give
  // one cut; 0 and the frame count are no cuts.
  const std::vector<Segment> s{
      {"A", 0, 100, {}}, {"B", 100, 200, {}}, {"C", 201, 299, {}}, {"D", 350, 399, {}}};
  EXPECT_EQ(boundariesOf(s, 400), (std::vector<int64_t>{100, 201, 300, 350}));
}

TEST(SegmentScore, MatchesBoundariesOneToOneWithinTolerance) {
  const auto m = scoreBoundaries({10, 12, 50, 90}, {11, 48, 70}, 2);
  EXPECT_EQ(m.correct, 2);  // 10~11 (12 cannot reuse 11), 50~48
  EXPECT_EQ(m.proposed, 4);
  EXPECT_EQ(m.truth, 3);
  EXPECT_EQ(scoreBoundaries({}, {1}, 5).correct, 0);
}
