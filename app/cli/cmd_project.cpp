// `motiondiff-cli project FILE [--json]`: a saved session as a report. Loads
// the project's takes with its settings and segments, aligns its pair of
// motions as the GUI's Match does (a reference motion against every target
// motion, or the one the coach picked, or the whole takes) and prints the
// cost, the markers that differ most and the coach's notes.
#include "Command.h"
#include "ComparisonOutput.h"
#include "MatchArgs.h"
#include "MatchOutput.h"

#include "analysis/Comparison.h"
#include "analysis/PreparedTake.h"
#include "analysis/Project.h"
#include "analysis/SettingNames.h"
#include "io/Json.h"
#include "io/ReadError.h"
#include "segment/SegmentFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

namespace md::cli {
namespace {

namespace fs = std::filesystem;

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

analysis::PreparedTake loadRole(const fs::path& project, const analysis::ProjectTake& t,
                                const char* role, const analysis::MatchSettings& settings) {
  if (t.file.empty()) throw ReadError(project, std::string("the project has no ") + role + " take");
  // No segments in the project: the take's own segment file, as the GUI does.
  std::optional<fs::path> csv;
  if (!t.segments) csv = segment::siblingSegmentFile(t.file);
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
  if (ref.model.markers.empty() || tgt.model.markers.empty())
    throw std::runtime_error(file.string() +
                             ": both takes need a recognised marker set to be matched");
  // As the GUI opens a project: the pair compared by the one core call, with
  // the project's settings (its whole-take band, its mirroring rule).
  analysis::ComparisonRequest rq = analysis::requestFor(ref, tgt, settings, project.pair.reference);
  rq.target_motion = project.pair.target;
  rq.cost_matrix_side = 0;
  analysis::Comparison c;
  try {
    c = analysis::compare(rq);
  } catch (const std::invalid_argument& e) {
    // A pair outside its take: the project is what is wrong.
    throw ReadError(file, e.what());
  }
  reportLeftOut(c);
  const analysis::Alignment& al = c.alignment;
  const bool picked = project.pair.target.has_value();
  const auto means = analysis::topDifferences(c, static_cast<size_t>(top));
  const auto refNotes = noteRows(project.reference.notes, al, true);
  const auto tgtNotes = noteRows(project.target.notes, al, false);

  if (a.flag("json")) {
    auto segJson = [](const fs::path& f, const Segment& s) {
      return json::Object{
          {"file", f.string()}, {"label", s.label}, {"start_frame", s.start}, {"end_frame", s.end}};
    };
    json::Object target = segJson(tgt.file, al.target);
    target.emplace_back("mirrored", c.mirrored);
    target.emplace_back("picked", picked);
    json::Array markers;
    for (const auto& m : means) {
      const auto k = static_cast<size_t>(m.marker);
      markers.push_back(json::Object{{"marker", analysis::markerTitle(c.differences, m.marker)},
                                     {"label", c.differences.labels[k]},
                                     {"compared_with", c.differences.compared_with[k]},
                                     {"mean", m.mean_mm},
                                     {"max", m.max_mm},
                                     {"unit", "mm"}});
    }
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
                     {"criterion", std::string(analysis::nameOf(al.criterion))},
                     {"markers", settings.criterion.markers},
                     {"mirror", std::string(analysis::nameOf(settings.mirror))},
                     {"summary", analysis::summaryLine(c)},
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
     << "criterion " << analysis::nameOf(al.criterion) << ", " << settings.criterion.markers
     << " attention markers, mirror " << analysis::nameOf(settings.mirror) << "\n"
     << "reference " << ref.file.string() << "  " << rangeText(al.reference) << " ("
     << al.reference.length() << " frames)\n"
     << "target    " << tgt.file.string() << "  " << rangeText(al.target) << " ("
     << al.target.length() << " frames)" << (c.mirrored ? ", mirrored" : "")
     << (picked ? ", as picked"
         : c.ranking.size() > 1
             ? ", the closest of " + std::to_string(c.ranking.size()) + " target motions"
             : "")
     << "\n"
     << "cost      " << fixed(al.cost, 3) << ", normalised " << fixed(al.normalized, 4) << "\n"
     << "path      " << al.path.size() << " points\n"
     << analysis::summaryLine(c) << "\n"
     << "\nmarkers that differ most (mean " << differenceHeading(c) << "):\n";
  for (const auto& m : means)
    os << "  " << analysis::markerTitle(c.differences, m.marker) << "  " << fixed(m.mean_mm, 1)
       << "\n";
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
