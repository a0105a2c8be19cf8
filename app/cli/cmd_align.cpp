// `motiondiff-cli align`: one reference motion against one target motion:
// DTW cost, the warping path and each attention marker's difference along it.
#include "Command.h"
#include "ComparisonOutput.h"
#include "MatchOutput.h"
#include "SegmentArg.h"

#include "analysis/Comparison.h"
#include "analysis/DifferenceTable.h"
#include "analysis/SettingNames.h"
#include "features/Criterion.h"

#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli align A.c3d [--segment S..E|LABEL] B.c3d [--segment S..E|LABEL]\n"
         "         [options] [--json]\n"
         "\n"
         "Aligns a reference motion (frames S..E of A, 0-based stored frames, end\n"
         "inclusive, as in the segment files; or the first segment called LABEL in A's\n"
         "segment file A.csv; LABEL#2 the second) with a target motion of B, as the GUI\n"
         "compares a pair (analysis::compare; mirroring by --mirror and --mirror-choice).\n"
         "Without --segment, the whole take; with neither, the whole takes in the\n"
         "whole-take band (--whole-band).\n\n" +
         matchOptionsUsage() +
         "  --json               JSON: cost, normalized_cost, path [[i, j], ...] in segment\n"
         "                       frames, markers, per_marker {label: [difference along path]}\n"
         "  --csv FILE           also write the difference table the GUI exports: one row\n"
         "                       per path point (path_index, reference_frame, target_frame,\n"
         "                       reference_time_s), then every marker of the target by its\n"
         "                       display name: its distance to the expert's marker in the\n"
         "                       waist frame, mm\n";
}

int run(const std::vector<std::string>& argv) {
  auto valued = matchValuedOptions();
  valued.push_back("segment");
  valued.push_back("csv");
  Args a(argv, valued, matchFlagOptions());
  std::vector<TakeArg> takes;
  std::vector<std::string> specs;
  for (const auto& [opt, val] : a.sequence()) {
    if (opt.empty()) {
      takes.push_back(takeArg(val));
      specs.emplace_back();
    } else if (opt == "segment") {
      if (takes.empty() || !specs.back().empty())
        throw ArgError("--segment must follow its take file");
      specs.back() = val;
    }
  }
  if (takes.size() != 2) throw ArgError("give exactly two takes: the reference and the target");
  const std::string csv = a.value("csv").value_or("");
  if (a.value("csv") && csv.empty()) throw ArgError("--csv needs a file name");
  const auto settings = matchSettings(a);
  const auto loaded = loadTakes(takes, settings, false);
  // An explicit pair (the whole take where no --segment is given), compared
  // as the GUI compares it: analysis::compare, mirroring by the settings.
  const bool whole = specs[0].empty() && specs[1].empty();
  analysis::ComparisonRequest rq = analysis::requestFor(
      loaded[0], loaded[1], settings,
      whole ? std::nullopt : std::optional<Segment>(resolveSegment(loaded[0], specs[0])));
  if (!whole) rq.target_motion = resolveSegment(loaded[1], specs[1]);
  rq.cost_matrix_side = 0;
  analysis::Comparison c;
  try {
    c = analysis::compare(rq);
  } catch (const std::invalid_argument& e) {
    throw ValueError(e.what());  // names the setting and what to do: no usage dump
  }
  reportLeftOut(c);
  const analysis::Alignment& al = c.alignment;
  const Segment& ra = al.reference;
  const Segment& rb = al.target;

  // Written before any report, so a write error fails the command cleanly.
  // The GUI's difference table (File > Export difference table), the same call.
  if (!csv.empty())
    analysis::writeDifferenceTable(
        csv, analysis::differenceTable(c.differences, al, c.reference_rate_hz));

  if (a.flag("json")) {
    json::Array path;
    for (auto [i, j] : al.path)
      path.push_back(json::Array{static_cast<int64_t>(i), static_cast<int64_t>(j)});
    json::Array markers;
    json::Object per;
    for (size_t k = 0; k < al.markers.size(); ++k) {
      markers.push_back(al.markers[k]);
      json::Array v;
      if (k < al.per_marker.size())
        for (double d : al.per_marker[k]) v.push_back(d);
      per.emplace_back(al.markers[k], std::move(v));
    }
    json::Value out = json::Object{
        {"criterion", std::string(analysis::nameOf(al.criterion))},
        {"reference",
         json::Object{{"file", takes[0].file}, {"start_frame", ra.start}, {"end_frame", ra.end}}},
        {"target",
         json::Object{{"file", takes[1].file}, {"start_frame", rb.start}, {"end_frame", rb.end}}},
        {"cost", al.cost},
        {"normalized_cost", al.normalized},
        {"mirrored", c.mirrored},
        {"summary", analysis::summaryLine(c)},
        {"path", std::move(path)},
        {"markers", std::move(markers)},
        {"per_marker", std::move(per)}};
    std::cout << json::write(out, 1) << "\n";
    return kOk;
  }
  std::cout << "criterion " << analysis::nameOf(al.criterion) << "\n"
            << "reference " << takes[0].file << " " << ra.start << ".." << ra.end << " ("
            << ra.length() << " frames)\n"
            << "target    " << takes[1].file << " " << rb.start << ".." << rb.end << " ("
            << rb.length() << " frames)\n"
            << "cost " << al.cost << ", normalised " << al.normalized << ", path of "
            << al.path.size() << " points" << (c.mirrored ? ", novice mirrored" : "") << "\n"
            << analysis::summaryLine(c)
            << "\n\nmean difference along the path per attention marker ("
            << analysis::nameOf(al.criterion) << "):\n";
  for (size_t k = 0; k < al.markers.size(); ++k) {
    double s = 0;
    if (k < al.per_marker.size())
      for (double d : al.per_marker[k]) s += d;
    std::cout << "  " << al.markers[k] << "  " << (al.path.empty() ? 0.0 : s / al.path.size())
              << "\n";
  }
  return kOk;
}

MD_CLI_COMMAND("align", "align two motions and show where they differ", usage(), run);

}  // namespace
}  // namespace md::cli
