#include "io/TrcReader.h"

#include "io/ReadError.h"
#include "io/detail/TextParse.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace md::io {

namespace {

using detail::excerpt;
using detail::forEachField;
using detail::forEachToken;
using detail::isBlankLine;
using detail::LineReader;
using detail::parseDouble;
using detail::parseInt64;
using detail::trim;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int64_t kMaxFrameNumber = 1'000'000'000'000'000;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Millimetres per stored unit; 0 when the unit is not known.
double millimetresPer(std::string_view unit) {
  const std::string u = lower(trim(unit));
  if (u == "mm" || u == "millimeters" || u == "millimetres") return 1.0;
  if (u == "cm" || u == "centimeters" || u == "centimetres") return 10.0;
  if (u == "m" || u == "meters" || u == "metres") return 1000.0;
  return 0.0;
}

// Header rows are padded with tabs and spaces ("  100.0\t\t  100.0"): both
// are separators there, and no key or value contains a blank.
std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  forEachToken(line, [&](std::string_view t) { out.push_back(t); });
  return out;
}

// Data and name rows are tab-separated (an empty cell is a gap); a row
// without any tab is taken as blank-separated, so it cannot hold blank cells.
template <class F>
void forEachCell(std::string_view line, F&& f) {
  if (line.find('\t') != std::string_view::npos) {
    forEachField(line, '\t', f);
  } else {
    size_t i = 0;
    forEachToken(line, [&](std::string_view t) { f(t, i++); });
  }
}

// Cells up to the last non-blank one: trailing tabs do not make columns.
size_t cellCount(std::string_view line) {
  size_t n = 0;
  forEachCell(line, [&](std::string_view c, size_t i) {
    if (!trim(c).empty()) n = i + 1;
  });
  return n;
}

bool startsWithNumber(std::string_view line) {
  bool numeric = false, first = true;
  forEachToken(line, [&](std::string_view t) {
    if (first) {
      double v;
      numeric = parseDouble(t, v);
      first = false;
    }
  });
  return numeric;
}

bool containsAny(const std::string& s, std::initializer_list<const char*> parts) {
  for (const char* p : parts)
    if (s.find(p) != std::string::npos) return true;
  return false;
}

}  // namespace

bool looksLikeTrc(std::span<const uint8_t> head) {
  return detail::startsWithWord(head, "PathFileType");
}

Axis detectTrcVertical(const Take& take, std::string* why) {
  const int m = take.markerCount();
  const int64_t frames = take.frameCount();
  auto say = [&](std::string s) {
    if (why) *why = std::move(s);
  };
  // Rule 1: trunk markers (pelvis, shoulders, C7, head) stand above foot
  // markers along the vertical, whatever direction the subject walks.
  std::vector<int> upper, feet;
  for (int i = 0; i < m; ++i) {
    const std::string n =
        lower(i < static_cast<int>(take.names.size()) ? take.names[i] : take.labels[i]);
    if (containsAny(
            n, {"head", "c7", "clav", "shoulder", "acr", "asi", "psi", "sacr", "strn", "sternum"}))
      upper.push_back(i);
    else if (containsAny(
                 n, {"toe", "heel", "hee", "ankle", "mt1", "mt2", "mt5", "cal", "mall", "foot"}) ||
             n == "lank" || n == "rank")
      feet.push_back(i);
  }
  auto meanOf = [&](const std::vector<int>& set, std::array<double, 3>& mean) {
    std::array<double, 3> sum{0, 0, 0};
    int64_t count = 0;
    for (int i : set)
      for (int64_t f = 0; f < frames; ++f)
        if (take.valid(f, i)) {
          for (int a = 0; a < 3; ++a) sum[a] += take.positions(f, 3 * i + a);
          ++count;
        }
    for (int a = 0; a < 3; ++a) mean[a] = count ? sum[a] / count : 0.0;
    return count > 0;
  };
  std::array<double, 3> up{}, down{};
  if (!upper.empty() && !feet.empty() && meanOf(upper, up) && meanOf(feet, down)) {
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (up[a] - down[a] > up[best] - down[best]) best = a;
    if (up[best] - down[best] > 300.0) {
      std::string mm;  // not an int cast: a hostile file can put them 1e300 mm apart
      detail::appendFixed(mm, up[best] - down[best], 0);
      say("trunk markers are " + mm + " mm above the foot markers along this axis");
      return static_cast<Axis>(best);
    }
  }
  // Rule 2: people are taller than they are wide: the axis of the largest
  // median per-frame extent, if it clearly beats the runner-up.
  if (m >= 2 && frames > 0) {
    std::array<std::vector<double>, 3> extents;
    for (int64_t f = 0; f < frames; ++f) {
      std::array<double, 3> lo{}, hi{};
      int n = 0;
      for (int i = 0; i < m; ++i) {
        if (!take.valid(f, i)) continue;
        for (int a = 0; a < 3; ++a) {
          const double v = take.positions(f, 3 * i + a);
          lo[a] = n ? std::min(lo[a], v) : v;
          hi[a] = n ? std::max(hi[a], v) : v;
        }
        ++n;
      }
      if (n >= 2)
        for (int a = 0; a < 3; ++a) extents[a].push_back(hi[a] - lo[a]);
    }
    if (!extents[0].empty()) {
      std::array<double, 3> median{};
      for (int a = 0; a < 3; ++a) {
        auto& e = extents[a];
        std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
        median[a] = e[e.size() / 2];
      }
      std::array<int, 3> order{0, 1, 2};
      std::sort(order.begin(), order.end(), [&](int a, int b) { return median[a] > median[b]; });
      if (median[order[0]] > 1.2 * median[order[1]]) {
        say("largest median per-frame extent of the markers");
        return static_cast<Axis>(order[0]);
      }
    }
  }
  say("not detectable from the markers; assumed y (the OpenSim convention)");
  return Axis::Y;
}

