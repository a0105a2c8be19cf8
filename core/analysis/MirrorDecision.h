// The take-level mirroring decision. A dancer does not change side within a
// take, so whether a target take is the mirror image of a reference take is
// decided once per (reference take, target take) pair, from all of its
// segments together, and then holds for every segment of the pair: a wrong
// figure that happens to fit better reflected cannot compete on its own.
//
// Rule: for each reference segment of the pair, its best-match cost among the
// pair's target segments, as recorded and as reflected; the target take is
// taken as reflected when the median of the reflected best matches is lower.
// A take against itself is one dancer on one side: never reflected. The rule
// uses costs only, no labels.
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

namespace md::analysis {

// costs[r][t]; NaN marks a pair that is not compared (a clip with itself).
using CostTable = std::vector<std::vector<double>>;

// The rule above for one block: rows of `recorded` and `reflected` are the
// pair's reference segments, columns its target segments. A block without a
// finite cost stays as recorded.
bool reflectedFitsBetter(const CostTable& recorded, const CostTable& reflected);

struct TakePairMirror {
  size_t reference_take = 0, target_take = 0;  // indices into the take lists
  bool reflected = false;
};

// Applies the decision to whole tables: reference row r belongs to take
// ref_take[r], target column t to take target_take[t]. Returns, per cell, the
// version its take pair chose; `decisions` (if given) gets one entry per pair
// that has cells, in order of reference take then target take. Pairs for
// which `same_take` is true stay as recorded. Throws std::invalid_argument
// when the shapes disagree.
CostTable choosePerTakePair(const CostTable& recorded, const CostTable& reflected,
                            const std::vector<size_t>& ref_take,
                            const std::vector<size_t>& target_take,
                            const std::function<bool(size_t, size_t)>& same_take = {},
                            std::vector<TakePairMirror>* decisions = nullptr);

// The same take, whatever path it was given by (a take is never compared
// reflected against itself).
bool sameTakeFile(const std::filesystem::path& a, const std::filesystem::path& b);

// The rule for one pair of prepared takes, from their segments as given, with
// the costs identify() computes (normalised DTW of every reference segment
// against every target segment, as recorded and reflected). `reflected_target`
// is mirroredCopy(target). Throws match::Cancelled when `cancel` is raised.
struct TakePairDecision {
  bool reflected = false;
  double median_recorded = 0, median_reflected = 0;  // of the best matches
  std::size_t motions = 0;                           // reference segments that had one
};
TakePairDecision decideTakePair(const PreparedTake& reference,
                                const std::vector<Segment>& reference_segments,
                                const PreparedTake& target, const PreparedTake& reflected_target,
                                const std::vector<Segment>& target_segments,
                                const MatchSettings& settings,
                                const std::atomic<bool>* cancel = nullptr);

}  // namespace md::analysis
