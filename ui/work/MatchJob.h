// One "Match" of the GUI, as plain core calls that run on a worker thread:
// a reference segment against every target segment (ranked by normalised DTW
// cost, the best kept), or the whole takes against each other; then the
// per-marker differences along the winning path (Differences.h). No Qt
// widgets here, so it can be tested and reused without a window.
#pragma once

#include "analysis/Alignment.h"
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
  analysis::MatchSettings settings;
  // Whole-take alignment: band half-width (percent); 0 = the full matrix (slow).
  double wholeTakeBand_percent = 10.0;
};

struct RankedTarget {
  Segment segment;
  double cost = 0.0;  // normalised DTW cost
  bool mirrored = false;
};

struct MatchResult {
  analysis::Alignment alignment;  // the winning pair; path in segment frames
  bool mirrored = false;          // the target matched reflected left<->right
  bool wholeTake = false;
  std::vector<RankedTarget> ranking;  // ascending cost (one row per target segment)
  Differences differences;            // per path point, per displayed target marker
  double elapsed_ms = 0.0;
};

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
