// The ways of computing one DTW agree bit for bit: direction matrix against
// crossings and divide and conquer over checkpoints, one worker against
// several (parallel strips), matrix against row filler; and the brute force
// on small cases.
#include "BruteForceDtw.h"
#include "match/Dtw.h"

#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <stdexcept>
#include <string>

namespace md::match {
namespace {

using test::bruteDtw;
using test::kInf;
using test::randomCost;

using test::kPatterns;

std::string name(StepPattern p, Index n, Index m, double band) {
  return std::string(toString(p)) + " " + std::to_string(n) + "x" + std::to_string(m) + " band " +
         std::to_string(band);
}

TEST(DtwMethods, DivideAndConquerGivesTheDirectionMatrixPathOnSmallCases) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> size(1, 90);
  for (int trial = 0; trial < 150; ++trial) {
    const Index n = size(rng), m = size(rng);
    const Eigen::MatrixXd dm = randomCost(rng, n, m, trial % 2 == 0);  // integers: ties
    const CostMatrix d = dm;
    for (StepPattern p : kPatterns)
      for (double b : {0.0, 5.0, 25.0}) {
        DtwOptions o;
        o.step = p;
        o.band_percent = b;
        const Band band(n, m, b);
        const double want = bruteDtw(dm, p, &band);
        const DtwPathResult direct = dtwPath(d, o);
        ASSERT_EQ(direct.plan.method, PathMethod::DirectionMatrix);
        // Budgets from nothing (8-row leaves) to a few blocks.
        for (std::size_t limit : {std::size_t{0}, std::size_t{2048}, std::size_t{16384}}) {
          DtwOptions small = o;
          small.path_memory_limit = limit;
          const DtwPathResult dc = dtwPath(d, small);
          const std::string what = name(p, n, m, b) + " limit " + std::to_string(limit);
          if (want == kInf) {
            EXPECT_TRUE(dc.path.empty()) << what;
            continue;
          }
          EXPECT_NEAR(dc.cost, want, 1e-9 * std::max(1.0, want)) << what;
          EXPECT_EQ(dc.cost, direct.cost) << what;
          EXPECT_EQ(dc.path, direct.path) << what;
        }
      }
  }
}

// Wide enough for parallel strips (the kernel keeps narrow problems on one
// thread), integer costs so that ties are everywhere.
TEST(DtwMethods, ParallelStripsGiveTheSameBits) {
  std::mt19937 rng(5);
  const std::pair<Index, Index> shapes[] = {{700, 2600}, {160, 2300}, {301, 4100}};
  for (auto [n, m] : shapes) {
    const CostMatrix d = randomCost(rng, n, m, true);
    const CostView filler =
        CostView::rowFiller(n, m, [&d](Index i, Index j0, Index j1, double* out) {
          for (Index j = j0; j <= j1; ++j) out[j - j0] = d(i, j);
        });
    for (StepPattern p : {StepPattern::Symmetric2, StepPattern::Symmetric1})
      for (double b : {0.0, 40.0}) {
        DtwOptions one;
        one.step = p;
        one.band_percent = b;
        DtwOptions many = one;
        many.threads = 3;
        const std::string what = name(p, n, m, b);
        const double cost = dtwCost(d, one).cost;
        EXPECT_EQ(dtwCost(d, many).cost, cost) << what;
        EXPECT_EQ(dtwCost(filler, many).cost, cost) << what;
        const DtwPathResult a = dtwPath(d, one), c = dtwPath(filler, many);
        EXPECT_EQ(a.cost, cost) << what;
        EXPECT_EQ(c.cost, cost) << what;
        EXPECT_EQ(c.path, a.path) << what;
        DtwOptions dc = many;
        dc.path_memory_limit = 256 << 10;  // forces divide and conquer
        const DtwPathResult h = dtwPath(filler, dc);
        EXPECT_EQ(h.plan.method, PathMethod::DivideAndConquer) << what;
        EXPECT_EQ(h.cost, cost) << what;
        EXPECT_EQ(h.path, a.path) << what;
      }
  }
}

TEST(DtwMethods, ParallelStripsPassOnErrorsAndCancellation) {
  const Index n = 600, m = 3000;
  std::atomic<bool> cancel{false};
  std::atomic<int> rowsSeen{0};
  const CostView failing = CostView::rowFiller(n, m, [&](Index i, Index, Index, double* out) {
    if (i == 333) throw std::runtime_error("row 333 is bad");
    out[0] = 1;
    ++rowsSeen;
  });
  DtwOptions o;
  o.threads = 2;
  EXPECT_THROW(dtwCost(failing, o), std::runtime_error);
  EXPECT_THROW(dtwPath(failing, o), std::runtime_error);
  const CostView cancelling =
      CostView::rowFiller(n, m, [&](Index i, Index j0, Index j1, double* out) {
        if (i == 200) cancel = true;
        for (Index j = j0; j <= j1; ++j) out[j - j0] = 1.0;
      });
  o.cancel = &cancel;
  EXPECT_THROW(dtwPath(cancelling, o), Cancelled);
}

// Budgets between nothing and the direction matrix's: every one the plan
// gives to crossings, with each period it picks.
std::vector<std::size_t> crossingBudgets(Index n, Index m, const DtwOptions& o) {
  std::vector<std::size_t> out;
  DtwOptions t = o;
  t.path_memory_limit = SIZE_MAX;
  const std::size_t direct = planPath(n, m, t).bytes;
  Index last = -1;
  for (double b = 1024; b < static_cast<double>(direct); b *= 1.15) {
    t.path_memory_limit = static_cast<std::size_t>(b);
    const PathPlan p = planPath(n, m, t);
    if (p.method == PathMethod::Crossings && p.period != last) {
      out.push_back(t.path_memory_limit);
      last = p.period;
    }
  }
  return out;
}

TEST(DtwMethods, CrossingsGiveTheDirectionMatrixPath) {
  // Integer costs (ties everywhere) and real ones, bands, both symmetric
  // patterns, shapes taller and wider; several checkpoint periods each.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(130, 420);
  int runs = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Index n = size(rng), m = size(rng);
    const CostMatrix d = randomCost(rng, n, m, trial % 3 != 0);
    for (StepPattern p : {StepPattern::Symmetric2, StepPattern::Symmetric1})
      for (double b : {0.0, 10.0, 30.0}) {
        DtwOptions o;
        o.step = p;
        o.band_percent = b;
        const DtwPathResult direct = dtwPath(d, o);
        ASSERT_EQ(direct.plan.method, PathMethod::DirectionMatrix);
        for (std::size_t limit : crossingBudgets(n, m, o)) {
          DtwOptions small = o;
          small.path_memory_limit = limit;
          const DtwPathResult c = dtwPath(d, small);
          const std::string what = name(p, n, m, b) + " period " + std::to_string(c.plan.period);
          ASSERT_EQ(c.plan.method, PathMethod::Crossings) << what;
          EXPECT_EQ(c.cost, direct.cost) << what;
          EXPECT_EQ(c.path, direct.path) << what;
          ++runs;
        }
      }
  }
  EXPECT_GT(runs, 100);  // the budgets above do reach crossings
}

