// One "Match" of the GUI on a worker thread: analysis::compare, the one core
// call `motiondiff-cli compare` makes too, then the findings of that
// comparison (report::analyse, as `motiondiff-cli report`), with the takes
// kept alive by shared pointers for as long as the worker runs. No Qt
// widgets here.
#pragma once

#include "analysis/Comparison.h"
#include "analysis/MatchSettings.h"
#include "model/Role.h"
#include "report/ReportInput.h"
#include "segment/Segment.h"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace md::ui {

struct MatchRequest {
  PreparedPtr reference, target;
  // The reference motion; nullopt: the whole takes are aligned.
  std::optional<Segment> referenceSegment;
  // Only this target motion (a row of an earlier ranking); nullopt: rank all.
  std::optional<Segment> targetSegment;
  // The takes' motions as the coach has them now (TakeDocument::segments,
  // edits included). An empty target list: the reference motion is searched
  // for in the whole target take.
  std::vector<Segment> referenceSegments, targetSegments;
  analysis::MatchSettings settings;
};

// What the GUI shows of a match is exactly core's comparison, with what the
// findings and every export are made from, computed once on the worker.
struct MatchResult : analysis::Comparison {
  PreparedPtr reference, target;  // the takes compared (the novice as recorded)
  PreparedPtr compared;           // the take aligned: target, or its mirrored copy
  std::shared_ptr<const analysis::Findings> findings;  // null when they could not be made
  std::string findings_error;                          // ... and why
  analysis::MatchSettings settings;                    // the request's
};
using RankedTarget = analysis::RankedCandidate;

inline constexpr int kCostMatrixSide = 512;
// Places of the reference motion searched for in an unsegmented target.
inline constexpr int kSearchCount = 5;

// The core request of a GUI request (the pointers borrow from `rq`).
analysis::ComparisonRequest comparisonRequest(const MatchRequest& rq);

struct MatchOutcome {
  std::shared_ptr<const MatchResult> result;  // null when cancelled or failed
  bool cancelled = false;
  std::string error;
};

// Runs the request. `cancel` is polled inside every DTW; `progress(done,
// total)` is called on the calling thread.
MatchOutcome runMatch(const MatchRequest& request, const std::atomic<bool>& cancel,
                      const std::function<void(int done, int total)>& progress = {});

// What the exports of `result` are made from (its comparison, takes and
// findings); the coach's notes and the date are the caller's to add.
report::ReportInput reportInput(const std::shared_ptr<const MatchResult>& result);

}  // namespace md::ui
