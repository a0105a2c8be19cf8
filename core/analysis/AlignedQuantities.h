// What differs along an alignment, point by point: for every marker the
// reference and the target share, the difference of waist-frame position (mm)
// and of speed (mm/s); for every joint angle they share, both angles and
// their difference (degrees). Each path point also carries the reference's
// normalised time (0-100 % of its motion), the axis findings, corridors and
// plots are drawn on. Computed from the same features the alignment used
// (waist levelling, gap bridging, body-size normalisation), so the numbers
// are those the criterion saw.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/PreparedTake.h"
#include "features/SegmentFeatures.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace md::analysis {

// One compared marker or joint: the reference's, and the target's column of
// the same name. With a mirrored pair that column holds the novice's other
// side (body/Mirror.h), which `novice_name` names.
struct ComparedItem {
  std::string name;          // reference clean marker name ("LELB") or joint name
  std::string expert_name;   // display name on the expert ("left elbow")
  std::string novice_name;   // display name of the novice's limb ("right elbow" when mirrored)
  int reference_index = -1;  // into the reference's features (markers or joints)
  int target_index = -1;     // into the target's features
  // Markers only: the take marker indices to highlight, the novice's in its
  // take as recorded (not the mirrored copy).
  int reference_marker = -1, novice_marker = -1;
};

struct AlignedQuantities {
  // Per path point p (P of them): stored-frame indices and the reference's
  // normalised time 100 * i / (N - 1) (0 for a one-frame motion).
  std::vector<int64_t> reference_frame, target_frame;
  std::vector<double> percent;
  int64_t reference_frames = 0, target_frames = 0;  // N, M: lengths of the aligned ranges
  double reference_rate_hz = 0.0, target_rate_hz = 0.0;
  bool mirrored = false;
  // Body-size normalisation factors applied to positions and speeds (1: none).
  double reference_scale = 1.0, target_scale = 1.0;

  std::vector<ComparedItem> markers, joints;

  // P x 3K: target minus reference position in the waist frame (x right,
  // y forward, z up of each dancer's pelvis), mm. NaN where either marker (or
  // a waist marker) is a gap in the cleaned take.
  Eigen::MatrixXd offset;
  Eigen::MatrixXd distance;  // P x K: |offset|, mm
  // P x K speeds |v| (mm/s, each in its own clock) and target minus reference.
  Eigen::MatrixXd reference_speed, target_speed, speed;
  // P x J angles (degrees, 180 = segments in line) and target minus reference:
  // negative = the novice's joint is more bent (more closed).
  Eigen::MatrixXd reference_angle, target_angle, angle;

  size_t points() const { return reference_frame.size(); }
  // Reference frame index i of path point p, relative to the aligned range.
  int64_t referenceIndex(size_t p) const { return reference_frame[p] - reference_frame.front(); }
};

// `target` is the take the alignment was made on: the novice's take, or its
// mirrored copy (analysis::mirroredCopy) when `mirrored`. `features` are the
// settings the alignment used (MatchSettings::features). Throws
// std::invalid_argument when the alignment's ranges or path do not fit the takes.
AlignedQuantities alignedQuantities(const PreparedTake& reference, const PreparedTake& target,
                                    const Alignment& alignment, bool mirrored,
                                    const features::FeatureOptions& features);

// Throws std::invalid_argument naming the take when an aligned range is not
// inside its take, or when the path is empty or leaves the ranges.
void requireFits(const PreparedTake& reference, const PreparedTake& target,
                 const Alignment& alignment);

// Per reference frame i (0..N-1): the mean of perPoint's rows over the path
// points of that frame, non-finite values skipped (NaN when none is finite).
// perPoint is P x C; the result N x C. The path must cover every i (a DTW
// path does).
Eigen::MatrixXd meanPerReferenceFrame(const match::WarpingPath& path, int64_t N,
                                      const Eigen::MatrixXd& perPoint);

}  // namespace md::analysis
