// How a finding is said: the direction words of each quantity and joint, and
// the one-line statement. Words follow what a coach says: a smaller angle at
// the elbow is "more bent", at the shoulder (arm against trunk) "arm less
// raised", at the ankle (shank against foot) "foot more flexed".
#pragma once

#include "analysis/Findings.h"

#include <string>

namespace md::analysis {

// The direction word of an angle difference at `joint` (its name: the last
// word picks the vocabulary); `difference` = novice minus expert, degrees.
std::string angleDirection(const std::string& joint, double difference);

// The statement of a finding whose numbers and direction are filled in;
// `in` gives the context (mirrored pair, durations for the tempo).
std::string findingText(const Finding& f, const Findings& in);

// "% of the motion" and seconds as the statements print them ("35 %", "41.20 s").
std::string formatPercent(double percent);
std::string formatSeconds(double s);

}  // namespace md::analysis
