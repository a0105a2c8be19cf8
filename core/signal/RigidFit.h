// Least-squares rigid motion between two sets of corresponding points (Kabsch):
// how a rigid marker group moved between a frame where it was fully seen and a
// frame where one of its markers is missing.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>

namespace md::signal {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

// The proper rotation R and translation t minimising sum |R from[i] + t - to[i]|^2
// (SVD of the cross-covariance, reflection removed). Needs at least three points that are
// not (nearly) collinear in `from`, since a rotation about their line would be unknown;
// returns nullopt otherwise or when the sizes differ.
std::optional<RigidTransform> fitRigid(std::span<const Eigen::Vector3d> from,
                                       std::span<const Eigen::Vector3d> to);

}  // namespace md::signal
