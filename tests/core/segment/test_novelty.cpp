#include "segment/Novelty.h"

#include <gtest/gtest.h>

#include <random>

using namespace md::segment;

TEST(Novelty, PeaksWhereTheSignalChangesFromOneRegimeToTheNext) {
  // Three regimes (each a noisy constant vector), changing at 60 and 130.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.2);
  FrameVectors x(200, 4);
  for (int r = 0; r < 200; ++r)
    for (int c = 0; c < 4; ++c)
      x(r, c) = (r < 60 ? 0.0 : r < 130 ? 2.0 : (c % 2 ? 1.0 : -1.0)) + noise(rng);
  const Eigen::VectorXd n = noveltyCurve(x, 15);
  const auto p = peaks(n, 15, n.mean());
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(double(p[0]), 60.0, 1.0);
  EXPECT_NEAR(double(p[1]), 130.0, 1.0);
  // Inside a regime, frames are alike: no novelty to speak of.
  EXPECT_LT(std::abs(n(95)), 0.1 * n(p[0]));
}

TEST(Novelty, PeaksKeepTheStrongerOfTwoCloseMaxima) {
  Eigen::VectorXd x(12);
  x << 0, 3, 0, 5, 0, 0, 0, 0, 4, 0, 1, 0;
  EXPECT_EQ(peaks(x, 3, 0.5), (std::vector<int64_t>{3, 8}));  // 1 too close to 3, 10 to 8
  EXPECT_EQ(peaks(x, 1, 3.5), (std::vector<int64_t>{3, 8}));
  EXPECT_TRUE(peaks(Eigen::VectorXd::Zero(5), 1, 0.0).empty());
}
