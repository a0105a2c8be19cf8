// `motiondiff-cli project FILE [--json]`: a saved session as a report. Loads
// the project's takes with its settings and segments, aligns its pair of
// motions as the GUI's Match does (a reference motion against every target
// motion, or the one the coach picked, or the whole takes) and prints the
// cost, the markers that differ most and the coach's notes.
#include "Command.h"
#include "MatchArgs.h"
#include "MatchOutput.h"

#include "analysis/Alignment.h"
#include "analysis/MotionSearch.h"
#include "analysis/PreparedTake.h"
#include "analysis/Project.h"
#include "features/Criterion.h"
#include "io/Json.h"
#include "io/ReadError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

namespace md::cli {
namespace {

namespace fs = std::filesystem;
using Mirror = analysis::MatchSettings::Mirror;

// The GUI's whole-take band (MainWindow): a full matrix of two whole takes is
// too slow to wait for, and the report must match what the coach saw.
constexpr double kWholeTakeBandPercent = 10.0;

std::string usage() {
  return "usage: motiondiff-cli project FILE.motiondiff [--top N] [--json]\n"
         "\n"
         "Reads a project saved by the MotionDiff GUI, loads its two takes with the\n"
         "project's settings and segments, and aligns its pair of motions as the GUI\n"
         "does: the reference motion against the target motion the coach picked, or\n"
         "against every target motion (the closest is shown), or the whole takes.\n"
         "Prints the DTW cost, the path length, the attention markers that differ\n"
         "most along the path, and the coach's notes with their frames (and, inside\n"
         "the aligned pair, the frame they correspond to in the other take).\n"
         "\n"
         "  --top N   markers listed [5]\n"
         "  --json    one JSON object: project, criterion, mirror, reference, target,\n"
         "            cost, normalized_cost, path_length, top_markers, notes\n"
         "\n"
         "exit status: 0 ok, 1 bad arguments, 2 the project or a take was refused\n";
}

std::string unitOf(features::Criterion c) {
  switch (features::baseQuantity(c)) {
    case features::Criterion::Distance:
      return "mm";
    case features::Criterion::Velocity:
      return "mm/s";
    case features::Criterion::Acceleration:
      return "mm/s^2";
    case features::Criterion::Angle:
      return "deg";
    default:
      return "";
  }
}

analysis::PreparedTake loadRole(const fs::path& project, const analysis::ProjectTake& t,
                                const char* role, const analysis::MatchSettings& settings) {
  if (t.file.empty()) throw ReadError(project, std::string("the project has no ") + role + " take");
  // No segments in the project: the take's own segment file, as the GUI does.
  std::optional<fs::path> csv;
  if (!t.segments) {
    fs::path sibling = t.file;
    sibling.replace_extension(".csv");
    if (fs::is_regular_file(sibling)) csv = sibling;
  }
  analysis::PreparedTake p = analysis::loadPreparedTake(t.file, csv, settings);
  if (t.segments) {
    for (const Segment& s : *t.segments)
      if (s.end >= p.take.frameCount())
        throw ReadError(project, std::string(role) + " segment " + s.label + " (" +
                                     std::to_string(s.start) + ".." + std::to_string(s.end) +
                                     ") lies outside " + t.file.filename().string() + "'s " +
                                     std::to_string(p.take.frameCount()) + " frames");
    p.segments = *t.segments;
  }
  return p;
}

struct Outcome {
  analysis::Alignment alignment;
  bool mirrored = false;
  bool picked = false;  // the project names the target motion
  size_t candidates = 1;
};

Outcome alignPair(const analysis::PreparedTake& ref, const analysis::PreparedTake& tgt,
                  const analysis::ProjectPair& pair, analysis::MatchSettings settings) {
  const bool whole = !pair.reference;
  if (whole && settings.dtw.band_percent == 0) settings.dtw.band_percent = kWholeTakeBandPercent;
  std::optional<analysis::PreparedTake> reflected;
  if (settings.mirror != Mirror::Off) reflected = analysis::mirroredCopy(tgt);
  std::vector<std::pair<const analysis::PreparedTake*, bool>> versions;
  if (settings.mirror != Mirror::On) versions.emplace_back(&tgt, false);
  if (reflected) versions.emplace_back(&*reflected, true);

  const Segment refSeg = whole ? analysis::wholeTake(ref) : *pair.reference;
  if (!whole && !pair.target && tgt.segments.empty()) {
    // As the GUI: a target without segments is searched for the motion.
    analysis::SearchOptions so;
    so.k = 1;
    auto found = analysis::searchMotion(ref, refSeg, tgt, settings, so);
    if (found.empty()) throw std::runtime_error("the reference motion does not fit in the target");
    Outcome o;
    o.alignment = std::move(found.front().alignment);
    o.mirrored = found.front().mirrored;
    return o;
  }
  std::vector<Segment> candidates;
  if (pair.target)
    candidates.push_back(*pair.target);
  else if (whole)
    candidates.push_back(analysis::wholeTake(tgt));
  else
    candidates = tgt.segments;

  Outcome o;
  o.picked = pair.target.has_value();
  o.candidates = candidates.size();
  if (candidates.size() * versions.size() == 1) {
    o.alignment = analysis::align(ref, refSeg, *versions[0].first, candidates[0], settings);
    o.mirrored = versions[0].second;
    return o;
  }
  // Rank without the per-marker matrices, then align the winner once in full.
  double best = std::numeric_limits<double>::infinity();
  const Segment* bestSeg = nullptr;
  const analysis::PreparedTake* bestTake = nullptr;
  bool bestMirrored = false;
  for (const Segment& c : candidates)
    for (const auto& [take, mirrored] : versions) {
      const double cost =
          analysis::align(ref, refSeg, *take, c, settings, {nullptr, false, {}}).normalized;
      if (cost < best) {
        best = cost;
        bestSeg = &c;
        bestTake = take;
        bestMirrored = mirrored;
      }
    }
  if (!bestTake) throw std::runtime_error("no target motion could be aligned with the reference");
  o.alignment = analysis::align(ref, refSeg, *bestTake, *bestSeg, settings);
  o.mirrored = bestMirrored;
  return o;
}

struct NoteRow {
  const Note* note;
  int64_t other = -1;  // the aligned frame in the other take; -1 outside the pair
};

// Where a note's frame lands in the other take along the warping path.
std::vector<NoteRow> noteRows(const std::vector<Note>& notes, const analysis::Alignment& a,
                              bool reference) {
  std::vector<NoteRow> rows;
  const Segment& own = reference ? a.reference : a.target;
  const Segment& other = reference ? a.target : a.reference;
  for (const Note& n : notes) {
    NoteRow r{&n};
    if (n.frame >= own.start && n.frame <= own.end) {
      const auto k = static_cast<size_t>(n.frame - own.start);
      for (auto [i, j] : a.path)
        if ((reference ? static_cast<size_t>(i) : static_cast<size_t>(j)) == k) {
          r.other = other.start + static_cast<int64_t>(reference ? j : i);
          break;
        }
    }
    rows.push_back(r);
  }
  return rows;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string range(const Segment& s) {
  return (s.label.empty() ? std::string() : s.label + " ") + std::to_string(s.start) + ".." +
         std::to_string(s.end);
}

int run(const std::vector<std::string>& argv) {
  Args a(argv, {"top"}, {"json"});
  if (a.positional().size() != 1) throw ArgError("give one project file");
  const int top = a.integer("top", 5);
  if (top < 0) throw ArgError("--top must not be negative");
  const fs::path file = a.positional()[0];
  const analysis::Project project = analysis::readProject(file);
  const auto& settings = project.settings;
  analysis::PreparedTake ref = loadRole(file, project.reference, "reference", settings);
  analysis::PreparedTake tgt = loadRole(file, project.target, "target", settings);
  reportBody(ref);
  reportBody(tgt);
  compareLikeWithLike({&ref, &tgt});
  if (ref.model.markers.empty() || tgt.model.markers.empty())
    throw std::runtime_error(file.string() +
                             ": both takes need a recognised marker set to be matched");
  Outcome o;
  try {
    o = alignPair(ref, tgt, project.pair, settings);
  } catch (const std::invalid_argument& e) {
    // A pair outside its take: the project is what is wrong.
    throw ReadError(file, e.what());
  }
  const analysis::Alignment& al = o.alignment;

  struct MarkerMean {
    std::string name;
    double mean;
  };
  std::vector<MarkerMean> means;
  for (size_t k = 0; k < al.markers.size(); ++k) {
    double s = 0;
    size_t n = 0;
    for (double d : al.per_marker[k]) {
      if (!std::isfinite(d)) continue;
      s += d;
      ++n;
    }
    means.push_back({al.markers[k], n ? s / n : 0.0});
  }
  std::stable_sort(means.begin(), means.end(),
                   [](const MarkerMean& x, const MarkerMean& y) { return x.mean > y.mean; });
  if (means.size() > static_cast<size_t>(top)) means.resize(static_cast<size_t>(top));
  const auto refNotes = noteRows(project.reference.notes, al, true);
  const auto tgtNotes = noteRows(project.target.notes, al, false);
  const std::string unit = unitOf(al.criterion);

  if (a.flag("json")) {
    auto segJson = [](const fs::path& f, const Segment& s) {
      return json::Object{
          {"file", f.string()}, {"label", s.label}, {"start_frame", s.start}, {"end_frame", s.end}};
    };
    json::Object target = segJson(tgt.file, al.target);
    target.emplace_back("mirrored", o.mirrored);
    target.emplace_back("picked", o.picked);
    json::Array markers;
    for (const auto& m : means)
      markers.push_back(json::Object{{"marker", m.name}, {"mean", m.mean}, {"unit", unit}});
    auto notesJson = [](const std::vector<NoteRow>& rows, double rate) {
      json::Array out;
      for (const auto& r : rows)
        out.push_back(
            json::Object{{"frame", r.note->frame},
                         {"time_s", rate > 0 ? static_cast<double>(r.note->frame) / rate : 0.0},
                         {"text", r.note->text},
                         {"aligned_frame", r.other >= 0 ? json::Value(r.other) : json::Value()}});
      return out;
    };
    json::Value out =
        json::Object{{"project", file.string()},
                     {"criterion", std::string(features::criterionName(al.criterion))},
                     {"markers", settings.criterion.markers},
                     {"mirror", mirrorName(settings.mirror)},
                     {"reference", segJson(ref.file, al.reference)},
                     {"target", std::move(target)},
                     {"cost", al.cost},
                     {"normalized_cost", al.normalized},
                     {"path_length", al.path.size()},
                     {"top_markers", std::move(markers)},
                     {"notes", json::Object{{"reference", notesJson(refNotes, ref.take.rate_hz)},
                                            {"target", notesJson(tgtNotes, tgt.take.rate_hz)}}}};
    std::cout << json::write(out, 1) << "\n";
    return kOk;
  }

  std::ostringstream os;
  os << "project   " << file.string() << "\n"
     << "criterion " << features::criterionName(al.criterion) << ", " << settings.criterion.markers
     << " attention markers, mirror " << mirrorName(settings.mirror) << "\n"
     << "reference " << ref.file.string() << "  " << range(al.reference) << " ("
     << al.reference.length() << " frames)\n"
     << "target    " << tgt.file.string() << "  " << range(al.target) << " (" << al.target.length()
     << " frames)" << (o.mirrored ? ", mirrored" : "")
     << (o.picked           ? ", as picked"
         : o.candidates > 1 ? ", the closest of " + std::to_string(o.candidates) + " target motions"
                            : "")
     << "\n"
     << "cost      " << fixed(al.cost, 3) << ", normalised " << fixed(al.normalized, 4) << "\n"
     << "path      " << al.path.size() << " points\n"
     << "\nmarkers that differ most (mean along the path" << (unit.empty() ? "" : ", " + unit)
     << "):\n";
  for (const auto& m : means) os << "  " << m.name << "  " << fixed(m.mean, 1) << "\n";
  auto printNotes = [&os](const char* role, const std::vector<NoteRow>& rows, double rate,
                          const char* other) {
    os << "\n" << role << " notes:" << (rows.empty() ? " none" : "") << "\n";
    for (const auto& r : rows) {
      os << "  frame " << r.note->frame;
      if (rate > 0) os << " (" << fixed(static_cast<double>(r.note->frame) / rate, 2) << " s)";
      if (r.other >= 0) os << " ~ " << other << " frame " << r.other;
      os << "  " << r.note->text << "\n";
    }
  };
  printNotes("reference", refNotes, ref.take.rate_hz, "target");
  printNotes("target", tgtNotes, tgt.take.rate_hz, "reference");
  std::cout << os.str();
  return kOk;
}

MD_CLI_COMMAND("project", "report on a saved project: its pair's cost, differences, notes", usage(),
               run);

}  // namespace
}  // namespace md::cli
