#include "segment/Grouping.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace md::segment;

TEST(Grouping, GroupsItemsCloserThanTheThresholdAndNumbersGroupsByFirstItem) {
  // Points on a line: {0, 1, 1.5} and {10, 10.5} and {30}.
  const std::vector<double> x{10, 0, 30, 1, 10.5, 1.5};
  Eigen::MatrixXd d(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) d(i, j) = std::abs(x[i] - x[j]);
  EXPECT_EQ(groupByDistance(d, 3.0), (std::vector<int>{0, 1, 2, 1, 0, 1}));
  EXPECT_EQ(groupByDistance(d, 0.1), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(groupByDistance(d, 100.0), (std::vector<int>(6, 0)));
}

TEST(Grouping, UsesTheMeanDistanceBetweenGroupsNotTheClosestPair) {
  // a-b close, c close to b only: single linkage would chain c in; the mean
  // distance of c to {a, b} is (4 + 1.9) / 2 = 2.95 > 2.5.
  Eigen::MatrixXd d(3, 3);
  d << 0, 1, 4, 1, 0, 1.9, 4, 1.9, 0;
  EXPECT_EQ(groupByDistance(d, 1.5), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(groupByDistance(d, 2.5), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(groupByDistance(d, 3.0), (std::vector<int>{0, 0, 0}));
  EXPECT_THROW(groupByDistance(Eigen::MatrixXd(2, 3), 1.0), std::invalid_argument);
}

TEST(Grouping, NamesGroupsLikeSpreadsheetColumns) {
  EXPECT_EQ(groupName(0), "A");
  EXPECT_EQ(groupName(25), "Z");
  EXPECT_EQ(groupName(26), "AA");
  EXPECT_EQ(groupName(27), "AB");
  EXPECT_EQ(groupName(26 + 26 * 26), "AAA");
  EXPECT_THROW(groupName(-1), std::invalid_argument);
}
