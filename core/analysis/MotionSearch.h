// Finding a reference motion inside a target take that has no segments: the
// coach cut one figure in the expert's take and asks where the novice danced
// it. Subsequence DTW (match/SubsequenceDtw.h) over the criterion's local cost
// gives the best non-overlapping spans; each span is then aligned exactly as a
// segment pair is (align()), so its cost and path compare with the ranking of
// segmented takes.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstddef>
#include <vector>

namespace md::analysis {

struct SearchOptions {
  std::size_t k = 3;                          // occurrences wanted at most
  const std::atomic<bool>* cancel = nullptr;  // polled between markers and inside the DTW
};

struct Occurrence {
  Segment span;            // target frames found (label: the reference's)
  double search_cost = 0;  // subsequence DTW cost normalised by the reference length
  Alignment alignment;     // the reference range aligned with `span`
  bool mirrored = false;   // found in the target reflected left<->right
};

// Best first (by search_cost), spans never overlapping. Fewer than k when the
// take holds no more room. settings.mirror as in identification: Off searches
// the take as recorded, On reflected, Either both (a span found in both
// versions counts once, in the closer one). Throws std::invalid_argument for a range outside the
// reference, match::Cancelled when options.cancel is raised.
std::vector<Occurrence> searchMotion(const PreparedTake& reference, const Segment& referenceRange,
                                     const PreparedTake& target, const MatchSettings& settings,
                                     const SearchOptions& options = {});

}  // namespace md::analysis
