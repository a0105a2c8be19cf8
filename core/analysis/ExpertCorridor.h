// The expert's own variability: when the reference take holds the same figure
// more than once (repeated segment labels), each repeat is aligned to the
// reference motion with align(), and for every quantity of AlignedQuantities
// (and the timing lag) the spread of the expert's performances along the
// reference's time forms a corridor. A novice's difference then counts only
// where it leaves the corridor (analysis/Findings.h).
//
// All values are differences from the reference motion, which is itself one
// of the performances (difference 0). At each reference frame, over the
// performances with a value there: mean, sample SD, and the corridor
//   lo = min(mean - k SD, smallest value), hi = max(mean + k SD, largest value),
// k = sd_factor (1: mean +- SD). Widening to the extremes keeps every expert
// performance inside, the reference included: a take compared with itself
// or with one of the expert's repeats is never outside.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/PreparedTake.h"
#include "features/SegmentFeatures.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace md::analysis {

struct CorridorBand {
  double mean = 0.0, sd = 0.0, lo = 0.0, hi = 0.0;
  int count = 0;  // finite values used
};

// The band over `values` (non-finite ones skipped). With fewer than two
// finite values there is no spread: mean/sd/lo/hi are NaN.
CorridorBand corridorBand(const std::vector<double>& values, double sd_factor);

// Per reference frame (rows) and column: the bands' fields as matrices.
struct CorridorSeries {
  Eigen::MatrixXd mean, sd, lo, hi;  // N x C; NaN where fewer than two performances have a value
};

struct ExpertCorridor {
  int performances = 0;          // the reference motion and its repeats
  std::vector<Segment> repeats;  // the repeats' frames in the reference take
  double sd_factor = 1.0;
  // Columns follow the reference take's features: marker k of
  // BodyModel::markers, joint k of BodyModel::joints.
  std::vector<std::string> marker_names, joint_names;
  CorridorSeries offset;  // N x 3K, mm: waist-frame position minus the reference's, per axis
  CorridorSeries speed;   // N x K, mm/s
  CorridorSeries angle;   // N x J, degrees
  CorridorSeries lag;     // N x 1, ms (analysis/Timing.h)
  CorridorBand tempo;     // tempo ratio minus 1, in %
  // The expert's absolute joint angles over the performances (N x J,
  // degrees), for plotting the corridor around the curves.
  Eigen::MatrixXd angle_mean_deg, angle_sd_deg;
};

// The other segments of `reference` with motion's label (the motion itself,
// matched by its frames, left out), in file order.
std::vector<Segment> repeatsOf(const PreparedTake& reference, const Segment& motion);
// The same among `segments` (the take's segments as the coach has them now).
std::vector<Segment> repeatsOf(const std::vector<Segment>& segments, const Segment& motion);

// Each repeat aligned to `motion` with align() (reference = motion, target =
// the repeat, both in the reference take, never mirrored); per-marker costs
// are not computed.
std::vector<Alignment> alignRepeats(const PreparedTake& reference, const Segment& motion,
                                    const MatchSettings& settings);
// The repeats found among `segments` instead of reference.segments.
std::vector<Alignment> alignRepeats(const PreparedTake& reference, const Segment& motion,
                                    const std::vector<Segment>& segments,
                                    const MatchSettings& settings);

// The corridor from alignments made as alignRepeats() makes them. Throws
// std::invalid_argument when `repeats` is empty or their reference ranges
// differ.
ExpertCorridor expertCorridor(const PreparedTake& reference, const std::vector<Alignment>& repeats,
                              const features::FeatureOptions& features, double sd_factor = 1.0);

}  // namespace md::analysis
