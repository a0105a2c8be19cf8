#include "segment/SegmentFile.h"

#include "io/AtomicWrite.h"
#include "io/ReadError.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace md::segment {

namespace {

std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  size_t e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// Splits one CSV line; fields may be quoted ("a,b" and "" for a quote).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

bool parseInt(const std::string& s, int64_t& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

std::string quoteCsv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::vector<Segment> readSegments(const std::filesystem::path& path, int64_t frameCount) {
  using W = ReadError::Where;
  if (std::filesystem::is_directory(path)) throw ReadError(path, "is a folder, not a segment file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path, "cannot open the file (missing or no read permission)");
  std::string line;
  int64_t lineNo = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++lineNo;
    if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (!trim(line).empty()) header = splitCsv(line);
  }
  if (header.empty()) throw ReadError(path, "empty segment file (expected a header row)");
  int iLabel = -1, iStart = -1, iEnd = -1;
  for (size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "label") iLabel = static_cast<int>(c);
    if (header[c] == "start_frame") iStart = static_cast<int>(c);
    if (header[c] == "end_frame") iEnd = static_cast<int>(c);
  }
  if (iLabel < 0 || iStart < 0 || iEnd < 0)
    throw ReadError(path, "header must name the columns label, start_frame and end_frame", W::Line,
                    lineNo);

  std::vector<Segment> out;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    auto f = splitCsv(line);
    if (f.size() < header.size())
      throw ReadError(path,
                      "expected " + std::to_string(header.size()) + " fields, found " +
                          std::to_string(f.size()),
                      W::Line, lineNo);
    Segment s;
    s.label = f[iLabel];
    if (!parseInt(f[iStart], s.start) || !parseInt(f[iEnd], s.end))
      throw ReadError(path, "start_frame and end_frame must be whole numbers", W::Line, lineNo);
    if (s.start < 0 || s.end < s.start)
      throw ReadError(path,
                      "bad frame range " + std::to_string(s.start) + ".." + std::to_string(s.end),
                      W::Line, lineNo);
    if (frameCount >= 0 && s.end >= frameCount)
      throw ReadError(path,
                      "segment " + s.label + " ends at frame " + std::to_string(s.end) +
                          " but the take has " + std::to_string(frameCount) + " frames",
                      W::Line, lineNo);
    for (size_t c = 0; c < header.size(); ++c)
      if (static_cast<int>(c) != iLabel && static_cast<int>(c) != iStart &&
          static_cast<int>(c) != iEnd)
        s.extra.emplace_back(header[c], f[c]);
    out.push_back(std::move(s));
  }
  return out;
}

void writeSegments(const std::filesystem::path& path, const std::vector<Segment>& segments) {
  // Extra columns: the union over all segments, in first-seen order.
  std::vector<std::string> extraCols;
  for (const auto& s : segments)
    for (const auto& [k, v] : s.extra)
      if (std::find(extraCols.begin(), extraCols.end(), k) == extraCols.end())
        extraCols.push_back(k);
  std::ostringstream os;
  os << "label,start_frame,end_frame";
  for (const auto& c : extraCols) os << ',' << quoteCsv(c);
  os << '\n';
  for (const auto& s : segments) {
    os << quoteCsv(s.label) << ',' << s.start << ',' << s.end;
    for (const auto& c : extraCols) {
      std::string v;
      for (const auto& [k, val] : s.extra)
        if (k == c) v = val;
      os << ',' << quoteCsv(v);
    }
    os << '\n';
  }
  io::writeAtomically(path, os.str());
}

Segment parseRange(const std::string& text) {
  auto dots = text.find("..");
  Segment s;
  if (dots == std::string::npos || !parseInt(trim(text.substr(0, dots)), s.start) ||
      !parseInt(trim(text.substr(dots + 2)), s.end) || s.start < 0 || s.end < s.start)
    throw std::invalid_argument("bad frame range '" + text +
                                "' (expected START..END, e.g. 10..250)");
  return s;
}

std::filesystem::path siblingSegmentPath(const std::filesystem::path& take) {
  return std::filesystem::path(take).replace_extension(".csv");
}

std::optional<std::filesystem::path> siblingSegmentFile(const std::filesystem::path& take) {
  // A take that is itself a CSV export has no sibling segment file.
  if (take.extension() == ".csv") return std::nullopt;
  auto p = siblingSegmentPath(take);
  std::error_code ec;
  if (std::filesystem::is_regular_file(p, ec)) return p;
  return std::nullopt;
}

}  // namespace md::segment
