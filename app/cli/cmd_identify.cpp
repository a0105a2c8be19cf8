// `motiondiff-cli identify`: the paper's identification experiment. Every
// reference segment is ranked against every target segment; the rate is the
// share of same-label targets among each reference's top k.
#include "Command.h"
#include "MatchOutput.h"

#include "features/Criterion.h"

#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli identify --reference A.c3d [--reference-segments A.csv]\n"
         "         --target B.c3d [--target-segments B.csv] [options] [--json]\n"
         "\n"
         "--reference and --target may repeat to gather several takes; a segment file\n"
         "follows its take (default: the take's name with .csv, if present). A reference\n"
         "segment that is also a target (same file and frames) is left out of its own\n"
         "ranking, so giving the same takes on both sides ranks each clip against all\n"
         "others.\n\n" +
         matchOptionsUsage() +
         "  --json               one JSON object: rate, top1, balanced, references, skipped,\n"
         "                       criterion, markers, ranking, and mirror_decisions when\n"
         "                       mirroring is decided per take pair\n"
         "\nexit status: 0 ok, 1 bad arguments, 2 a file was refused\n";
}

int run(const std::vector<std::string>& argv) {
  const ExperimentArgs e = parseExperimentArgs(argv);
  const Args& a = e.args;
  const auto settings = matchSettings(a);
  auto refs = loadTakes(e.references, settings, true);
  auto tgts = loadTakes(e.targets, settings, true);
  compareLikeWithLike(refs, tgts);
  const auto res =
      analysis::identify(refs, tgts, settings, segmentFilter(a), terminalProgress("identify"));

  if (a.flag("json")) {
    json::Array ranking;
    for (const auto& r : res.ranking) {
      json::Array targets;
      for (const auto& t : r.targets) {
        json::Value v = segmentJson(t.segment);
        v.set("cost", t.cost);
        targets.push_back(std::move(v));
      }
      json::Value v = segmentJson(r.reference);
      json::Array att;
      for (const auto& n : r.attention) att.push_back(n);
      v.set("attention", std::move(att));
      v.set("targets", std::move(targets));
      ranking.push_back(std::move(v));
    }
    json::Value out = scoreJson(res.score);
    out.set("criterion", std::string(features::criterionName(res.criterion)));
    out.set("markers", settings.criterion.attention.empty()
                           ? json::Value(res.markers)
                           : json::Value(static_cast<int>(settings.criterion.attention.size())));
    out.set("ranking", std::move(ranking));
    if (!res.mirror_decisions.empty()) {
      json::Array decisions;
      for (const auto& d : res.mirror_decisions)
        decisions.push_back(json::Object{{"reference_file", d.reference_file},
                                         {"target_file", d.target_file},
                                         {"reflected", d.reflected}});
      out.set("mirror_decisions", std::move(decisions));
    }
    std::cout << json::write(out, 1) << "\n";
    return kOk;
  }
  std::cout << "criterion " << features::criterionName(res.criterion) << ", n = " << res.markers
            << "\n\n";
  for (const auto& r : res.ranking) {
    std::cout << r.reference.label << " " << r.reference.file << " " << r.reference.start << ".."
              << r.reference.end << "\n";
    size_t shown = 0;
    for (const auto& t : r.targets) {
      if (++shown > 5) break;
      std::cout << "   " << (t.segment.label == r.reference.label ? "*" : " ") << " "
                << t.segment.label << "  cost " << t.cost << "  " << t.segment.file << " "
                << t.segment.start << ".." << t.segment.end << "\n";
    }
  }
  for (const auto& d : res.mirror_decisions)
    if (d.reflected)
      std::cout << "\nreflected: " << d.target_file << " against " << d.reference_file;
  std::cout << "\nidentification rate " << percent(res.score.rate) << " %  top-1 "
            << percent(res.score.top1) << " %  balanced " << percent(res.score.balanced) << " %  ("
            << res.score.references << " references, " << res.score.skipped
            << " skipped without a same-label target)\n";
  return kOk;
}

MD_CLI_COMMAND("identify", "rank target segments against reference segments (DTW)", usage(), run);

}  // namespace
}  // namespace md::cli
