// The options every matching command shares (criterion, markers, cleaning,
// DTW, mirroring), parsed into MatchSettings whose defaults are the program's.
#pragma once

#include "Args.h"

#include "analysis/Identification.h"
#include "analysis/MatchSettings.h"
#include "features/Criterion.h"

#include <string>
#include <vector>

namespace md::cli {

// The name of a mirror mode (analysis/SettingNames.h).
std::string mirrorName(analysis::MatchSettings::Mirror m);
// "distance=1,velocity=0.5" for the combined criterion's terms, and back.
// Throws ArgError naming --weights for an unknown criterion, a missing or
// negative weight, a repeated criterion or no positive weight.
std::vector<features::CombinedTerm> parseWeights(const std::string& text);
std::string weightsText(const std::vector<features::CombinedTerm>& terms);

// Option names (without "--") that take a value, and flags.
std::vector<std::string> matchValuedOptions();
std::vector<std::string> matchFlagOptions();
// Usage lines for the shared options.
std::string matchOptionsUsage();

// --bvh-unit, which every command that reads takes accepts: its usage lines
// and the read options it gives (ValueError for a unit that is none).
std::string bvhUnitUsage();
io::ReadOptions readOptions(const Args& args);

// The options on top of MatchSettings{}, checked by analysis::validate (its
// message names the setting; a bad value is a ValueError listing valid ones).
analysis::MatchSettings matchSettings(const Args& args);
analysis::SegmentFilter segmentFilter(const Args& args);

// Takes given as `--NAME FILE [--NAME-segments CSV]`, repeatable; a take given
// without a segment file uses its sibling (segment::siblingSegmentFile).
struct TakeArg {
  std::string file;
  std::string segments;  // empty: none
};
std::vector<TakeArg> takeArgs(const Args& args, const std::string& name);
// A take file given alone: its sibling segment file, if any.
TakeArg takeArg(const std::string& file);

// Prints progress to stderr as a percentage when stderr is a terminal.
analysis::RunControl terminalProgress(const std::string& what);

}  // namespace md::cli
