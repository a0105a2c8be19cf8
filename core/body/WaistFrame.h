// The waist moving frame of method.md, with both of its **Decisions**:
//   x(i) = X_rb - X_lb, z(i) = (X_rb - X_lb) x (X_lf - X_lb) (up), ny = nz x nx,
//   R(i) = [nx ny nz], G(i) = centroid of the four, p' = R^T (p - G);
//   levelling T0 = B^T A at a reference posture frame 0, A = R(0),
//   B = [ex ey ez], ex = horizontal part of nx(0) normalised, ez = lab z, ey = ez x ex;
//   p'' = T0 p'.
// So x points to the dancer's right, y forward, z up, origin in the pelvis, and
// the heading and position of the dancer in the lab drop out.
// Other waist kinds (WaistKind) fill the same roles:
//   Sacral: x = X_rf - X_lf, z = x × (X_lf - X_s), G = (X_rf + X_lf + 2 X_s) / 4
//           (the sacral marker stands for both back markers; x from the front pair
//           because the back pair would be one point);
//   Hips:   x = hip_R - hip_L, z = x × ((up - root) × x), G = root;
//   Cloud:  no pelvis, a level frame made from the take's markers (TakeFrame.h).
// Takes must be z-up (io::rotateYUpToZUp) before levelling.
#pragma once

#include "body/BodyModel.h"
#include "io/Take.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>

namespace md::body {

struct WaistPose {
  Eigen::Matrix3d R;  // columns nx, ny, nz in lab coordinates
  Eigen::Vector3d G;  // origin in the lab
};

// The frame at stored frame f; nullopt when a waist marker is a gap there or the
// points are degenerate (coincident or collinear).
std::optional<WaistPose> waistPose(const Take& take, const WaistPoints& w, int64_t f);

// T0 = B^T A for A = R(0) (method.md, second transform), with ez = `up` (the
// lab's vertical, +z unless the whole lab was rotated) and ex the part of nx(0)
// perpendicular to it. Throws std::invalid_argument if nx(0) is vertical.
Eigen::Matrix3d tiltCorrection(const Eigen::Matrix3d& A,
                               const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// First frame of [first, last] (inclusive) with a valid waist; -1 when none.
int64_t firstValidWaistFrame(const Take& take, const BodyModel& model, int64_t first, int64_t last);

struct WaistOptions {
  // Stored-frame index (0-based) of the reference posture used for levelling;
  // -1: the first frame of the range with a valid waist.
  int64_t reference_frame = -1;
  bool level = true;  // false: T0 = I (the first transform only)
  // The lab's up direction used for levelling. Always +z for MotionDiff takes
  // (io rotates y-up files); exposed so a take rotated as a whole, lab vertical
  // included, can be levelled consistently (p'' then does not change).
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

// Waist-frame coordinates p'' of every marker of the take over stored frames
// [first, last] (inclusive).
struct WaistCoordinates {
  int64_t first = 0, last = -1;
  int64_t reference_frame = -1;  // the frame T0 was taken at
  Eigen::Matrix3d T0 = Eigen::Matrix3d::Identity();
  Positions pos;  // (last - first + 1) x 3 * take markers; NaN at gaps and invalid waist
  Eigen::Array<bool, Eigen::Dynamic, 1> waist_valid;  // per frame of the range
};

// Throws std::runtime_error when no frame of the range has a valid waist (or
// the chosen reference frame has none), std::out_of_range for a bad range.
WaistCoordinates toWaistFrame(const Take& take, const BodyModel& model, int64_t first, int64_t last,
                              const WaistOptions& options = {});

}  // namespace md::body
