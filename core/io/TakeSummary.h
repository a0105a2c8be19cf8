// What a take holds without its positions: the facts `motiondiff-cli info`
// prints (rate, frames, markers, gap frames per marker, units, events,
// warnings). A C3D is summarised while streaming its frames through a small
// buffer (io::summarizeC3d), so a large file costs about a read of it, not
// the allocation and zeroing of its whole position array.
#pragma once

#include "io/Take.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace md {

struct TakeSummary {
  std::string name;
  std::filesystem::path source;
  std::string format;
  double rate_hz = 0.0;
  int64_t first_frame = 1;
  int64_t frames = 0;
  std::vector<std::string> labels;  // as stored
  std::vector<std::string> names;   // clean names
  std::vector<int64_t> gaps;        // per marker: the frames in which it is a gap
  std::string original_unit = "mm";
  std::vector<Event> events;
  Axis vertical = Axis::Z;
  std::vector<std::string> warnings;

  int markerCount() const { return static_cast<int>(labels.size()); }
  // As Take::duration_s.
  double duration_s() const { return rate_hz > 0 ? frames / rate_hz : 0.0; }
  int64_t validFrames(int marker) const { return frames - gaps[static_cast<size_t>(marker)]; }
};

namespace io {

// Adds to gaps[m] the frames among `frames` rows of frame-major validity
// (`markers` per row) in which marker m is a gap.
void addGaps(const bool* valid, int64_t frames, int markers, std::vector<int64_t>& gaps);

// The summary of a take in memory: gaps counted in one pass over the frames.
TakeSummary summarize(const Take& take);

// The summary from a take's description (everything but positions and
// validity, which are not looked at) and its frame count and gap counts.
TakeSummary describe(const Take& description, int64_t frames, std::vector<int64_t> gaps);

}  // namespace io
}  // namespace md
