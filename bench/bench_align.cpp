// Whole-take alignment (docs/performance.md, "Whole takes"): two real dance
// takes (choreonet 15.c3d and ll_qq_02_2.c3d, 80 Hz) resampled to 200 Hz and
// repeated to the length asked, prepared as the program prepares any take,
// then aligned whole with a 10 % band on all cores: wall time, the growth of
// the peak resident set during align() (VmHWM), and the process's peak with
// both takes loaded.
//
// range(0): tenths of a minute per take (5 .. 100); range(1): 0 = the default criterion
// (acceleration, n = 8), 1 = distance, n = 8; range(2): DTW workers (0: all
// cores, 1: one, for the CPU time of one core). For memory against N run one
// length per process: --benchmark_filter='WholeTakes/100/'.
#include "BenchSupport.h"
#include "analysis/Alignment.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "io/ReadTake.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <filesystem>
#include <memory>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace md;

constexpr double kRate = 200.0;
using md::bench::repeated;

// User + system time of the whole process (every thread), in seconds.
double cpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

struct Pair {
  int64_t frames = 0;
  analysis::PreparedTake a, b;
};

// The pair of the current length (one at a time: a 10-minute pair is large).
const Pair* pair(benchmark::State& st, int64_t frames) {
  static std::unique_ptr<Pair> p;
  const fs::path dir = fs::path(MD_SHARED_DATA) / "choreonet/c3d";
  if (!fs::exists(dir / "15.c3d") || !fs::exists(dir / "ll_qq_02_2.c3d")) {
    st.SkipWithError("shared data absent (choreonet/c3d/15.c3d, ll_qq_02_2.c3d): skipped");
    return nullptr;
  }
  if (!p || p->frames != frames) {
    p.reset();
    auto q = std::make_unique<Pair>();
    q->frames = frames;
    const analysis::MatchSettings s;
    q->a = analysis::prepareTake(repeated(dir / "15.c3d", frames), s);
    q->b = analysis::prepareTake(repeated(dir / "ll_qq_02_2.c3d", frames), s);
    p = std::move(q);
  }
  return p.get();
}

void BM_WholeTakes(benchmark::State& st) {
  const double minutes = static_cast<double>(st.range(0)) / 10.0;
  const auto frames = static_cast<int64_t>(minutes * 60.0 * kRate);
  const Pair* p = pair(st, frames);
  if (!p) return;
  analysis::MatchSettings s;
  s.dtw.band_percent = 10;
  if (st.range(1) == 1) s.criterion.criterion = features::Criterion::Distance;
  analysis::AlignControl control;
  control.per_marker = true;
  control.threads = static_cast<unsigned>(st.range(2));
  double grown = 0, cost = 0, before = 0, cpu = 0;
  size_t pathLength = 0;
  const analysis::AlignEstimate est = analysis::estimateAlignment(frames, frames, s, control);
  for (auto _ : st) {
    md::bench::resetPeak();
    before = md::bench::statusMB("VmRSS");
    const double cpu0 = cpuSeconds();
    const analysis::Alignment a = analysis::align(p->a, analysis::wholeTake(p->a), p->b,
                                                  analysis::wholeTake(p->b), s, control);
    grown = md::bench::statusMB("VmHWM") - before;
    cpu = cpuSeconds() - cpu0;
    cost = a.normalized;
    pathLength = a.path.size();
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  st.counters["frames"] = static_cast<double>(frames);
  st.counters["cells"] = est.cells;
  st.counters["cells/s"] = benchmark::Counter(est.cells * static_cast<double>(st.iterations()),
                                              benchmark::Counter::kIsRate);
  st.counters["rss_before_MB"] = before;
  st.counters["align_peak_growth_MB"] = grown;
  st.counters["cpu_s_all_threads"] = cpu;
  st.counters["process_peak_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  st.counters["path_MB"] = static_cast<double>(est.path_bytes) / 1e6;
  st.counters["path"] = static_cast<double>(pathLength);
  st.counters["load"] = md::bench::loadAverage();
  st.SetLabel(std::string(st.range(1) == 1 ? "distance n=8" : "acceleration n=8") +
              (st.range(2) == 1 ? ", 1 worker" : ", all cores") + ", " +
              md::match::toString(est.path_method) + ", cost " + std::to_string(cost));
}
BENCHMARK(BM_WholeTakes)
    ->ArgsProduct({{5, 25, 50, 100}, {0, 1}, {0}})
    ->Args({100, 0, 1})
    ->Args({100, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
