#include "analysis/IdentificationScore.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace md::analysis;

namespace {
Query makeQuery(const std::string& label, std::vector<std::pair<std::string, double>> c) {
  Query q{label, {}};
  for (auto& [l, v] : c) q.candidates.push_back({l, v});
  return q;
}

// Brute force: average the number correct in the top k over every ordering of
// tied candidates (all permutations consistent with the costs).
double bruteExpected(const Query& q, int k) {
  std::vector<int> idx(q.candidates.size());
  std::iota(idx.begin(), idx.end(), 0);
  double total = 0;
  int orders = 0;
  std::sort(idx.begin(), idx.end());
  do {
    bool sorted = true;
    for (size_t i = 1; i < idx.size(); ++i)
      if (q.candidates[idx[i - 1]].cost > q.candidates[idx[i]].cost) sorted = false;
    if (!sorted) continue;
    ++orders;
    for (int i = 0; i < k; ++i) total += q.candidates[idx[i]].label == q.label;
  } while (std::next_permutation(idx.begin(), idx.end()));
  return total / orders;
}
}  // namespace

TEST(IdentificationScore, CountsCorrectInTopK) {
  // k = 2 (two "A" candidates); ranked: A(1) B(2) A(3) -> 1 of 2 correct.
  auto q = makeQuery("A", {{"B", 2}, {"A", 1}, {"A", 3}});
  EXPECT_DOUBLE_EQ(expectedCorrectInTopK(q, 2), 1.0);
  auto s = score({q});
  EXPECT_DOUBLE_EQ(s.rate, 50.0);
  EXPECT_DOUBLE_EQ(s.top1, 100.0);
  EXPECT_EQ(s.references, 1);
  EXPECT_EQ(s.slots, 2);
}

TEST(IdentificationScore, TiesCountTheirExpectedValue) {
  // Three candidates tied for the single top slot, one of them correct: 1/3.
  auto q = makeQuery("A", {{"A", 1}, {"B", 1}, {"C", 1}, {"A", 5}});
  EXPECT_NEAR(expectedCorrectInTopK(q, 1), 1.0 / 3.0, 1e-15);
  // All candidates equal (a degenerate criterion) never scores by luck above chance.
  auto flat = makeQuery("A", {{"A", 0}, {"A", 0}, {"B", 0}, {"B", 0}, {"B", 0}});
  EXPECT_NEAR(expectedCorrectInTopK(flat, 2), 2.0 * 2.0 / 5.0, 1e-15);
}

TEST(IdentificationScore, MatchesBruteForceOverOrderings) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    int n = 1 + rng() % 7;
    Query q{"A", {}};
    for (int i = 0; i < n; ++i)
      q.candidates.push_back({rng() % 2 ? "A" : "B", static_cast<double>(rng() % 3)});
    for (int k = 1; k <= n; ++k)
      EXPECT_NEAR(expectedCorrectInTopK(q, k), bruteExpected(q, k), 1e-12);
  }
}

TEST(IdentificationScore, SkipsQueriesWithoutSameLabelCandidates) {
  auto s = score({makeQuery("Z", {{"A", 1}}), makeQuery("A", {{"A", 1}, {"B", 2}})});
  EXPECT_EQ(s.skipped, 1);
  EXPECT_EQ(s.references, 1);
  EXPECT_DOUBLE_EQ(s.rate, 100.0);
}

TEST(IdentificationScore, BalancedRateAveragesLabels) {
  // Label A: 2 queries both right (k=1 each); label B: 1 query wrong.
  std::vector<Query> qs = {makeQuery("A", {{"A", 1}, {"B", 2}}),
                           makeQuery("A", {{"A", 1}, {"B", 2}}),
                           makeQuery("B", {{"A", 1}, {"B", 2}})};
  auto s = score(qs);
  EXPECT_NEAR(s.rate, 200.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.balanced, 50.0);
  EXPECT_DOUBLE_EQ(s.perLabelRate.at("A"), 100.0);
  EXPECT_DOUBLE_EQ(s.perLabelRate.at("B"), 0.0);
  EXPECT_DOUBLE_EQ(s.confusion.at("B").at("A"), 1.0);
}

TEST(IdentificationScore, NanCostsRankLast) {
  auto q = makeQuery("A", {{"B", std::nan("")}, {"A", 10}});
  EXPECT_DOUBLE_EQ(expectedCorrectInTopK(q, 1), 1.0);
}
