// `motiondiff-cli search`: where in an unsegmented take the reference motion
// was danced (subsequence DTW, analysis/MotionSearch.h): the GUI's Match when
// the target has no segments.
#include "Command.h"
#include "MatchArgs.h"
#include "MatchOutput.h"
#include "SegmentArg.h"

#include "analysis/MotionSearch.h"
#include "analysis/SettingsJson.h"
#include "features/Criterion.h"

#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli search A.c3d --segment S..E|LABEL B.c3d [--count K]\n"
         "         [options] [--json]\n"
         "\n"
         "Finds the K (default 3) places of take B most like the reference motion\n"
         "(frames S..E of A, or the first segment called LABEL in A.csv), best first,\n"
         "never overlapping, and aligns each with the reference. B needs no segments.\n\n" +
         matchOptionsUsage() +
         "  --json               JSON: criterion, reference, occurrences [{start_frame,\n"
         "                       end_frame, search_cost, cost, normalized_cost, mirrored}],\n"
         "                       settings (what merge checks before combining runs)\n";
}

int run(const std::vector<std::string>& argv) {
  auto valued = matchValuedOptions();
  valued.push_back("segment");
  valued.push_back("count");
  Args a(argv, valued, matchFlagOptions());
  std::vector<TakeArg> takes;
  std::string spec;
  for (const auto& [opt, val] : a.sequence()) {
    if (opt.empty()) {
      takes.push_back(takes.empty() ? takeArg(val) : TakeArg{val, {}});
    } else if (opt == "segment") {
      if (takes.size() != 1) throw ArgError("--segment must follow the reference take");
      spec = val;
    }
  }
  if (takes.size() != 2) throw ArgError("give exactly two takes: the reference and the target");
  if (spec.empty()) throw ArgError("--segment S..E|LABEL: which reference motion to look for");
  const int count = a.integer("count", 3);
  if (count < 1) throw ArgError("--count must be at least 1");
  const auto settings = matchSettings(a);
  auto loaded = loadTakes(takes, settings, false);
  compareLikeWithLike({&loaded[0], &loaded[1]});
  const Segment ref = resolveSegment(loaded[0], spec);
  analysis::SearchOptions options;
  options.k = static_cast<size_t>(count);
  std::vector<analysis::Occurrence> found;
  try {
    found = analysis::searchMotion(loaded[0], ref, loaded[1], settings, options);
  } catch (const std::invalid_argument& e) {
    throw ArgError(e.what());
  }

  if (a.flag("json")) {
    json::Array occ;
    for (const auto& o : found)
      occ.push_back(json::Object{{"start_frame", o.span.start},
                                 {"end_frame", o.span.end},
                                 {"search_cost", o.search_cost},
                                 {"cost", o.alignment.cost},
                                 {"normalized_cost", o.alignment.normalized},
                                 {"mirrored", o.mirrored}});
    json::Value out = json::Object{
        {"criterion", std::string(features::criterionName(settings.criterion.criterion))},
        {"reference", json::Object{{"file", takes[0].file},
                                   {"label", ref.label},
                                   {"start_frame", ref.start},
                                   {"end_frame", ref.end}}},
        {"target", takes[1].file},
        {"occurrences", std::move(occ)},
        // What merge checks before combining the outputs of many runs.
        {"settings", analysis::settingsToJson(settings)}};
    std::cout << json::write(out, 1) << "\n";
    return kOk;
  }
  std::cout << "criterion " << features::criterionName(settings.criterion.criterion) << "\n"
            << "reference " << takes[0].file << " " << ref.start << ".." << ref.end << " ("
            << ref.length() << " frames)\n"
            << "in " << takes[1].file << ", best first:\n";
  for (const auto& o : found)
    std::cout << "  " << o.span.start << ".." << o.span.end << "  search cost " << o.search_cost
              << "  aligned cost " << o.alignment.normalized << (o.mirrored ? "  mirrored" : "")
              << "\n";
  if (found.empty()) std::cout << "  (none: the take is shorter than the search allows)\n";
  return kOk;
}

MD_CLI_COMMAND("search", "find a reference motion inside an unsegmented take", usage(), run);

}  // namespace
}  // namespace md::cli