Take parseTrc(std::string_view text, const std::filesystem::path& source) {
  auto errorAt = [&](int64_t line, const std::string& what) {
    return ReadError(source, what, ReadError::Where::Line, line);
  };
  Take take;
  take.source = source;
  take.format = "trc";
  take.name = source.stem().string();

  LineReader lines(text);
  std::string_view line;
  if (!lines.next(line) || (isBlankLine(line) && isBlankLine(lines.rest())))
    throw ReadError(source, "empty file: not a TRC file");
  if (!trim(line).starts_with("PathFileType"))
    throw errorAt(
        1, "not a TRC file: expected 'PathFileType' at the start, found " + excerpt(trim(line)));

  // Lines 2 and 3: header keys and their values.
  std::string_view keyLine, valueLine;
  if (!lines.next(keyLine) || isBlankLine(keyLine))
    throw errorAt(2, "truncated header: expected the header keys (DataRate CameraRate ...)");
  if (!lines.next(valueLine) || isBlankLine(valueLine))
    throw errorAt(3, "truncated header: expected the header values");
  const auto keys = tokens(keyLine);
  const auto values = tokens(valueLine);
  if (values.size() < keys.size())
    take.warnings.push_back("line 3: " + std::to_string(values.size()) + " header values for " +
                            std::to_string(keys.size()) + " keys");
  auto value = [&](std::string_view key) -> std::string_view {
    for (size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return i < values.size() ? values[i] : std::string_view("<missing>");
    return {};
  };
  if (value("DataRate").empty() && value("CameraRate").empty())
    throw errorAt(
        2, "expected header keys such as DataRate and CameraRate, found " + excerpt(trim(keyLine)));

  double rate = kNaN;
  if (!parseDouble(value("DataRate"), rate) || !(rate > 0) || !std::isfinite(rate)) {
    double camera = kNaN;
    if (!parseDouble(value("CameraRate"), camera) || !(camera > 0) || !std::isfinite(camera))
      throw errorAt(3,
                    "DataRate is missing or not a positive number: " + excerpt(value("DataRate")));
    take.warnings.push_back("line 3: DataRate " + excerpt(value("DataRate")) +
                            " is not usable; using CameraRate");
    rate = camera;
  }
  take.rate_hz = rate;

  double scale = 1.0;
  if (const auto units = value("Units"); units.empty()) {
    take.warnings.push_back("line 2: no Units in the header; assumed mm");
  } else if (const double s = millimetresPer(units); s > 0) {
    scale = s;
    take.original_unit = lower(units);
    if (take.original_unit.size() > 2) take.original_unit = s == 1 ? "mm" : s == 10 ? "cm" : "m";
  } else {
    take.original_unit = std::string(units);
    take.warnings.push_back("line 3: unknown Units " + excerpt(units) + "; assumed mm");
  }

  int64_t headerFrames = -1, headerMarkers = -1;
  for (auto [key, out] :
       {std::pair{"NumFrames", &headerFrames}, std::pair{"NumMarkers", &headerMarkers}}) {
    const auto v = value(key);
    if (!v.empty() && !parseInt64(v, *out)) {
      take.warnings.push_back(std::string("line 3: ") + key + " " + excerpt(v) +
                              " is not a whole number; ignored");
      *out = -1;
    }
  }

  // Line 4: "Frame#  Time  name1 . . name2 ..."; line 5: "X1 Y1 Z1 X2 ...".
  std::string_view nameLine, axisLine;
  if (!lines.next(nameLine) || isBlankLine(nameLine))
    throw errorAt(4, "truncated header: expected the 'Frame# Time' marker-name line");
  {
    std::string first;
    forEachCell(nameLine, [&](std::string_view c, size_t i) {
      if (i == 0) first = lower(trim(c));
    });
    if (!first.starts_with("frame"))
      throw errorAt(4, "expected 'Frame#' as the first column of the marker-name line, found " +
                           excerpt(first));
  }
  std::vector<std::pair<size_t, std::string_view>> named;  // (cell index, name)
  forEachCell(nameLine, [&](std::string_view c, size_t i) {
    if (i >= 2 && !trim(c).empty()) named.emplace_back(i, trim(c));
  });
  // Names normally sit over their X column (cells 2, 5, 8, ...), which keeps
  // blank labels in place; files listing names one per cell are read in order.
  const bool positional =
      std::all_of(named.begin(), named.end(), [](const auto& n) { return (n.first - 2) % 3 == 0; });
  std::vector<std::string> names;
  for (const auto& [cell, name] : named) {
    const size_t slot = positional ? (cell - 2) / 3 : names.size();
    if (names.size() <= slot) names.resize(slot + 1);
    names[slot] = std::string(name);
  }

  int64_t dataLine = 6;
  std::string_view data = lines.rest();
  std::vector<std::string> xLabels;  // line 5's X cell of each triplet ("X34")
  size_t axisTriplets = std::string_view::npos;
  if (!lines.next(axisLine)) throw errorAt(5, "truncated header: expected the X1 Y1 Z1 line");
  if (startsWithNumber(axisLine)) {
    take.warnings.push_back("line 5: no X1 Y1 Z1 line; data start at line 5");
    dataLine = 5;
  } else {
    size_t n = 0;
    forEachCell(axisLine, [&](std::string_view c, size_t i) {
      n += !trim(c).empty();
      if (i >= 2 && (i - 2) % 3 == 0) {
        if (xLabels.size() <= (i - 2) / 3) xLabels.resize((i - 2) / 3 + 1);
        xLabels[(i - 2) / 3] = std::string(trim(c));
      }
    });
    axisTriplets = n / 3;
    data = lines.rest();
  }

  // Pass 1: size the take by the rows and columns actually present, never by
  // the header's claims, so a lying header cannot make us allocate.
  int64_t rows = 0;
  size_t maxCells = 0;
  {
    LineReader scan(data);
    std::string_view row;
    while (scan.next(row)) {
      if (isBlankLine(row)) continue;
      ++rows;
      maxCells = std::max(maxCells, cellCount(row));
    }
  }
  if (rows == 0) throw errorAt(dataLine, "no data rows after the header");
  const size_t dataMarkers = maxCells > 2 ? (maxCells - 2 + 2) / 3 : 0;
  // Columns the header lays out (names, X/Y/Z labels) exist even when every
  // row leaves them empty, as a writer does for a marker that is never seen.
  const size_t headerDeclared =
      axisTriplets == std::string_view::npos ? names.size() : std::max(names.size(), axisTriplets);
  const size_t markers = std::max(dataMarkers, headerDeclared);
  if (markers == 0) throw errorAt(dataLine, "the data rows hold no marker columns");
  if (markers > static_cast<size_t>(std::numeric_limits<int>::max() / 3))
    throw errorAt(4, "more marker columns than a take can hold");
  if (static_cast<double>(rows) * static_cast<double>(markers) * 3.0 >
      4.0 * static_cast<double>(text.size()) + (1 << 20))
    throw ReadError(source, std::to_string(rows) + " rows of " + std::to_string(markers) +
                                " markers are far more than the file's " +
                                std::to_string(text.size()) + " bytes can hold");
  if (names.size() < markers) {
    take.warnings.push_back("the data hold " + std::to_string(markers) +
                            " markers but line 4 names " + std::to_string(names.size()) +
                            "; the others have blank labels");
    names.resize(markers);
  } else if (names.size() > markers) {
    take.warnings.push_back("line 4 names " + std::to_string(names.size()) +
                            " markers but the data hold " + std::to_string(markers) +
                            "; the extra names are dropped");
    names.resize(markers);
  }
  if (headerMarkers >= 0 && static_cast<size_t>(headerMarkers) != markers)
    take.warnings.push_back("header NumMarkers says " + std::to_string(headerMarkers) +
                            " but the file has " + std::to_string(markers) +
                            " marker columns; using the columns present");
  if (headerFrames >= 0 && headerFrames != rows)
    take.warnings.push_back("header NumFrames says " + std::to_string(headerFrames) +
                            " but the file holds " + std::to_string(rows) +
                            " frame rows; using the rows present");

  take.labels = std::move(names);
  take.names.reserve(take.labels.size());
  for (size_t k = 0; k < take.labels.size(); ++k) {
    std::string n = cleanMarkerName(take.labels[k]);
    // A data column without a name on line 4 is still a marker the user must
    // be able to tell apart: "unnamed 34" after line 5's "X34" (else its place).
    if (n.empty()) {
      std::string number = k < xLabels.size() ? xLabels[k] : std::string();
      while (!number.empty() && !std::isdigit(static_cast<unsigned char>(number.front())))
        number.erase(number.begin());
      if (number.empty() || !std::all_of(number.begin(), number.end(),
                                         [](unsigned char c) { return std::isdigit(c) != 0; }))
        number = std::to_string(k + 1);
      n = "unnamed " + number;
    }
    take.names.push_back(std::move(n));
  }
  const int m = static_cast<int>(markers);
  take.resize(rows, m);

  // Pass 2: fill. Cells are parsed in place; a blank or NaN cell is a gap.
  LineReader rowsReader(data);
  std::string_view row;
  int64_t r = 0;
  bool warnedNumbering = false;
  while (rowsReader.next(row)) {
    if (isBlankLine(row)) continue;
    const int64_t lineNo = dataLine - 1 + rowsReader.lineNumber();
    double* out = take.positions.row(r).data();
    forEachCell(row, [&](std::string_view cell, size_t i) {
      if (i == 0) {
        int64_t frame = 0;
        double f = 0;
        if (!parseInt64(cell, frame)) {
          if (!parseDouble(cell, f) || f != std::floor(f) || std::abs(f) > 1e15)
            throw errorAt(lineNo, "bad frame number " + excerpt(trim(cell)));
          frame = static_cast<int64_t>(f);
        }
        // Far beyond any capture, and keeps first_frame + row from overflowing.
        if (frame > kMaxFrameNumber || frame < -kMaxFrameNumber)
          throw errorAt(lineNo, "frame number " + excerpt(trim(cell)) + " is out of range");
        if (r == 0) take.first_frame = frame;
        if (frame != take.first_frame + r && !warnedNumbering) {
          take.warnings.push_back("line " + std::to_string(lineNo) + ": frame number " +
                                  std::to_string(frame) + " breaks the sequence (expected " +
                                  std::to_string(take.first_frame + r) + ")");
          warnedNumbering = true;
        }
        return;
      }
      if (i < 2 || i >= 2 + 3 * markers) return;  // Time is implied by the rate
      const auto t = trim(cell);
      if (t.empty()) return;
      double v;
      if (!parseDouble(t, v)) {
        const size_t k = (i - 2) / 3;
        throw errorAt(lineNo, "bad number " + excerpt(t) + " for marker " +
                                  excerpt(take.labels[k]) + " " + "XYZ"[(i - 2) % 3]);
      }
      out[i - 2] = std::isfinite(v) ? v * scale : kNaN;
    });
    for (int k = 0; k < m; ++k) {
      const bool ok = std::isfinite(out[3 * k]) && std::isfinite(out[3 * k + 1]) &&
                      std::isfinite(out[3 * k + 2]);
      take.valid(r, k) = ok;
      if (!ok) out[3 * k] = out[3 * k + 1] = out[3 * k + 2] = kNaN;
    }
    ++r;
  }

  std::string why;
  take.vertical = detectTrcVertical(take, &why);
  if (why.starts_with("not detectable")) take.warnings.push_back("vertical axis " + why);
  return take;
}

Take readTrc(const std::filesystem::path& path) {
  const std::string text = detail::readTextFile(path);
  return parseTrc(text, path);
}

}  // namespace md::io