TEST(DtwMethods, CrossingsWithParallelStripsGiveTheSameBits) {
  std::mt19937 rng(11);
  const std::pair<Index, Index> shapes[] = {{700, 2600}, {2400, 2300}};
  for (auto [n, m] : shapes) {
    const CostMatrix d = randomCost(rng, n, m, true);
    const CostView filler =
        CostView::rowFiller(n, m, [&d](Index i, Index j0, Index j1, double* out) {
          for (Index j = j0; j <= j1; ++j) out[j - j0] = d(i, j);
        });
    for (double b : {0.0, 40.0}) {
      DtwOptions one;
      one.band_percent = b;
      const DtwPathResult want = dtwPath(d, one);
      DtwOptions many = one;
      many.threads = 3;
      const std::vector<std::size_t> budgets = crossingBudgets(n, m, many);
      ASSERT_FALSE(budgets.empty()) << name(one.step, n, m, b);
      for (std::size_t limit : {budgets.front(), budgets.back()}) {
        many.path_memory_limit = limit;
        const DtwPathResult c = dtwPath(filler, many);
        const std::string what =
            name(one.step, n, m, b) + " period " + std::to_string(c.plan.period);
        ASSERT_EQ(c.plan.method, PathMethod::Crossings) << what;
        EXPECT_EQ(c.cost, want.cost) << what;
        EXPECT_EQ(c.path, want.path) << what;
      }
    }
  }
}

// The plan's bytes bound the method's buffers; a 2 % band over 12,000 rows
// needs about 2 MB for its directions, the budget allows 1 MiB: `want`,
// within the budget, the direction matrix's path.
void expectWithinBudget(StepPattern step, PathMethod want) {
  const Index n = 12000, m = 10000;
  DtwOptions o;
  o.step = step;
  o.band_percent = 2;
  o.path_memory_limit = std::size_t{1} << 20;
  const PathPlan plan = planPath(n, m, o);
  EXPECT_EQ(plan.method, want);
  EXPECT_LE(plan.bytes, o.path_memory_limit);
  auto f = [](Index i, Index j) {
    return std::abs(std::sin(0.001 * static_cast<double>(i)) -
                    std::sin(0.00125 * static_cast<double>(j)));
  };
  const DtwPathResult r = dtwPath(n, m, f, o);
  DtwOptions big = o;
  big.path_memory_limit = std::size_t{1} << 30;
  const DtwPathResult direct = dtwPath(n, m, f, big);
  EXPECT_EQ(direct.plan.method, PathMethod::DirectionMatrix);
  EXPECT_EQ(r.cost, direct.cost);
  EXPECT_EQ(r.path, direct.path);
}

TEST(DtwMethods, CrossingsStayWithinTheirBudget) {
  expectWithinBudget(StepPattern::Symmetric2, PathMethod::Crossings);
}

TEST(DtwMethods, DivideAndConquerStaysWithinItsBudget) {
  // Asymmetric (no horizontal step) has no crossings.
  expectWithinBudget(StepPattern::Asymmetric, PathMethod::DivideAndConquer);
}

}  // namespace
}  // namespace md::match
