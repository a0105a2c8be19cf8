// `motiondiff-cli align`: one reference motion against one target motion:
// DTW cost, the warping path and each attention marker's difference along it.
#include "Command.h"
#include "MatchOutput.h"
#include "SegmentArg.h"

#include "analysis/Alignment.h"
#include "analysis/DifferenceTable.h"
#include "features/Criterion.h"
#include "segment/SegmentFile.h"

#include <algorithm>
#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli align A.c3d [--segment S..E|LABEL] B.c3d [--segment S..E|LABEL]\n"
         "         [options] [--json]\n"
         "\n"
         "Aligns a reference motion (frames S..E of A, 0-based stored frames, end\n"
         "inclusive, as in the segment files; or the first segment called LABEL in A's\n"
         "segment file A.csv) with a target motion of B. Without --segment, the whole\n"
         "take.\n\n" +
         matchOptionsUsage() +
         "  --json               JSON: cost, normalized_cost, path [[i, j], ...] in segment\n"
         "                       frames, markers, per_marker {label: [difference along path]}\n"
         "  --csv FILE           also write the difference table: one row per path point\n"
         "                       (path_index, reference_frame, target_frame, reference_time_s,\n"
         "                       then each attention marker's difference, in the criterion's\n"
         "                       unit: mm for distance)\n";
}

// The unit of the per-marker quantity (Alignment::per_marker) of criterion `c`.
std::string perMarkerUnit(features::Criterion c) {
  using features::Criterion;
  switch (c) {
    case Criterion::Velocity:
      return "mm/s";
    case Criterion::Acceleration:
      return "mm/s^2";
    case Criterion::Angle:
    case Criterion::AngleVariance:
      return "deg";
    default:  // distance, its variance, and combined (which shows distances)
      return "mm";
  }
}

void writeCsv(const std::string& file, const analysis::Alignment& al, double rate_hz) {
  analysis::DifferenceTable t;
  t.markers = al.markers;
  t.unit = perMarkerUnit(al.criterion);
  t.reference_rate_hz = rate_hz;
  t.frames.reserve(al.path.size());
  for (auto [i, j] : al.path) t.frames.emplace_back(al.reference.start + i, al.target.start + j);
  const size_t m = al.markers.size();
  t.values.assign(al.path.size() * m, 0.0);
  for (size_t k = 0; k < m && k < al.per_marker.size(); ++k)
    for (size_t p = 0; p < al.path.size(); ++p) t.values[p * m + k] = al.per_marker[k][p];
  analysis::writeDifferenceTable(file, t);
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
      takes.push_back({val, {}});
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
  for (auto& t : takes) {
    auto sibling = std::filesystem::path(t.file).replace_extension(".csv");
    if (std::filesystem::is_regular_file(sibling)) t.segments = sibling.string();
  }
  const auto settings = matchSettings(a);
  auto loaded = loadTakes(takes, settings, false);
  compareLikeWithLike({&loaded[0], &loaded[1]});
  // align shows one path: "either" picks the closer version of the target.
  const Segment ra0 = resolveSegment(loaded[0], specs[0]);
  const Segment rb0 = resolveSegment(loaded[1], specs[1]);
  using M = analysis::MatchSettings::Mirror;
  if (settings.mirror == M::On) {
    loaded[1] = analysis::mirroredCopy(loaded[1]);
  } else if (settings.mirror == M::Either) {
    auto mirrored = analysis::mirroredCopy(loaded[1]);
    try {
      if (analysis::align(loaded[0], ra0, mirrored, rb0, settings).normalized <
          analysis::align(loaded[0], ra0, loaded[1], rb0, settings).normalized)
        loaded[1] = std::move(mirrored);
    } catch (const std::invalid_argument& e) {
      throw ArgError(e.what());
    }
  }
  const Segment ra = resolveSegment(loaded[0], specs[0]);
  const Segment rb = resolveSegment(loaded[1], specs[1]);
  analysis::Alignment al;
  try {
    al = analysis::align(loaded[0], ra, loaded[1], rb, settings);
  } catch (const std::invalid_argument& e) {
    throw ArgError(e.what());
  }

  // Written before any report, so a write error fails the command cleanly.
  if (!csv.empty()) writeCsv(csv, al, loaded[0].take.rate_hz);

  if (a.flag("json")) {
    json::Array path;
    for (auto [i, j] : al.path)
      path.push_back(json::Array{static_cast<int64_t>(i), static_cast<int64_t>(j)});
    json::Array markers;
    json::Object per;
    for (size_t k = 0; k < al.markers.size(); ++k) {
      markers.push_back(al.markers[k]);
      json::Array v;
      for (double d : al.per_marker[k]) v.push_back(d);
      per.emplace_back(al.markers[k], std::move(v));
    }
    json::Value out = json::Object{
        {"criterion", std::string(features::criterionName(al.criterion))},
        {"reference",
         json::Object{{"file", takes[0].file}, {"start_frame", ra.start}, {"end_frame", ra.end}}},
        {"target",
         json::Object{{"file", takes[1].file}, {"start_frame", rb.start}, {"end_frame", rb.end}}},
        {"cost", al.cost},
        {"normalized_cost", al.normalized},
        {"path", std::move(path)},
        {"markers", std::move(markers)},
        {"per_marker", std::move(per)}};
    std::cout << json::write(out, 1) << "\n";
    return kOk;
  }
  std::cout << "criterion " << features::criterionName(al.criterion) << "\n"
            << "reference " << takes[0].file << " " << ra.start << ".." << ra.end << " ("
            << ra.length() << " frames)\n"
            << "target    " << takes[1].file << " " << rb.start << ".." << rb.end << " ("
            << rb.length() << " frames)\n"
            << "cost " << al.cost << ", normalised " << al.normalized << ", path of "
            << al.path.size()
            << " points\n\nmean difference along the path per attention marker:\n";
  for (size_t k = 0; k < al.markers.size(); ++k) {
    double s = 0;
    for (double d : al.per_marker[k]) s += d;
    std::cout << "  " << al.markers[k] << "  " << (al.path.empty() ? 0.0 : s / al.path.size())
              << "\n";
  }
  return kOk;
}

MD_CLI_COMMAND("align", "align two motions and show where they differ", usage(), run);

}  // namespace
}  // namespace md::cli
