// Exact DTW against the brute force, paths, band, closed forms, stretch,
// memory plan, cancellation.
#include "BruteForceDtw.h"
#include "match/Dtw.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <thread>

namespace md::match {
namespace {

using test::bruteDtw;
using test::kInf;
using test::randomCost;

using test::kPatterns;

void expectNear(double a, double b, const std::string& what) {
  if (a == kInf || b == kInf) {
    EXPECT_EQ(a, b) << what;
  } else {
    EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(b))) << what;
  }
}

// Checks a returned path: corners, valid steps, inside the band, and its
// weighted sum equals the reported cost.
void checkPath(const DtwPathResult& r, const CostMatrix& d, const DtwOptions& o,
               const std::string& what) {
  const Index n = d.rows(), m = d.cols();
  if (r.cost == kInf) {
    EXPECT_TRUE(r.path.empty()) << what;
    return;
  }
  ASSERT_FALSE(r.path.empty()) << what;
  EXPECT_EQ(r.path.front(), PathPoint(0, 0)) << what;
  EXPECT_EQ(r.path.back(), PathPoint(n - 1, m - 1)) << what;
  EXPECT_TRUE(isValidStepSequence(r.path, o.step)) << what;
  const Band band(n, m, o.band_percent);
  for (auto [i, j] : r.path) EXPECT_TRUE(band.contains(i, j)) << what << " at " << i << "," << j;
  expectNear(pathCost(r.path, d, o.step), r.cost, what + " path cost");
}

TEST(Dtw, MatchesBruteForceOnRandomSmallInputs) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> size(1, 30);
  const double bands[] = {0, 3, 10, 30};
  for (int trial = 0; trial < 400; ++trial) {
    Index n = size(rng), m = size(rng);
    if (trial % 10 == 0) n = 1;
    if (trial % 10 == 1) m = 1;
    const bool integers = trial % 3 == 0;  // integer costs: many ties
    const Eigen::MatrixXd dm = randomCost(rng, n, m, integers);
    const CostMatrix d = dm;
    for (StepPattern p : kPatterns)
      for (double b : bands) {
        DtwOptions o;
        o.step = p;
        o.band_percent = b;
        const Band band(n, m, b);
        const double want = bruteDtw(dm, p, &band);
        const std::string what = std::string(toString(p)) + " " + std::to_string(n) + "x" +
                                 std::to_string(m) + " band " + std::to_string(b);
        const DtwResult c = dtwCost(d, o);
        expectNear(c.cost, want, what + " matrix");
        if (want < kInf) expectNear(c.normalized, want / normaliser(p, n, m), what + " norm");
        expectNear(
            dtwCost(CostView::cellFunctor(n, m, [&](Index i, Index j) { return dm(i, j); }), o)
                .cost,
            want, what + " row filler");
        expectNear(dtwCost(
                       n, m, [&](Index i, Index j) { return dm(i, j); }, o)
                       .cost,
                   want, what + " functor");
        const DtwPathResult pr = dtwPath(d, o);
        EXPECT_EQ(pr.plan.method, PathMethod::DirectionMatrix);
        expectNear(pr.cost, want, what + " path");
        checkPath(pr, d, o, what);
        // Force the linear-space divide and conquer down to single rows.
        DtwOptions lo = o;
        lo.path_memory_limit = 0;
        const DtwPathResult hr = dtwPath(d, lo);
        EXPECT_EQ(hr.plan.method, PathMethod::DivideAndConquer);
        expectNear(hr.cost, want, what + " divide and conquer");
        checkPath(hr, d, lo, what + " d&c");
      }
  }
}

TEST(Dtw, StripKernelMatchesRowKernelOnLargerInputs) {
  // The unbanded cost-only path uses the skewed-strip kernel; dtwPath uses
  // the row kernel. Shapes exercise every strip height (8, 4, 2, 1).
  std::mt19937 rng(7);
  const std::pair<Index, Index> shapes[] = {{200, 173}, {37, 500}, {500, 3}, {15, 15}, {9, 2}};
  for (auto [n, m] : shapes)
    for (StepPattern p : kPatterns) {
      const CostMatrix d = randomCost(rng, n, m, false);
      DtwOptions o;
      o.step = p;
      const double a = dtwCost(d, o).cost, b = dtwPath(d, o).cost;
      expectNear(a, b,
                 std::string(toString(p)) + " " + std::to_string(n) + "x" + std::to_string(m));
      if (n <= 200 && m <= 200) expectNear(a, bruteDtw(d, p), "brute");
    }
}

