// The lab's vertical axis: read from the file when it says so, otherwise
// detected from the markers; and the proper rotation that brings a y-up take
// into MotionDiff's z-up convention.
#pragma once

#include "io/Take.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace md::io {

// Parses a C3D screen-axis string such as "+Z", "-Y" or "Z" (nullopt if not one).
std::optional<Axis> parseScreenAxis(const std::string& s);

// Heuristic, in order:
//  1. head markers (names with HEAD/FHD/BHD) above foot markers (TOE/HEE/ANK/FOOT/MT5):
//     the axis of the largest head-minus-feet mean difference, if it exceeds 300 mm;
//  2. the point cloud: the axis with the largest median per-frame extent across
//     markers (people are taller than they are wide, whatever they walk along),
//     accepted only when it beats the runner-up by 20 %;
//  3. otherwise Z (the C3D convention).
// `why`, when given, receives a short sentence saying which rule decided.
Axis detectVerticalAxis(const Take& take, std::string* why = nullptr);

// detectVerticalAxis fed a block of frames at a time, for a reader that never
// holds the whole take (io::summarizeC3d): the same rules on the same sums, so
// both give the same axis.
class VerticalAxisCues {
 public:
  // Markers named by `take`'s names (else labels); its positions are not used.
  VerticalAxisCues(const Take& take, int64_t frames);
  // Frames [first, first + count), frame-major as in Take::positions / valid;
  // blocks in order, each frame once.
  void addFrames(int64_t first, int64_t count, const double* positions, const bool* valid);
  // For a block without a sampled frame (!samples), the same as addFrames
  // from just the traced markers: each one's count x 3 positions and flags.
  bool samples(int64_t first, int64_t count) const;
  const std::vector<int>& traced() const { return traced_; }
  void addMarker(int marker, int64_t count, const double* xyz, const bool* valid);
  Axis decide(std::string* why = nullptr);

 private:
  struct Sum {
    std::array<double, 3> s{0, 0, 0};
    int64_t n = 0;
  };
  int64_t nextSample(int64_t f) const;
  void add(int marker, int64_t count, const double* xyz, size_t stride, const bool* valid,
           size_t validStride);

  int markers_;
  int64_t frames_, step_;
  std::vector<int> head_, foot_;
  std::vector<int> traced_;  // head and foot markers when there are both: their means decide first
  std::vector<Sum> sums_;    // per marker, over its valid frames in order
  std::array<std::vector<double>, 3> extents_;
};

// Rotates a y-up take by +90 degrees about X, (x, y, z) -> (x, -z, y), so the old
// +Y points along +Z. A proper rotation (det +1): handedness is kept, which an
// axis swap would break. Gaps stay NaN. Sets take.vertical to Z. No-op if the
// take is not y-up.
void rotateYUpToZUp(Take& take);

}  // namespace md::io
