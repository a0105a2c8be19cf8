// Where a take changes from one motion to the next, from its self-similarity
// (Foote's novelty): frames within a figure resemble each other more than
// frames of the figures on either side of a boundary, so a checkerboard kernel
// slid along the diagonal of the frame-to-frame distance matrix peaks there.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace md::segment {

using FrameVectors = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// novelty(i) = (mean distance across i - mean distance within either side)
// over the 2*halfWidth frames around i, with a Gaussian taper (sigma =
// halfWidth / 2); distances are Euclidean between rows of x. Only the band
// |a - b| <= 2 * halfWidth of the distance matrix is computed: O(n * halfWidth^2).
Eigen::VectorXd noveltyCurve(const FrameVectors& x, int halfWidth);

// Local maxima of x above `threshold`, strongest first kept, none closer than
// minDistance to a stronger one; returned in time order.
std::vector<int64_t> peaks(const Eigen::VectorXd& x, int64_t minDistance, double threshold);

}  // namespace md::segment
