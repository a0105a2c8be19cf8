#include "segment/IntervalSelection.h"

#include <gtest/gtest.h>

#include <random>

using namespace md::segment;

namespace {

bool overlap(const Candidate& a, const Candidate& b) {
  return a.start <= b.end && b.start <= a.end;
}

// Every subset, for a reference answer.
double bruteForce(const std::vector<Candidate>& c, std::size_t maxCount) {
  double best = 0;
  const std::size_t n = c.size();
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    double g = 0;
    std::size_t count = 0;
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) {
      if (!(mask >> i & 1)) continue;
      if (c[i].gain <= 0) ok = false;
      ++count;
      g += c[i].gain;
      for (std::size_t j = 0; j < i && ok; ++j)
        if ((mask >> j & 1) && overlap(c[i], c[j])) ok = false;
    }
    if (ok && (maxCount == 0 || count <= maxCount)) best = std::max(best, g);
  }
  return best;
}

}  // namespace

TEST(IntervalSelection, MatchesBruteForceOnRandomCandidates) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> start(0, 60), len(1, 20);
  std::uniform_real_distribution<double> gain(-1.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Candidate> c(1 + trial % 12);
    for (auto& x : c) {
      x.start = start(rng);
      x.end = x.start + len(rng) - 1;
      x.gain = gain(rng);
    }
    for (std::size_t limit : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{4}}) {
      const auto chosen = selectNonOverlapping(c, limit);
      double g = 0;
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        g += c[chosen[k]].gain;
        EXPECT_GT(c[chosen[k]].gain, 0);
        if (k > 0) {
          EXPECT_LT(c[chosen[k - 1]].end, c[chosen[k]].start) << "time order, no shared frame";
        }
      }
      if (limit) {
        EXPECT_LE(chosen.size(), limit);
      }
      EXPECT_NEAR(g, bruteForce(c, limit), 1e-9) << "trial " << trial << " limit " << limit;
    }
  }
}

TEST(IntervalSelection, PrefersTwoNeighboursToOneSpanAcrossThemAndSharedFramesClash) {
  // [0,9] + [10,19] (6 + 6) beat [0,19] (10); [0,9] and [9,19] share frame 9.
  const std::vector<Candidate> c{{0, 19, 10}, {0, 9, 6}, {10, 19, 6}, {9, 19, 7}};
  EXPECT_EQ(selectNonOverlapping(c), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(selectNonOverlapping(c, 1), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(selectNonOverlapping({}).empty());
  EXPECT_TRUE(selectNonOverlapping({{0, 5, 0.0}, {2, 3, -1.0}}).empty());
}
