#include "segment/BeatGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace md::segment {

void requireValid(const BeatGrid& grid, double rate_hz) {
  if (!(std::isfinite(grid.bpm) && grid.bpm > 0))
    throw std::invalid_argument("the tempo must be a positive number of beats per minute, not " +
                                std::to_string(grid.bpm));
  if (!std::isfinite(grid.first_beat_s))
    throw std::invalid_argument("the first-beat time must be a finite number of seconds");
  if (!(std::isfinite(rate_hz) && rate_hz > 0))
    throw std::invalid_argument("beats need a take with a frame rate");
}

int64_t nearestBeatFrame(const BeatGrid& grid, double rate_hz, int64_t frame) {
  requireValid(grid, rate_hz);
  const double period = 60.0 / grid.bpm;
  const double t = static_cast<double>(frame) / rate_hz;
  const double k = std::round((t - grid.first_beat_s) / period);
  return static_cast<int64_t>(std::llround((grid.first_beat_s + k * period) * rate_hz));
}

std::vector<Segment> snapToBeats(const std::vector<Segment>& segments, const BeatGrid& grid,
                                 double rate_hz, int64_t frameCount) {
  requireValid(grid, rate_hz);
  auto snap = [&](int64_t f) {
    return std::clamp<int64_t>(nearestBeatFrame(grid, rate_hz, f), 0, frameCount);
  };
  std::vector<Segment> out;
  for (const Segment& s : segments) {
    Segment t = s;
    t.start = snap(s.start);
    t.end = snap(s.end + 1) - 1;
    // Snapping is monotone, so order and non-overlap survive; only a segment
    // shorter than half a beat can collapse.
    if (t.end >= t.start && t.start < frameCount) out.push_back(std::move(t));
  }
  return out;
}

}  // namespace md::segment
