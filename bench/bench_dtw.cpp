// DTW engine figures (docs/performance.md, "DTW"): the bare recursion over a
// precomputed matrix; the recursion with every criterion's local cost
// computed in the loop (features::LocalCostRows, n = 1, 8, 41 markers) and the
// cost rows alone; each instruction set of the row kernel; path recovery; a
// squared-Euclidean cost over D dimensions for the side-by-side comparison
// with dtaidistance's C DTW; and the paper-sized identification experiment.
#include "BenchSupport.h"
#include "features/Criterion.h"
#include "features/LocalCost.h"
#include "features/SegmentFeatures.h"
#include "features/detail/CostKernels.h"
#include "match/Dtw.h"

#include <benchmark/benchmark.h>

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace md::match;
using md::features::Criterion;
using md::features::SegmentFeatures;

void setCells(benchmark::State& st, double cellsPerIter) {
  st.counters["cells/s"] = benchmark::Counter(cellsPerIter * static_cast<double>(st.iterations()),
                                              benchmark::Counter::kIsRate);
  st.counters["load"] = md::bench::loadAverage();
}

CostMatrix randomMatrix(Index n, Index m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  CostMatrix d(n, m);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < m; ++j) d(i, j) = u(rng);
  return d;
}

// ---- The bare recursion (costs read from a matrix) ----

