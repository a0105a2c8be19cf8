// The full report of a 5-s motion (performer B's first Cha-cha figure C-1,
// 400 frames at 80 Hz, against performer C's take), what `motiondiff-cli
// report` and the GUI's Export > Everything do once the takes are loaded:
// the comparison (the ranked target motions), the findings with the expert
// corridor, and every file (plots as PNG/SVG/PDF, the A4 report, CSV, JSON,
// aligned C3D/TRC and the 1280 x 720, 30 fps MP4). Target: under 5 s on the
// 2-core machine. BM_ReportFiles is the writing alone, BM_ReportVideo the
// video alone. Qt draws on its offscreen platform, as in the report tool.
#include "BenchSupport.h"
#include "analysis/Comparison.h"
#include "report/AlignedVideo.h"
#include "report/ReportFiles.h"

#include <QGuiApplication>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace {

using namespace md;
namespace fs = std::filesystem;

struct Loaded {
  analysis::MatchSettings settings;
  std::shared_ptr<analysis::PreparedTake> expert, novice;
  analysis::ComparisonRequest request;
};

// Loaded once; nullptr when the shared data is absent.
const Loaded* loaded() {
  static const std::unique_ptr<Loaded> p = []() -> std::unique_ptr<Loaded> {
    const fs::path d = fs::path(MD_SHARED_DATA) / "choreonet";
    if (!fs::exists(d / "c3d/15.c3d")) return nullptr;
    auto q = std::make_unique<Loaded>();
    q->expert = std::make_shared<analysis::PreparedTake>(
        analysis::loadPreparedTake(d / "c3d/15.c3d", d / "segments/15.csv", q->settings));
    q->novice = std::make_shared<analysis::PreparedTake>(analysis::loadPreparedTake(
        d / "c3d/ll_qq_02_2.c3d", d / "segments/ll_qq_02_2.csv", q->settings));
    std::optional<Segment> motion;
    for (const auto& s : q->expert->segments)
      if (s.label == "C-1" && !motion) motion = s;
    if (!motion) return nullptr;
    q->request = analysis::requestFor(*q->expert, *q->novice, q->settings, motion);
    return q;
  }();
  return p.get();
}

report::ReportInput analysed(const Loaded& l) {
  report::ReportInput in;
  in.reference = l.expert;
  in.target = l.novice;
  in.settings = l.settings;
  in.comparison = std::make_shared<const analysis::Comparison>(analysis::compare(l.request));
  const auto a = report::analyse(in.reference, in.target, *in.comparison, l.settings,
                                 l.request.reference_segments);
  in.compared = a.compared;
  in.findings = a.findings;
  return in;
}

const fs::path& outDir() {
  static const fs::path d = fs::temp_directory_path() / "motiondiff-bench-report";
  return d;
}

void label(benchmark::State& st, const report::ReportInput& in, size_t files) {
  st.SetLabel(std::to_string(in.comparison->alignment.reference.length()) + " frames, " +
              std::to_string(in.comparison->alignment.path.size()) + " path points, " +
              std::to_string(files) + " files, load " + std::to_string(bench::loadAverage()));
}

void BM_FullReport(benchmark::State& st) {
  const Loaded* l = loaded();
  if (!l) return st.SkipWithError("shared data (choreonet) not found");
  size_t files = 0;
  report::ReportInput in;
  for (auto _ : st) {
    in = analysed(*l);
    files = report::writeReport(in, outDir()).files.size();
  }
  label(st, in, files);
  fs::remove_all(outDir());
}
BENCHMARK(BM_FullReport)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_ReportFiles(benchmark::State& st) {
  const Loaded* l = loaded();
  if (!l) return st.SkipWithError("shared data (choreonet) not found");
  const report::ReportInput in = analysed(*l);
  size_t files = 0;
  for (auto _ : st) files = report::writeReport(in, outDir()).files.size();
  label(st, in, files);
  fs::remove_all(outDir());
}
BENCHMARK(BM_ReportFiles)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_ReportVideo(benchmark::State& st) {
  const Loaded* l = loaded();
  if (!l) return st.SkipWithError("shared data (choreonet) not found");
  const report::ReportInput in = analysed(*l);
  fs::create_directories(outDir());
  int frames = 0;
  for (auto _ : st) frames = report::writeVideo(outDir() / "video.mp4", in).frames;
  st.counters["frames"] = frames;
  label(st, in, 1);
  fs::remove_all(outDir());
}
BENCHMARK(BM_ReportVideo)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  // Qt for text in images and PDFs, without a display (as the report tool).
  qputenv("QT_QPA_PLATFORM", "offscreen");
  int qargc = 1;
  char name[] = "bench_report";
  char* qargv[] = {name, nullptr};
  QGuiApplication app(qargc, qargv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
