// What differs, said plainly: from an aligned expert/novice pair, the
// statements a coach tells a dancer ("Left elbow: 21° more bent than the
// expert from 35 % to 60 % of the motion", "Reaches 50 % of the motion 140 ms
// late"), only where the difference matters, ranked, each with its frames,
// times and the numbers behind it. One call for the GUI and the CLI.
//
// A difference matters where it leaves the expert's corridor
// (analysis/ExpertCorridor.h) by more than a margin, when the expert's
// repeats are given; otherwise where it exceeds a fixed threshold. Rules,
// defaults and their reasons: docs/findings.md.
#pragma once

#include "analysis/AlignedQuantities.h"
#include "analysis/Alignment.h"
#include "analysis/ExpertCorridor.h"
#include "analysis/MatchSettings.h"
#include "analysis/PreparedTake.h"
#include "analysis/Timing.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace md::analysis {

enum class Quantity { Position, Speed, Angle, Timing, Tempo };
// "position", "speed", "angle", "timing", "tempo".
const char* quantityName(Quantity q);

// One limit per quantity.
struct QuantityLimits {
  double position_mm = 0.0;    // waist-frame distance
  double speed_mm_s = 0.0;     // speed difference
  double angle_deg = 0.0;      // joint-angle difference
  double timing_ms = 0.0;      // lag on the expert's clock
  double tempo_percent = 0.0;  // overall duration difference
  double of(Quantity q) const;
};

struct FindingsOptions {
  // One expert performance: a difference counts where it exceeds these.
  QuantityLimits threshold{100.0, 500.0, 10.0, 100.0, 10.0};
  // Expert repeats given: where it leaves the corridor by more than these.
  QuantityLimits corridor_margin{50.0, 250.0, 5.0, 50.0, 5.0};
  double corridor_sd = 1.0;  // corridor = mean +- corridor_sd x SD (widened to every performance)
  double min_duration_s = 0.20;  // shorter stretches are not findings
  double merge_gap_s = 0.10;     // stretches of one sign this close are one finding
  bool positions = true, speeds = true, angles = true, timing = true;  // quantities judged
  // Of position or speed findings on markers of one rigid group (one body
  // part) that overlap in time, only the strongest is kept.
  bool one_per_body_part = true;
};

// Throws std::invalid_argument naming the option when one is not a positive
// finite number (corridor_sd and merge_gap_s may be 0).
void validate(const FindingsOptions& options);

struct Finding {
  Quantity quantity = Quantity::Angle;
  int item = -1;            // into AlignedQuantities::markers or ::joints; -1 for timing and tempo
  std::string name;         // the reference's marker or joint name; empty for timing and tempo
  std::string expert_name;  // display names of the two limbs compared (differ when mirrored)
  std::string novice_name;
  std::string direction;  // "more bent", "lower", "faster", "late", "slower", ...
  std::string unit;       // "mm", "mm/s", "deg", "ms", "%"
  // Mean over the span's significant points: the distance for positions;
  // target minus reference otherwise (timing: positive = late; tempo:
  // positive = slower).
  double value = 0.0;
  double peak = 0.0;          // the largest difference in the span (with its sign)
  double peak_percent = 0.0;  // where it is, % of the motion
  // The span, inclusive: path points, stored frames, times (stored frame /
  // rate) and the reference's normalised time.
  size_t first_point = 0, last_point = 0;
  int64_t reference_first = 0, reference_last = 0, target_first = 0, target_last = 0;
  double reference_start_s = 0.0, reference_end_s = 0.0, target_start_s = 0.0, target_end_s = 0.0;
  double start_percent = 0.0, end_percent = 0.0;
  // Ranking key: the mean, over the significant points of the span, of how
  // far the difference lies beyond the expert (corridor or zero) in units of
  // the margin it had to exceed there (so >= 1).
  double severity = 0.0;
  bool against_corridor = false;  // some point judged against the expert corridor (else thresholds)
  std::string text;               // the plain-language statement
};

struct Findings {
  std::string reference_name, target_name, motion;  // take names and the motion's label
  bool mirrored = false;
  bool size_normalised = false;
  FindingsOptions options;
  AlignedQuantities quantities;
  Timing timing;
  std::optional<ExpertCorridor> corridor;  // when repeats were given
  std::vector<std::string> notes;          // how the pair was compared, for every report
  std::vector<Finding> findings;           // ranked: largest severity first
};

// `target` is the take the alignment was made on (the novice's take, or its
// mirrored copy when `mirrored`); `settings` those of the alignment;
// `repeats` the expert's repeats aligned to the same reference motion
// (alignRepeats()), or none. Throws std::invalid_argument for inconsistent
// inputs or options.
Findings computeFindings(const PreparedTake& reference, const PreparedTake& target,
                         const Alignment& alignment, bool mirrored, const MatchSettings& settings,
                         const std::vector<Alignment>& repeats = {},
                         const FindingsOptions& options = {});

}  // namespace md::analysis
