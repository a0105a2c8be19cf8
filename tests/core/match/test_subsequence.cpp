// Subsequence DTW against the brute force over all spans, and finding
// embedded segments.
#include "BruteForceDtw.h"
#include "match/Dtw.h"
#include "match/SubsequenceDtw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace md::match {
namespace {

using test::kInf;

TEST(SubsequenceDtw, MatchesBruteForceOverAllSpans) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> qn(1, 10), tm(1, 30);
  for (int trial = 0; trial < 150; ++trial) {
    const Index n = trial % 7 == 0 ? 1 : qn(rng);
    const Index m = trial % 11 == 0 ? 1 : tm(rng);
    const Eigen::MatrixXd dm = test::randomCost(rng, n, m, trial % 3 == 0);
    const CostMatrix d = dm;
    for (StepPattern p :
         {StepPattern::Asymmetric, StepPattern::Symmetric2, StepPattern::Symmetric1}) {
      SubsequenceOptions o;
      o.dtw.step = p;
      const double want = test::bruteSubsequence(dm, p);
      const auto got = subsequenceDtw(d, o);
      const std::string what =
          std::string(toString(p)) + " " + std::to_string(n) + "x" + std::to_string(m);
      if (want == kInf) {
        EXPECT_TRUE(got.empty()) << what;
        continue;
      }
      ASSERT_EQ(got.size(), 1u) << what;
      const SubsequenceMatch& mt = got[0];
      EXPECT_NEAR(mt.normalized, want, 1e-12) << what;
      // The reported span really has that closed-DTW cost.
      EXPECT_NEAR(test::bruteDtw(dm.middleCols(mt.start, mt.end - mt.start + 1), p), mt.cost, 1e-12)
          << what;
      ASSERT_FALSE(mt.path.empty());
      EXPECT_EQ(mt.path.front(), PathPoint(0, mt.start)) << what;
      EXPECT_EQ(mt.path.back(), PathPoint(n - 1, mt.end)) << what;
      EXPECT_TRUE(isValidStepSequence(mt.path, p)) << what;
      EXPECT_NEAR(pathCost(mt.path, d, p), mt.cost, 1e-12) << what;
      // The profile agrees with brute force for every end frame.
      const SubsequenceProfile prof = subsequenceProfile(CostView::matrix(d), o);
      for (Index e = 0; e < m; ++e) {
        double best = kInf;
        for (Index s = 0; s <= e; ++s)
          best = std::min(best, test::bruteDtw(dm.middleCols(s, e - s + 1), p));
        if (best == kInf) {
          EXPECT_EQ(prof.cost[e], kInf);
        } else {
          EXPECT_NEAR(prof.cost[e], best, 1e-12) << what << " end " << e;
        }
      }
    }
  }
}

double wave(double t) {
  return std::sin(t) + 0.6 * std::sin(2.3 * t + 0.4) + 0.3 * std::cos(5.1 * t);
}

TEST(SubsequenceDtw, FindsEmbeddedSegments) {
  // Target: noise-like background with the query inserted at 300 as is, and
  // at 1200 stretched 1.3x. k = 2 must find both, best the exact copy.
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 1);
  const Index n = 120, m = 2000;
  Eigen::VectorXd q(n), t(m);
  for (Index i = 0; i < n; ++i) q[i] = wave(0.1 * static_cast<double>(i));
  for (Index j = 0; j < m; ++j) t[j] = 1.5 * noise(rng);
  for (Index i = 0; i < n; ++i) t[300 + i] = q[i];
  const Index len2 = 156;  // 1.3 x 120
  for (Index k = 0; k < len2; ++k)
    t[1200 + k] = wave(0.1 * static_cast<double>(k) / 1.3) + 0.01 * noise(rng);
  const CostView d =
      CostView::cellFunctor(n, m, [&](Index i, Index j) { return std::abs(q[i] - t[j]); });
  SubsequenceOptions o;
  o.k = 2;
  const auto got = subsequenceDtw(d, o);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].start, 300);
  EXPECT_EQ(got[0].end, 300 + n - 1);
  EXPECT_NEAR(got[0].normalized, 0, 1e-12);
  EXPECT_NEAR(static_cast<double>(got[1].start), 1200, 2);
  EXPECT_NEAR(static_cast<double>(got[1].end), 1200 + len2 - 1, 2);
  EXPECT_LT(got[0].normalized, got[1].normalized);
  EXPECT_TRUE(got[1].end < got[0].start || got[1].start > got[0].end);
  EXPECT_NEAR(pathCost(got[1].path, d, o.dtw.step), got[1].cost, 1e-9);
}

// Callers hand the costs as a row filler (never N x M; SegmentProposal,
// identification): profile, matches and paths are the matrix's, bit for bit,
// also with ties everywhere (integer costs) and several matches.
TEST(SubsequenceDtw, ARowFillerGivesTheMatrixBits) {
  std::mt19937 rng(23);
  for (auto [n, m] : {std::pair<Index, Index>{1, 50}, {17, 400}, {64, 2100}}) {
    const CostMatrix d = test::randomCost(rng, n, m, true);
    const CostView filler =
        CostView::rowFiller(n, m, [&d](Index i, Index j0, Index j1, double* out) {
          for (Index j = j0; j <= j1; ++j) out[j - j0] = d(i, j);
        });
    for (StepPattern p : {StepPattern::Asymmetric, StepPattern::Symmetric2}) {
      SubsequenceOptions o;
      o.dtw.step = p;
      o.k = 4;
      const std::string what =
          std::string(toString(p)) + " " + std::to_string(n) + "x" + std::to_string(m);
      const SubsequenceProfile a = subsequenceProfile(CostView::matrix(d), o);
      const SubsequenceProfile b = subsequenceProfile(filler, o);
      ASSERT_EQ(a.cost.size(), m) << what;
      for (Index e = 0; e < m; ++e) EXPECT_EQ(a.cost(e), b.cost(e)) << what << " end " << e;
      EXPECT_EQ(a.start, b.start) << what;
      const auto x = subsequenceDtw(d, o), y = subsequenceDtw(filler, o);
      ASSERT_EQ(x.size(), y.size()) << what;
      ASSERT_FALSE(x.empty()) << what;
      for (size_t k = 0; k < x.size(); ++k) {
        EXPECT_EQ(x[k].start, y[k].start) << what;
        EXPECT_EQ(x[k].end, y[k].end) << what;
        EXPECT_EQ(x[k].cost, y[k].cost) << what;
        EXPECT_EQ(x[k].path, y[k].path) << what;
      }
    }
  }
}

TEST(SubsequenceDtw, KBestAreNonOverlappingAndSorted) {
  std::mt19937 rng(11);
  const CostMatrix d = test::randomCost(rng, 6, 200, false);
  SubsequenceOptions o;
  o.k = 10;
  o.with_paths = false;
  const auto got = subsequenceDtw(d, o);
  ASSERT_GE(got.size(), 5u);
  for (std::size_t a = 0; a < got.size(); ++a) {
    if (a > 0) {
      EXPECT_LE(got[a - 1].normalized, got[a].normalized);
    }
    for (std::size_t b = 0; b < a; ++b)
      EXPECT_TRUE(got[a].end < got[b].start || got[a].start > got[b].end);
  }
  // The first is the global optimum.
  EXPECT_NEAR(got[0].normalized, test::bruteSubsequence(d, StepPattern::Asymmetric), 1e-12);
}

}  // namespace
}  // namespace md::match
