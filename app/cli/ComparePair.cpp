#include "ComparePair.h"

#include "MatchArgs.h"
#include "MatchOutput.h"
#include "SegmentArg.h"

#include <stdexcept>

namespace md::cli {

std::vector<std::string> pairValuedOptions() {
  return {"reference", "reference-segments", "target", "target-segments",
          "segment",   "target-segment",     "count"};
}

std::vector<std::string> pairFlagOptions() { return {"whole"}; }

std::string pairUsage() {
  return "  --reference FILE, --target FILE\n"
         "                       the takes, instead of REFERENCE TARGET\n"
         "  --reference-segments CSV, --target-segments CSV\n"
         "                       their segment files [each take's name with .csv]\n"
         "  --segment LABEL|S..E the expert's motion: the first segment called LABEL\n"
         "                       (LABEL#2 the second), or frames S..E (0-based, inclusive)\n"
         "  --whole              align the whole takes instead (in a band, --whole-band)\n"
         "  --target-segment LABEL|S..E\n"
         "                       only this target motion [all, ranked; none: searched]\n"
         "  --count K            places listed when searching [5]\n";
}

ComparedPair comparedPair(const Args& a, const analysis::MatchSettings& settings) {
  const bool flagged = a.value("reference") || a.value("target");
  TakeArg ref, tgt;
  if (flagged) {
    if (!a.positional().empty())
      throw ArgError("give the takes either as REFERENCE TARGET or with --reference and --target");
    const auto refs = takeArgs(a, "reference"), tgts = takeArgs(a, "target");
    if (refs.size() != 1 || tgts.size() != 1)
      throw ArgError("give exactly one --reference and one --target");
    ref = refs[0];
    tgt = tgts[0];
  } else {
    if (a.positional().size() != 2)
      throw ArgError("give exactly two takes: the reference and the target");
    ref = takeArg(a.positional()[0]);
    tgt = takeArg(a.positional()[1]);
    if (auto s = a.value("reference-segments")) ref.segments = *s;
    if (auto s = a.value("target-segments")) tgt.segments = *s;
  }
  const bool whole = a.flag("whole");
  const auto spec = a.value("segment");
  if (whole == spec.has_value())
    throw ArgError("give the reference motion with --segment LABEL|S..E, or --whole");
  if (whole && a.value("target-segment"))
    throw ArgError("--target-segment picks a target motion; --whole aligns the whole takes");
  const int count = a.integer("count", 5);
  if (count < 1) throw ArgError("--count must be at least 1");

  auto loaded = loadTakes({ref, tgt}, settings, false);
  ComparedPair out;
  out.reference = std::make_shared<analysis::PreparedTake>(std::move(loaded[0]));
  out.target = std::make_shared<analysis::PreparedTake>(std::move(loaded[1]));
  std::optional<Segment> motion;
  if (spec) motion = resolveSegment(*out.reference, *spec);
  out.request = analysis::requestFor(*out.reference, *out.target, settings, motion);
  if (auto t = a.value("target-segment"))
    out.request.target_motion = resolveSegment(*out.target, *t);
  out.request.search_count = static_cast<size_t>(count);
  return out;
}

analysis::Comparison runCompare(const analysis::ComparisonRequest& request) {
  try {
    return analysis::compare(request);
  } catch (const std::invalid_argument& e) {
    // The engine's refusal names the setting and what to do: no usage dump.
    throw ValueError(e.what());
  }
}

}  // namespace md::cli
