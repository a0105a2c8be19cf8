#include "analysis/AutoCriterion.h"

#include "analysis/SettingNames.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace md::analysis {

using features::Criterion;
using Mirror = MatchSettings::Mirror;

const std::vector<Criterion>& autoCriteria() {
  static const std::vector<Criterion> c = {Criterion::Acceleration, Criterion::Velocity,
                                           Criterion::Distance, Criterion::Angle};
  return c;
}

const std::vector<int>& autoMarkerCounts() {
  static const std::vector<int> n = {4, 8, 16};
  return n;
}

namespace {

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string mirrorWords(Mirror m, const MatchSettings& s) {
  if (m == Mirror::Off) return "as recorded";
  if (m == Mirror::On) return "reflected";
  return s.mirror_choice == MatchSettings::MirrorChoice::PerTakePair
             ? "mirroring decided per take pair"
             : "mirroring decided per motion";
}

// Better: higher rate, then higher top-1; equal scores keep the earlier one.
bool better(const IdentificationScore& a, const IdentificationScore& b) {
  if (a.rate != b.rate) return a.rate > b.rate;
  return a.top1 > b.top1;
}

}  // namespace

AutoChoice chooseAuto(const std::vector<PreparedTake>& references, const MatchSettings& settings,
                      const SegmentFilter& filter, const RunControl& control) {
  const features::CriterionOptions fixed;  // the program's fixed default
  AutoChoice out;
  out.criterion = fixed.criterion;
  out.markers = fixed.markers;
  out.mirror = settings.mirror;

  // Repeats: reference motions whose label another reference motion shares.
  std::map<std::string, int> count;
  for (const auto& t : references)
    for (const auto& s : t.segments)
      if (filter.accepts(s.label)) ++count[s.label];
  for (const auto& [label, k] : count)
    if (k >= 2) {
      out.repeats += k;
      ++out.figures;
    }
  const std::string fixedWords = std::string(nameOf(fixed.criterion)) +
                                 " n=" + std::to_string(fixed.markers) + ", " +
                                 mirrorWords(settings.mirror, settings);
  if (out.repeats < 2) {
    out.reason = "auto: " + fixedWords +
                 " (the fixed default: the reference motions hold no repeated figure to learn "
                 "from)";
    return out;
  }

  // Leave-one-out on the references: the same takes on both sides, so each
  // reference motion is ranked against the others (Identification.h).
  std::vector<PreparedTake> refs;
  for (const auto& t : references)
    if (!t.segments.empty()) refs.push_back(t);
  MatchSettings trial = settings;
  trial.criterion.attention.clear();
  std::vector<int> counts = autoMarkerCounts();
  if (std::find(counts.begin(), counts.end(), fixed.markers) == counts.end())
    counts.push_back(fixed.markers);
  const int most = *std::max_element(counts.begin(), counts.end());
  const SweepResult res = sweep(refs, refs, trial, autoCriteria(), most, filter, control, counts);

  // Trial order, which settles ties: the fixed default first, then every
  // criterion x n as recorded, then (mirroring Either) in the settings'
  // mirroring: with several reference takes a target is reflected only when
  // that finds the expert's own repeats better, since reflecting turns a
  // left-hand motion into its right-hand twin.
  auto add = [&](const std::vector<SweepRow>& rows, Mirror m) {
    for (const auto& r : rows) out.candidates.push_back({r.criterion, r.markers, m, r.score});
  };
  // Within one take nothing is ever reflected (MirrorDecision.h), so the
  // expert's repeats can tell about mirroring only across two takes or more.
  if (refs.size() >= 2) add(res.recorded_rows, Mirror::Off);
  add(res.rows, settings.mirror);
  auto isFixed = [&](const AutoCandidate& c) {
    return c.criterion == fixed.criterion && c.markers == fixed.markers &&
           c.mirror == settings.mirror;
  };
  std::stable_partition(out.candidates.begin(), out.candidates.end(), isFixed);
  if (out.candidates.empty()) {
    out.reason = "auto: " + fixedWords + " (the fixed default: no setting could be tried)";
    return out;
  }
  const AutoCandidate* best = &out.candidates.front();
  for (const auto& c : out.candidates)
    if (better(c.score, best->score)) best = &c;
  out.criterion = best->criterion;
  out.markers = best->markers;
  out.mirror = best->mirror;
  out.rate = best->score.rate;
  out.calibrated = true;
  out.reason =
      "auto: " + std::string(nameOf(best->criterion)) + " n=" + std::to_string(best->markers) +
      ", " + mirrorWords(best->mirror, settings) + ", chosen from " + std::to_string(out.repeats) +
      " repeated reference motions of " + std::to_string(out.figures) +
      (out.figures == 1 ? " figure" : " figures") + " (leave-one-out " + percent(best->score.rate) +
      " %" +
      (isFixed(out.candidates.front()) ? "; fixed default " + fixedWords + ": " +
                                             percent(out.candidates.front().score.rate) + " %"
                                       : "") +
      ")";
  return out;
}

MatchSettings applyAuto(MatchSettings settings, const AutoChoice& choice) {
  settings.criterion.criterion = choice.criterion;
  settings.criterion.markers = choice.markers;
  settings.mirror = choice.mirror;
  return settings;
}

MatchSettings withoutAuto(MatchSettings settings) {
  if (settings.criterion.criterion == Criterion::Auto) {
    const features::CriterionOptions fixed;
    settings.criterion.criterion = fixed.criterion;
    settings.criterion.markers = fixed.markers;
  }
  return settings;
}

}  // namespace md::analysis
