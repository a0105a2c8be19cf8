// How exports name what they show: the takes, the motion, the criterion and
// the date, in the words every plot, video frame and report page uses.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/PreparedTake.h"
#include "report/ReportInput.h"

#include <QString>

#include <vector>

namespace md::report {

// The take's file name ("15.c3d"), or its name when made in memory.
QString takeLabel(const analysis::PreparedTake& take);
// "C-10 (frames 3032–3178)", or "the whole takes".
QString motionText(const analysis::Comparison& c);
// "distance, 8 markers" (the criterion's word and its attention markers).
QString criterionText(const analysis::Comparison& c);
// "expert 15.c3d vs novice ll_qq_02_2.c3d (mirrored) · motion C-10 (frames
// 3032–3178) · criterion distance, 8 markers": the second line of every title.
QString pairLine(const ReportInput& in);
// "Made 2026-12-17 with MotionDiff 0.1.0".
QString dateLine(const ReportInput& in);

// Play time along the path on the expert's clock (s) per path point: the
// reference frame's time, spread evenly over the points where the reference
// holds still, so the time never doubles back (as the GUI's cursor plays it).
std::vector<double> pathTimes(const analysis::Alignment& a, double reference_rate_hz);

}  // namespace md::report
