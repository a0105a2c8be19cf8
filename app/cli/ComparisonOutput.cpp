#include "ComparisonOutput.h"

#include "analysis/SettingNames.h"

#include <cstdio>
#include <sstream>

namespace md::cli {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string rangeText(const Segment& s) {
  return (s.label.empty() ? std::string() : s.label + " ") + std::to_string(s.start) + ".." +
         std::to_string(s.end);
}

namespace {

// "37.90-39.73 s" on the take's own clock (frames count from 0, as in the segment files).
std::string seconds(const Segment& s, double rate) {
  if (!(rate > 0)) return {};
  return fixed(static_cast<double>(s.start) / rate, 2) + "-" +
         fixed(static_cast<double>(s.end) / rate, 2) + " s";
}

std::string modeName(analysis::ComparisonMode m) {
  using M = analysis::ComparisonMode;
  return m == M::Ranked     ? "ranked"
         : m == M::Picked   ? "picked"
         : m == M::Searched ? "searched"
                            : "whole takes";
}

std::string mirrorText(const analysis::Comparison& c, const analysis::MatchSettings& s) {
  const auto& m = c.mirror;
  std::string t = std::string(analysis::nameOf(s.mirror));
  if (m.decided_by == "take pair")
    t += ", decided for the pair of takes from " + std::to_string(m.motions) +
         " reference motions (median best cost " + fixed(m.median_recorded, 2) + " as recorded, " +
         fixed(m.median_reflected, 2) + " reflected)";
  else if (m.decided_by == "same take")
    t += ": the same take, never reflected";
  else if (m.decided_by == "motion")
    t += ", decided by the motions compared";
  return t + (c.mirrored ? ": novice reflected" : ": novice as recorded");
}

}  // namespace

void reportLeftOut(const analysis::Comparison& c) {
  for (const auto& l : c.left_out) std::fprintf(stderr, "note: %s\n", l.c_str());
}

std::string differenceHeading(const analysis::Comparison& c) {
  std::string h = "distance to the expert's marker in the waist frame, mm";
  if (c.mirrored)
    h += "; the novice was reflected: the novice's left is compared with the expert's right";
  return h;
}

json::Value segmentJson(const std::string& file, const Segment& s, double rate) {
  json::Object o{
      {"file", file}, {"label", s.label}, {"start_frame", s.start}, {"end_frame", s.end}};
  if (rate > 0) {
    o.emplace_back("start_s", static_cast<double>(s.start) / rate);
    o.emplace_back("end_s", static_cast<double>(s.end) / rate);
  }
  return o;
}

json::Value comparisonJson(const analysis::Comparison& c, const analysis::ComparisonRequest& rq,
                           std::size_t top) {
  using json::Array;
  using json::Object;
  const auto& a = c.alignment;
  const auto& s = rq.settings;
  Array ranking;
  for (const auto& r : c.ranking)
    ranking.push_back(Object{{"label", r.segment.label},
                             {"start_frame", r.segment.start},
                             {"end_frame", r.segment.end},
                             {"cost", r.cost},
                             {"mirrored", r.mirrored}});
  Array diffs;
  for (const auto& d : analysis::topDifferences(c, top)) {
    const auto k = static_cast<size_t>(d.marker);
    diffs.push_back(Object{{"marker", c.differences.names[k]},
                           {"label", c.differences.labels[k]},
                           {"compared_with", c.differences.compared_with[k]},
                           {"title", analysis::markerTitle(c.differences, d.marker)},
                           {"mean_mm", d.mean_mm},
                           {"max_mm", d.max_mm}});
  }
  json::Value target = segmentJson(rq.target->file.string(), a.target, rq.target->take.rate_hz);
  target.set("mirrored", c.mirrored);
  return Object{
      {"mode", modeName(c.mode)},
      // The criterion used (auto resolved; "choice" says why), as identify does.
      {"criterion", std::string(analysis::nameOf(c.criterion.criterion))},
      {"markers", c.criterion.markers},
      {"mirror", Object{{"mode", std::string(analysis::nameOf(s.mirror))},
                        {"choice", std::string(analysis::nameOf(s.mirror_choice))},
                        {"decided_by", c.mirror.decided_by},
                        {"reflected", c.mirrored}}},
      {"reference", segmentJson(rq.reference->file.string(), a.reference, c.reference_rate_hz)},
      {"target", std::move(target)},
      {"cost_name", c.cost_name},
      {"cost", c.cost},
      {"normalized_cost", a.normalized},
      {"raw_cost", a.cost},
      {"path_length", a.path.size()},
      {"band_percent", c.mode == analysis::ComparisonMode::WholeTakes ? c.whole_take_band_percent
                                                                      : s.dtw.band_percent},
      {"similarity", c.similarity ? json::Value(Object{{"percent", c.similarity->percent},
                                                       {"band", c.similarity->band},
                                                       {"repeat_cost", c.similarity->scale.repeat},
                                                       {"other_cost", c.similarity->scale.other},
                                                       {"repeats", c.similarity->scale.repeats},
                                                       {"others", c.similarity->scale.others}})
                                  : json::Value()},
      {"ranking", std::move(ranking)},
      {"top_differences", std::move(diffs)},
      {"left_out",
       [&] {
         Array a;
         for (const auto& l : c.left_out) a.push_back(l);
         return a;
       }()},
      {"choice", c.choice},
      {"summary", analysis::summaryLine(c)}};
}

std::string comparisonText(const analysis::Comparison& c, const analysis::ComparisonRequest& rq,
                           std::size_t top, std::size_t ranked) {
  const auto& a = c.alignment;
  const auto& s = rq.settings;
  std::ostringstream os;
  os << "criterion " << analysis::nameOf(c.criterion.criterion) << ", " << c.criterion.markers
     << " attention markers\n";
  if (!c.choice.empty()) os << c.choice << "\n";
  os << "reference " << rq.reference->file.string() << "  " << rangeText(a.reference) << " ("
     << a.reference.length() << " frames, " << seconds(a.reference, c.reference_rate_hz) << ")\n"
     << "target    " << rq.target->file.string() << "  " << rangeText(a.target) << " ("
     << a.target.length() << " frames, " << seconds(a.target, rq.target->take.rate_hz) << ")\n"
     << "mirror    " << mirrorText(c, s) << "\n";
  if (c.mode == analysis::ComparisonMode::WholeTakes)
    os << "band      " << fixed(c.whole_take_band_percent, 1) << " % (whole takes)\n";
  if (c.ranking.size() > 1) {
    os << "\nranking (" << c.cost_name << ", lowest first):\n";
    for (size_t k = 0; k < c.ranking.size() && k < ranked; ++k) {
      const auto& r = c.ranking[k];
      os << "  " << (k + 1) << ". " << rangeText(r.segment) << "  " << fixed(r.cost, 2)
         << (r.mirrored ? "  mirrored" : "") << "\n";
    }
    if (c.ranking.size() > ranked) os << "  ... " << (c.ranking.size() - ranked) << " more\n";
  }
  os << "\n" << analysis::summaryLine(c) << "\n";
  if (c.similarity)
    os << "similarity: 100 % is as close as the expert's own repeat (cost "
       << fixed(c.similarity->scale.repeat, 2)
       << "), 0 % as far as another of the expert's figures (cost "
       << fixed(c.similarity->scale.other, 2) << ")\n";
  os << "path of " << a.path.size() << " points, normalised DTW cost " << fixed(a.normalized, 4)
     << "\n\nmarkers that differ most (mean " << differenceHeading(c) << "):\n";
  for (const auto& d : analysis::topDifferences(c, top))
    os << "  " << analysis::markerTitle(c.differences, d.marker) << "  " << fixed(d.mean_mm, 1)
       << " (max " << fixed(d.max_mm, 1) << ")\n";
  return os.str();
}

}  // namespace md::cli
