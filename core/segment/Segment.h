// A Segment: one basic motion cut out of a take (a dance figure, a step).
// Frames are 0-based indices of stored frames, end inclusive, as in the
// segment files of the shared captures.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace md {

struct Segment {
  std::string label;  // the motion class, e.g. "C-10"
  int64_t start = 0;  // first frame (0-based stored-frame index)
  int64_t end = 0;    // last frame, inclusive
  // Columns beyond label/start/end (e.g. "take"), kept in file order.
  std::vector<std::pair<std::string, std::string>> extra;

  int64_t length() const { return end - start + 1; }
  bool operator==(const Segment& o) const {
    return label == o.label && start == o.start && end == o.end;
  }
};

}  // namespace md
