#include "report/ReportInput.h"

#include "analysis/ComparisonFindings.h"

#include <stdexcept>

namespace md::report {

ComparisonAnalysis analyse(const TakeRef& reference, const TakeRef& target,
                           const analysis::Comparison& c, const analysis::MatchSettings& settings,
                           const std::vector<Segment>& reference_segments) {
  if (!reference || !target) throw std::invalid_argument("findings: two takes are needed");
  ComparisonAnalysis out;
  out.compared =
      c.mirrored ? std::make_shared<const analysis::PreparedTake>(analysis::mirroredCopy(*target))
                 : target;
  out.findings = std::make_shared<const analysis::Findings>(
      analysis::comparisonFindings(*reference, *out.compared, c, settings, reference_segments));
  return out;
}

void requireComparison(const ReportInput& in) {
  if (!in.reference || !in.target || !in.comparison)
    throw std::invalid_argument("there is nothing to export: match the takes first");
}

void requireComplete(const ReportInput& in) {
  requireComparison(in);
  if (!in.compared || !in.findings)
    throw std::invalid_argument("the findings of this match could not be made");
}

}  // namespace md::report
