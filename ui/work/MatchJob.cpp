#include "work/MatchJob.h"

#include "match/Cancelled.h"

namespace md::ui {

analysis::ComparisonRequest comparisonRequest(const MatchRequest& rq) {
  analysis::ComparisonRequest c;
  c.reference = rq.reference.get();
  c.target = rq.target.get();
  c.reference_motion = rq.referenceSegment;
  c.target_motion = rq.targetSegment;
  c.reference_segments = rq.referenceSegments;
  c.target_segments = rq.targetSegments;
  c.settings = rq.settings;
  c.search_count = kSearchCount;
  c.cost_matrix_side = kCostMatrixSide;
  return c;
}

MatchOutcome runMatch(const MatchRequest& rq, const std::atomic<bool>& cancel,
                      const std::function<void(int, int)>& progress) {
  MatchOutcome out;
  if (!rq.reference || !rq.target) {
    out.error = "two takes are needed";
    return out;
  }
  try {
    out.result = std::make_shared<const MatchResult>(
        analysis::compare(comparisonRequest(rq), {&cancel, progress}));
  } catch (const match::Cancelled&) {
    out.cancelled = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace md::ui
