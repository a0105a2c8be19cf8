#include "features/SegmentFeatures.h"

#include "body/BodySize.h"
#include "io/detail/HugePages.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace md::features {

namespace {

// Linear bridging of one marker's NaN samples (all three coordinates are gaps
// together); returns the number filled.
int bridgeMarker(Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>,
                            0, Eigen::OuterStride<>>
                     p) {
  const Eigen::Index n = p.rows();
  auto ok = [&](Eigen::Index f) {
    return std::isfinite(p(f, 0)) && std::isfinite(p(f, 1)) && std::isfinite(p(f, 2));
  };
  Eigen::Index prev = -1;
  int filled = 0;
  for (Eigen::Index f = 0; f < n; ++f) {
    if (!ok(f)) continue;
    if (prev < 0) {
      for (Eigen::Index g = 0; g < f; ++g) p.row(g) = p.row(f);  // hold the first sample
      filled += static_cast<int>(f);
    } else if (f > prev + 1) {
      for (Eigen::Index g = prev + 1; g < f; ++g) {
        const double t = static_cast<double>(g - prev) / static_cast<double>(f - prev);
        p.row(g) = (1.0 - t) * p.row(prev) + t * p.row(f);
      }
      filled += static_cast<int>(f - prev - 1);
    }
    prev = f;
  }
  if (prev >= 0)
    for (Eigen::Index g = prev + 1; g < n; ++g) p.row(g) = p.row(prev), ++filled;
  return prev >= 0 ? filled : 0;
}

}  // namespace

double jointAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = a - b, v = c - b;
  return std::atan2(u.cross(v).norm(), u.dot(v)) * (180.0 / std::numbers::pi);
}

int SegmentFeatures::markerIndex(const std::string& name) const {
  for (size_t k = 0; k < marker_names.size(); ++k)
    if (marker_names[k] == name) return static_cast<int>(k);
  return -1;
}

int SegmentFeatures::jointIndex(const std::string& name) const {
  for (size_t k = 0; k < joint_names.size(); ++k)
    if (joint_names[k] == name) return static_cast<int>(k);
  return -1;
}

SegmentFeatures computeFeatures(const Take& take, const body::BodyModel& model, int64_t first,
                                int64_t last, const FeatureOptions& options) {
  if (!(take.rate_hz > 0)) throw std::runtime_error("take '" + take.name + "' has no frame rate");
  body::WaistCoordinates wc = body::toWaistFrame(take, model, first, last, options.waist);

  SegmentFeatures s;
  s.frames = static_cast<int>(last - first + 1);
  s.markers = static_cast<int>(model.markers.size());
  s.joints = static_cast<int>(model.joints.size());
  s.rate_hz = take.rate_hz;
  s.first = first;
  s.last = last;
  s.reference_frame = wc.reference_frame;
  s.take_markers = model.markers;
  // Named by landmark (docs/body.md): takes recorded with different marker sets
  // then pair the same landmark, whatever each lab calls it.
  for (size_t i = 0; i < model.markers.size(); ++i) {
    const auto k = static_cast<size_t>(model.markers[i]);
    s.marker_names.push_back(i < model.landmarks.size() ? model.landmarks[i]
                             : k < take.names.size()    ? take.names[k]
                                                        : std::to_string(k));
  }
  for (const auto& j : model.joints) s.joint_names.push_back(j.name);

  if (options.normalise_size) {
    const double measure =
        options.body_size_mm > 0 ? options.body_size_mm : body::bodySize(take, model);
    const double standard =
        options.standard_size_mm > 0 ? options.standard_size_mm : model.standard_size_mm;
    s.scale = body::sizeScale(measure, standard);
    wc.pos *= s.scale;
  }

  // Bridging on the take-wide block so virtual joint points see bridged markers too.
  if (options.bridge_gaps) {
    std::vector<int> used = model.markers;
    for (const auto& j : model.joints)
      for (const auto* p : {&j.a, &j.b, &j.c})
        for (const auto& t : p->terms) used.push_back(t.first);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (int m : used) s.bridged += bridgeMarker(wc.pos.middleCols(3 * m, 3));
  }

  const Eigen::Index N = s.frames, M = s.markers;
  // Angles first (their virtual points read any take marker), then the
  // waist coordinates of all markers are given up before the derivatives are
  // allocated: a whole 30-minute take's features then peak at about two
  // N x 3M blocks, not three (tests/ui/test_long_take).
  io::detail::resizeForWrite(s.angle, N, s.joints);
  for (int j = 0; j < s.joints; ++j) {
    const auto& J = model.joints[static_cast<size_t>(j)];
    for (Eigen::Index f = 0; f < N; ++f)
      s.angle(f, j) = jointAngleDeg(J.a.at(wc.pos, f), J.b.at(wc.pos, f), J.c.at(wc.pos, f));
  }
  bool allInOrder = 3 * M == wc.pos.cols();
  for (Eigen::Index k = 0; k < M && allInOrder; ++k) allInOrder = model.markers[k] == k;
  if (allInOrder) {
    s.pos = std::move(wc.pos);  // the same columns: no copy
  } else {
    io::detail::resizeForWrite(s.pos, N, 3 * M);
    for (Eigen::Index k = 0; k < M; ++k)
      s.pos.middleCols<3>(3 * k) = wc.pos.middleCols<3>(3 * model.markers[k]);
  }
  wc.pos.resize(0, 0);

  // Derivatives of the waist-frame positions (method.md baseline).
  const double r = take.rate_hz;
  io::detail::resizeForWrite(s.speed, N, M);
  io::detail::resizeForWrite(s.accel, N, M);
  s.speed.setZero();
  s.accel.setZero();
  for (Eigen::Index k = 0; k < M; ++k) {
    auto p = s.pos.middleCols<3>(3 * k);
    if (N >= 2) {
      s.speed(0, k) = (p.row(1) - p.row(0)).norm() * r;
      s.speed(N - 1, k) = (p.row(N - 1) - p.row(N - 2)).norm() * r;
    }
    if (N >= 3) {
      for (Eigen::Index f = 1; f + 1 < N; ++f) {
        s.speed(f, k) = (p.row(f + 1) - p.row(f - 1)).norm() * (0.5 * r);
        s.accel(f, k) = (p.row(f + 1) - 2.0 * p.row(f) + p.row(f - 1)).norm() * (r * r);
      }
      s.accel(0, k) = s.accel(1, k);
      s.accel(N - 1, k) = s.accel(N - 2, k);
    } else if (N >= 1 && !p.allFinite()) {
      s.speed.col(k).setConstant(std::numeric_limits<double>::quiet_NaN());
      s.accel.col(k).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }

  return s;
}

}  // namespace md::features
