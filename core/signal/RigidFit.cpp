#include "signal/RigidFit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace md::signal {

std::optional<RigidTransform> fitRigid(std::span<const Eigen::Vector3d> from,
                                       std::span<const Eigen::Vector3d> to) {
  const size_t n = from.size();
  if (n < 3 || to.size() != n) return std::nullopt;
  Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    cf += from[i];
    ct += to[i];
  }
  cf /= static_cast<double>(n);
  ct /= static_cast<double>(n);
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero(), cross = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d f = from[i] - cf;
    spread += f * f.transpose();
    cross += f * (to[i] - ct).transpose();
  }
  // Collinear (or coincident) points: the middle principal spread vanishes.
  const Eigen::Vector3d ev =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread, Eigen::EigenvaluesOnly)
          .eigenvalues();  // ascending
  if (!(ev[1] > 1e-10 * ev[2]) || !(ev[2] > 0.0)) return std::nullopt;

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  Eigen::Vector3d s(1.0, 1.0, (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  RigidTransform t;
  t.rotation = v * s.asDiagonal() * u.transpose();
  t.translation = ct - t.rotation * cf;
  return t;
}

}  // namespace md::signal
