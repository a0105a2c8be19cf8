#include "view/ScenePlacement.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::ui::placement {

void Bounds::addPoint(const std::array<double, 3>& p) {
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min(lo[i], p[i]);
    hi[i] = std::max(hi[i], p[i]);
  }
}

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min(lo[i], b.lo[i]);
    hi[i] = std::max(hi[i], b.hi[i]);
  }
}

Vec3 toZUp(const Take& take, Eigen::Index frame, int marker) {
  const double* p = take.positions.data() + frame * take.positions.cols() + 3 * marker;
  switch (take.vertical) {
    case Axis::Y:
      return {p[0], -p[2], p[1]};
    case Axis::X:
      return {p[1], p[2], p[0]};
    case Axis::Z:
      break;
  }
  return {p[0], p[1], p[2]};
}

std::array<double, 3> arr(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

bool shown(const Take& take, Eigen::Index frame, int marker) {
  if (!take.valid(frame, marker)) return false;
  const double* p = take.positions.data() + frame * take.positions.cols() + 3 * marker;
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

int markersIn(const Take& take) {
  return static_cast<int>(std::min<Eigen::Index>(take.valid.cols(), take.positions.cols() / 3));
}

Bounds takeBounds(const Take& take) {
  // One pass over the contiguous rows in lab axes, then the axes turned to
  // z-up once: a 30-minute take (15 M points) in tens of milliseconds, where
  // a per-point toZUp took most of a second on the GUI thread.
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) {
    lo[c] = std::numeric_limits<double>::infinity();
    hi[c] = -std::numeric_limits<double>::infinity();
  }
  const int markers = markersIn(take);
  const Eigen::Index cols = take.positions.cols();
  const double* data = take.positions.data();
  for (Eigen::Index f = 0; f < take.positions.rows(); ++f) {
    const double* row = data + f * cols;
    for (int m = 0; m < markers; ++m) {
      const double* p = row + 3 * m;
      if (!take.valid(f, m) || !std::isfinite(p[0] + p[1] + p[2])) continue;
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], p[c]);
        hi[c] = std::max(hi[c], p[c]);
      }
    }
  }
  Bounds b;
  if (!(lo[0] <= hi[0])) return b;
  // toZUp per axis: scene axis i = sign * lab axis from[i].
  int from[3] = {0, 1, 2};
  double sign[3] = {1, 1, 1};
  if (take.vertical == Axis::Y) {
    from[1] = 2, from[2] = 1, sign[1] = -1;
  } else if (take.vertical == Axis::X) {
    from[0] = 1, from[1] = 2, from[2] = 0;
  }
  for (int i = 0; i < 3; ++i) {
    const double a = sign[i] * lo[from[i]], z = sign[i] * hi[from[i]];
    b.lo[i] = std::min(a, z);
    b.hi[i] = std::max(a, z);
  }
  return b;
}

Bounds transformed(const Bounds& b, const Placement& pl) {
  Bounds out;
  if (b.empty()) return out;
  for (int c = 0; c < 8; ++c)
    out.addPoint(arr(pl.apply(
        {(c & 1) ? b.hi[0] : b.lo[0], (c & 2) ? b.hi[1] : b.lo[1], (c & 4) ? b.hi[2] : b.lo[2]})));
  return out;
}

bool shareFloor(const Bounds& a, const Bounds& b) {
  if (a.empty() || b.empty()) return false;
  const double ox = std::min(a.hi[0], b.hi[0]) - std::max(a.lo[0], b.lo[0]);
  const double oy = std::min(a.hi[1], b.hi[1]) - std::max(a.lo[1], b.lo[1]);
  const double areaA = (a.hi[0] - a.lo[0]) * (a.hi[1] - a.lo[1]);
  const double areaB = (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]);
  const double small = std::max(1.0, std::min(areaA, areaB));
  return ox > 0 && oy > 0 && ox * oy > 0.5 * small;
}

std::optional<Vec3> startPoint(const Take& take) {
  const int markers = markersIn(take);
  for (Eigen::Index f = 0; f < take.positions.rows(); ++f) {
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (int m = 0; m < markers; ++m)
      if (shown(take, f, m)) {
        sum += toZUp(take, f, m);
        ++n;
      }
    if (n > 0) return Vec3(sum.x() / n, sum.y() / n, 0.0);
  }
  return std::nullopt;
}

