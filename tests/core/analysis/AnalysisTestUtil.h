// Shared helpers of the analysis tests (header only, one executable).
#pragma once

#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "features/Criterion.h"

#include "TestData.h"

#include <map>
#include <string>

namespace md::test {

// MatchSettings{} with another criterion and attention size.
inline analysis::MatchSettings settingsWith(features::Criterion c, int n) {
  analysis::MatchSettings s;
  s.criterion.criterion = c;
  s.criterion.markers = n;
  return s;
}

// A demo take ("15" or "ll_qq_02_2") with its segments, prepared with the
// default settings once per process.
inline const analysis::PreparedTake& demoTake(const std::string& stem) {
  static std::map<std::string, analysis::PreparedTake> cache;
  auto it = cache.find(stem);
  if (it == cache.end()) {
    const auto dir = sourceDir() / "resources/demo";
    it = cache
             .emplace(stem, analysis::loadPreparedTake(dir / (stem + ".c3d"), dir / (stem + ".csv"),
                                                       analysis::MatchSettings{}))
             .first;
  }
  return it->second;
}

}  // namespace md::test
