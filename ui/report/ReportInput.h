// What every export of a matched pair is made from: both takes, the take the
// alignment was made on, the comparison (analysis::compare), its findings
// (analysis::comparisonFindings), the settings and the coach's notes. The GUI
// builds it from its last match, `motiondiff-cli report` from the compare it
// runs; the exports read nothing else, so both write the same files.
#pragma once

#include "analysis/Comparison.h"
#include "analysis/Findings.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "segment/Segment.h"

#include <QDate>

#include <memory>
#include <string>
#include <vector>

namespace md::report {

using TakeRef = std::shared_ptr<const analysis::PreparedTake>;

struct ReportInput {
  TakeRef reference, target;  // as loaded (the novice as recorded)
  // The take the alignment was made on: target, or its mirrored copy.
  TakeRef compared;
  std::shared_ptr<const analysis::Comparison> comparison;
  std::shared_ptr<const analysis::Findings> findings;
  analysis::MatchSettings settings;   // the request's
  std::vector<std::string> notes;     // the coach's, one line each
  QDate date = QDate::currentDate();  // printed on every plot and page
};

// The half of a ReportInput a comparison does not carry: the compared take
// and the findings. Computed once per comparison (the GUI: on its worker).
struct ComparisonAnalysis {
  TakeRef compared;
  std::shared_ptr<const analysis::Findings> findings;
};
// Throws what analysis::comparisonFindings throws.
ComparisonAnalysis analyse(const TakeRef& reference, const TakeRef& target,
                           const analysis::Comparison& comparison,
                           const analysis::MatchSettings& settings,
                           const std::vector<Segment>& reference_segments);

// Throw std::invalid_argument when a part is missing: the takes and the
// comparison (what the differences and cost-matrix plots need), and with them
// the compared take and the findings (everything else).
void requireComparison(const ReportInput& in);
void requireComplete(const ReportInput& in);

}  // namespace md::report
