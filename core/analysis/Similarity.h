// A similarity a coach can read, next to the raw DTW cost: where the novice's
// cost lies between the expert repeating the figure and the expert dancing a
// different figure, both measured on the expert's own take with the same
// settings (so it needs no labels of the novice and no fixed scale).
//
//   repeat = median cost of the reference motion against the expert's other
//            performances of it (segments with the same label); 0 when there
//            are none (a motion against itself costs 0);
//   other  = median cost of the reference motion against the expert's other
//            figures (segments with another label);
//   similarity = 100 % x (other - cost) / (other - repeat), clamped to 0..100.
// 100 %: as close as the expert to himself; 0 %: as far as another figure.
// Bands: >= 75 % "very close", >= 40 % "close", else "different".
// Not available (std::nullopt) for whole takes, or when the expert's take has
// no other figure to calibrate against.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "segment/Segment.h"

#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace md::analysis {

struct SimilarityScale {
  double repeat = 0;  // median cost of the expert's repeats (0: none, the motion itself)
  double other = 0;   // median cost of the expert's other figures
  int repeats = 0, others = 0;
};

struct Similarity {
  double percent = 0;  // 0..100
  std::string band;    // "very close", "close" or "different"
  SimilarityScale scale;
};

// The scale of `motion` from the reference take's segments (normalised DTW
// costs of align() under `settings`); nullopt without another figure.
std::optional<SimilarityScale> similarityScale(const PreparedTake& reference, const Segment& motion,
                                               const std::vector<Segment>& reference_segments,
                                               const MatchSettings& settings,
                                               const std::atomic<bool>* cancel = nullptr);

Similarity similarityOf(double cost, const SimilarityScale& scale);
std::string similarityBand(double percent);

}  // namespace md::analysis
