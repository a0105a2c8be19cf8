// Choosing the best set of non-overlapping spans among scored candidates
// (weighted interval scheduling): what turns independent spottings of many
// figures into one labelling of a take, where each stretch goes to at most
// one figure and the total gain is as large as it can be.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace md::segment {

struct Candidate {
  int64_t start = 0, end = 0;  // frames, inclusive
  double gain = 0;             // > 0; candidates with gain <= 0 are never chosen
};

// Indices into `candidates` of a non-overlapping subset (no shared frame) with
// the largest total gain, at most `maxCount` of them (0: no limit), in time
// order. Exact: dynamic programming over the candidates sorted by end,
// O(n log n) without a limit, O(n * maxCount) with one.
std::vector<std::size_t> selectNonOverlapping(const std::vector<Candidate>& candidates,
                                              std::size_t maxCount = 0);

}  // namespace md::segment
