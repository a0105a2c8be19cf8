#include "analysis/FindingsExport.h"

#include "io/AtomicWrite.h"

#include <charconv>
#include <cmath>

namespace md::analysis {

namespace {

// Shortest round-trip form, '.' whatever the locale; empty for a gap.
void appendValue(std::string& out, double v) {
  out += ',';
  if (!std::isfinite(v)) return;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// Column names come from marker and joint names: a comma, quote or line break
// in one would split the header, so those become '_'.
std::string header(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = '_';
  return s;
}

json::Value pair(double a, double b) { return json::Array{a, b}; }
json::Value pair(int64_t a, int64_t b) { return json::Array{a, b}; }

json::Value limits(const QuantityLimits& l) {
  return json::Object{{"position_mm", l.position_mm},
                      {"speed_mm_s", l.speed_mm_s},
                      {"angle_deg", l.angle_deg},
                      {"timing_ms", l.timing_ms},
                      {"tempo_percent", l.tempo_percent}};
}

json::Value finite(double v) { return std::isfinite(v) ? json::Value(v) : json::Value(nullptr); }

}  // namespace

std::string formatFindingsCsv(const Findings& f) {
  const AlignedQuantities& q = f.quantities;
  std::string out =
      "path_index,reference_frame,target_frame,reference_time_s,target_time_s,percent,lag_ms";
  for (const auto& m : q.markers)
    for (const char* col :
         {" distance (mm)", " dx (mm)", " dy (mm)", " dz (mm)", " speed difference (mm/s)"})
      out += ',' + header(m.name + col);
  for (const auto& j : q.joints)
    for (const char* col : {" expert (deg)", " novice (deg)", " difference (deg)"})
      out += ',' + header(j.name + col);
  out += '\n';
  for (size_t p = 0; p < q.points(); ++p) {
    const auto row = static_cast<Eigen::Index>(p);
    out += std::to_string(p) + ',' + std::to_string(q.reference_frame[p]) + ',' +
           std::to_string(q.target_frame[p]);
    appendValue(out, static_cast<double>(q.reference_frame[p]) / q.reference_rate_hz);
    appendValue(out, static_cast<double>(q.target_frame[p]) / q.target_rate_hz);
    appendValue(out, q.percent[p]);
    appendValue(out, f.timing.lag_ms[static_cast<size_t>(q.referenceIndex(p))]);
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(q.markers.size()); ++k) {
      appendValue(out, q.distance(row, k));
      for (int a = 0; a < 3; ++a) appendValue(out, q.offset(row, 3 * k + a));
      appendValue(out, q.speed(row, k));
    }
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(q.joints.size()); ++k) {
      appendValue(out, q.reference_angle(row, k));
      appendValue(out, q.target_angle(row, k));
      appendValue(out, q.angle(row, k));
    }
    out += '\n';
  }
  return out;
}

json::Value findingsJson(const Findings& f) {
  const AlignedQuantities& q = f.quantities;
  auto take = [&](const std::string& name, const std::vector<int64_t>& frames, double rate) {
    const auto [lo, hi] = std::minmax_element(frames.begin(), frames.end());
    return json::Object{{"take", name},
                        {"frames", frames.empty() ? json::Value() : pair(*lo, *hi)},
                        {"rate_hz", rate}};
  };
  json::Array findings;
  for (const auto& x : f.findings)
    findings.push_back(json::Object{
        {"quantity", quantityName(x.quantity)},
        {"name", x.name},
        {"expert_name", x.expert_name},
        {"novice_name", x.novice_name},
        {"direction", x.direction},
        {"unit", x.unit},
        {"value", finite(x.value)},
        {"peak", finite(x.peak)},
        {"peak_percent", x.peak_percent},
        {"path_points",
         pair(static_cast<int64_t>(x.first_point), static_cast<int64_t>(x.last_point))},
        {"reference_frames", pair(x.reference_first, x.reference_last)},
        {"target_frames", pair(x.target_first, x.target_last)},
        {"reference_time_s", pair(x.reference_start_s, x.reference_end_s)},
        {"target_time_s", pair(x.target_start_s, x.target_end_s)},
        {"percent", pair(x.start_percent, x.end_percent)},
        {"severity", x.severity},
        {"against_corridor", x.against_corridor},
        {"text", x.text}});
  json::Value corridor;
  if (f.corridor) {
    json::Array repeats;
    for (const auto& s : f.corridor->repeats) repeats.push_back(pair(s.start, s.end));
    corridor = json::Object{{"performances", f.corridor->performances},
                            {"sd_factor", f.corridor->sd_factor},
                            {"repeats", std::move(repeats)}};
  }
  json::Array notes(f.notes.begin(), f.notes.end());
  return json::Object{
      {"reference", take(f.reference_name, q.reference_frame, q.reference_rate_hz)},
      {"target", take(f.target_name, q.target_frame, q.target_rate_hz)},
      {"motion", f.motion},
      {"mirrored", f.mirrored},
      {"size_normalised", f.size_normalised},
      {"reference_duration_s", f.timing.reference_duration_s},
      {"target_duration_s", f.timing.target_duration_s},
      {"tempo_ratio", f.timing.tempo_ratio},
      {"corridor", std::move(corridor)},
      {"options", json::Object{{"threshold", limits(f.options.threshold)},
                               {"corridor_margin", limits(f.options.corridor_margin)},
                               {"corridor_sd", f.options.corridor_sd},
                               {"min_duration_s", f.options.min_duration_s},
                               {"merge_gap_s", f.options.merge_gap_s}}},
      {"notes", std::move(notes)},
      {"findings", std::move(findings)}};
}

void writeFindingsCsv(const std::filesystem::path& path, const Findings& findings) {
  io::writeAtomically(path, formatFindingsCsv(findings));
}

void writeFindingsJson(const std::filesystem::path& path, const Findings& findings) {
  io::writeAtomically(path, json::write(findingsJson(findings), 2) + "\n");
}

}  // namespace md::analysis
