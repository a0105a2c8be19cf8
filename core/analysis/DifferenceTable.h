// The differences along a warping path as a CSV table a coach can open in a
// spreadsheet: one row per path point (path index, reference frame, target
// frame, reference time in seconds), then one column per marker. Plain vectors
// in, so the GUI (waist-frame distances) and the CLI (the criterion's
// per-marker quantity) share one writer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace md::analysis {

struct DifferenceTable {
  std::vector<std::string> markers;  // column names
  std::string unit = "mm";           // appended to each marker column's header
  // Per path point: (reference frame, target frame), 0-based stored-frame indices.
  std::vector<std::pair<int64_t, int64_t>> frames;
  double reference_rate_hz = 0.0;  // reference time = reference frame / rate
  // points x markers, row-major; a non-finite value is written as an empty field.
  std::vector<double> values;
};

// Throws std::invalid_argument when the sizes disagree or the rate is not a
// positive number.
std::string formatDifferenceTable(const DifferenceTable& table);

// Written through io::writeAtomically: a reader never sees half a table.
// Throws std::invalid_argument as above, std::runtime_error naming the file.
void writeDifferenceTable(const std::filesystem::path& path, const DifferenceTable& table);

}  // namespace md::analysis