TEST(Dtw, ClosedForms) {
  // Constant cost c: Symmetric2 weight sum is N + M, so normalised = c;
  // Asymmetric sums N cells; Symmetric1 takes the shortest path, max(N, M).
  for (auto [n, m] : {std::pair<Index, Index>{7, 11}, {1, 5}, {5, 1}, {40, 40}}) {
    const CostMatrix d = CostMatrix::Constant(n, m, 0.5);
    DtwOptions o;
    EXPECT_DOUBLE_EQ(dtwCost(d, o).cost, 0.5 * static_cast<double>(n + m));
    EXPECT_DOUBLE_EQ(dtwCost(d, o).normalized, 0.5);
    o.step = StepPattern::Symmetric1;
    EXPECT_DOUBLE_EQ(dtwCost(d, o).cost, 0.5 * static_cast<double>(std::max(n, m)));
    o.step = StepPattern::Asymmetric;
    if (m - 1 <= 2 * (n - 1)) {
      EXPECT_DOUBLE_EQ(dtwCost(d, o).normalized, 0.5);
    }
  }
  // A sequence against itself: cost 0 and the diagonal path.
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(50, 0, 7).array().sin();
  const CostMatrix self = (x.replicate(1, 50) - x.transpose().replicate(50, 1)).cwiseAbs();
  const DtwPathResult r = dtwPath(self);
  EXPECT_EQ(r.cost, 0);
  ASSERT_EQ(r.path.size(), 50u);
  for (Index k = 0; k < 50; ++k) EXPECT_EQ(r.path[static_cast<std::size_t>(k)], PathPoint(k, k));
  // Asymmetric is infeasible when the query is more than twice as long.
  DtwOptions a;
  a.step = StepPattern::Asymmetric;
  EXPECT_EQ(dtwCost(CostMatrix::Ones(3, 6), a).cost, kInf);
  EXPECT_TRUE(dtwPath(CostMatrix::Ones(3, 6), a).path.empty());
  EXPECT_LT(dtwCost(CostMatrix::Ones(3, 5), a).cost, kInf);
  EXPECT_THROW(dtwCost(CostMatrix(0, 3)), std::invalid_argument);
}

TEST(Dtw, RecoversTimeStretch) {
  // y(t) = x(t / 1.5): the path slope dj/di must be 1.5.
  auto sig = [](double t) { return std::sin(t) + 0.5 * std::sin(2.7 * t + 1) + 0.05 * t; };
  const Index n = 400, m = 600;
  Eigen::VectorXd x(n), y(m);
  for (Index i = 0; i < n; ++i) x[i] = sig(0.05 * static_cast<double>(i));
  for (Index j = 0; j < m; ++j) y[j] = sig(0.05 * static_cast<double>(j) / 1.5);
  for (double band : {0.0, 10.0}) {
    DtwOptions o;
    o.band_percent = band;
    const DtwPathResult r = dtwPath(
        n, m, [&](Index i, Index j) { return std::abs(x[i] - y[j]); }, o);
    // Least-squares slope of j over i along the path.
    double si = 0, sj = 0, sii = 0, sij = 0;
    const double k = static_cast<double>(r.path.size());
    for (auto [i, j] : r.path) {
      si += static_cast<double>(i);
      sj += static_cast<double>(j);
      sii += static_cast<double>(i * i);
      sij += static_cast<double>(i * j);
    }
    const double slope = (k * sij - si * sj) / (k * sii - si * si);
    EXPECT_NEAR(slope, 1.5, 0.02) << "band " << band;
    // And every point stays near the true correspondence j = 1.5 i.
    for (auto [i, j] : r.path)
      EXPECT_NEAR(static_cast<double>(j), 1.5 * static_cast<double>(i), 4.0);
  }
}

