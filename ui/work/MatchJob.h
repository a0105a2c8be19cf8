// One "Match" of the GUI, as plain core calls that run on a worker thread:
// a reference segment against every target segment (ranked by normalised DTW
// cost, the best kept), or the whole takes against each other; then the
// per-marker differences along the winning path (Differences.h) and its
// reduced local cost matrix (analysis/CostMatrix.h). No Qt
// widgets here, so it can be tested and reused without a window.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/CostMatrix.h"
#include "analysis/MatchSettings.h"
#include "model/Role.h"
#include "segment/Segment.h"
#include "work/Differences.h"

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace md::ui {

struct MatchRequest {
  PreparedPtr reference, target;
  // The reference motion; nullopt: the whole takes are aligned.
  std::optional<Segment> referenceSegment;
  // Only this target motion (a row of an earlier ranking); nullopt: rank all.
  std::optional<Segment> targetSegment;
  // The target's motions as the coach has them now (TakeDocument::segments,
  // edits included). Empty: the reference motion is searched for in the whole
  // target take (analysis/MotionSearch.h).
  std::vector<Segment> targetSegments;
  analysis::MatchSettings settings;
  // Whole-take alignment: band half-width (percent); 0 = the full matrix (slow).
  double wholeTakeBand_percent = 10.0;
};

struct RankedTarget {
  Segment segment;
  double cost = 0.0;  // normalised DTW cost (searched places: the subsequence search cost)
  bool mirrored = false;
};

struct MatchResult {
  analysis::Alignment alignment;  // the winning pair; path in segment frames
  bool mirrored = false;          // the target matched reflected left<->right
  bool wholeTake = false;
  bool searched = false;  // the target had no segments: the ranking holds the places found
  std::vector<RankedTarget> ranking;  // ascending cost (one row per target segment)
  Differences differences;            // per path point, per displayed target marker
  // The winning pair's local costs (the DTW's criterion), reduced to at most
  // kCostMatrixSide cells per axis for drawing; empty if it could not be computed.
  analysis::ReducedCostMatrix cost;
  double reference_rate_hz = 0.0;  // to put the path on the reference's clock
  double elapsed_ms = 0.0;
};

inline constexpr int kCostMatrixSide = 512;
// Places of the reference motion searched for in an unsegmented target.
inline constexpr int kSearchCount = 5;

struct MatchOutcome {
  std::shared_ptr<const MatchResult> result;  // null when cancelled or failed
  bool cancelled = false;
  std::string error;
};

// Runs the request. `cancel` is polled between alignments and inside every
// DTW; `progress(done, total)` is called on the calling thread.
MatchOutcome runMatch(const MatchRequest& request, const std::atomic<bool>& cancel,
                      const std::function<void(int done, int total)>& progress = {});

}  // namespace md::ui
