// DTW engine figures (docs/dtw.md): recursion cells/s with a precomputed cost
// matrix, path recovery, local-cost matrices for n = 1, 2, 4, 8 markers, and
// the paper-sized identification experiment.
#include "match/Dtw.h"
#include "match/DtwStream.h"
#include "match/LocalCost.h"
#include "match/Ranking.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace {

using namespace md::match;

CostMatrix randomMatrix(Index n, Index m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  CostMatrix d(n, m);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < m; ++j) d(i, j) = u(rng);
  return d;
}

void setCells(benchmark::State& st, double cellsPerIter) {
  st.counters["cells/s"] = benchmark::Counter(cellsPerIter * static_cast<double>(st.iterations()),
                                              benchmark::Counter::kIsRate);
}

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

void BM_DtwPath(benchmark::State& st) {
  const Index n = st.range(0);
  const CostMatrix d = randomMatrix(n, n, 3);
  DtwOptions o;
  if (st.range(1)) o.path_memory_limit = 1 << 16;  // force divide and conquer
  for (auto _ : st) benchmark::DoNotOptimize(dtwPath(d, o).cost);
  setCells(st, static_cast<double>(n * n));
  st.SetLabel(st.range(1) ? "divide-and-conquer" : "direction matrix");
}
BENCHMARK(BM_DtwPath)->ArgsProduct({{400, 2000}, {0, 1}})->Unit(benchmark::kMicrosecond);

Trajectories smoothTraj(Index frames, int markers, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  Trajectories t(frames, 3 * markers);
  Eigen::RowVectorXd p = Eigen::RowVectorXd::Zero(3 * markers), v = p;
  for (Index i = 0; i < frames; ++i) {
    for (Index c = 0; c < t.cols(); ++c) {
      v[c] = 0.95 * v[c] + g(rng);
      p[c] += v[c];
    }
    t.row(i) = p;
  }
  return t;
}

void BM_LocalCostMatrix(benchmark::State& st) {
  const int nm = static_cast<int>(st.range(0));
  const Index n = 400;
  const Trajectories a = smoothTraj(n, nm, 1), b = smoothTraj(n, nm, 2);
  for (auto _ : st) benchmark::DoNotOptimize(markerDistanceMatrix(a, b).data());
  setCells(st, static_cast<double>(n * n));
}
BENCHMARK(BM_LocalCostMatrix)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

// Cost computed on the fly by the templated cell functor inside the DTW.
template <int NM>
void BM_DtwMarkerFunctor(benchmark::State& st) {
  const Index n = 400;
  const Trajectories a = smoothTraj(n, NM, 1), b = smoothTraj(n, NM, 2);
  const auto f = markerDistance<NM>(a, b);
  for (auto _ : st) benchmark::DoNotOptimize(dtwCost(n, n, f).cost);
  setCells(st, static_cast<double>(n * n));
}
BENCHMARK(BM_DtwMarkerFunctor<1>)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DtwMarkerFunctor<8>)->Unit(benchmark::kMicrosecond);

// The paper's experiment at full size: 20 reference x 20 target segments of
// 400 frames, 8 attention markers, six criteria (distance, distance
// variance, velocity, acceleration, angle, angle variance), n = 1..8 with
// nested top-n marker lists: each marker's cost row is computed once per pair
// and criterion and added to running sums (and sums of squares, for the
// variances), which feed one DtwStream per n, row by row: no N x M matrix
// is stored or re-read.
// 20 x 20 x 6 x 8 = 19,200 DTWs of 400 x 400 = 3.1e9 cells, on all cores.
struct Segment {
  Trajectories pos;       // 400 x 24
  Eigen::MatrixXd speed;  // 400 x 8 (|v| per marker)
  Eigen::MatrixXd accel;  // 400 x 8
  Eigen::MatrixXd angle;  // 400 x 8
};