TEST(Band, MembershipFollowsTheDocumentedFormula) {
  for (Index n = 2; n <= 40; n += 3)
    for (Index m = 2; m <= 40; m += 4)
      for (double p : {0.5, 5.0, 20.0}) {
        const Band b(n, m, p);
        const double L = static_cast<double>(std::max(n, m));
        const double s = (L - 1) / static_cast<double>(std::min(n, m) - 1);
        const double w = std::max({p / 100 * L, (s + 1) / 2, 1.0});
        for (Index i = 0; i < n; ++i) {
          if (i > 0) {
            EXPECT_GE(b.lo(i), b.lo(i - 1));
            EXPECT_GE(b.hi(i), b.hi(i - 1));
          }
          for (Index j = 0; j < m; ++j) {
            const double dist = std::abs(static_cast<double>(i) / static_cast<double>(n - 1) -
                                         static_cast<double>(j) / static_cast<double>(m - 1)) *
                                (L - 1);
            if (std::abs(dist - w) < 1e-6) continue;  // on the boundary
            EXPECT_EQ(b.contains(i, j), b.full() || dist <= w)
                << n << "x" << m << " " << i << "," << j;
          }
        }
      }
}

TEST(Band, AlwaysLeavesAFeasiblePath) {
  std::mt19937 rng(3);
  for (Index n = 1; n <= 45; ++n)
    for (Index m = 1; m <= 45; m += 2)
      for (double p : {0.01, 1.0, 4.0}) {
        const CostMatrix d = randomCost(rng, n, m, false);
        for (StepPattern st : kPatterns) {
          DtwOptions o;
          o.step = st;
          o.band_percent = p;
          const bool feasible = st != StepPattern::Asymmetric || m - 1 <= 2 * (n - 1);
          EXPECT_EQ(dtwCost(d, o).cost < kInf, feasible) << toString(st) << " " << n << "x" << m;
        }
      }
}

TEST(Dtw, MemoryPlanForTwoTenMinuteTakes) {
  // 10 min at 200 Hz = 120,000 frames each.
  const Index n = 120000;
  DtwOptions o;  // 1 GiB default budget
  const double gib = 1024.0 * 1024.0 * 1024.0;
  DtwOptions unlimited;
  unlimited.path_memory_limit = SIZE_MAX;
  const PathPlan full = planPath(n, n, unlimited);
  EXPECT_EQ(full.method, PathMethod::DirectionMatrix);
  EXPECT_GT(static_cast<double>(full.bytes), 3.5e9);  // 2 bits x 1.44e10 cells
  // Without a band: crossings within the budget (a quarter of it for the
  // checkpoint rows), or divide and conquer under a tight one.
  const PathPlan cr = planPath(n, n, o);
  EXPECT_EQ(cr.method, PathMethod::Crossings);
  EXPECT_LT(static_cast<double>(cr.bytes), 0.3 * gib);
  DtwOptions tight = o;
  tight.path_memory_limit = std::size_t{64} << 20;
  const PathPlan dc = planPath(n, n, tight);
  EXPECT_EQ(dc.method, PathMethod::DivideAndConquer);
  EXPECT_LT(static_cast<double>(dc.bytes), 0.1 * gib);
  o.band_percent = 1;
  const PathPlan banded = planPath(n, n, o);
  EXPECT_EQ(banded.method, PathMethod::DirectionMatrix);
  EXPECT_LT(static_cast<double>(banded.bytes), 0.1 * gib);
  o.band_percent = 10;  // 2.4e9 cells -> 0.6 GB of directions: still direct
  const PathPlan wide = planPath(n, n, o);
  EXPECT_EQ(wide.method, PathMethod::DirectionMatrix);
  EXPECT_LT(static_cast<double>(wide.bytes), gib);
  std::printf(
      "120k x 120k path bytes: full %.3g, crossings %.3g (every %lld rows), d&c %.3g, band 1%% "
      "%.3g, band 10%% %.3g\n",
      static_cast<double>(full.bytes), static_cast<double>(cr.bytes),
      static_cast<long long>(cr.period), static_cast<double>(dc.bytes),
      static_cast<double>(banded.bytes), static_cast<double>(wide.bytes));
}

