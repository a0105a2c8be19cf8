#include "MatchOutput.h"

#include "features/Criterion.h"

#include <cstdio>
#include <optional>
#include <stdexcept>

namespace md::cli {

std::vector<analysis::PreparedTake> loadTakes(const std::vector<TakeArg>& takes,
                                              const analysis::MatchSettings& settings,
                                              bool needSegments) {
  std::vector<analysis::PreparedTake> out;
  for (const auto& t : takes) {
    if (needSegments && t.segments.empty())
      throw std::runtime_error(t.file +
                               ": no segment file (give one with --…-segments, or put a .csv of "
                               "the same name beside it)");
    std::optional<std::filesystem::path> seg;
    if (!t.segments.empty()) seg = t.segments;
    out.push_back(analysis::loadPreparedTake(t.file, seg, settings));
    reportBody(out.back());
  }
  return out;
}

void reportBody(const analysis::PreparedTake& take) {
  for (const auto& n : take.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
}

void compareLikeWithLike(const std::vector<analysis::PreparedTake*>& takes) {
  for (const auto& l : analysis::keepCommonLandmarks(takes))
    std::fprintf(stderr, "note: %s\n", l.c_str());
}

void compareLikeWithLike(std::vector<analysis::PreparedTake>& references,
                         std::vector<analysis::PreparedTake>& targets) {
  std::vector<analysis::PreparedTake*> all;
  for (auto* v : {&references, &targets})
    for (auto& t : *v) all.push_back(&t);
  compareLikeWithLike(all);
}

ExperimentArgs parseExperimentArgs(const std::vector<std::string>& argv,
                                   const std::vector<std::string>& extra) {
  auto valued = matchValuedOptions();
  for (const char* o : {"reference", "reference-segments", "target", "target-segments"})
    valued.push_back(o);
  valued.insert(valued.end(), extra.begin(), extra.end());
  ExperimentArgs e{Args(argv, valued, matchFlagOptions()), {}, {}};
  if (!e.args.positional().empty())
    throw ArgError("unexpected argument '" + e.args.positional()[0] + "'");
  e.references = takeArgs(e.args, "reference");
  e.targets = takeArgs(e.args, "target");
  if (e.references.empty() || e.targets.empty())
    throw ArgError("give at least one --reference and one --target");
  return e;
}

json::Value segmentJson(const analysis::SegmentId& s) {
  return json::Object{
      {"file", s.file}, {"label", s.label}, {"start_frame", s.start}, {"end_frame", s.end}};
}

json::Value scoreJson(const analysis::IdentificationScore& s) {
  json::Object perLabel;
  for (const auto& [l, r] : s.perLabelRate) perLabel.emplace_back(l, r);
  json::Object confusion;
  for (const auto& [l, row] : s.confusion) {
    json::Object o;
    for (const auto& [k, v] : row) o.emplace_back(k, v);
    confusion.emplace_back(l, std::move(o));
  }
  return json::Object{{"rate", s.rate},
                      {"top1", s.top1},
                      {"balanced", s.balanced},
                      {"references", s.references},
                      {"skipped", s.skipped},
                      {"per_label", std::move(perLabel)},
                      {"confusion", std::move(confusion)}};
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%5.1f", v);
  return b;
}

json::Value identifyJson(const analysis::IdentifyResult& res, int markers) {
  json::Array ranking;
  for (const auto& r : res.ranking) {
    json::Array targets;
    for (const auto& t : r.targets) {
      json::Value v = segmentJson(t.segment);
      v.set("cost", t.cost);
      targets.push_back(std::move(v));
    }
    json::Value v = segmentJson(r.reference);
    json::Array att;
    for (const auto& n : r.attention) att.push_back(n);
    v.set("attention", std::move(att));
    v.set("targets", std::move(targets));
    ranking.push_back(std::move(v));
  }
  json::Value out = scoreJson(res.score);
  out.set("criterion", std::string(features::criterionName(res.criterion)));
  out.set("markers", markers);
  if (!res.choice.empty()) out.set("choice", res.choice);
  out.set("ranking", std::move(ranking));
  if (!res.mirror_decisions.empty()) {
    json::Array decisions;
    for (const auto& d : res.mirror_decisions)
      decisions.push_back(json::Object{{"reference_file", d.reference_file},
                                       {"target_file", d.target_file},
                                       {"reflected", d.reflected}});
    out.set("mirror_decisions", std::move(decisions));
  }
  return out;
}

void printIdentify(std::ostream& os, const analysis::IdentifyResult& res) {
  os << "criterion " << features::criterionName(res.criterion) << ", n = " << res.markers << "\n";
  if (!res.choice.empty()) os << res.choice << "\n";
  os << "\n";
  for (const auto& r : res.ranking) {
    os << r.reference.label << " " << r.reference.file << " " << r.reference.start << ".."
       << r.reference.end << "\n";
    size_t shown = 0;
    for (const auto& t : r.targets) {
      if (++shown > 5) break;
      os << "   " << (t.segment.label == r.reference.label ? "*" : " ") << " " << t.segment.label
         << "  cost " << t.cost << "  " << t.segment.file << " " << t.segment.start << ".."
         << t.segment.end << "\n";
    }
  }
  for (const auto& d : res.mirror_decisions)
    if (d.reflected) os << "\nreflected: " << d.target_file << " against " << d.reference_file;
  os << "\nidentification rate " << percent(res.score.rate) << " %  top-1 "
     << percent(res.score.top1) << " %  balanced " << percent(res.score.balanced) << " %  ("
     << res.score.references << " references, " << res.score.skipped
     << " skipped without a same-label target)\n";
}

}  // namespace md::cli
