// Throughput of the cleaning stage on a long take: 100,000 frames x 60 markers
// (about 8 minutes at 200 Hz), the size the brief asks the filter to handle.
#include "io/Take.h"
#include "signal/Clean.h"
#include "signal/LowPass.h"
#include "signal/ZeroPhaseFilter.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

constexpr int64_t kFrames = 100000;
constexpr int kMarkers = 60;

const md::Take& bigTake() {
  static const md::Take take = [] {
    md::Take t;
    t.rate_hz = 200.0;
    for (int m = 0; m < kMarkers; ++m) {
      std::string label(1, 'M');  // appended, not "M" + ...: g++ 12 warns falsely (-Wrestrict)
      label += std::to_string(m);
      t.labels.push_back(label);
      t.names.push_back(label);
    }
    t.resize(kFrames, kMarkers);
    for (int64_t f = 0; f < kFrames; ++f)
      for (int m = 0; m < kMarkers; ++m) {
        // A few short gaps per marker, so runs are realistic rather than one per marker.
        const bool gap = (f + 997 * m) % 20000 < 8;
        t.valid(f, m) = !gap;
        if (gap) continue;
        for (int a = 0; a < 3; ++a)
          t.positions(f, 3 * m + a) =
              1000.0 * std::sin(1e-3 * f + m + a) + std::sin(0.9 * f * (a + 1));
      }
    return t;
  }();
  return take;
}

// filtfilt of every coordinate of every valid run (lowPass on the whole take), in place.
void BM_LowPassTake(benchmark::State& state) {
  md::Take t = bigTake();
  const md::signal::FilterOptions options;
  for (auto _ : state) {
    auto report = md::signal::lowPass(t, options);
    benchmark::DoNotOptimize(report.runs_filtered);
    benchmark::ClobberMemory();
  }
  const double samples = static_cast<double>(kFrames) * kMarkers * 3;
  state.counters["samples/s"] = benchmark::Counter(
      samples * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LowPassTake)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// One contiguous channel: the filter kernel without the gather/scatter of a take.
void BM_FiltFiltContiguous(benchmark::State& state) {
  std::vector<double> x(kFrames);
  for (int64_t i = 0; i < kFrames; ++i) x[i] = std::sin(1e-3 * i) + std::sin(0.9 * i);
  md::signal::ZeroPhaseFilter filter(md::signal::butterworthLowpass(2, 6.0, 200.0));
  for (auto _ : state) {
    filter.apply(x);
    benchmark::ClobberMemory();
  }
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(kFrames) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FiltFiltContiguous)->Unit(benchmark::kMicrosecond);

// The whole pipeline with defaults: spikes, gaps, low-pass, derivatives.
void BM_CleanTake(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    md::Take t = bigTake();
    state.ResumeTiming();
    auto report = md::signal::clean(t);
    benchmark::DoNotOptimize(report.filter.runs_filtered);
  }
  state.counters["samples/s"] = benchmark::Counter(
      static_cast<double>(kFrames) * kMarkers * 3 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CleanTake)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
