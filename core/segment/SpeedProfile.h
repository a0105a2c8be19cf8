// Whole-body speed in the waist frame, per frame: how fast the limbs move
// relative to the pelvis, whatever the dancer's travel across the floor. A
// dance figure ends where the body is about to change what it does, which is
// where this speed passes through a minimum.
#pragma once

#include "features/SegmentFeatures.h"

#include <Eigen/Core>

#include <cstdint>

namespace md::segment {

// Mean over the feature markers of |v| (mm/s), one value per frame of f.
Eigen::VectorXd wholeBodySpeed(const features::SegmentFeatures& f);

// Centred moving average over `window` samples (odd; shrinks at the ends).
Eigen::VectorXd movingAverage(const Eigen::VectorXd& x, int window);

// Index of the smallest x in [at - radius, at + radius] (clipped to x), the
// one closest to `at` among equals.
int64_t lowestNear(const Eigen::VectorXd& x, int64_t at, int64_t radius);

}  // namespace md::segment
