#include "MatchArgs.h"

#include "analysis/SettingNames.h"
#include "analysis/ValidateSettings.h"
#include "features/Criterion.h"
#include "io/LengthUnit.h"
#include "match/StepPattern.h"
#include "segment/SegmentFile.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace md::cli {

std::string mirrorName(analysis::MatchSettings::Mirror m) {
  return std::string(analysis::nameOf(m));
}

std::string weightsText(const std::vector<features::CombinedTerm>& terms) {
  std::ostringstream o;
  for (size_t k = 0; k < terms.size(); ++k)
    o << (k ? "," : "") << analysis::nameOf(terms[k].criterion) << "=" << terms[k].weight;
  return o.str();
}

std::vector<std::string> matchValuedOptions() {
  return {"criterion",     "markers",    "marker-list", "cutoff",     "filter-order", "band",
          "step",          "skip-label", "spike-speed", "max-gap",    "waist-frame",  "mirror",
          "mirror-choice", "weights",    "whole-band",  "marker-set", "bvh-unit"};
}

std::vector<std::string> matchFlagOptions() {
  return {"no-filter", "winter", "normalize-size", "no-level", "json"};
}

std::string matchOptionsUsage() {
  using analysis::nameOf;
  using analysis::wordList;
  const analysis::MatchSettings d;
  std::ostringstream o;
  o << "matching options (defaults in brackets):\n"
    << "  --criterion NAME     " << wordList<features::Criterion>() << "\n"
    << "                       [" << nameOf(d.criterion.criterion) << "]\n"
    << "  --markers N          attention markers (joints for angle criteria) ["
    << d.criterion.markers << "]\n"
    << "  --marker-list A,B    explicit attention markers by name (instead of --markers)\n"
    << "  --cutoff HZ          low-pass cutoff [" << d.clean.filter.cutoff_hz << "]\n"
    << "  --filter-order N     Butterworth order per pass [" << d.clean.filter.order << "]\n"
    << "  --winter             correct the cutoff for the double pass\n"
    << "  --no-filter          no low-pass filtering\n"
    << "  --spike-speed MM_S   faster samples become gaps [" << d.clean.spikes.max_speed_mm_s
    << "]\n"
    << "  --max-gap S          longest gap filled by spline [" << d.clean.gaps.max_gap_s << "]\n"
    << "  --band PERCENT       DTW band half-width for motions, % of the longer one\n"
    << "                       (0 = none) [" << d.dtw.band_percent << "]\n"
    << "  --whole-band PERCENT the band when whole takes are aligned (0 = none) ["
    << d.whole_take_band_percent << "]\n"
    << "  --step NAME          " << wordList<match::StepPattern>() << " [" << nameOf(d.dtw.step)
    << "]\n"
    << "  --mirror MODE        off, on (reflect targets left<->right) or either (a target\n"
    << "                       matches as recorded or reflected, whichever is closer) ["
    << nameOf(d.mirror) << "]\n"
    << "  --mirror-choice C    with --mirror either, where the cheaper version is chosen:\n"
    << "                       segment (per segment pair) or take (once per pair of takes,\n"
    << "                       from all their segments) [" << nameOf(d.mirror_choice) << "]\n"
    << "  --weights C=W,...    terms of the combined criterion, e.g. distance=1,velocity=0.5\n"
    << "                       (each divided by its scale from the reference segments)\n"
    << "                       [" << weightsText(d.criterion.combined) << "]\n"
    << "  --normalize-size     scale every take to a standard body size\n"
    << "  --no-level           skip the waist frame's tilt correction\n"
    << "  --waist-frame F      levelling posture frame (default: first valid of each segment)\n"
    << "  --skip-label L       leave segments labelled L out (repeatable)\n"
    << "  --marker-set FILE    a marker-set file tried before the built-in sets\n"
    << bvhUnitUsage();
  return o.str();
}

std::string bvhUnitUsage() {
  return "  --bvh-unit U         the unit of BVH files, which do not store it: mm, cm, m,\n"
         "                       in, ft or millimetres per unit (e.g. 56.44) [" +
         io::lengthUnitName(io::ReadOptions{}.bvh_unit_mm) + "]\n";
}

io::ReadOptions readOptions(const Args& a) {
  io::ReadOptions o;
  if (auto u = a.value("bvh-unit")) {
    try {
      o.bvh_unit_mm = io::parseLengthUnit(*u);
    } catch (const std::invalid_argument& e) {
      throw ValueError(std::string("--bvh-unit: ") + e.what());
    }
  }
  return o;
}

namespace {
std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}
}  // namespace

