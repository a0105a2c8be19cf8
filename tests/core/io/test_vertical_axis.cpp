// Vertical axis: screen-axis parsing, detection heuristics, and the y-up ->
// z-up rotation being a proper rotation (never an axis swap).
#include "io/VerticalAxis.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

using md::Axis;
using md::Take;

namespace {

// A standing figure: head 1700 mm up the given axis, feet at 0, 300 mm wide.
Take figure(Axis up, bool named, int64_t frames = 50) {
  Take t;
  const char* labels[] = {"S:LFHD", "S:RFHD", "S:LTOE", "S:RTOE", "S:LWRA"};
  for (const char* l : labels) {
    t.labels.push_back(named ? l : "p");
    t.names.push_back(md::cleanMarkerName(t.labels.back()));
  }
  t.resize(frames, 5);
  const double height[] = {1700, 1700, 0, 0, 900};
  const double side[] = {-80, 80, -150, 150, -300};
  for (int64_t f = 0; f < frames; ++f)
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

// Fed in uneven blocks (as summarizeC3d streams a file), the cues decide as
// detectVerticalAxis does on the whole take, by either rule.
TEST(io_VerticalAxis, CuesInBlocksDecideAsTheWholeTake) {
  auto inBlocks = [](const Take& t, std::string* why) {
    md::io::VerticalAxisCues cues(t, t.frameCount());
    for (int64_t f0 = 0, n = 1; f0 < t.frameCount(); f0 += n, n = n % 7 + 3) {
      n = std::min<int64_t>(n, t.frameCount() - f0);
      cues.addFrames(f0, n, t.positions.row(f0).data(), t.valid.row(f0).data());
    }
    return cues.decide(why);
  };
  for (bool named : {true, false})
    for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
      Take t = figure(a, named);
      t.valid(7, 0) = t.valid(8, 2) = false;
      std::string whole, blocks;
      EXPECT_EQ(md::io::detectVerticalAxis(t, &whole), a);
      EXPECT_EQ(inBlocks(t, &blocks), a);
      EXPECT_EQ(blocks, whole);
    }
  // 1000 frames: the point-cloud rule samples every 5th frame. Those stand
  // along X, all others along Z: sampling any other frames would say Z.
  Take t = figure(Axis::X, false, 1000);
  const Take z = figure(Axis::Z, false, 1000);
  for (int64_t f = 0; f < t.frameCount(); ++f)
    if (f % 5 != 0) t.positions.row(f) = z.positions.row(f);
  std::string why;
  EXPECT_EQ(md::io::detectVerticalAxis(t, &why), Axis::X);
  EXPECT_EQ(inBlocks(t, &why), Axis::X);
  EXPECT_NE(why.find("extent"), std::string::npos);
}

// A reader may feed the blocks without a sampled frame as the head and foot
// markers' columns alone (addMarker): the same sums, so the same decision.
// Here the head is seen only in such blocks; without them the head/foot rule
// could not decide.
TEST(io_VerticalAxis, CuesFromMarkerColumnsDecideAsTheWholeTake) {
  Take t = figure(Axis::Y, true, 1000);  // every 5th frame sampled
  for (int64_t f = 0; f < t.frameCount(); ++f)
    if (f % 5 != 2 && f % 5 != 3)
      for (int m : {0, 1}) {
        t.valid(f, m) = false;
        t.positions.block<1, 3>(f, 3 * m).setConstant(NAN);
      }
  std::string whole, mixed;
  ASSERT_EQ(md::io::detectVerticalAxis(t, &whole), Axis::Y);
  ASSERT_NE(whole.find("head"), std::string::npos);
  md::io::VerticalAxisCues cues(t, t.frameCount());
  ASSERT_EQ(cues.traced(), (std::vector<int>{0, 1, 2, 3}));
  int columns = 0;
  for (int64_t f0 = 0; f0 < t.frameCount(); f0 += 2) {
    if (cues.samples(f0, 2)) {
      cues.addFrames(f0, 2, t.positions.row(f0).data(), t.valid.row(f0).data());
      continue;
    }
    ++columns;
    for (int m : cues.traced()) {
      const double xyz[6] = {t.positions(f0, 3 * m),         t.positions(f0, 3 * m + 1),
                             t.positions(f0, 3 * m + 2),     t.positions(f0 + 1, 3 * m),
                             t.positions(f0 + 1, 3 * m + 1), t.positions(f0 + 1, 3 * m + 2)};
      const bool ok[2] = {t.valid(f0, m), t.valid(f0 + 1, m)};
      cues.addMarker(m, 2, xyz, ok);
    }
  }
  EXPECT_GT(columns, 100);
  EXPECT_EQ(cues.decide(&mixed), Axis::Y);
  EXPECT_EQ(mixed, whole);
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
