// One check of MatchSettings for every way settings come in (CLI options,
// the GUI, project files). A message names the setting by its key in project
// files ("criterion.markers") and in words, never by a CLI flag, so the same
// mistake reads the same wherever it was made.
#pragma once

#include "analysis/MatchSettings.h"

#include <stdexcept>
#include <string>

namespace md::analysis {

class SettingError : public std::invalid_argument {
 public:
  SettingError(std::string key, const std::string& problem)
      : std::invalid_argument(key + ": " + problem), key_(std::move(key)), problem_(problem) {}
  const std::string& key() const { return key_; }          // "criterion.markers"
  const std::string& problem() const { return problem_; }  // "... must be at least 1, not 0"

 private:
  std::string key_, problem_;
};

// Throws SettingError for the first setting out of its range.
void validate(const MatchSettings& settings);

}  // namespace md::analysis
