// Per-segment features on waist-frame quantities: what every criterion
// compares. Computed once per segment (reference or target) from a take the
// caller has already cleaned (gap filling, low-pass filtering).
#pragma once

#include "body/BodyModel.h"
#include "body/WaistFrame.h"
#include "io/Take.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace md::features {

struct FeatureOptions {
  // Levelling posture: reference_frame -1 = the first frame of the segment with
  // a valid waist (as the baseline); a stored-frame index to choose another.
  body::WaistOptions waist;
  // Linear bridging of residual gaps (marker gaps or invalid waist) inside the
  // segment before differentiation, holding the nearest sample at the ends,
  // so costs stay finite. A marker with no sample in the segment stays NaN.
  bool bridge_gaps = true;
  // Body-size normalisation (body/BodySize.h): scale p'' by standard / measure.
  bool normalise_size = false;
  double standard_size_mm = 0.0;  // 0: the marker set's standard_size_mm
  double body_size_mm = 0.0;      // 0: measured on the whole take
};

struct SegmentFeatures {
  int frames = 0;   // N = last - first + 1
  int markers = 0;  // M: the marker set's markers present in the take (BodyModel::markers)
  int joints = 0;   // J: BodyModel::joints
  double rate_hz = 0.0;
  int64_t first = 0, last = -1;  // stored-frame range, 0-based, inclusive
  int64_t reference_frame = -1;  // where T0 was levelled
  double scale = 1.0;            // size normalisation factor applied (1: none)
  int bridged = 0;               // marker samples filled by bridging

  // N x 3M waist coordinates p'' (mm, scaled), row f: x0 y0 z0 x1 y1 z1 ...
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> pos;
  Eigen::MatrixXd speed;  // N x M, |v| in mm/s: central differences, one-sided at the ends
  Eigen::MatrixXd accel;  // N x M, |a| in mm/s^2: 3-point second difference (ends: neighbour)
  Eigen::MatrixXd angle;  // N x J, degrees, in [0, 180]

  std::vector<int> take_markers;          // take marker index of each feature marker
  std::vector<std::string> marker_names;  // landmarks (BodyModel::landmarks; else Take::names)
  std::vector<std::string> joint_names;

  int markerIndex(const std::string& name) const;  // -1 if absent
  int jointIndex(const std::string& name) const;   // -1 if absent
};

// Features over stored frames [first, last] (0-based, inclusive). Throws
// std::out_of_range for a bad range, std::runtime_error when the take has no
// rate or no frame of the segment has a valid waist.
SegmentFeatures computeFeatures(const Take& take, const body::BodyModel& model, int64_t first,
                                int64_t last, const FeatureOptions& options = {});

// The angle in degrees at b between b->a and b->c (atan2 form: exact near 0 and 180).
double jointAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace md::features
