#include "body/WaistFrame.h"

#include "body/TakeFrame.h"
#include "io/detail/HugePages.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace md::body {

namespace {

bool validAt(const Take& take, const BodyPoint& p, int64_t f) { return p.valid(take, f); }

}  // namespace

std::optional<WaistPose> waistPose(const Take& take, const WaistPoints& w, int64_t f) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), aux = x, G = x;
  switch (w.kind) {
    case WaistKind::Cloud:
      return takeFramePose(take, w, f);
    case WaistKind::Four: {
      for (const auto* p : {&w.right_front, &w.left_front, &w.right_back, &w.left_back})
        if (!validAt(take, *p, f)) return std::nullopt;
      const Eigen::Vector3d rf = w.right_front.at(take.positions, f),
                            lf = w.left_front.at(take.positions, f),
                            rb = w.right_back.at(take.positions, f),
                            lb = w.left_back.at(take.positions, f);
      x = rb - lb;
      aux = lf - lb;
      G = 0.25 * (rf + lf + rb + lb);
      break;
    }
    case WaistKind::Sacral: {
      for (const auto* p : {&w.right_front, &w.left_front, &w.right_back})
        if (!validAt(take, *p, f)) return std::nullopt;
      const Eigen::Vector3d rf = w.right_front.at(take.positions, f),
                            lf = w.left_front.at(take.positions, f),
                            s = w.right_back.at(take.positions, f);
      x = rf - lf;
      aux = lf - s;
      G = 0.25 * (rf + lf + 2.0 * s);
      break;
    }
    case WaistKind::Hips: {
      for (const auto* p : {&w.left_hip, &w.right_hip, &w.root, &w.up})
        if (!validAt(take, *p, f)) return std::nullopt;
      const Eigen::Vector3d l = w.left_hip.at(take.positions, f),
                            r = w.right_hip.at(take.positions, f),
                            root = w.root.at(take.positions, f), up = w.up.at(take.positions, f);
      x = r - l;
      aux = (up - root).cross(x);  // forward: up x right
      G = root;
      break;
    }
  }
  const Eigen::Vector3d z = x.cross(aux);
  const double xn = x.norm(), zn = z.norm();
  // Coincident or collinear points give no frame; the tolerance is relative.
  if (!(xn > 1e-9) || !(zn > 1e-9 * xn * aux.norm()) || !std::isfinite(zn)) return std::nullopt;
  WaistPose pose;
  pose.R.col(0) = x / xn;
  pose.R.col(2) = z / zn;
  pose.R.col(1) = pose.R.col(2).cross(pose.R.col(0));
  pose.G = G;
  return pose;
}

Eigen::Matrix3d tiltCorrection(const Eigen::Matrix3d& A, const Eigen::Vector3d& up) {
  const Eigen::Vector3d ez = up.normalized();
  // With up = +z this is (nx_x, nx_y, 0) normalised, as method.md writes it.
  Eigen::Vector3d ex = A.col(0) - A.col(0).dot(ez) * ez;
  const double n = ex.norm();
  if (!(n > 1e-9))
    throw std::invalid_argument("waist x axis is vertical at the reference frame: cannot level");
  ex /= n;
  Eigen::Matrix3d B;
  B.col(0) = ex;
  B.col(1) = ez.cross(ex);
  B.col(2) = ez;
  // Decision (method.md): B^T A, the tilt expressed in waist coordinates, free of heading.
  return B.transpose() * A;
}

int64_t firstValidWaistFrame(const Take& take, const BodyModel& model, int64_t first,
                             int64_t last) {
  first = std::max<int64_t>(first, 0);
  last = std::min<int64_t>(last, take.frameCount() - 1);
  for (int64_t f = first; f <= last; ++f)
    if (waistPose(take, model.waist, f)) return f;
  return -1;
}

WaistCoordinates toWaistFrame(const Take& take, const BodyModel& model, int64_t first, int64_t last,
                              const WaistOptions& options) {
  if (first < 0 || last < first || last >= take.frameCount())
    throw std::out_of_range("frame range [" + std::to_string(first) + ", " + std::to_string(last) +
                            "] is outside take '" + take.name + "' (" +
                            std::to_string(take.frameCount()) + " frames)");
  WaistCoordinates wc;
  wc.first = first;
  wc.last = last;
  const int64_t ref = options.reference_frame >= 0 ? options.reference_frame
                                                   : firstValidWaistFrame(take, model, first, last);
  if (ref < 0)
    throw std::runtime_error("take '" + take.name + "': no frame in [" + std::to_string(first) +
                             ", " + std::to_string(last) + "] has all waist markers");
  if (ref >= take.frameCount())
    throw std::out_of_range("reference frame " + std::to_string(ref) + " is outside the take");
  auto refPose = waistPose(take, model.waist, ref);
  if (!refPose)
    throw std::runtime_error("take '" + take.name +
                             "': the waist is not valid at reference frame " + std::to_string(ref));
  wc.reference_frame = ref;
  wc.T0 = options.level ? tiltCorrection(refPose->R, options.up) : Eigen::Matrix3d::Identity();

  const Eigen::Index n = last - first + 1;
  const int M = take.markerCount();
  io::detail::resizeForWrite(wc.pos, n, 3 * M);
  wc.pos.setConstant(std::numeric_limits<double>::quiet_NaN());
  wc.waist_valid.setConstant(n, false);
  for (Eigen::Index k = 0; k < n; ++k) {
    auto pose = waistPose(take, model.waist, first + k);
    if (!pose) continue;
    wc.waist_valid(k) = true;
    const Eigen::Matrix3d Q = wc.T0 * pose->R.transpose();
    // A row-major frame row x0 y0 z0 x1 ... is a column-major 3 x M matrix.
    Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> src(
        take.positions.data() + (first + k) * take.positions.cols(), 3, M);
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic>> dst(wc.pos.data() + k * wc.pos.cols(), 3,
                                                             M);
    dst.noalias() = Q * (src.colwise() - pose->G);
    for (int m = 0; m < M; ++m)
      if (!take.valid(first + k, m))
        dst.col(m).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return wc;
}

}  // namespace md::body
