// Vertical axis: screen-axis parsing, detection heuristics, and the y-up ->
// z-up rotation being a proper rotation (never an axis swap).
#include "io/VerticalAxis.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>

using md::Axis;
using md::Take;

namespace {

// A standing figure: head 1700 mm up the given axis, feet at 0, 300 mm wide.
Take figure(Axis up, bool named) {
  Take t;
  const char* labels[] = {"S:LFHD", "S:RFHD", "S:LTOE", "S:RTOE", "S:LWRA"};
  for (const char* l : labels) {
    t.labels.push_back(named ? l : "p");
    t.names.push_back(md::cleanMarkerName(t.labels.back()));
  }
  t.resize(50, 5);
  const double height[] = {1700, 1700, 0, 0, 900};
  const double side[] = {-80, 80, -150, 150, -300};
  for (int64_t f = 0; f < 50; ++f)
    for (int m = 0; m < 5; ++m) {
      Eigen::Vector3d p(0, 0, 0);
      const int u = static_cast<int>(up);
      p[u] = height[m];
      p[(u + 1) % 3] = side[m];
      p[(u + 2) % 3] = 10.0 * f;  // walking
      t.positions.block<1, 3>(f, 3 * m) = p.transpose();
      t.valid(f, m) = true;
    }
  return t;
}

}  // namespace

TEST(io_VerticalAxis, ParsesScreenAxes) {
  EXPECT_EQ(md::io::parseScreenAxis("+Z"), Axis::Z);
  EXPECT_EQ(md::io::parseScreenAxis("-Y"), Axis::Y);
  EXPECT_EQ(md::io::parseScreenAxis(" x "), Axis::X);
  EXPECT_FALSE(md::io::parseScreenAxis("up"));
  EXPECT_FALSE(md::io::parseScreenAxis(""));
}

TEST(io_VerticalAxis, DetectsHeadAboveFeet) {
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    std::string why;
    EXPECT_EQ(md::io::detectVerticalAxis(figure(a, true), &why), a);
    EXPECT_NE(why.find("head"), std::string::npos);
  }
}

TEST(io_VerticalAxis, DetectsFromPointCloudWithoutNames) {
  std::string why;
  EXPECT_EQ(md::io::detectVerticalAxis(figure(Axis::Y, false), &why), Axis::Y);
  EXPECT_NE(why.find("extent"), std::string::npos);
}

TEST(io_VerticalAxis, EmptyTakeDefaultsToZ) {
  Take t;
  EXPECT_EQ(md::io::detectVerticalAxis(t), Axis::Z);
}

TEST(io_VerticalAxis, RotationIsProperAndMapsUpToZ) {
  Take t = figure(Axis::Y, true);
  t.vertical = Axis::Y;
  // A right-handed triad stored as three markers of frame 0, plus a gap.
  t.positions.block<1, 9>(0, 0) << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  t.valid(1, 4) = false;
  t.positions.block<1, 3>(1, 12).setConstant(NAN);
  const Take before = t;
  md::io::rotateYUpToZUp(t);
  EXPECT_EQ(t.vertical, Axis::Z);
  const Eigen::Vector3d ex = t.positions.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d ey = t.positions.block<1, 3>(0, 3).transpose();
  const Eigen::Vector3d ez = t.positions.block<1, 3>(0, 6).transpose();
  EXPECT_TRUE(ey.isApprox(Eigen::Vector3d(0, 0, 1)));  // old up is new up
  EXPECT_TRUE(ex.cross(ey).isApprox(ez));              // handedness kept: det = +1
  // Distances between markers are unchanged (a rigid motion).
  for (int64_t f = 2; f < t.frameCount(); ++f)
    EXPECT_NEAR((t.positions.block<1, 3>(f, 0) - t.positions.block<1, 3>(f, 6)).norm(),
                (before.positions.block<1, 3>(f, 0) - before.positions.block<1, 3>(f, 6)).norm(),
                1e-9);
  EXPECT_TRUE(std::isnan(t.positions(1, 12)));
  EXPECT_EQ(md::io::detectVerticalAxis(t), Axis::Z);
  md::io::rotateYUpToZUp(t);  // no-op when already z-up
  EXPECT_TRUE(ey.isApprox(t.positions.block<1, 3>(0, 3).transpose()));
}
