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
    auto r = std::make_shared<MatchResult>();
    static_cast<analysis::Comparison&>(*r) =
        analysis::compare(comparisonRequest(rq), {&cancel, progress});
    if (cancel.load()) throw match::Cancelled();
    r->reference = rq.reference;
    r->target = rq.target;
    r->settings = rq.settings;
    r->compared = rq.target;
    // The findings, once per result: the comparison stands without them.
    try {
      const report::ComparisonAnalysis a =
          report::analyse(rq.reference, rq.target, *r, rq.settings, rq.referenceSegments);
      r->compared = a.compared;
      r->findings = a.findings;
    } catch (const std::exception& e) {
      r->findings_error = e.what();
    }
    out.result = std::move(r);
  } catch (const match::Cancelled&) {
    out.cancelled = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

report::ReportInput reportInput(const std::shared_ptr<const MatchResult>& result) {
  report::ReportInput in;
  if (!result) return in;
  in.reference = result->reference;
  in.target = result->target;
  in.compared = result->compared;
  in.comparison = result;
  in.findings = result->findings;
  in.settings = result->settings;
  return in;
}

}  // namespace md::ui
