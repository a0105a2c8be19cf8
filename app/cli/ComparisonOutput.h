// What `compare` (and `project`) print about an analysis::Comparison: the
// ranking, the chosen pair, the mirroring and why, the cost and the markers
// that differ most, as text and as JSON. The summary line is core's
// (analysis::summaryLine), so the GUI prints the same one.
#pragma once

#include "analysis/Comparison.h"
#include "io/Json.h"

#include <cstddef>
#include <string>

namespace md::cli {

// "%.*f" with `digits` decimals; "C-10 3032..3178" (label, frames).
std::string fixed(double v, int digits);
std::string rangeText(const Segment& s);

json::Value segmentJson(const std::string& file, const Segment& s, double rate_hz);
json::Value comparisonJson(const analysis::Comparison& c, const analysis::ComparisonRequest& rq,
                           std::size_t top);
// `ranked`: how many ranking rows to list (all when larger).
std::string comparisonText(const analysis::Comparison& c, const analysis::ComparisonRequest& rq,
                           std::size_t top, std::size_t ranked = 10);
// Landmarks one take has and the other lacks (Comparison::left_out), as
// notes on stderr: "note: A.c3d: 5 markers left out (not in B.c3d): ...".
void reportLeftOut(const analysis::Comparison& c);

// "distance to the expert's marker in the waist frame, mm" and, for a
// mirrored pair, the rule "the novice's left is compared with the expert's right".
std::string differenceHeading(const analysis::Comparison& c);

}  // namespace md::cli
