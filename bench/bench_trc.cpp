// TRC parse throughput in MB/s of text (figures in docs/performance.md, "I/O")
// on a large TRC (20,000 frames x 60 markers, 1% gaps) written by
// io::writeTrc into a temporary directory, against a warm read of its bytes.
#include "io/TrcReader.h"
#include "io/TrcWriter.h"
#include "io/detail/FileBytes.h"

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int64_t kFrames = 20000;
constexpr int kMarkers = 60;

struct File {
  fs::path dir, path;
  File() {
    dir = fs::temp_directory_path() / ("motiondiff-bench-trc-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    path = dir / "large.trc";
    md::Take t;
    t.name = "bench";
    t.rate_hz = 100.0;
    t.resize(kFrames, kMarkers);
    t.labels.resize(kMarkers);
    t.names.resize(kMarkers);
    for (int m = 0; m < kMarkers; ++m) {
      char label[16];  // (not "M" + to_string: GCC 12's false -Wrestrict, bug 105329)
      std::snprintf(label, sizeof label, "M%d", m);
      t.labels[m] = t.names[m] = label;
    }
    for (int64_t f = 0; f < kFrames; ++f)
      for (int m = 0; m < kMarkers; ++m) {
        if ((f * 7 + m * 13) % 100 == 0) continue;  // gap
        const double ph = 0.01 * static_cast<double>(f) + m;
        t.positions(f, 3 * m) = 1000.0 * std::sin(ph) + 10.0 * m;
        t.positions(f, 3 * m + 1) = 800.0 * std::cos(0.7 * ph);
        t.positions(f, 3 * m + 2) = 900.0 + 300.0 * std::sin(1.3 * ph) + 20.0 * m;
        t.valid(f, m) = true;
      }
    md::io::writeTrc(t, path);
  }
  ~File() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const File& file() {
  static const File f;
  return f;
}

void BM_TrcWarmRead(benchmark::State& state) {
  size_t bytes = 0;
  for (auto _ : state) {
    auto b = md::io::detail::readFileBytes(file().path);
    bytes = b.size();
    benchmark::DoNotOptimize(b.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}

void BM_TrcParse(benchmark::State& state) {
  const auto bytes = md::io::detail::readFileBytes(file().path);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  for (auto _ : state) {
    md::Take t = md::io::parseTrc(text, file().path);
    benchmark::DoNotOptimize(t.positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

void BM_ReadTrc(benchmark::State& state) {
  const auto size = static_cast<int64_t>(fs::file_size(file().path));
  for (auto _ : state) {
    md::Take t = md::io::readTrc(file().path);
    benchmark::DoNotOptimize(t.positions.data());
  }
  state.SetBytesProcessed(state.iterations() * size);
}

}  // namespace

BENCHMARK(BM_TrcWarmRead)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrcParse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadTrc)->Unit(benchmark::kMillisecond);
