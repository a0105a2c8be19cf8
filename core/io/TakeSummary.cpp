#include "io/TakeSummary.h"

#include <utility>

namespace md::io {

void addGaps(const bool* valid, int64_t frames, int markers, std::vector<int64_t>& gaps) {
  // Frame by frame (validity is frame-major: a column at a time would stride
  // through it once per marker).
  for (int64_t f = 0; f < frames && markers > 0; ++f) {
    const bool* v = valid + f * markers;
    for (int m = 0; m < markers; ++m) gaps[static_cast<size_t>(m)] += !v[m];
  }
}

TakeSummary summarize(const Take& take) {
  std::vector<int64_t> gaps(static_cast<size_t>(take.markerCount()), 0);
  addGaps(take.valid.data(), take.frameCount(), take.markerCount(), gaps);
  return describe(take, take.frameCount(), std::move(gaps));
}

TakeSummary describe(const Take& d, int64_t frames, std::vector<int64_t> gaps) {
  TakeSummary s;
  s.name = d.name;
  s.source = d.source;
  s.format = d.format;
  s.rate_hz = d.rate_hz;
  s.first_frame = d.first_frame;
  s.frames = frames;
  s.labels = d.labels;
  s.names = d.names;
  s.gaps = std::move(gaps);
  s.original_unit = d.original_unit;
  s.events = d.events;
  s.vertical = d.vertical;
  s.warnings = d.warnings;
  return s;
}

}  // namespace md::io
