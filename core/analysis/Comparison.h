// The one comparison of an expert's motion with a novice's take: what the
// GUI's Match, `motiondiff-cli compare`, `align` and `project` all call, so
// they cannot give different answers for the same input.
//
// Given the two prepared takes, a reference motion (or none: the whole takes),
// the target's motions as they are now (or none: the motion is searched for),
// and MatchSettings, it ranks the candidates, decides mirroring by the
// settings, aligns the winner and computes what the coach looks at: the
// per-marker differences in the waist frame and the reduced cost matrix.
//
// Mirroring (MatchSettings::mirror, mirror_choice):
//   Off / On: the target as recorded / reflected, for every candidate.
//   Either, per segment: each candidate in whichever version costs less.
//   Either, per take pair (the default, as identify() decides it): once for
//     the pair of takes, from all reference motions against all target
//     motions (MirrorDecision.h); a take against itself is never reflected.
//     When either side has no motions to decide from (whole takes, a search,
//     no reference segments), the pair is decided by the motion compared.
//
// The whole-take band is MatchSettings::whole_take_band_percent, applied here
// and nowhere else.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/CostMatrix.h"
#include "analysis/Differences.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "analysis/Similarity.h"
#include "segment/Segment.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace md::analysis {

struct ComparisonRequest {
  const PreparedTake* reference = nullptr;
  const PreparedTake* target = nullptr;
  // The expert's motion; nullopt: the whole takes are aligned.
  std::optional<Segment> reference_motion;
  // A target motion the coach picked: only it is aligned (mirroring still
  // decided by the settings, so it keeps the version the ranking gave it).
  std::optional<Segment> target_motion;
  // The takes' motions as the coach has them now (edits included). An empty
  // target list with a reference motion: the motion is searched for.
  std::vector<Segment> reference_segments, target_segments;
  MatchSettings settings;
  std::size_t search_count = 5;  // places listed when searching
  int cost_matrix_side = 512;    // cells per axis of the reduced cost matrix (0: none)
};

// Fills the segment lists from the prepared takes (what the CLI has).
ComparisonRequest requestFor(const PreparedTake& reference, const PreparedTake& target,
                             const MatchSettings& settings,
                             std::optional<Segment> reference_motion = std::nullopt);

enum class ComparisonMode {
  Ranked,      // the reference motion against every target motion
  Picked,      // against the one the coach picked
  Searched,    // searched for in an unsegmented target
  WholeTakes,  // the whole takes
};

struct RankedCandidate {
  Segment segment;
  double cost = 0.0;  // what the ranking is ordered by (Comparison::cost_name)
  bool mirrored = false;
};

struct MirrorDecisionInfo {
  bool reflected = false;
  // "take pair", "motion" (decided by the compared motion alone), "setting"
  // (off/on), "same take".
  std::string decided_by;
  // Take pair: the median best-match cost as recorded and reflected, and how
  // many reference motions it came from.
  double median_recorded = 0, median_reflected = 0;
  std::size_t motions = 0;
};

struct Comparison {
  ComparisonMode mode = ComparisonMode::Ranked;
  bool wholeTakes() const { return mode == ComparisonMode::WholeTakes; }
  bool searched() const { return mode == ComparisonMode::Searched; }
  Alignment alignment;    // the winner; path in segment frames
  bool mirrored = false;  // the winner's target was reflected left<->right
  MirrorDecisionInfo mirror;
  // The winner's cost as ranked: the normalised DTW cost, or for a searched
  // target the search cost (subsequence DTW normalised by the reference length).
  double cost = 0.0;
  std::string cost_name = "cost";        // "cost" or "search cost"
  std::vector<RankedCandidate> ranking;  // ascending cost
  // How close the winner is, read against the expert's own take
  // (Similarity.h, from the alignment's normalised DTW cost); nullopt when it
  // cannot be said (whole takes, no other figure in the expert's take).
  std::optional<Similarity> similarity;
  Differences differences;        // per path point, per displayed target marker
  ReducedCostMatrix cost_matrix;  // empty when it could not be computed
  double reference_rate_hz = 0.0;
  double whole_take_band_percent = 0.0;  // the band used (whole takes)
  // Takes with different marker sets are compared on the landmarks both have
  // (body/CommonLandmarks.h): one line per take and reason for what was left
  // out; empty when they share their markers.
  std::vector<std::string> left_out;
  // Criterion auto: the criterion, n and mirroring used and why (AutoCriterion.h).
  std::string choice;
  // The criterion options the alignment used (auto resolved): what later steps
  // on this result (the findings' expert corridor) align with.
  features::CriterionOptions criterion;
  double elapsed_ms = 0.0;
};

struct CompareControl {
  const std::atomic<bool>* cancel = nullptr;
  // Called on the calling thread: steps done of total.
  std::function<void(int done, int total)> progress;
};

// Throws std::invalid_argument for a missing take, a take without a body
// model, a range outside its take, or no candidate; std::runtime_error when
// nothing could be aligned; match::Cancelled when control.cancel is raised.
Comparison compare(const ComparisonRequest& request, const CompareControl& control = {});

// The markers that differ most: the top `n` of rankMarkers(differences).
std::vector<MarkerDifference> topDifferences(const Comparison& c, std::size_t n);

// One line that the GUI (--screenshot mode) and `compare` both print:
// "matched C-10 3032..3178 with C-10 2364..2520 (mirrored), cost 412.35,
// similarity 64 % (close)" (the novice reflected).
std::string summaryLine(const Comparison& c);

}  // namespace md::analysis
