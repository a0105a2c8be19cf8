// `motiondiff-cli segment`: proposes the segments of an untrimmed take, either
// labelled from a reference take's figures (--like) or cut from the motion
// alone (--auto), optionally on the beats of the music
// (analysis/SegmentProposal.h). --out writes a segment file the other
// commands read; --score-against measures the proposals against labelled clips
// (docs/segmentation.md).
#include "Command.h"
#include "MatchArgs.h"
#include "MatchOutput.h"

#include "analysis/SegmentProposal.h"
#include "io/Json.h"
#include "segment/SegmentFile.h"
#include "segment/SegmentScore.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace md::cli {
namespace {

std::string usage() {
  return "usage: motiondiff-cli segment TAKE (--like REF [--reference-segments CSV] | --auto)\n"
         "         [--bpm B --first-beat S] [--max N] [options] [--json] [--out CSV]\n"
         "\n"
         "Proposes the segments of TAKE, in time order and never overlapping:\n"
         "  --like REF           each labelled with the reference figure it matches\n"
         "                       (REF's segments: --reference-segments, else REF.csv)\n"
         "  --auto               cut where the motion changes, repeats named alike (A, B, ...)\n"
         "  --bpm B --first-beat S  boundaries on the beats of music at B beats per minute\n"
         "                       with a beat at S seconds (stored frame f is at f / rate)\n"
         "  --max N              at most N segments\n"
         "  --method spotting|routine  (--like) spot each figure anywhere (default), or\n"
         "                       align the reference routine as a whole, in its order\n"
         "  --refine dtw|speed|none    (--like) boundary refinement (default dtw)\n"
         "  --out CSV            write the proposals as a segment file\n"
         "  --score-against CSV  compare with labelled segments: per-segment precision,\n"
         "                       recall, F1 (same label, both ends within --tolerance)\n"
         "                       and boundary F1\n"
         "  --tolerance S        seconds (default 0.25)\n\n" +
         matchOptionsUsage() +
         "  --json               JSON: take, rate_hz, frames, segments [{label, start_frame,\n"
         "                       end_frame, score, cost, mirrored}] (0-based stored frames,\n"
         "                       end inclusive; score in [0, 1], 1 = a perfect match)\n";
}

std::optional<segment::BeatGrid> beatGrid(const Args& a) {
  const bool bpm = a.value("bpm").has_value(), first = a.value("first-beat").has_value();
  if (!bpm && !first) return std::nullopt;
  if (bpm != first) throw ArgError("--bpm and --first-beat go together");
  segment::BeatGrid g;
  g.bpm = a.number("bpm", 0);
  g.first_beat_s = a.number("first-beat", 0);
  if (!(std::isfinite(g.bpm) && g.bpm > 0)) throw ArgError("--bpm must be a positive number");
  if (!std::isfinite(g.first_beat_s)) throw ArgError("--first-beat must be a number of seconds");
  return g;
}

analysis::LabelOptions labelOptions(const Args& a) {
  analysis::LabelOptions o;
  const std::string method = a.value("method").value_or("spotting");
  if (method == "spotting")
    o.method = analysis::LabelOptions::Method::Spotting;
  else if (method == "routine")
    o.method = analysis::LabelOptions::Method::Routine;
  else
    throw ArgError("--method must be spotting or routine, not '" + method + "'");
  const std::string refine = a.value("refine").value_or("dtw");
  if (refine == "dtw")
    o.refine = analysis::LabelOptions::Refine::Dtw;
  else if (refine == "speed")
    o.refine = analysis::LabelOptions::Refine::SpeedMinimum;
  else if (refine == "none")
    o.refine = analysis::LabelOptions::Refine::None;
  else
    throw ArgError("--refine must be dtw, speed or none, not '" + refine + "'");
  return o;
}

// Labelled from a reference, only the clips whose label the reference has can
// be found: those are the truth of the per-segment score (all count for the
// boundaries).
void printScore(const std::vector<Segment>& proposed, const std::string& truthFile,
                const analysis::PreparedTake& take, const std::vector<Segment>* referenceFigures,
                double toleranceS, bool json, json::Object& out) {
  const auto all = segment::readSegments(truthFile, take.take.frameCount());
  std::vector<Segment> truth;
  for (const Segment& t : all)
    if (!referenceFigures || std::any_of(referenceFigures->begin(), referenceFigures->end(),
                                         [&](const Segment& f) { return f.label == t.label; }))
      truth.push_back(t);
  const auto tol = static_cast<int64_t>(std::floor(toleranceS * take.take.rate_hz + 1e-9));
  const auto seg = segment::scoreSegments(proposed, truth, tol);
  const int64_t n = take.take.frameCount();
  const auto bnd = segment::scoreBoundaries(segment::boundariesOf(proposed, n),
                                            segment::boundariesOf(truth, n), tol);
  if (json) {
    auto counts = [](const segment::MatchCount& m) {
      return json::Object{{"proposed", m.proposed}, {"truth", m.truth},
                          {"correct", m.correct},   {"precision", m.precision()},
                          {"recall", m.recall()},   {"f1", m.f1()}};
    };
    out.emplace_back("score", json::Object{{"against", truthFile},
                                           {"tolerance_frames", tol},
                                           {"labelled", static_cast<int64_t>(all.size())},
                                           {"segments", counts(seg)},
                                           {"boundaries", counts(bnd)}});
    return;
  }
  std::cout << "against " << truthFile << " (tolerance " << tol << " frames)\n"
            << "  segments: " << seg.correct << " right of " << seg.proposed << " proposed, "
            << seg.truth << " labelled" << (referenceFigures ? " with a reference label" : "")
            << "; precision " << seg.precision() << " recall " << seg.recall() << " F1 " << seg.f1()
            << "\n"
            << "  boundaries: " << bnd.correct << " of " << bnd.proposed << " proposed, "
            << bnd.truth << " labelled; precision " << bnd.precision() << " recall " << bnd.recall()
            << " F1 " << bnd.f1() << "\n";
}

int run(const std::vector<std::string>& argv) {
  auto valued = matchValuedOptions();
  for (const char* o : {"like", "reference-segments", "bpm", "first-beat", "max", "out", "method",
                        "refine", "score-against", "tolerance"})
    valued.push_back(o);
  auto flags = matchFlagOptions();
  flags.push_back("auto");
  Args a(argv, valued, flags);
  if (a.positional().size() != 1) throw ArgError("give exactly one take to segment");
  const bool automatic = a.flag("auto");
  const auto like = a.value("like");
  if (automatic == like.has_value()) throw ArgError("give either --like REF or --auto");
  if (automatic && a.value("reference-segments"))
    throw ArgError("--reference-segments goes with --like");
  const int max = a.integer("max", 0);
  if (max < 0) throw ArgError("--max must not be negative");
  const double tolerance = a.number("tolerance", 0.25);
  if (!(tolerance >= 0)) throw ArgError("--tolerance must not be negative");
  const auto beats = beatGrid(a);
  auto settings = matchSettings(a);
  const std::string file = a.positional()[0];

  std::vector<analysis::Proposal> proposals;
  std::vector<analysis::PreparedTake> loaded;
  analysis::RunControl terminal = terminalProgress("segmenting");
  analysis::ProposalControl control;
  if (terminal.progress)
    control.progress = [p = terminal.progress](double f) {
      p(static_cast<size_t>(std::lround(100 * f)), 100);
    };
  try {
    if (automatic) {
      loaded = loadTakes({{file, {}}}, settings, false);
      analysis::AutoCutOptions o;
      o.max_segments = static_cast<size_t>(max);
      o.beats = beats;
      proposals = analysis::cutAutomatically(loaded[0], settings, o, control);
    } else {
      TakeArg ref{*like, a.value("reference-segments").value_or("")};
      if (ref.segments.empty()) {
        auto sibling = std::filesystem::path(ref.file).replace_extension(".csv");
        if (std::filesystem::is_regular_file(sibling)) ref.segments = sibling.string();
      }
      loaded = loadTakes({ref}, settings, true);
      if (loaded[0].segments.empty()) throw ArgError(ref.segments + " has no segments");
      // The target is compared at the reference's rate.
      if (settings.common_rate_hz <= 0) settings.common_rate_hz = loaded[0].take.rate_hz;
      loaded.push_back(loadTakes({{file, {}}}, settings, false)[0]);
      analysis::LabelOptions o = labelOptions(a);
      o.max_segments = static_cast<size_t>(max);
      o.beats = beats;
      proposals = analysis::labelFromReference(loaded[0], loaded[0].segments, loaded[1], settings,
                                               o, control);
    }
  } catch (const std::invalid_argument& e) {
    throw ArgError(e.what());
  }
  const analysis::PreparedTake& take = loaded.back();
  const std::vector<Segment> segments = analysis::segmentsOf(proposals);
  if (auto out = a.value("out")) segment::writeSegments(*out, segments);

  const bool json = a.flag("json");
  json::Object root;
  if (json) {
    json::Array list;
    for (const auto& p : proposals)
      list.push_back(json::Object{{"label", p.segment.label},
                                  {"start_frame", p.segment.start},
                                  {"end_frame", p.segment.end},
                                  {"score", p.score},
                                  {"cost", p.cost},
                                  {"mirrored", p.mirrored}});
    root.emplace_back("take", file);
    root.emplace_back("rate_hz", take.take.rate_hz);
    root.emplace_back("frames", take.take.frameCount());
    root.emplace_back("mode", std::string(automatic ? "auto" : "like"));
    if (like) root.emplace_back("reference", *like);
    root.emplace_back("segments", std::move(list));
  } else {
    std::cout << (automatic ? "cut automatically: " : "labelled from " + *like + ": ") << file
              << " (" << proposals.size() << " segments)\n";
    for (const auto& p : proposals)
      std::cout << "  " << p.segment.label << "  " << p.segment.start << ".." << p.segment.end
                << "  score " << p.score << (p.mirrored ? "  mirrored" : "") << "\n";
  }
  if (auto truth = a.value("score-against"))
    printScore(segments, *truth, take, automatic ? nullptr : &loaded[0].segments, tolerance, json,
               root);
  if (json) std::cout << json::write(json::Value(std::move(root)), 1) << "\n";
  return kOk;
}

MD_CLI_COMMAND("segment",
               "propose the segments of an untrimmed take (from a reference or automatically)",
               usage(), run);

}  // namespace
}  // namespace md::cli