Segment makeSegment(unsigned seed) {
  Segment s;
  const Index n = 400;
  s.pos = smoothTraj(n, 8, seed);
  s.speed.resize(n, 8);
  s.accel.resize(n, 8);
  s.angle.resize(n, 8);
  for (Index i = 0; i < n; ++i)
    for (int m = 0; m < 8; ++m) {
      const Index a = std::max<Index>(i - 1, 0), b = std::min<Index>(i + 1, n - 1);
      const Eigen::Vector3d v =
          (s.pos.row(b).segment<3>(3 * m) - s.pos.row(a).segment<3>(3 * m)).transpose();
      s.speed(i, m) = v.norm();
      s.angle(i, m) = std::fmod(std::abs(s.pos(i, 3 * m)), 180.0);
    }
  for (Index i = 0; i < n; ++i)
    for (int m = 0; m < 8; ++m)
      s.accel(i, m) = std::abs(s.speed(std::min<Index>(i + 1, n - 1), m) - s.speed(i, m));
  return s;
}

void BM_PaperExperiment(benchmark::State& st) {
  const int segs = 20, markers = 8;
  const Index n = 400;
  std::vector<Segment> ref, tgt;
  for (int k = 0; k < segs; ++k) ref.push_back(makeSegment(100 + k));
  for (int k = 0; k < segs; ++k) tgt.push_back(makeSegment(200 + k));
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  double checksum = 0;
  for (auto _ : st) {
    std::atomic<int> next{0};
    std::vector<double> sums(threads, 0.0);
    auto work = [&](unsigned w) {
      std::vector<double> one(n), s1(n), s2(n), var(n);
      Trajectories tk(n, 3);
      // One criterion group: per reference row i, perMarker(k, i, out) gives
      // marker k's cost row; the running sums over k = 0..n-1 feed the
      // streams of n = 1..8 (and of the variance when wanted).
      auto group = [&](bool withVariance, auto&& perMarker) {
        std::vector<DtwStream> sum, vars;
        for (int k = 0; k < markers; ++k) {
          sum.emplace_back(n, n);
          if (withVariance) vars.emplace_back(n, n);
        }
        for (Index i = 0; i < n; ++i) {
          std::fill(s1.begin(), s1.end(), 0.0);
          std::fill(s2.begin(), s2.end(), 0.0);
          for (int k = 0; k < markers; ++k) {
            perMarker(k, i, one.data());
            if (withVariance) {
              for (Index j = 0; j < n; ++j) {
                s1[j] += one[j];
                s2[j] += one[j] * one[j];
              }
            } else {
              for (Index j = 0; j < n; ++j) s1[j] += one[j];
            }
            sum[k].push(s1.data());
            if (withVariance) {
              const double inv = 1.0 / (k + 1);
              for (Index j = 0; j < n; ++j) {
                const double m1 = s1[j] * inv;
                var[j] = std::max(s2[j] * inv - m1 * m1, 0.0);
              }
              vars[k].push(var.data());
            }
          }
        }
        double s = 0;
        for (auto& x : sum) s += x.result().normalized;
        for (auto& x : vars) s += x.result().normalized;
        return s;
      };
      for (int pair; (pair = next.fetch_add(1)) < segs * segs;) {
        const Segment& r = ref[static_cast<std::size_t>(pair / segs)];
        const Segment& t = tgt[static_cast<std::size_t>(pair % segs)];
        // Marker k's Euclidean distances, on the fly (the view copies the
        // target; rks keeps the reference columns alive).
        std::vector<CostView> dist;
        std::vector<Trajectories> rks;
        rks.reserve(markers);
        for (int k = 0; k < markers; ++k) {
          rks.push_back(r.pos.middleCols(3 * k, 3));
          tk = t.pos.middleCols(3 * k, 3);
          dist.push_back(markerDistanceView(rks.back(), tk));
        }
        auto absDiff = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
          return [&a, &b](int k, Index i, double* out) {
            const double ri = a(i, k);
            const double* tv = b.col(k).data();
            for (Index j = 0; j < b.rows(); ++j) out[j] = std::abs(tv[j] - ri);
          };
        };
        double s = group(true, [&](int k, Index i, double* out) {
          dist[static_cast<std::size_t>(k)].fill(i, 0, n - 1, out);
        });
        s += group(false, absDiff(r.speed, t.speed));
        s += group(false, absDiff(r.accel, t.accel));
        s += group(true, absDiff(r.angle, t.angle));
        sums[w] += s;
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
}
BENCHMARK(BM_PaperExperiment)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
