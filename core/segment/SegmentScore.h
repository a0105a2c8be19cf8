// How well proposed segments agree with labelled ones: the measures of the
// segmentation evaluation (docs/segmentation.md), in one place so the CLI, the
// tests and the benchmarks count alike.
#pragma once

#include "segment/Segment.h"

#include <cstdint>
#include <vector>

namespace md::segment {

struct MatchCount {
  int proposed = 0, truth = 0, correct = 0;
  double precision() const { return proposed ? double(correct) / proposed : 0.0; }
  double recall() const { return truth ? double(correct) / truth : 0.0; }
  double f1() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
};

// A proposal is right when a labelled segment has the same label (unless
// `compareLabels` is false) and both its ends within `tolerance` frames; each
// labelled segment counts for one proposal at most (closest first).
MatchCount scoreSegments(const std::vector<Segment>& proposed, const std::vector<Segment>& truth,
                         int64_t tolerance, bool compareLabels = true);

// The cut positions of a segmentation: each segment's start and the frame after
// its end, in order, positions within `merge` frames of each other counted
// once (adjacent clips of the shared files share a frame), the take's own ends
// (0 and frameCount) left out.
std::vector<int64_t> boundariesOf(const std::vector<Segment>& segments, int64_t frameCount,
                                  int64_t merge = 1);

// One-to-one matching of sorted boundary lists within `tolerance` frames (a
// sweep, which is a maximum matching for points on a line).
MatchCount scoreBoundaries(const std::vector<int64_t>& proposed, const std::vector<int64_t>& truth,
                           int64_t tolerance);

}  // namespace md::segment
