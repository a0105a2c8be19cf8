// `motiondiff-cli compare`: exactly what the GUI's Match does, through the
// same core call (analysis::compare): the ranking of the target's motions,
// the chosen pair, mirrored or not and why, the cost, and the markers that
// differ most in millimetres with their display names.
#include "Command.h"
#include "ComparePair.h"
#include "ComparisonOutput.h"
#include "MatchArgs.h"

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
         "Segment files default to each take's name with .csv, if present. The takes may\n"
         "also be given as --reference A [--reference-segments CSV] --target B\n"
         "[--target-segments CSV].\n\n" +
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
  for (const auto& o : pairValuedOptions()) valued.push_back(o);
  valued.push_back("top");
  auto flags = matchFlagOptions();
  for (const auto& o : pairFlagOptions()) flags.push_back(o);
  Args a(argv, valued, flags);
  const int top = a.integer("top", 5);
  if (top < 0) throw ArgError("--top must not be negative");
  const ComparedPair pair = comparedPair(a, matchSettings(a));
  const analysis::ComparisonRequest& rq = pair.request;
  const analysis::Comparison c = runCompare(rq);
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
