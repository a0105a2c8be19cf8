// Segmentation figures (docs/segmentation.md): labelling a five-minute 200 Hz
// take from 20 reference figures (the demo take resampled to 200 Hz, its
// figures the reference, the take repeated to five minutes the target), and
// cutting the same take automatically. Needs ../shared/data (the demo take's
// original).
#include "analysis/PreparedTake.h"
#include "analysis/SegmentProposal.h"
#include "signal/Resample.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace md;
using namespace md::analysis;

struct Pair {
  PreparedTake reference, target;
  std::vector<Segment> figures;
};

std::filesystem::path sharedChoreonet() {
  return std::filesystem::path(MD_SHARED_DATA) / "choreonet";
}

bool haveData() { return std::filesystem::exists(sharedChoreonet() / "c3d/15.c3d"); }

const Pair& fiveMinutes() {
  static const Pair p = [] {
    Pair out;
    const std::filesystem::path data = sharedChoreonet();
    MatchSettings s;
    PreparedTake b = loadPreparedTake(data / "c3d/15.c3d", data / "segments/15.csv", s);
    const double k = 200.0 / b.take.rate_hz;
    // Resampled after cleaning (loadPreparedTake resamples before; the
    // labelling's work is the same).
    out.reference = b;
    out.reference.take = signal::resample(b.take, 200.0);
    for (size_t i = 0; i < 20; ++i) {
      Segment f = b.segments.at(i);
      f.start = static_cast<int64_t>(std::lround(f.start * k));
      f.end = std::min<int64_t>(static_cast<int64_t>(std::lround((f.end + 1) * k)) - 1,
                                out.reference.take.frameCount() - 1);
      out.figures.push_back(f);
    }
    const Take& one = out.reference.take;
    const int64_t frames = 5 * 60 * 200;
    Take t = one;
    t.positions.resize(frames, one.positions.cols());
    t.valid.resize(frames, one.markerCount());
    for (int64_t f = 0; f < frames; ++f) {
      t.positions.row(f) = one.positions.row(f % one.frameCount());
      t.valid.row(f) = one.valid.row(f % one.frameCount());
    }
    out.target = out.reference;
    out.target.take = std::move(t);
    out.target.segments.clear();
    return out;
  }();
  return p;
}

// Runs `propose` (returning the proposals) as the benchmark's loop body.
template <class F>
void run(benchmark::State& st, F&& propose) {
  if (!haveData()) {
    st.SkipWithError("shared data suite absent (choreonet/c3d/15.c3d): skipped");
    return;
  }
  const Pair& p = fiveMinutes();
  size_t found = 0;
  for (auto _ : st) {
    found = propose(p).size();
    benchmark::DoNotOptimize(found);
  }
  st.counters["proposals"] = static_cast<double>(found);
  st.counters["target_frames"] = static_cast<double>(p.target.take.frameCount());
}

void BM_LabelFiveMinutesFromTwentyFigures(benchmark::State& st) {
  run(st, [](const Pair& p) {
    return labelFromReference(p.reference, p.figures, p.target, MatchSettings{});
  });
}
BENCHMARK(BM_LabelFiveMinutesFromTwentyFigures)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_CutFiveMinutesAutomatically(benchmark::State& st) {
  run(st, [](const Pair& p) { return cutAutomatically(p.target, MatchSettings{}); });
}
BENCHMARK(BM_CutFiveMinutesAutomatically)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
