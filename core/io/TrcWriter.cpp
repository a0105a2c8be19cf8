#include "io/TrcWriter.h"

#include "io/AtomicWrite.h"
#include "io/detail/TakeShape.h"
#include "io/detail/TextParse.h"

#include <cmath>

namespace md::io {

namespace {
// Tabs and line breaks would split a label into columns or lines.
std::string cellText(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return out;
}
}  // namespace

std::string formatTrc(const Take& take, const std::string& fileName) {
  detail::requireConsistentShape(take, "writeTrc");
  const int m = take.markerCount();
  const int64_t n = take.frameCount();
  const double rate = take.rate_hz > 0 ? take.rate_hz : 0.0;
  std::string out;
  // Roughly 12 bytes per coordinate: one allocation for the whole file.
  out.reserve(static_cast<size_t>(512 + 40 * m + n * (24 + 36 * static_cast<int64_t>(m))));
  out += "PathFileType\t4\t(X/Y/Z)\t";
  out += cellText(fileName);
  out += '\n';
  out +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n";
  std::string r;
  detail::appendShortest(r, rate);
  out += r + "\t" + r + "\t" + std::to_string(n) + "\t" + std::to_string(m) + "\tmm\t" + r + "\t" +
         std::to_string(take.first_frame) + "\t" + std::to_string(n) + "\n";
  out += "Frame#\tTime";
  for (int k = 0; k < m; ++k) {
    out += '\t';
    out += cellText(take.labels[k]);
    out += "\t\t";
  }
  out += "\n\t";
  for (int k = 1; k <= m; ++k) {
    const auto s = std::to_string(k);
    for (const char* axis : {"\tX", "\tY", "\tZ"}) {
      out += axis;
      out += s;
    }
  }
  out += "\n\n";
  for (int64_t f = 0; f < n; ++f) {
    out += std::to_string(take.first_frame + f);
    out += '\t';
    detail::appendFixed(out, detail::frameTime(take, f), kTrcDecimals);
    const double* p = take.positions.row(f).data();
    for (int k = 0; k < m; ++k) {
      const bool ok = take.valid(f, k) && std::isfinite(p[3 * k]) && std::isfinite(p[3 * k + 1]) &&
                      std::isfinite(p[3 * k + 2]);
      for (int a = 0; a < 3; ++a) {
        out += '\t';
        if (ok) detail::appendFixed(out, p[3 * k + a], kTrcDecimals);
      }
    }
    out += '\n';
  }
  return out;
}

void writeTrc(const Take& take, const std::filesystem::path& path) {
  writeAtomically(path, formatTrc(take, path.filename().string()));
}

}  // namespace md::io
