#include "io/CsvExport.h"

#include "io/AtomicWrite.h"
#include "io/detail/TakeShape.h"
#include "io/detail/TextParse.h"

#include <cmath>

namespace md::io {

namespace {
void appendColumnName(std::string& out, const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) {
    out += name;
    return;
  }
  out += '"';
  for (char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}
}  // namespace

std::string formatCsv(const Take& take) {
  detail::requireConsistentShape(take, "writeCsv");
  const int m = take.markerCount();
  const int64_t n = take.frameCount();
  std::string out;
  out.reserve(static_cast<size_t>(64 + 30 * m + n * (24 + 36 * static_cast<int64_t>(m))));
  out += "frame,time_s";
  for (int k = 0; k < m; ++k) {
    const std::string base =
        take.labels[k].empty() ? "marker" + std::to_string(k + 1) : take.labels[k];
    for (const char* axis : {"_x", "_y", "_z"}) {
      out += ',';
      appendColumnName(out, base + axis);
    }
  }
  out += '\n';
  for (int64_t f = 0; f < n; ++f) {
    out += std::to_string(take.first_frame + f);
    out += ',';
    if (take.rate_hz > 0) detail::appendFixed(out, detail::frameTime(take, f), 6);
    const double* p = take.positions.row(f).data();
    for (int k = 0; k < m; ++k) {
      const bool ok = take.valid(f, k) && std::isfinite(p[3 * k]) && std::isfinite(p[3 * k + 1]) &&
                      std::isfinite(p[3 * k + 2]);
      for (int a = 0; a < 3; ++a) {
        out += ',';
        if (ok) detail::appendFixed(out, p[3 * k + a], 6);
      }
    }
    out += '\n';
  }
  return out;
}

void writeCsv(const Take& take, const std::filesystem::path& path) {
  writeAtomically(path, formatCsv(take));
}

}  // namespace md::io