SideBySidePlacement sideBySide(const Bounds& a, const Bounds& b, const Vec3& right, double gap_mm,
                               const std::optional<Vec3>& a_start,
                               const std::optional<Vec3>& b_start) {
  SideBySidePlacement out;
  if (a.empty() || b.empty()) return out;
  if (shareFloor(a, b)) {
    out.how = SideBySide::SteppedAside;
    out.offset = -gap_mm * right;
    return out;
  }
  // The horizontal gap between the two floor rectangles (0 where they overlap).
  const double gx = std::max({0.0, a.lo[0] - b.hi[0], b.lo[0] - a.hi[0]});
  const double gy = std::max({0.0, a.lo[1] - b.hi[1], b.lo[1] - a.hi[1]});
  const double dz = a.lo[2] - b.lo[2];
  constexpr double kFarApart_mm = 5000.0, kOtherFloor_mm = 300.0;
  if (std::hypot(gx, gy) <= kFarApart_mm && std::abs(dz) <= kOtherFloor_mm) return out;
  const Vec3 ca((a.lo[0] + a.hi[0]) / 2, (a.lo[1] + a.hi[1]) / 2, 0.0);
  const Vec3 cb((b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2, 0.0);
  out.how = SideBySide::BroughtBeside;
  out.apart_mm = (ca - cb).norm();
  out.floor_mm = dz;
  out.other_floor = std::abs(dz) > kOtherFloor_mm;
  // Where each starts, so a walk and a turn begin side by side.
  const Vec3 sa = a_start ? Vec3(a_start->x(), a_start->y(), 0.0) : ca;
  const Vec3 sb = b_start ? Vec3(b_start->x(), b_start->y(), 0.0) : cb;
  out.offset = sa - sb - gap_mm * right + Vec3(0, 0, dz);
  return out;
}

DancerGeometry dancerGeometry(const Take& take, const body::WaistPoints& waist, const Bounds& b) {
  DancerGeometry d;
  d.centre = b.empty() ? Vec3::Zero() : Vec3((b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2, 0.0);
  // The waist frame needs z-up data (as core's does) and its markers present.
  if (take.vertical != Axis::Z) return d;
  const auto used = waist.markers();
  if (used.empty()) return d;
  for (int m : used)
    if (m < 0 || m >= markersIn(take)) return d;
  const Eigen::Index frames = take.frameCount();
  // A sample of frames is plenty for means; T0 uses the first valid frame
  // exactly as core's toWaistFrame does, so Overlay shows core's p''.
  const Eigen::Index stride = std::max<Eigen::Index>(1, frames / 2000);
  Vec3 forward = Vec3::Zero(), g = Vec3::Zero();
  int n = 0;
  bool first = true;
  for (Eigen::Index f = 0; f < frames; ++f) {
    if (!first && f % stride != 0) continue;
    const auto pose = body::waistPose(take, waist, f);
    if (!pose) continue;
    if (first) {
      try {
        d.T0 = body::tiltCorrection(pose->R);
      } catch (const std::invalid_argument&) {
        return d;  // the waist lies on its side: no usable frame
      }
      first = false;
    }
    forward += Vec3(pose->R(0, 1), pose->R(1, 1), 0.0);
    g += pose->G;
    ++n;
  }
  if (n == 0) return d;
  d.waistOk = true;
  g /= n;
  d.centre = Vec3(g.x(), g.y(), 0.0);
  d.pelvisHeight = g.z();
  if (forward.norm() > 1e-9) d.heading = forward.normalized();
  return d;
}

Placement labPlacement(const DancerGeometry& g, bool mirrored, const Vec3& offset) {
  Placement pl;
  if (mirrored) {
    const Vec3 n = g.heading ? g.heading->cross(Vec3::UnitZ()) : Vec3::UnitX();
    pl.M = Mat3::Identity() - 2.0 * n * n.transpose();
    pl.t = 2.0 * n * n.dot(g.centre);
  }
  pl.t += offset;
  return pl;
}

Placement overlayPlacement(const body::WaistPose& pose, const Mat3& T0, bool mirrored,
                           double height) {
  Placement pl;
  pl.M = T0 * pose.R.transpose();
  pl.t = -pl.M * pose.G;
  if (mirrored) {
    pl.M.row(0) *= -1.0;
    pl.t.x() = -pl.t.x();
  }
  pl.t.z() += height;
  return pl;
}

}  // namespace md::ui::placement
