#include "body/TakeFrame.h"

#include "body/Label.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::body {

namespace {

Eigen::Vector3d at(const Take& t, int m, int64_t f) {
  return t.positions.row(f).segment<3>(3 * m).transpose();
}

}  // namespace

WaistPoints takeFrame(const Take& take, const std::vector<int>& markers) {
  WaistPoints w;
  w.kind = WaistKind::Cloud;
  w.cloud = markers;
  const auto n = static_cast<Eigen::Index>(markers.size());
  // The reference posture: the first frame tracking the most markers.
  int64_t ref = -1;
  int best = 0;
  for (int64_t f = 0; f < take.frameCount(); ++f) {
    int c = 0;
    for (int m : markers) c += take.valid(f, m);
    if (c > best) best = c, ref = f;
    if (best == n) break;
  }
  if (ref < 0)
    throw std::runtime_error("take '" + take.name + "': none of its " +
                             std::to_string(markers.size()) + " markers is ever tracked");

  Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  for (int m : markers)
    if (take.valid(ref, m)) c0 += at(take, m, ref);
  c0 /= best;
  double sxx = 0, syy = 0, sxy = 0;
  Eigen::Vector3d left = Eigen::Vector3d::Zero(), right = left;
  int nl = 0, nr = 0;
  for (int m : markers) {
    if (!take.valid(ref, m)) continue;
    const Eigen::Vector3d d = at(take, m, ref) - c0;
    sxx += d.x() * d.x();
    syy += d.y() * d.y();
    sxy += d.x() * d.y();
    const Side s = labelSide(take.names[static_cast<size_t>(m)]);
    if (s == Side::Left) left += d, ++nl;
    if (s == Side::Right) right += d, ++nr;
  }
  // Major axis of the 2 x 2 covariance (0 when the cloud has no horizontal spread).
  const double phi = (sxx + syy) > 1e-12 ? 0.5 * std::atan2(2.0 * sxy, sxx - syy) : 0.0;
  Eigen::Vector3d ex(std::cos(phi), std::sin(phi), 0.0);
  const Eigen::Vector3d lr =
      nl && nr ? Eigen::Vector3d(right / nr - left / nl) : Eigen::Vector3d::Zero();
  const double side = Eigen::Vector2d(lr.x(), lr.y()).norm() > 1e-9 ? lr.dot(ex)
                      : std::abs(ex.x()) > 1e-12                    ? ex.x()
                                                                    : ex.y();
  if (side < 0) ex = -ex;
  Eigen::Matrix3d R0;
  R0.col(0) = ex;
  R0.col(2) = Eigen::Vector3d::UnitZ();
  R0.col(1) = R0.col(2).cross(R0.col(0));

  w.cloud_template.setConstant(n, 3, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index k = 0; k < n; ++k)
    if (take.valid(ref, markers[static_cast<size_t>(k)]))
      w.cloud_template.row(k) =
          (R0.transpose() * (at(take, markers[static_cast<size_t>(k)], ref) - c0)).transpose();
  return w;
}

std::optional<WaistPose> takeFramePose(const Take& take, const WaistPoints& w, int64_t f) {
  const auto n = static_cast<Eigen::Index>(w.cloud.size());
  if (n == 0 || w.cloud_template.rows() != n) return std::nullopt;
  Eigen::Vector3d mf = Eigen::Vector3d::Zero(), mt = mf;
  int s = 0, usable = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(w.cloud_template(k, 0))) continue;
    ++usable;
    const int m = w.cloud[static_cast<size_t>(k)];
    if (m < 0 || m >= take.markerCount() || !take.valid(f, m)) continue;
    mf += at(take, m, f);
    mt += w.cloud_template.row(k).transpose();
    ++s;
  }
  if (s == 0) return std::nullopt;
  mf /= s;
  mt /= s;
  WaistPose pose;
  pose.R.setIdentity();
  if (usable >= 2) {
    if (s < 2) return std::nullopt;
    double cs = 0, cc = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const int m = w.cloud[static_cast<size_t>(k)];
      if (!std::isfinite(w.cloud_template(k, 0)) || m >= take.markerCount() || !take.valid(f, m))
        continue;
      const Eigen::Vector3d a = w.cloud_template.row(k).transpose() - mt, b = at(take, m, f) - mf;
      cs += a.x() * b.y() - a.y() * b.x();
      cc += a.x() * b.x() + a.y() * b.y();
    }
    if (!(cs * cs + cc * cc > 1e-18) || !std::isfinite(cs + cc)) return std::nullopt;
    const double th = std::atan2(cs, cc);
    pose.R << std::cos(th), -std::sin(th), 0, std::sin(th), std::cos(th), 0, 0, 0, 1;
  }
  pose.G = mf - pose.R * mt;
  return pose;
}

}  // namespace md::body