std::vector<features::CombinedTerm> parseWeights(const std::string& text) {
  std::vector<features::CombinedTerm> terms;
  for (const auto& item : splitList(text)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw ArgError("--weights: '" + item + "' is not CRITERION=WEIGHT");
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    const auto c = analysis::tryParseWord<features::Criterion>(name);
    if (!c || *c == features::Criterion::Combined || *c == features::Criterion::Auto)
      throw ValueError("--weights: unknown criterion '" + name +
                       "' (distance, distance-variance, velocity, acceleration, angle, "
                       "angle-variance)");
    double w = 0;
    size_t used = 0;
    try {
      w = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || !std::isfinite(w) || w < 0)
      throw ArgError("--weights: the weight of " + name + " must be a number >= 0, not '" + value +
                     "'");
    for (const auto& t : terms)
      if (t.criterion == *c) throw ArgError("--weights: " + name + " is given twice");
    terms.push_back({*c, w});
  }
  bool any = false;
  for (const auto& t : terms) any = any || t.weight > 0;
  if (!any) throw ArgError("--weights needs at least one positive weight");
  return terms;
}

analysis::MatchSettings matchSettings(const Args& a) {
  using analysis::parseWord;
  analysis::MatchSettings s;
  try {
    if (auto c = a.value("criterion"))
      s.criterion.criterion = parseWord<features::Criterion>(*c, "--criterion");
    if (auto st = a.value("step")) s.dtw.step = parseWord<match::StepPattern>(*st, "--step");
    if (auto m = a.value("mirror"))
      s.mirror = parseWord<analysis::MatchSettings::Mirror>(*m, "--mirror");
    if (auto c = a.value("mirror-choice")) {
      s.mirror_choice = parseWord<analysis::MatchSettings::MirrorChoice>(*c, "--mirror-choice");
      if (s.mirror != analysis::MatchSettings::Mirror::Either)
        throw ArgError("--mirror-choice applies only with --mirror either");
    }
  } catch (const std::invalid_argument& e) {
    throw ValueError(e.what());
  }
  s.criterion.markers = a.integer("markers", s.criterion.markers);
  if (auto l = a.value("marker-list")) s.criterion.attention = splitList(*l);
  s.clean.filter.cutoff_hz = a.number("cutoff", s.clean.filter.cutoff_hz);
  s.clean.filter.order = a.integer("filter-order", s.clean.filter.order);
  s.clean.filter.winter_correction = a.flag("winter");
  if (a.flag("no-filter")) s.clean.filter.enabled = false;
  s.clean.spikes.max_speed_mm_s = a.number("spike-speed", s.clean.spikes.max_speed_mm_s);
  s.clean.gaps.max_gap_s = a.number("max-gap", s.clean.gaps.max_gap_s);
  s.dtw.band_percent = a.number("band", s.dtw.band_percent);
  s.whole_take_band_percent = a.number("whole-band", s.whole_take_band_percent);
  if (auto w = a.value("weights")) s.criterion.combined = parseWeights(*w);
  s.features.normalise_size = a.flag("normalize-size");
  if (a.flag("no-level")) s.features.waist.level = false;
  if (a.value("waist-frame")) s.features.waist.reference_frame = a.integer("waist-frame", -1);
  if (auto f = a.value("marker-set")) s.marker_set_file = *f;
  s.read = readOptions(a);
  try {
    analysis::validate(s);
  } catch (const analysis::SettingError& e) {
    throw ValueError(e.what());
  }
  return s;
}

analysis::SegmentFilter segmentFilter(const Args& a) {
  analysis::SegmentFilter f;
  for (const auto& v : a.values("skip-label"))
    for (const auto& l : splitList(v)) f.skip_labels.push_back(l);
  return f;
}

std::vector<TakeArg> takeArgs(const Args& a, const std::string& name) {
  std::vector<TakeArg> out;
  for (const auto& [opt, val] : a.sequence()) {
    if (opt == name) {
      out.push_back({val, {}});
    } else if (opt == name + "-segments") {
      if (out.empty() || !out.back().segments.empty())
        throw ArgError("--" + name + "-segments must follow its --" + name + " FILE");
      out.back().segments = val;
    }
  }
  for (auto& t : out)
    if (t.segments.empty()) t.segments = takeArg(t.file).segments;
  return out;
}

TakeArg takeArg(const std::string& file) {
  const auto sibling = segment::siblingSegmentFile(file);
  return {file, sibling ? sibling->string() : std::string()};
}

analysis::RunControl terminalProgress(const std::string& what) {
  analysis::RunControl c;
  if (isatty(STDERR_FILENO)) {
    c.progress = [what](size_t done, size_t total) {
      std::fprintf(stderr, "\r%s %3d%%", what.c_str(), static_cast<int>(100 * done / total));
      if (done == total) std::fprintf(stderr, "\n");
    };
  }
  return c;
}

}  // namespace md::cli
