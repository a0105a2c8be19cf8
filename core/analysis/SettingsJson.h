// MatchSettings as JSON, for project files (and any tool that saves a match's
// settings). Every key is optional when reading: a missing one keeps
// MatchSettings{}'s default, so files written before a setting existed still
// load and mean what they meant.
#pragma once

#include "analysis/MatchSettings.h"
#include "io/Json.h"

namespace md::analysis {

// Every plain setting (the cancel flag and other runtime hooks are not saved).
json::Value settingsToJson(const MatchSettings& settings);

// Throws std::invalid_argument naming the key ("settings.criterion.criterion")
// and the problem: a wrong type, a value out of range, an unknown criterion,
// step pattern or mirror mode (naming it and the valid ones).
MatchSettings settingsFromJson(const json::Value& value);

}  // namespace md::analysis
