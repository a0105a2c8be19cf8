// The one place where the DTW defaults are defined.
#pragma once

#include "match/StepPattern.h"

#include <atomic>
#include <cstddef>

namespace md::match {

struct DtwOptions {
  StepPattern step = StepPattern::Symmetric2;
  // Half-width of the band around the line (0,0)-(N-1,M-1), in percent of the
  // longer side, measured along the longer axis (Band.h). 0 = no band.
  double band_percent = 0;
  // Path recovery keeps a 2-bit direction matrix over the band when it fits in
  // this many bytes, else it switches to divide and conquer within it.
  std::size_t path_memory_limit = std::size_t{1} << 30;
  // Workers of one Symmetric1/2 DTW (parallel strips, one tile apart): 1 =
  // the calling thread only; 0 = all cores. Small or narrow problems stay on
  // one. With more than one, a row filler is called from several threads at
  // once (it must be thread-safe).
  unsigned threads = 1;
  // Polled once per row (every few rows in the fast kernel); when it becomes
  // true the computation throws md::match::Cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace md::match
