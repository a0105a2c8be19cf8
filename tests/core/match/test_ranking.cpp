// Ranking one reference against many targets: parallel equals serial, pruned
// top-k equals the full ranking's top-k, progress and cancellation.
#include "BruteForceDtw.h"
#include "match/Dtw.h"
#include "match/Ranking.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

namespace md::match {
namespace {

struct Pool {
  std::vector<CostMatrix> mats;
  std::vector<Eigen::VectorXd> sigs;
  Eigen::VectorXd ref;
  std::vector<CostView> views;
};

// Half the targets as precomputed matrices, half as on-the-fly functors. On
// the heap: the views point into the pool, which must not move.
std::unique_ptr<Pool> makePool(int count, unsigned seed) {
  auto pp = std::make_unique<Pool>();
  Pool& p = *pp;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> len(40, 160);
  std::normal_distribution<double> noise(0, 1);
  const Index n = 100;
  p.ref.resize(n);
  for (Index i = 0; i < n; ++i) p.ref[i] = std::sin(0.1 * static_cast<double>(i));
  p.sigs.resize(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const Index m = len(rng);
    Eigen::VectorXd s(m);
    const double amp = 0.2 + 0.05 * (k % 13);
    for (Index j = 0; j < m; ++j)
      s[j] = std::sin(0.1 * static_cast<double>(j) * 100.0 / static_cast<double>(m)) +
             amp * noise(rng);
    p.sigs[static_cast<std::size_t>(k)] = s;
  }
  p.mats.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXd& s = p.sigs[static_cast<std::size_t>(k)];
    if (k % 2 == 0) {
      p.mats.emplace_back(
          (p.ref.replicate(1, s.size()) - s.transpose().replicate(n, 1)).cwiseAbs());
      p.views.push_back(CostView::matrix(p.mats.back()));
    } else {
      p.views.push_back(CostView::cellFunctor(
          n, s.size(), [&r = p.ref, &s](Index i, Index j) { return std::abs(r[i] - s[j]); }));
    }
  }
  return pp;
}

TEST(Ranking, ParallelEqualsSerialAndDirectDtw) {
  const auto pp = makePool(40, 1);
  const Pool& p = *pp;
  for (double band : {0.0, 10.0}) {
    RankingOptions o;
    o.dtw.band_percent = band;
    o.threads = 1;
    const RankingResult serial = rankTargets(p.views, o);
    o.threads = 0;  // all cores
    const RankingResult par = rankTargets(p.views, o);
    o.threads = 7;  // more threads than cores
    const RankingResult many = rankTargets(p.views, o);
    ASSERT_EQ(serial.ranked.size(), 40u);
    for (std::size_t k = 0; k < 40; ++k) {
      EXPECT_EQ(serial.ranked[k].target, par.ranked[k].target);
      EXPECT_EQ(serial.ranked[k].cost, par.ranked[k].cost);
      EXPECT_EQ(serial.ranked[k].target, many.ranked[k].target);
      EXPECT_EQ(serial.ranked[k].cost, dtwCost(p.views[serial.ranked[k].target], o.dtw).normalized);
      if (k > 0) {
        EXPECT_LE(serial.ranked[k - 1].cost, serial.ranked[k].cost);
      }
    }
    EXPECT_FALSE(par.cancelled);
    EXPECT_EQ(par.abandoned, 0u);
  }
}

TEST(Ranking, PrunedTopKEqualsFullRankingTopK) {
  const auto pp = makePool(60, 2);
  const Pool& p = *pp;
  for (StepPattern st : {StepPattern::Symmetric2, StepPattern::Symmetric1, StepPattern::Asymmetric})
    for (double band : {0.0, 15.0})
      for (std::size_t k : {1u, 2u, 5u}) {
        RankingOptions o;
        o.dtw.step = st;
        o.dtw.band_percent = band;
        const RankingResult full = rankTargets(p.views, o);
        o.top_k = k;
        for (unsigned th : {1u, 2u}) {
          o.threads = th;
          const RankingResult top = rankTargets(p.views, o);
          ASSERT_EQ(top.ranked.size(), k);
          for (std::size_t r = 0; r < k; ++r) {
            EXPECT_EQ(top.ranked[r].target, full.ranked[r].target) << toString(st) << " k " << k;
            EXPECT_EQ(top.ranked[r].cost, full.ranked[r].cost);
          }
          if (th == 1 && st != StepPattern::Asymmetric) {
            EXPECT_GT(top.abandoned, 0u) << toString(st);
          }
        }
      }
}

TEST(Ranking, TiesAreBrokenByIndexAndKeptByPruning) {
  // Identical targets: same cost; top-k must keep the lowest indices.
  CostMatrix a = CostMatrix::Constant(30, 30, 1.0), b = CostMatrix::Constant(30, 30, 2.0);
  std::vector<CostView> v = {CostView::matrix(b), CostView::matrix(a), CostView::matrix(b),
                             CostView::matrix(a), CostView::matrix(a)};
  RankingOptions o;
  o.top_k = 2;
  o.threads = 1;
  const RankingResult r = rankTargets(v, o);
  ASSERT_EQ(r.ranked.size(), 2u);
  EXPECT_EQ(r.ranked[0].target, 1u);
  EXPECT_EQ(r.ranked[1].target, 3u);
}

TEST(Ranking, ReportsProgress) {
  const auto pp = makePool(25, 3);
  const Pool& p = *pp;
  RankingOptions o;
  std::mutex mu;
  std::vector<std::size_t> seen;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 25u);
    std::lock_guard lk(mu);
    seen.push_back(done);
  };
  rankTargets(p.views, o);
  ASSERT_EQ(seen.size(), 25u);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k + 1);
}

TEST(Ranking, CancellationStopsAllWorkersQuickly) {
  // Four 30,000 x 30,000 on-the-fly targets: ~minutes of work.
  const Index n = 30000;
  auto f = [](Index i, Index j) {
    return std::abs(std::sin(0.001 * static_cast<double>(i)) -
                    std::cos(0.001 * static_cast<double>(j)));
  };
  std::vector<CostView> v(4, CostView::cellFunctor(n, n, f));
  std::atomic<bool> stop{false};
  RankingOptions o;
  o.dtw.cancel = &stop;
  std::chrono::steady_clock::time_point raised;
  std::jthread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    raised = std::chrono::steady_clock::now();
    stop = true;
  });
  const RankingResult r = rankTargets(v, o);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - raised).count();
  t.join();
  EXPECT_TRUE(r.cancelled);
  EXPECT_LT(r.ranked.size(), 4u);
  std::printf("ranking stop latency %.2f ms\n", ms);
  EXPECT_LT(ms, 100);
}

}  // namespace
}  // namespace md::match
