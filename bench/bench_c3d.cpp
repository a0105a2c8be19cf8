// C3D decode throughput and memory (figures in docs/performance.md, "I/O").
//
// Files: a large take written by MotionDiff's own writer (100,000 frames x 60
// markers, Intel float storage: the writer writes no other storage, so there
// is no integer-storage variant) in a temporary directory, and the shared
// dance take choreonet/c3d/15.c3d when the shared suite is present.
//
// BM_WarmRead:   the file's bytes into memory from the page cache (the floor).
// BM_Decode:     decodeC3d on bytes already in memory (the reader proper).
// BM_ReadC3d:    readC3d end to end (load + decode).
// BM_Summary:    summarizeC3d end to end (what `motiondiff-cli info` reads:
//                the frames stream through a small buffer, no position array).
// BM_PeakMemory: one readC3d / decodeC3d / summarizeC3d with the peak resident
//                set (VmHWM) reset before it; reports the growth vs the
//                positions' size.
#include "BenchSupport.h"
#include "io/C3dReader.h"
#include "io/C3dWriter.h"
#include "io/detail/FileBytes.h"

#include <benchmark/benchmark.h>

#include <malloc.h>
#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int64_t kFrames = 100000;
constexpr int kMarkers = 60;

// A smooth, dancer-sized synthetic take with 1% gaps.
md::Take syntheticTake(int64_t frames, int markers) {
  md::Take t;
  t.name = "bench";
  t.rate_hz = 100.0;
  t.resize(frames, markers);
  t.labels.resize(markers);
  t.names.resize(markers);
  for (int m = 0; m < markers; ++m) {
    char label[16];  // (not "M" + to_string: GCC 12's false -Wrestrict, bug 105329)
    std::snprintf(label, sizeof label, "M%d", m);
    t.labels[m] = t.names[m] = label;
  }
  for (int64_t f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m) {
      if ((f * 7 + m * 13) % 100 == 0) continue;  // gap: NaN, valid = false
      const double ph = 0.01 * static_cast<double>(f) + m;
      t.positions(f, 3 * m) = 1000.0 * std::sin(ph) + 10.0 * m;
      t.positions(f, 3 * m + 1) = 800.0 * std::cos(0.7 * ph);
      t.positions(f, 3 * m + 2) = 900.0 + 300.0 * std::sin(1.3 * ph) + 20.0 * m;
      t.valid(f, m) = true;
    }
  return t;
}

// The benchmark's files, made once; the temporary directory goes at exit.
// With MD_BENCH_C3D_KEEP=FILE the large take is written to FILE (when absent)
// and kept, for timing whole commands on it (docs/performance.md).
struct Files {
  fs::path dir;
  fs::path large;
  fs::path dance;  // empty when the shared suite is absent
  Files() {
    dir = fs::temp_directory_path() / ("motiondiff-bench-c3d-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const char* keep = std::getenv("MD_BENCH_C3D_KEEP");
    large = keep && *keep ? fs::path(keep) : dir / "large_float.c3d";
    if (!fs::exists(large)) md::io::writeC3d(syntheticTake(kFrames, kMarkers), large);
    const fs::path d = fs::path(MD_SHARED_DATA) / "choreonet/c3d/15.c3d";
    if (fs::exists(d)) dance = d;
  }
  ~Files() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  const fs::path& get(int which) const { return which == 0 ? large : dance; }
};

const Files& files() {
  static const Files f;
  return f;
}

bool pick(benchmark::State& state, fs::path& path) {
  path = files().get(static_cast<int>(state.range(0)));
  if (path.empty()) {
    state.SkipWithError("shared data suite absent (choreonet/c3d/15.c3d): skipped");
    return false;
  }
  state.SetLabel(path.filename().string());
  return true;
}

void BM_WarmRead(benchmark::State& state) {
  fs::path path;
  if (!pick(state, path)) return;
  size_t bytes = 0;
  for (auto _ : state) {
    auto b = md::io::detail::readFileBytes(path);
    bytes = b.size();
    benchmark::DoNotOptimize(b.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}

void BM_Decode(benchmark::State& state) {
  fs::path path;
  if (!pick(state, path)) return;
  const auto bytes = md::io::detail::readFileBytes(path);
  for (auto _ : state) {
    md::Take t = md::io::decodeC3d(bytes, path);
    benchmark::DoNotOptimize(t.positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

void BM_ReadC3d(benchmark::State& state) {
  fs::path path;
  if (!pick(state, path)) return;
  const auto size = static_cast<int64_t>(fs::file_size(path));
  for (auto _ : state) {
    md::Take t = md::io::readC3d(path);
    benchmark::DoNotOptimize(t.positions.data());
  }
  state.SetBytesProcessed(state.iterations() * size);
}

void BM_Summary(benchmark::State& state) {
  fs::path path;
  if (!pick(state, path)) return;
  const auto size = static_cast<int64_t>(fs::file_size(path));
  for (auto _ : state) {
    md::TakeSummary s = md::io::summarizeC3d(path);
    benchmark::DoNotOptimize(s.gaps.data());
  }
  state.SetBytesProcessed(state.iterations() * size);
}

using md::bench::resetPeak;
using md::bench::statusMB;

// range(0): file; range(1): 0 = readC3d (file -> Take), 1 = decodeC3d (bytes -> Take),
// 2 = summarizeC3d (file -> TakeSummary; positions_MB is what readC3d would hold).
void BM_PeakMemory(benchmark::State& state) {
  fs::path path;
  if (!pick(state, path)) return;
  const int64_t mode = state.range(1);
  const bool decodeOnly = mode == 1;
  std::vector<uint8_t> bytes;
  if (decodeOnly) bytes = md::io::detail::readFileBytes(path);
  double grown = 0, decoded = 0;
  for (auto _ : state) {
    // resetPeak hands freed heap pages back first: otherwise memory that
    // earlier benchmarks freed (still resident) would be reused unseen.
    if (!resetPeak()) {
      state.SkipWithError("cannot reset VmHWM (/proc/self/clear_refs)");
      return;
    }
    const double before = statusMB("VmRSS");
    int64_t values = 0;
    if (mode == 2) {
      const md::TakeSummary s = md::io::summarizeC3d(path);
      grown = statusMB("VmHWM") - before;
      values = s.frames * 3 * s.markerCount();
      benchmark::DoNotOptimize(s.gaps.data());
    } else {
      md::Take t = decodeOnly ? md::io::decodeC3d(bytes, path) : md::io::readC3d(path);
      grown = statusMB("VmHWM") - before;
      values = t.positions.size();
      benchmark::DoNotOptimize(t.positions.data());
    }
    decoded = static_cast<double>(values) * sizeof(double) / (1024.0 * 1024.0);
  }
  const char* what[] = {" readC3d", " decodeC3d", " summarizeC3d"};
  state.SetLabel(path.filename().string() + what[mode]);
  state.counters["peak_growth_MB"] = grown;
  state.counters["positions_MB"] = decoded;
  state.counters["ratio"] = grown / decoded;
}

}  // namespace

BENCHMARK(BM_WarmRead)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Decode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadC3d)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Summary)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PeakMemory)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
