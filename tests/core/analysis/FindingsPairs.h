// Constructed expert/novice pairs for the findings tests: the bundled demo
// take of performer B (resources/demo/15.c3d, ChoreoNet, Cha-cha, 80 Hz) as
// the expert, and copies of it with one known change: a joint bent by a known
// angle over known frames, a known delay, a uniform change of tempo.
#pragma once

#include "analysis/Alignment.h"
#include "analysis/PreparedTake.h"
#include "features/SegmentFeatures.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestData.h"

namespace md::test {

// Distance criterion: the criterion a coach reads most directly; the
// constructed changes are visible to every criterion.
inline analysis::MatchSettings findingsSettings() {
  analysis::MatchSettings s;
  s.criterion.criterion = features::Criterion::Distance;
  s.criterion.markers = 8;
  return s;
}

// Performer B's take with its segments, prepared once per test program.
inline const analysis::PreparedTake& demoExpert() {
  static const analysis::PreparedTake t =
      analysis::loadPreparedTake(demoFile("15.c3d"), demoFile("15.csv"), findingsSettings());
  return t;
}

// The n-th (1-based) segment labelled `label`.
inline Segment segmentOf(const analysis::PreparedTake& t, const std::string& label, int n = 1) {
  for (const auto& s : t.segments)
    if (s.label == label && --n == 0) return s;
  throw std::runtime_error("no segment " + label);
}

inline int markerOf(const Take& t, const std::string& name) {
  const int m = t.find(name);
  if (m < 0) throw std::runtime_error("no marker " + name);
  return m;
}

inline Eigen::Vector3d at(const Take& t, int m, int64_t f) {
  return t.positions.row(f).segment<3>(3 * m).transpose();
}

// A copy whose elbow on `side` ("L" or "R") is bent by `degrees(f)` more
// (negative: opened) on stored frames [first, last]: the forearm and hand
// markers turn rigidly about the elbow marker in the plane of shoulder, elbow
// and wrist centre, so the elbow angle changes by exactly that and no other
// angle of the set changes.
template <class Degrees>
analysis::PreparedTake bentElbow(const analysis::PreparedTake& p, const std::string& side,
                                 int64_t first, int64_t last, Degrees degrees) {
  analysis::PreparedTake out = p;
  Take& t = out.take;
  const int sho = markerOf(t, side + "SHO"), elb = markerOf(t, side + "ELB");
  const int wra = markerOf(t, side + "WRA"), wrb = markerOf(t, side + "WRB");
  const std::vector<int> moved = {markerOf(t, side + "FRM"), wra, wrb, markerOf(t, side + "FIN")};
  for (int64_t f = first; f <= last; ++f) {
    const Eigen::Vector3d s = at(t, sho, f), e = at(t, elb, f);
    const Eigen::Vector3d w = 0.5 * (at(t, wra, f) + at(t, wrb, f));
    const Eigen::Vector3d n = (s - e).cross(w - e).normalized();
    // A positive turn about n takes (s - e) towards (w - e); the wrist turns
    // the other way, towards the shoulder.
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(-degrees(f) * std::numbers::pi / 180.0, n).toRotationMatrix();
    for (int m : moved)
      t.positions.row(f).segment<3>(3 * m) = (e + R * (at(t, m, f) - e)).transpose();
  }
  return out;
}

inline analysis::PreparedTake bentElbow(const analysis::PreparedTake& p, const std::string& side,
                                        int64_t first, int64_t last, double degrees) {
  return bentElbow(p, side, first, last, [degrees](int64_t) { return degrees; });
}

// Linear interpolation of the whole take at fractional stored frame x.
inline Eigen::RowVectorXd sampleAt(const Take& t, double x) {
  const auto f = static_cast<int64_t>(std::floor(x));
  const double u = x - static_cast<double>(f);
  if (u == 0.0) return t.positions.row(f);
  return (1.0 - u) * t.positions.row(f) + u * t.positions.row(f + 1);
}

// A copy in which, inside `motion`, stored frame start + j shows the expert at
// start + j - d(j) with d a smooth bump 0 -> delay -> 0 over [a, a + L)
// frames of the motion (d = delay * sin^2(pi (j - a) / L)): the novice falls
// behind by up to `delayFrames` at j = a + L / 2 and catches up again, in the
// same total time. Negative delays run ahead. Monotone while |delay| < L / pi.
inline analysis::PreparedTake delayedCopy(const analysis::PreparedTake& p, const Segment& motion,
                                          int64_t a, int64_t L, double delayFrames) {
  if (std::abs(delayFrames) * std::numbers::pi >= static_cast<double>(L))
    throw std::invalid_argument("the bump would fold time back");
  analysis::PreparedTake out = p;
  for (int64_t j = a; j < a + L && j < motion.length(); ++j) {
    const double s =
        std::sin(std::numbers::pi * static_cast<double>(j - a) / static_cast<double>(L));
    const double x = static_cast<double>(motion.start + j) - delayFrames * s * s;
    out.take.positions.row(motion.start + j) = sampleAt(p.take, x);
  }
  return out;
}

// The motion danced uniformly slower by `factor` (> 1: longer), as a new take
// of that motion alone (the take's other frames are left out).
inline analysis::PreparedTake stretchedMotion(const analysis::PreparedTake& p,
                                              const Segment& motion, double factor) {
  analysis::PreparedTake out = p;
  const auto n =
      static_cast<int64_t>(std::llround(static_cast<double>(motion.length() - 1) * factor)) + 1;
  out.take.resize(n, p.take.markerCount());
  out.take.labels = p.take.labels;
  out.take.names = p.take.names;
  for (int64_t j = 0; j < n; ++j) {
    const double x = static_cast<double>(motion.start) +
                     static_cast<double>(j) * static_cast<double>(motion.length() - 1) /
                         static_cast<double>(n - 1);
    out.take.positions.row(j) = sampleAt(p.take, std::min(x, static_cast<double>(motion.end)));
    for (int m = 0; m < p.take.markerCount(); ++m)
      out.take.valid(j, m) = out.take.positions.row(j).segment<3>(3 * m).allFinite();
  }
  out.segments = {Segment{motion.label, 0, n - 1, {}}};
  return out;
}

}  // namespace md::test
