// Frame ranges and the valid runs of a marker: the unit every cleaning step
// works on, since no step may reach across a gap.
#pragma once

#include "io/Take.h"

#include <cstdint>

namespace md::signal {

// Rows [begin, end) of a take, 0-based (not the file's frame numbers).
struct FrameRange {
  int64_t begin = 0;
  int64_t end = 0;
  int64_t size() const { return end - begin; }
  bool operator==(const FrameRange&) const = default;
};

struct MarkerRange {
  int marker = 0;
  FrameRange frames;
  bool operator==(const MarkerRange&) const = default;
};

// Calls fn(begin, end) for each maximal run of rows where mask(row, col) == value.
template <class Mask, class Fn>
void forEachRun(const Mask& mask, Eigen::Index col, bool value, Fn&& fn) {
  const int64_t n = mask.rows();
  int64_t f = 0;
  while (f < n) {
    if (mask(f, col) != value) {
      ++f;
      continue;
    }
    const int64_t b = f;
    while (f < n && mask(f, col) == value) ++f;
    fn(b, f);
  }
}

}  // namespace md::signal