double sigA(Index i) { return std::sin(0.003 * static_cast<double>(i)); }
double sigB(Index j) { return std::sin(0.0031 * static_cast<double>(j) + 0.1); }

TEST(Dtw, ScaledLongPathWithBandUnderSmallBudgets) {
  // A real 20,000 x 20,000 run with a 2 % band, costs computed on the fly.
  const Index n = 20000;
  auto f = [](Index i, Index j) { return std::abs(sigA(i) - sigB(j)); };
  DtwOptions o;
  o.band_percent = 2;
  const DtwPathResult r = dtwPath(n, n, f, o);
  EXPECT_EQ(r.plan.method, PathMethod::DirectionMatrix);
  EXPECT_LT(r.plan.bytes, std::size_t{20} << 20);  // 8e8 cells x 2 bits = 0.2 GB without band
  ASSERT_FALSE(r.path.empty());
  EXPECT_TRUE(isValidStepSequence(r.path, o.step));
  EXPECT_NEAR(pathCost(r.path, CostView::cellFunctor(n, n, f), o.step), r.cost, 1e-9 * r.cost);
  EXPECT_DOUBLE_EQ(r.cost, dtwCost(n, n, f, o).cost);
  // Same band under a 5 MiB budget (direct would need ~7 MB): crossings; under
  // 1 MiB: divide and conquer. Within the budget, the same path.
  for (auto [limit, method] : {std::pair{std::size_t{5} << 20, PathMethod::Crossings},
                               std::pair{std::size_t{1} << 20, PathMethod::DivideAndConquer}}) {
    DtwOptions small = o;
    small.path_memory_limit = limit;
    const DtwPathResult h = dtwPath(n, n, f, small);
    EXPECT_EQ(h.plan.method, method) << toString(method);
    if (method == PathMethod::Crossings) {
      EXPECT_LE(h.plan.bytes, small.path_memory_limit);
    }
    EXPECT_EQ(h.cost, r.cost) << toString(method);
    EXPECT_EQ(h.path, r.path) << toString(method);
  }
}

// Raises the flag after `after`, returns how long the call took after that.
template <class Fn>
double msToStop(Fn&& fn, std::chrono::milliseconds after) {
  std::atomic<bool> stop{false};
  std::chrono::steady_clock::time_point raised;
  std::jthread t([&] {
    std::this_thread::sleep_for(after);
    raised = std::chrono::steady_clock::now();
    stop = true;
  });
  bool threw = false;
  try {
    fn(&stop);
  } catch (const Cancelled&) {
    threw = true;
  }
  const auto end = std::chrono::steady_clock::now();
  t.join();
  EXPECT_TRUE(threw);
  return std::chrono::duration<double, std::milli>(end - raised).count();
}

TEST(Dtw, CancellationStopsQuickly) {
  // 120,000 x 120,000 computed on the fly would take minutes: each must stop
  // within 100 ms of the flag (asserted with headroom for a loaded machine).
  const Index n = 120000;
  auto f = [](Index i, Index j) { return std::abs(sigA(i) - sigB(j)); };
  const auto after = std::chrono::milliseconds(50);
  const double tCost = msToStop(
      [&](const std::atomic<bool>* c) {
        DtwOptions o;
        o.cancel = c;
        dtwCost(n, n, f, o);
      },
      after);
  const double tBand = msToStop(
      [&](const std::atomic<bool>* c) {
        DtwOptions o;
        o.cancel = c;
        o.band_percent = 50;
        o.step = StepPattern::Asymmetric;
        dtwCost(n, n, f, o);
      },
      after);
  const double tPath = msToStop(
      [&](const std::atomic<bool>* c) {
        DtwOptions o;
        o.cancel = c;
        dtwPath(n, n, f, o);
      },
      after);
  std::printf("stop latency: cost %.2f ms, banded %.2f ms, path %.2f ms\n", tCost, tBand, tPath);
  EXPECT_LT(tCost, 100);
  EXPECT_LT(tBand, 100);
  EXPECT_LT(tPath, 100);
}

}  // namespace
}  // namespace md::match
