// `motiondiff-cli identify`: the paper's identification experiment. Every
// reference segment is ranked against every target segment; the rate is the
// share of same-label targets among each reference's top k.
#include "Command.h"
#include "MatchOutput.h"

#include "analysis/SettingsJson.h"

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
         "  --threads N          worker threads, 0 = every core [0]; batch jobs that each\n"
         "                       get one core say 1 (docs/batch.md)\n"
         "  --json               one JSON object: rate, top1, balanced, references, skipped,\n"
         "                       criterion, markers, ranking, mirror_decisions when\n"
         "                       mirroring is decided per take pair, and settings (what\n"
         "                       merge checks before combining runs)\n"
         "\nexit status: 0 ok, 1 bad arguments, 2 a file was refused\n";
}

int run(const std::vector<std::string>& argv) {
  const ExperimentArgs e = parseExperimentArgs(argv, {"threads"});
  const Args& a = e.args;
  const auto settings = matchSettings(a);
  auto control = terminalProgress("identify");
  const int threads = a.integer("threads", 0);
  if (threads < 0) throw ArgError("--threads must be 0 (every core) or more");
  control.threads = static_cast<unsigned>(threads);
  auto refs = loadTakes(e.references, settings, true);
  auto tgts = loadTakes(e.targets, settings, true);
  compareLikeWithLike(refs, tgts);
  const auto res = analysis::identify(refs, tgts, settings, segmentFilter(a), control);

  if (a.flag("json")) {
    json::Value out =
        identifyJson(res, settings.criterion.attention.empty()
                              ? res.markers
                              : static_cast<int>(settings.criterion.attention.size()));
    // What merge checks before combining the outputs of many runs.
    out.set("settings", analysis::settingsToJson(settings));
    std::cout << json::write(out, 1) << "\n";
    return kOk;
  }
  printIdentify(std::cout, res);
  return kOk;
}

MD_CLI_COMMAND("identify", "rank target segments against reference segments (DTW)", usage(), run);

}  // namespace
}  // namespace md::cli
