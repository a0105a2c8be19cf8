// Helpers for the text-format tests: catching a ReadError, and the
// conformance table of docs/formats-text.md (the one source of truth for
// the expected frame counts, rates and marker counts of the shared files).
#pragma once

#include "io/ReadError.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace md::test {

struct CaughtReadError {
  bool thrown = false;
  std::string what;  // full message: file, line, problem
  md::ReadError::Where where = md::ReadError::Where::None;
  int64_t at = -1;
};

template <class F>
CaughtReadError catchReadError(F&& f) {
  CaughtReadError c;
  try {
    f();
  } catch (const md::ReadError& e) {
    c.thrown = true;
    c.what = e.what();
    c.where = e.where();
    c.at = e.at();
  }
  return c;
}

struct ConformanceRow {
  std::string file;  // relative to the shared data folder
  std::string format;
  int64_t frames = 0;
  double rate_hz = 0;
  int markers = 0;
  int64_t first_frame = 1;
  int joints = -1;  // BVH: ROOT + JOINT count; -1 for marker files
  char vertical = '?';
};

inline std::string trimCell(const std::string& s) {
  const auto b = s.find_first_not_of(" \t`");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t`");
  return s.substr(b, e - b + 1);
}

// Rows between <!-- conformance:begin --> and <!-- conformance:end -->:
// | file | format | frames | rate (Hz) | markers | first frame | joints | vertical |
inline std::vector<ConformanceRow> conformanceTable(const std::filesystem::path& doc) {
  std::ifstream in(doc);
  std::vector<ConformanceRow> rows;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("<!-- conformance:begin -->") != std::string::npos) inside = true;
    if (line.find("<!-- conformance:end -->") != std::string::npos) break;
    if (!inside || line.empty() || line[0] != '|' || line.find("---") != std::string::npos)
      continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) cells.push_back(trimCell(cell));
    if (cells.size() < 8 || cells[0] == "file") continue;
    ConformanceRow r;
    r.file = cells[0];
    r.format = cells[1];
    r.frames = std::stoll(cells[2]);
    r.rate_hz = std::stod(cells[3]);
    r.markers = std::stoi(cells[4]);
    r.first_frame = std::stoll(cells[5]);
    r.joints = cells[6] == "-" ? -1 : std::stoi(cells[6]);
    r.vertical = cells[7].empty() ? '?' : cells[7][0];
    rows.push_back(r);
  }
  return rows;
}

}  // namespace md::test
