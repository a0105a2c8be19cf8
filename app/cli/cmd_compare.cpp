// `motiondiff-cli compare`: exactly what the GUI's Match does, through the
// same core call (analysis::compare): the ranking of the target's motions,
// the chosen pair, mirrored or not and why, the cost, and the markers that
// differ most in millimetres with their display names.
#include "Command.h"
#include "ComparisonOutput.h"
#include "MatchArgs.h"
#include "MatchOutput.h"
#include "SegmentArg.h"

#include "analysis/Comparison.h"

#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli compare REFERENCE TARGET [--reference-segments CSV]\n"
         "         [--target-segments CSV] (--segment LABEL|S..E | --whole)\n"
         "         [--target-segment LABEL|S..E] [options] [--top N] [--json]\n"
         "\n"
         "Compares the expert's motion (--segment: the first segment called LABEL in the\n"
         "reference's segment file, LABEL#2 the second, or frames S..E, 0-based stored\n"
         "frames, end inclusive) with the novice's take, as the GUI's Match does: against\n"
         "every target motion (ranked, the closest is shown), or the one named by\n"
         "--target-segment, or, when the target has no segments, searched for in the\n"
         "whole take. --whole aligns the whole takes (in a band, --whole-band).\n"
         "Segment files default to each take's name with .csv, if present.\n\n" +
         matchOptionsUsage() +
         "  --top N              markers listed [5]\n"
         "  --count K            places listed when searching [5]\n"
         "  --json               one JSON object: mode, criterion, markers, mirror,\n"
         "                       reference, target, cost_name, cost, normalized_cost,\n"
         "                       ranking, top_differences, summary\n"
         "\nexit status: 0 ok, 1 bad arguments, 2 a file was refused\n";
}

int run(const std::vector<std::string>& argv) {
  auto valued = matchValuedOptions();
  for (const char* o :
       {"reference-segments", "target-segments", "segment", "target-segment", "top", "count"})
    valued.push_back(o);
  auto flags = matchFlagOptions();
  flags.push_back("whole");
  Args a(argv, valued, flags);
  if (a.positional().size() != 2)
    throw ArgError("give exactly two takes: the reference and the target");
  const bool whole = a.flag("whole");
  const auto spec = a.value("segment");
  if (whole == spec.has_value())
    throw ArgError("give the reference motion with --segment LABEL|S..E, or --whole");
  if (whole && a.value("target-segment"))
    throw ArgError("--target-segment picks a target motion; --whole aligns the whole takes");
  const int top = a.integer("top", 5);
  if (top < 0) throw ArgError("--top must not be negative");
  const int count = a.integer("count", 5);
  if (count < 1) throw ArgError("--count must be at least 1");

  TakeArg ref = takeArg(a.positional()[0]), tgt = takeArg(a.positional()[1]);
  if (auto s = a.value("reference-segments")) ref.segments = *s;
  if (auto s = a.value("target-segments")) tgt.segments = *s;
  const auto settings = matchSettings(a);
  const auto loaded = loadTakes({ref, tgt}, settings, false);

  std::optional<Segment> motion;
  if (spec) motion = resolveSegment(loaded[0], *spec);
  analysis::ComparisonRequest rq = analysis::requestFor(loaded[0], loaded[1], settings, motion);
  if (auto t = a.value("target-segment")) rq.target_motion = resolveSegment(loaded[1], *t);
  rq.search_count = static_cast<size_t>(count);
  analysis::Comparison c;
  try {
    c = analysis::compare(rq);
  } catch (const std::invalid_argument& e) {
    throw ArgError(e.what());
  }
  reportLeftOut(c);
  if (a.flag("json")) {
    std::cout << json::write(comparisonJson(c, rq, static_cast<size_t>(top)), 1) << "\n";
    return kOk;
  }
  std::cout << comparisonText(c, rq, static_cast<size_t>(top));
  return kOk;
}

MD_CLI_COMMAND("compare", "compare an expert motion with the novice, as the GUI's Match", usage(),
               run);

}  // namespace
}  // namespace md::cli