void BM_DtwCost(benchmark::State& st) {
  const Index n = st.range(0);
  const auto step = static_cast<StepPattern>(st.range(1));
  const CostMatrix d = randomMatrix(n, n, 1);
  DtwOptions o;
  o.step = step;
  for (auto _ : st) benchmark::DoNotOptimize(dtwCost(d, o).cost);
  setCells(st, static_cast<double>(n * n));
  st.SetLabel(std::string(toString(step)));
}
BENCHMARK(BM_DtwCost)->ArgsProduct({{400, 2000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

void BM_DtwCostBand(benchmark::State& st) {
  const Index n = st.range(0);
  const CostMatrix d = randomMatrix(n, n, 2);
  DtwOptions o;
  o.band_percent = 10;
  const double cells = Band(n, n, o.band_percent).cells();
  for (auto _ : st) benchmark::DoNotOptimize(dtwCost(d, o).cost);
  setCells(st, cells);
}
BENCHMARK(BM_DtwCostBand)->Arg(2000)->Unit(benchmark::kMicrosecond);

// Path budgets: 0 the default (the direction matrix fits), 1 and 2 smaller
// ones (2000^2 without a band: crossings under 1 MiB, divide and conquer
// under 256 KiB; the label names the method the plan chose).
std::size_t pathBudget(std::int64_t k) {
  return k == 0 ? DtwOptions{}.path_memory_limit : k == 1 ? std::size_t{1} << 20 : 256u << 10;
}

void BM_DtwPath(benchmark::State& st) {
  const Index n = st.range(0);
  const CostMatrix d = randomMatrix(n, n, 3);
  DtwOptions o;
  o.path_memory_limit = pathBudget(st.range(1));
  for (auto _ : st) benchmark::DoNotOptimize(dtwPath(d, o).cost);
  setCells(st, static_cast<double>(n * n));
  st.SetLabel(md::match::toString(planPath(n, n, o).method));
}
BENCHMARK(BM_DtwPath)->ArgsProduct({{400, 2000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

// ---- Local costs computed in the loop ----

// Smooth random-walk features of `markers` markers and as many joints, as
// computeFeatures would give (waist-frame mm, |v| in mm/s, |a| in mm/s^2,
// angles in degrees).
SegmentFeatures syntheticFeatures(Index frames, int markers, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  SegmentFeatures s;
  s.frames = static_cast<int>(frames);
  s.markers = s.joints = markers;
  s.rate_hz = 200;
  s.last = frames - 1;
  s.pos.resize(frames, 3 * markers);
  s.speed.resize(frames, markers);
  s.accel.resize(frames, markers);
  s.angle.resize(frames, markers);
  Eigen::RowVectorXd p = Eigen::RowVectorXd::Zero(3 * markers), v = p;
  Eigen::RowVectorXd th = Eigen::RowVectorXd::Constant(markers, 90.0);
  for (Index i = 0; i < frames; ++i) {
    for (Index c = 0; c < 3 * markers; ++c) {
      v[c] = 0.95 * v[c] + g(rng);
      p[c] += v[c];
    }
    for (Index k = 0; k < markers; ++k) th[k] = std::clamp(th[k] + g(rng), 0.0, 180.0);
    s.pos.row(i) = p;
    s.angle.row(i) = th;
  }
  for (Index i = 0; i < frames; ++i)
    for (int k = 0; k < markers; ++k) {
      const Index a = std::max<Index>(i - 1, 0), b = std::min<Index>(i + 1, frames - 1);
      s.speed(i, k) = (s.pos.row(b).segment<3>(3 * k) - s.pos.row(a).segment<3>(3 * k)).norm();
      s.accel(i, k) = (s.pos.row(b).segment<3>(3 * k) - 2 * s.pos.row(i).segment<3>(3 * k) +
                       s.pos.row(a).segment<3>(3 * k))
                          .norm();
    }
  for (int k = 0; k < markers; ++k) {
    char name[16];  // (not "M" + to_string: GCC 12's false -Wrestrict, bug 105329)
    std::snprintf(name, sizeof name, "M%d", k);
    s.marker_names.push_back(name);
    std::snprintf(name, sizeof name, "J%d", k);
    s.joint_names.push_back(name);
  }
  return s;
}

constexpr int kMarkers = 41;  // the Cha-cha takes' marker count

const SegmentFeatures& features(int which) {
  static const SegmentFeatures a = syntheticFeatures(2000, kMarkers, 11),
                               b = syntheticFeatures(2000, kMarkers, 12);
  return which == 0 ? a : b;
}

std::vector<int> firstN(int n) {
  std::vector<int> v(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) v[static_cast<size_t>(k)] = k;
  return v;
}

CostView view(const md::features::LocalCostRows& rows) {
  return CostView::rowFiller(
      rows.rows(), rows.cols(),
      [&rows](Index i, Index j0, Index j1, double* out) { rows.fill(i, j0, j1, out); });
}

// range(0): criterion (kBaseCriteria index, 6 = combined), range(1): n.
std::vector<md::features::CostTerm> termsFor(int criterion, int n) {
  if (criterion < 6) return {{md::features::kBaseCriteria[criterion], firstN(n), 1.0}};
  // Combined: distance, velocity, acceleration, angle (weights as unit scales).
  return {{Criterion::Distance, firstN(n), 1.0 / 300},
          {Criterion::Velocity, firstN(n), 1.0 / 500},
          {Criterion::Acceleration, firstN(n), 1.0 / 5000},
          {Criterion::Angle, firstN(n), 1.0 / 20}};
}

std::string criterionLabel(int criterion) {
  return criterion < 6
             ? std::string(md::features::criterionName(md::features::kBaseCriteria[criterion]))
             : "combined";
}

// The DTW (Symmetric2, no band, one thread) with the local cost in the loop.
void BM_CostInLoop(benchmark::State& st) {
  const int c = static_cast<int>(st.range(0)), n = static_cast<int>(st.range(1));
  const md::features::LocalCostRows rows(features(0), features(1), termsFor(c, n));
  const Index N = rows.rows(), M = rows.cols();
  for (auto _ : st) benchmark::DoNotOptimize(dtwCost(view(rows)).cost);
  setCells(st, static_cast<double>(N * M));
  st.SetLabel(criterionLabel(c) + " n=" + std::to_string(n) + " " +
              std::string(md::features::detail::isaName(md::features::detail::bestIsa())));
}
BENCHMARK(BM_CostInLoop)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {1, 8, 41}})
    ->Unit(benchmark::kMillisecond);

// The cost rows alone (what the recursion adds to them is the difference).
void BM_CostRows(benchmark::State& st) {
  const int c = static_cast<int>(st.range(0)), n = static_cast<int>(st.range(1));
  const md::features::LocalCostRows rows(features(0), features(1), termsFor(c, n));
  const Index N = rows.rows(), M = rows.cols();
  std::vector<double> out(static_cast<size_t>(M));
  for (auto _ : st) {
    for (Index i = 0; i < N; ++i) rows.fill(i, 0, M - 1, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  setCells(st, static_cast<double>(N * M));
  st.SetLabel(criterionLabel(c) + " n=" + std::to_string(n));
}
BENCHMARK(BM_CostRows)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {1, 8, 41}})
    ->Unit(benchmark::kMillisecond);

// The path with the cost in the loop: range(0) criterion as BM_CostInLoop,
// n = 8; range(1) the budget as BM_DtwPath.
void BM_PathInLoop(benchmark::State& st) {
  const int c = static_cast<int>(st.range(0));
  const md::features::LocalCostRows rows(features(0), features(1), termsFor(c, 8));
  DtwOptions o;
  o.path_memory_limit = pathBudget(st.range(1));
  for (auto _ : st) benchmark::DoNotOptimize(dtwPath(view(rows), o).cost);
  setCells(st, static_cast<double>(rows.rows() * rows.cols()));
  st.SetLabel(criterionLabel(c) + " n=8, " +
              md::match::toString(planPath(rows.rows(), rows.cols(), o).method));
}
BENCHMARK(BM_PathInLoop)->ArgsProduct({{0, 3}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

// Distance n = 8 in the loop with each instruction set of the row kernel.
void BM_CostInLoopIsa(benchmark::State& st) {
  const auto isas = md::features::detail::availableIsas();
  if (static_cast<size_t>(st.range(0)) >= isas.size()) {
    st.SkipWithError("instruction set not available on this machine");
    return;
  }
  const auto isa = isas[static_cast<size_t>(st.range(0))];
  md::features::LocalCostRows rows(features(0), features(1), termsFor(0, 8));
  rows.useIsa(isa);
  for (auto _ : st) benchmark::DoNotOptimize(dtwCost(view(rows)).cost);
  setCells(st, static_cast<double>(rows.rows() * rows.cols()));
  st.SetLabel(std::string(md::features::detail::isaName(isa)));
}
BENCHMARK(BM_CostInLoopIsa)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// The bound of distance n = 8 on this machine: eight double-precision square
// roots per cell and nothing else (AVX-512 when available, else SSE2), over
// rows of 2000 in the first-level cache.
__attribute__((target("avx512f"))) void sqrt8x512(const double* x, Index m, double* out) {
  for (Index j = 0; j + 8 <= m; j += 8) {
    __m512d s = _mm512_setzero_pd();
    for (int k = 0; k < 8; ++k)
      s = _mm512_add_pd(s, _mm512_maskz_sqrt_pd(0xFF, _mm512_loadu_pd(x + k * m + j)));
    _mm512_storeu_pd(out + j, s);
  }
}
void sqrt8x128(const double* x, Index m, double* out) {
  for (Index j = 0; j + 2 <= m; j += 2) {
    __m128d s = _mm_setzero_pd();
    for (int k = 0; k < 8; ++k) s = _mm_add_pd(s, _mm_sqrt_pd(_mm_loadu_pd(x + k * m + j)));
    _mm_storeu_pd(out + j, s);
  }
}
void BM_SquareRootsOnly(benchmark::State& st) {
  const Index m = 2000;
  std::vector<double> x(static_cast<size_t>(8 * m)), out(static_cast<size_t>(m));
  for (size_t k = 0; k < x.size(); ++k) x[k] = 1.0 + static_cast<double>(k % 977);
  const bool wide = md::features::detail::bestIsa() == md::features::detail::Isa::Avx512;
  for (auto _ : st) {
    for (Index i = 0; i < 2000; ++i) (wide ? sqrt8x512 : sqrt8x128)(x.data(), m, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  setCells(st, 2000.0 * static_cast<double>(m));
  st.SetLabel(wide ? "8 sqrt per cell, avx512" : "8 sqrt per cell, sse2");
}
BENCHMARK(BM_SquareRootsOnly)->Unit(benchmark::kMillisecond);

// Workers on one DTW (parallel strips), n = 8, 10 % band on N x N (wall
// time): range(0) criterion (0 distance, 3 acceleration), range(1) N,
// range(2) workers (compare 1 with 2), range(3) the path (below).
void BM_CostInLoopThreads(benchmark::State& st) {
  const int c = static_cast<int>(st.range(0));
  const Index n = st.range(1);
  const SegmentFeatures a = syntheticFeatures(n, 8, 21), b = syntheticFeatures(n, 8, 22);
  const md::features::LocalCostRows rows(a, b, termsFor(c, 8));
  DtwOptions o;
  o.band_percent = 10;
  o.threads = static_cast<unsigned>(st.range(2));
  // range(3): 0 cost only, 1 path within align()'s 256 MiB, 2 path by the
  // direction matrix (budget unlimited).
  const int path = static_cast<int>(st.range(3));
  o.path_memory_limit = path == 2 ? SIZE_MAX : std::size_t{256} << 20;
  for (auto _ : st)
    benchmark::DoNotOptimize(path ? dtwPath(view(rows), o).cost : dtwCost(view(rows), o).cost);
  setCells(st, Band(n, n, 10).cells());
  st.SetLabel(criterionLabel(c) +
              (path ? std::string(", path by ") + md::match::toString(planPath(n, n, o).method)
                    : std::string(", cost")) +
              ", " + std::to_string(st.range(2)) + " worker(s)");
}
BENCHMARK(BM_CostInLoopThreads)
    ->ArgsProduct({{0, 3}, {20000}, {1, 2}, {0, 1}})
    ->ArgsProduct({{3}, {60000, 120000}, {1, 2}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1);

// ---- Side by side with dtaidistance (docs/performance.md) ----

// d(i, j) = sum over D dimensions of (a_d(i) - b_d(j))^2, the squared
// Euclidean inner distance of dtaidistance's dtw_distance_ndim, vectorised
// over j from a component-major copy of b: 32 columns at a time in registers
// over the dimensions (AVX-512 when the machine has it, else plain loops).
struct SquaredEuclid {
  int dims;
  std::vector<double> a;   // row-major: a[i * dims + d]
  std::vector<double> bt;  // component-major: bt[d * m + j]
  Index m;
  bool wide = md::features::detail::bestIsa() == md::features::detail::Isa::Avx512;

  void fill(Index i, Index j0, Index j1, double* out) const {
    const Index len = j1 - j0 + 1;
    const double* ai = a.data() + i * dims;
    Index j = wide ? fill512(ai, j0, len, out) : 0;
    for (; j < len; ++j) {
      double acc = 0;
      for (int d = 0; d < dims; ++d) {
        const double t = bt[static_cast<size_t>(d * m + j0 + j)] - ai[d];
        acc += t * t;
      }
      out[j] = acc;
    }
  }
  // Whole blocks of 32 columns; returns how many columns it wrote.
  __attribute__((target("avx512f"))) Index fill512(const double* ai, Index j0, Index len,
                                                   double* out) const {
    Index j = 0;
    for (; j + 32 <= len; j += 32) {
      __m512d s0 = _mm512_setzero_pd(), s1 = s0, s2 = s0, s3 = s0;
      for (int d = 0; d < dims; ++d) {
        const __m512d x = _mm512_set1_pd(ai[d]);
        const double* b = bt.data() + d * m + j0 + j;
        const __m512d t0 = _mm512_sub_pd(_mm512_loadu_pd(b), x);
        const __m512d t1 = _mm512_sub_pd(_mm512_loadu_pd(b + 8), x);
        const __m512d t2 = _mm512_sub_pd(_mm512_loadu_pd(b + 16), x);
        const __m512d t3 = _mm512_sub_pd(_mm512_loadu_pd(b + 24), x);
        s0 = _mm512_fmadd_pd(t0, t0, s0);
        s1 = _mm512_fmadd_pd(t1, t1, s1);
        s2 = _mm512_fmadd_pd(t2, t2, s2);
        s3 = _mm512_fmadd_pd(t3, t3, s3);
      }
      _mm512_storeu_pd(out + j, s0);
      _mm512_storeu_pd(out + j + 8, s1);
      _mm512_storeu_pd(out + j + 16, s2);
      _mm512_storeu_pd(out + j + 24, s3);
    }
    return j;
  }
};

void BM_SquaredEuclidean(benchmark::State& st) {
  const int dims = static_cast<int>(st.range(0));
  const Index n = 2000;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  SquaredEuclid se{dims, std::vector<double>(static_cast<size_t>(n * dims)),
                   std::vector<double>(static_cast<size_t>(n * dims)), n};
  for (double& x : se.a) x = u(rng);
  for (double& x : se.bt) x = u(rng);
  const CostView v = CostView::rowFiller(
      n, n, [&se](Index i, Index j0, Index j1, double* out) { se.fill(i, j0, j1, out); });
  DtwOptions o;
  o.step = StepPattern::Symmetric1;  // dtaidistance's recursion
  for (auto _ : st) benchmark::DoNotOptimize(dtwCost(v, o).cost);
  setCells(st, static_cast<double>(n * n));
  st.SetLabel("D=" + std::to_string(dims));
}
BENCHMARK(BM_SquaredEuclidean)
    ->Arg(1)
    ->Arg(3)
    ->Arg(8)
    ->Arg(12)
    ->Arg(24)
    ->Unit(benchmark::kMillisecond);

// ---- The paper's experiment at full size ----

// 20 reference x 20 target segments of 400 frames, 8 attention markers, six
// criteria, n = 1..8: 19,200 DTWs of 400 x 400 = 3.1e9 cells, each with its
// local cost in the loop, as identify() runs them, on all cores.
void BM_PaperExperiment(benchmark::State& st) {
  const int segs = 20, markers = 8;
  std::vector<SegmentFeatures> ref, tgt;
  for (int k = 0; k < segs; ++k) ref.push_back(syntheticFeatures(400, markers, 100 + k));
  for (int k = 0; k < segs; ++k) tgt.push_back(syntheticFeatures(400, markers, 200 + k));
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  double checksum = 0;
  for (auto _ : st) {
    std::atomic<int> next{0};
    std::vector<double> sums(threads, 0.0);
    auto work = [&](unsigned w) {
      for (int pair; (pair = next.fetch_add(1)) < segs * segs;) {
        const SegmentFeatures& r = ref[static_cast<size_t>(pair / segs)];
        const SegmentFeatures& t = tgt[static_cast<size_t>(pair % segs)];
        for (Criterion c : md::features::kBaseCriteria)
          for (int n = 1; n <= markers; ++n) {
            const md::features::LocalCostRows rows(r, t, {{c, firstN(n), 1.0}});
            sums[w] += dtwCost(view(rows)).normalized;
          }
      }
    };
    {
      std::vector<std::jthread> pool;
      for (unsigned w = 0; w < threads; ++w) pool.emplace_back(work, w);
    }
    for (double s : sums) checksum += s;
  }
  benchmark::DoNotOptimize(checksum);
  st.counters["threads"] = threads;
  st.counters["dtws"] = 19200;
  st.counters["dtw_cells/s"] = benchmark::Counter(
      19200.0 * 160000.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["load"] = md::bench::loadAverage();
}
BENCHMARK(BM_PaperExperiment)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
