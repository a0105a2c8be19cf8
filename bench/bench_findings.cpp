// Findings figures (docs/findings.md): the analysis of one matched pair on a
// 5-s motion (performer B's first Cha-cha figure C-1, 400 frames at 80 Hz,
// against performer C's), without and with the expert corridor, and the data
// exports (CSV, JSON, aligned C3D and TRC).
#include "analysis/AlignedMotions.h"
#include "analysis/Findings.h"
#include "analysis/FindingsExport.h"
#include "io/C3dWriter.h"
#include "io/TrcWriter.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace {

using namespace md;
using namespace md::analysis;

struct Pair {
  MatchSettings settings;
  PreparedTake expert, novice;
  Segment motion, target;
  Alignment alignment;
};

Segment firstOf(const PreparedTake& t, const std::string& label) {
  for (const auto& s : t.segments)
    if (s.label == label) return s;
  throw std::runtime_error("no " + label);
}

// Loaded once; nullptr when the shared data is absent.
const Pair* pair() {
  static const std::unique_ptr<Pair> p = []() -> std::unique_ptr<Pair> {
    const std::filesystem::path d = std::filesystem::path(MD_SHARED_DATA) / "choreonet";
    if (!std::filesystem::exists(d / "c3d/15.c3d")) return nullptr;
    auto q = std::make_unique<Pair>();
    q->expert = loadPreparedTake(d / "c3d/15.c3d", d / "segments/15.csv", q->settings);
    q->novice =
        loadPreparedTake(d / "c3d/ll_qq_02_2.c3d", d / "segments/ll_qq_02_2.csv", q->settings);
    q->motion = firstOf(q->expert, "C-1");
    q->target = firstOf(q->novice, "C-1");
    q->alignment = align(q->expert, q->motion, q->novice, q->target, q->settings);
    return q;
  }();
  return p.get();
}

void BM_Findings(benchmark::State& st) {
  const Pair* p = pair();
  if (!p) return st.SkipWithError("shared data (choreonet) not found");
  for (auto _ : st)
    benchmark::DoNotOptimize(
        computeFindings(p->expert, p->novice, p->alignment, false, p->settings).findings.size());
  st.SetLabel(std::to_string(p->motion.length()) + " x " + std::to_string(p->target.length()) +
              " frames");
}
BENCHMARK(BM_Findings)->Unit(benchmark::kMillisecond);

// Aligning the expert's repeat included: what a report with a corridor costs.
void BM_FindingsWithCorridor(benchmark::State& st) {
  const Pair* p = pair();
  if (!p) return st.SkipWithError("shared data (choreonet) not found");
  for (auto _ : st) {
    const auto repeats = alignRepeats(p->expert, p->motion, p->settings);
    benchmark::DoNotOptimize(
        computeFindings(p->expert, p->novice, p->alignment, false, p->settings, repeats)
            .findings.size());
  }
}
BENCHMARK(BM_FindingsWithCorridor)->Unit(benchmark::kMillisecond);

void BM_FindingsExports(benchmark::State& st) {
  const Pair* p = pair();
  if (!p) return st.SkipWithError("shared data (choreonet) not found");
  const Findings f = computeFindings(p->expert, p->novice, p->alignment, false, p->settings);
  const auto dir = std::filesystem::temp_directory_path() / "motiondiff-bench-findings";
  std::filesystem::create_directories(dir);
  for (auto _ : st) {
    writeFindingsCsv(dir / "aligned.csv", f);
    writeFindingsJson(dir / "findings.json", f);
    const Take t = alignedMotions(p->expert, p->novice, p->alignment, false);
    io::writeC3d(t, dir / "aligned.c3d");
    io::writeTrc(t, dir / "aligned.trc");
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_FindingsExports)->Unit(benchmark::kMillisecond);

}  // namespace
