// One reference against many targets, in parallel on all cores: every
// target's DTW cost (full ranking) or only the k best (exact pruning).
#pragma once

#include "match/CostSource.h"
#include "match/DtwOptions.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace md::match {

struct RankingOptions {
  DtwOptions dtw;        // step pattern, band; dtw.cancel stops the whole ranking
  unsigned threads = 0;  // 0 = std::thread::hardware_concurrency()
  // 0 = full ranking (every target's cost is computed and reported).
  // k > 0 = only the k best: DTWs are abandoned early once they provably
  // cannot beat the current k-th best; the result is identical to the first
  // k entries of the full ranking.
  std::size_t top_k = 0;
  // Called after each finished target with (done, total), from the worker
  // threads but never concurrently.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct RankedTarget {
  std::size_t target = 0;  // index into the targets vector
  double cost = 0;         // normalised DTW cost (inf when no path exists)
};

struct RankingResult {
  std::vector<RankedTarget> ranked;  // ascending cost, ties by target index
  std::size_t abandoned = 0;         // DTWs stopped early (top_k only)
  bool cancelled = false;            // dtw.cancel was raised; ranked is partial
};

// Each target is the local-cost source between the reference (rows) and that
// target (columns).
RankingResult rankTargets(const std::vector<CostView>& targets, const RankingOptions& opts = {});

}  // namespace md::match
