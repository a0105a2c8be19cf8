// Small random features for the local-cost tests: positions in +-1000 mm,
// speeds, accelerations and angles in their ranges, markers "M<k>", joints
// "J<k>".
#pragma once

#include "features/SegmentFeatures.h"

#include <random>
#include <string>

namespace md::features::test {

inline SegmentFeatures randomFeatures(int frames, int markers, int joints, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1000, 1000), pos(0, 1);
  SegmentFeatures s;
  s.frames = frames;
  s.markers = markers;
  s.joints = joints;
  s.rate_hz = 80;
  s.last = frames - 1;
  s.pos.resize(frames, 3 * markers);
  s.speed.resize(frames, markers);
  s.accel.resize(frames, markers);
  s.angle.resize(frames, joints);
  for (Eigen::Index i = 0; i < s.pos.size(); ++i) s.pos.data()[i] = u(g);
  for (Eigen::Index i = 0; i < s.speed.size(); ++i) s.speed.data()[i] = 3000 * pos(g);
  for (Eigen::Index i = 0; i < s.accel.size(); ++i) s.accel.data()[i] = 50000 * pos(g);
  for (Eigen::Index i = 0; i < s.angle.size(); ++i) s.angle.data()[i] = 180 * pos(g);
  for (int m = 0; m < markers; ++m)
    s.marker_names.push_back(std::string(1, 'M').append(std::to_string(m)));
  for (int j = 0; j < joints; ++j)
    s.joint_names.push_back(std::string(1, 'J').append(std::to_string(j)));
  return s;
}

}  // namespace md::features::test
