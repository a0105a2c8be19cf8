// The music's beats as frames of a take, from a tempo and the time of one
// beat: dance figures start on beats, so with the music known a proposed
// boundary belongs on the nearest beat.
#pragma once

#include "segment/Segment.h"

#include <cstdint>
#include <vector>

namespace md::segment {

struct BeatGrid {
  double bpm = 0;           // beats per minute, > 0
  double first_beat_s = 0;  // time of a beat, seconds from stored frame 0 (frame f at f / rate)
};

// Throws std::invalid_argument for a tempo that is not positive and finite, a
// first-beat time that is not finite, or a non-positive rate.
void requireValid(const BeatGrid& grid, double rate_hz);

// The stored frame nearest the beat nearest `frame` (beats continue before
// first_beat_s too).
int64_t nearestBeatFrame(const BeatGrid& grid, double rate_hz, int64_t frame);

// Each boundary (a segment's start, and the frame after its end) moved to the
// nearest beat, inside [0, frameCount); a segment left shorter than one frame
// is dropped. Segments that touched or were apart stay so; order is kept.
std::vector<Segment> snapToBeats(const std::vector<Segment>& segments, const BeatGrid& grid,
                                 double rate_hz, int64_t frameCount);

}  // namespace md::segment
