#include "analysis/FindingText.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace md::analysis {

namespace {

std::string lastWord(const std::string& s) {
  const auto at = s.find_last_of(' ');
  return at == std::string::npos ? s : s.substr(at + 1);
}

// What moves when the angle changes, for joints whose angle is not read as
// bending ("Left shoulder: arm 15° lower ...").
std::string angleSubject(const std::string& joint) {
  const std::string w = lastWord(joint);
  if (w == "shoulder") return "arm ";
  if (w == "ankle") return "foot ";
  return {};
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", std::abs(v) < 0.5 ? 0.0 : v);
  return buf;
}

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// Whose limb: with a mirrored pair the novice's other side is named too.
std::string subject(const Finding& f, bool mirrored) {
  if (mirrored && f.novice_name != f.expert_name)
    return "Novice's " + f.novice_name + " vs expert's " + f.expert_name;
  return capitalised(f.expert_name);
}

std::string twoDecimals(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", s);
  return buf;
}

std::string span(const Finding& f) {
  return "from " + formatPercent(f.start_percent) + " to " + formatPercent(f.end_percent) +
         " of the motion (" + twoDecimals(f.reference_start_s) + "\u2013" +
         formatSeconds(f.reference_end_s) + ")";
}

}  // namespace

std::string formatPercent(double percent) { return number(percent) + " %"; }

std::string formatSeconds(double s) { return twoDecimals(s) + " s"; }

std::string angleDirection(const std::string& joint, double d) {
  const std::string w = lastWord(joint);
  if (w == "shoulder") return d < 0 ? "lower" : "higher";  // the arm nearer the trunk line
  if (w == "ankle") return d < 0 ? "more flexed" : "more pointed";
  return d < 0 ? "more bent" : "straighter";  // 180° = segments in line
}

std::string findingText(const Finding& f, const Findings& in) {
  const double v = std::abs(f.value);
  switch (f.quantity) {
    case Quantity::Position:
      return subject(f, in.mirrored) + ": " + number(v) + " mm off the expert's position, mostly " +
             f.direction + ", " + span(f);
    case Quantity::Speed:
      return subject(f, in.mirrored) + ": moves " + number(v) + " mm/s " + f.direction +
             " than the expert " + span(f);
    case Quantity::Angle:
      return subject(f, in.mirrored) + ": " + angleSubject(f.name) + number(v) + "\u00b0 " +
             f.direction + " than the expert " + span(f);
    case Quantity::Timing:
      return "Reaches " + formatPercent(f.peak_percent) + " of the motion " +
             number(std::abs(f.peak)) + " ms " + f.direction + ": " +
             (f.peak > 0 ? "behind" : "ahead of") + " the expert " + span(f);
    case Quantity::Tempo:
      return "Overall " + number(v) + " % " + f.direction + " than the expert (" +
             formatSeconds(in.timing.target_duration_s) + " against " +
             formatSeconds(in.timing.reference_duration_s) + " for the motion)";
  }
  return {};
}

}  // namespace md::analysis
