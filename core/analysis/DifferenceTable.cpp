#include "analysis/DifferenceTable.h"

#include "io/AtomicWrite.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace md::analysis {

namespace {

// RFC 4180 quoting, only when needed (marker names are usually plain).
void appendField(std::string& out, const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) {
    out += s;
    return;
  }
  out += '"';
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

// Fixed decimals with '.' whatever the locale: to_chars never localises.
void appendNumber(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) return;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec == std::errc()) out.append(buf, r.ptr);
}

void appendInt(std::string& out, int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

std::string formatDifferenceTable(const DifferenceTable& t) {
  if (!(t.reference_rate_hz > 0) || !std::isfinite(t.reference_rate_hz))
    throw std::invalid_argument("difference table: the reference rate must be positive");
  const size_t n = t.frames.size(), m = t.markers.size();
  if (t.values.size() != n * m)
    throw std::invalid_argument("difference table: " + std::to_string(t.values.size()) +
                                " values for " + std::to_string(n) + " path points x " +
                                std::to_string(m) + " markers");
  std::string out = "path_index,reference_frame,target_frame,reference_time_s";
  const std::string suffix = t.unit.empty() ? std::string() : " (" + t.unit + ")";
  for (const auto& name : t.markers) {
    out += ',';
    appendField(out, name + suffix);
  }
  out += '\n';
  out.reserve(out.size() + n * (24 + 9 * m));
  for (size_t p = 0; p < n; ++p) {
    appendInt(out, static_cast<int64_t>(p));
    out += ',';
    appendInt(out, t.frames[p].first);
    out += ',';
    appendInt(out, t.frames[p].second);
    out += ',';
    appendNumber(out, static_cast<double>(t.frames[p].first) / t.reference_rate_hz, 4);
    for (size_t k = 0; k < m; ++k) {
      out += ',';
      appendNumber(out, t.values[p * m + k], 2);
    }
    out += '\n';
  }
  return out;
}

void writeDifferenceTable(const std::filesystem::path& path, const DifferenceTable& table) {
  io::writeAtomically(path, formatDifferenceTable(table));
}

}  // namespace md::analysis
