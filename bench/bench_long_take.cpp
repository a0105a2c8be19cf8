// Long sessions (issue 16): a 30-minute 200 Hz take of 41 markers, made from
// the demo expert take resampled and repeated, written once as C3D to the
// temporary folder (the GUI measurements open the same file), then read and
// prepared as the program does: wall time and the growth of the resident set.
//
// range(0): minutes of the take (1, 10, 30). The file's path is printed in the
// label so that `motiondiff FILE` can be timed on it by hand.
#include "BenchSupport.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "io/C3dWriter.h"
#include "io/ReadTake.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace md;

// The long take's file, written when absent (empty when the demo take is absent).
fs::path longTakeFile(int minutes) {
  const fs::path demo = fs::path(MD_SHARED_DATA) / "choreonet/c3d/15.c3d";
  if (!fs::exists(demo)) return {};
  const fs::path out =
      fs::temp_directory_path() / ("motiondiff-long-" + std::to_string(minutes) + "min.c3d");
  if (!fs::exists(out))
    io::writeC3d(md::bench::repeated(demo, static_cast<int64_t>(minutes) * 60 * 200), out);
  return out;
}

void BM_ReadLongTake(benchmark::State& st) {
  const fs::path file = longTakeFile(static_cast<int>(st.range(0)));
  if (file.empty()) return st.SkipWithError("shared data absent (choreonet/c3d/15.c3d): skipped");
  double grown = 0;
  int64_t frames = 0;
  for (auto _ : st) {
    md::bench::resetPeak();
    const double before = md::bench::statusMB("VmRSS");
    const Take t = io::readTake(file);
    grown = md::bench::statusMB("VmHWM") - before;
    frames = t.frameCount();
  }
  st.counters["frames"] = static_cast<double>(frames);
  st.counters["file_MB"] = static_cast<double>(fs::file_size(file)) / 1e6;
  st.counters["peak_growth_MB"] = grown;
  st.counters["load"] = md::bench::loadAverage();
  st.SetLabel(file.string());
}
BENCHMARK(BM_ReadLongTake)->Arg(1)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond)->Iterations(1);

// Read + recognise the body + clean (spikes, gaps, low-pass): what opening a take costs.
void BM_PrepareLongTake(benchmark::State& st) {
  const fs::path file = longTakeFile(static_cast<int>(st.range(0)));
  if (file.empty()) return st.SkipWithError("shared data absent (choreonet/c3d/15.c3d): skipped");
  double grown = 0, kept = 0;
  for (auto _ : st) {
    md::bench::resetPeak();
    const double before = md::bench::statusMB("VmRSS");
    {
      const analysis::PreparedTake p = analysis::prepareTake(io::readTake(file), {});
      grown = md::bench::statusMB("VmHWM") - before;
      kept = md::bench::statusMB("VmRSS") - before;
      benchmark::DoNotOptimize(p.take.positions.data());
    }
  }
  st.counters["peak_growth_MB"] = grown;
  st.counters["kept_MB"] = kept;
  st.counters["load"] = md::bench::loadAverage();
}
BENCHMARK(BM_PrepareLongTake)
    ->Arg(1)
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
