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
  // this many bytes, else it switches to linear-space divide and conquer.
  std::size_t path_memory_limit = std::size_t{1} << 30;
  // Polled once per row (every few rows in the fast kernel); when it becomes
  // true the computation throws md::match::Cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace md::match
