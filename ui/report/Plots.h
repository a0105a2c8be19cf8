// The plots of a matched pair, as LinePlots (report/LinePlot.h) titled with
// the takes, the motion and the criterion, with axes in units a coach reads:
// the differences over aligned time, the joint-angle curves of both dancers
// with the expert corridor, and one plot per finding. The x axis of all of
// them is the expert's clock along the path (seconds of the reference take),
// the axis of the GUI's cursor.
#pragma once

#include "analysis/Findings.h"
#include "report/LinePlot.h"
#include "report/ReportInput.h"

#include <optional>
#include <vector>

namespace md::report {

// The default markers of the differences plot: the `n` that differ most on
// average (analysis::rankMarkers, as the GUI's list).
std::vector<int> defaultDifferenceMarkers(const analysis::Comparison& c, int n = 5);

// Each marker's distance from the expert's (Differences indices: the
// novice's markers as displayed), and with `mean` the mean of all markers.
LinePlot differencesPlot(const ReportInput& in, const std::vector<int>& markers, bool mean = true);

// Joint `joint` (into findings->quantities.joints): both dancers' angles, the
// expert corridor (or the threshold around the expert without repeats)
// shaded, and the spans of the angle findings of that joint.
LinePlot anglePlot(const ReportInput& in, int joint);
// The joints a report plots: those of the angle findings, by rank, then the
// joint that differs most on average; at most `n`.
std::vector<int> reportedJoints(const ReportInput& in, int n);
// A joint's title: "left elbow", or "novice's right elbow vs expert's left elbow".
QString jointTitle(const analysis::ComparedItem& joint, bool mirrored);

// The plot of one finding (titled by its statement, its span shaded):
// positions the marker's distance, speeds both speeds, angles both angles,
// timing the lag; nullopt for the tempo (one number).
std::optional<LinePlot> findingPlot(const ReportInput& in, const analysis::Finding& f);

}  // namespace md::report
