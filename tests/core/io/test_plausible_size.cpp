// io::implausibleSizeWarning: a take not the size of a person in the unit it
// was read in is said to be, naming its size and unit; a person is not,
// standing, lying down or beside a partner.
#include "io/PlausibleSize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

// `markers` markers in a line from the origin to `extent` (mm), three frames.
md::Take line(int markers, const Eigen::Vector3d& extent, const std::string& format = "c3d",
              md::Axis vertical = md::Axis::Z) {
  md::Take t;
  t.format = format;
  t.original_unit = format == "bvh" ? "cm" : "mm";
  t.vertical = vertical;
  for (int m = 0; m < markers; ++m) {
    std::string label = "M";  // not "M" + to_string(): GCC 12 warns falsely (-Wrestrict)
    label += std::to_string(m);
    t.labels.push_back(label);
  }
  t.names = t.labels;
  t.resize(3, markers);
  for (int f = 0; f < 3; ++f)
    for (int m = 0; m < markers; ++m) {
      t.positions.block<1, 3>(f, 3 * m) = (extent * m / (markers - 1)).transpose();
      t.valid(f, m) = true;
    }
  return t;
}

}  // namespace

TEST(PlausibleSize, APersonStandingLyingOrBesideAPartnerIsLeftAlone) {
  const md::io::TakeSize s = md::io::medianFrameSize(line(12, {300, 200, 1700}));
  EXPECT_DOUBLE_EQ(s.largest_side_mm, 1700);
  EXPECT_DOUBLE_EQ(s.height_mm, 1700);
  EXPECT_FALSE(md::io::implausibleSizeWarning(line(12, {300, 200, 1700})));
  EXPECT_FALSE(md::io::implausibleSizeWarning(line(12, {1700, 100, 200})));   // lying down
  EXPECT_FALSE(md::io::implausibleSizeWarning(line(12, {4000, 300, 1700})));  // two people
  // y-up: the height is along y.
  EXPECT_DOUBLE_EQ(
      md::io::medianFrameSize(line(12, {100, 1700, 200}, "c3d", md::Axis::Y)).height_mm, 1700);
}

TEST(PlausibleSize, TenTimesTooSmallOrTooTallIsNamedWithItsUnit) {
  const auto small = md::io::implausibleSizeWarning(line(12, {30, 20, 170}));
  ASSERT_TRUE(small);
  EXPECT_EQ(
      small->rfind("the markers' figure spans only 0.17 m (median frame) with its unit taken as mm",
                   0),
      0u)
      << *small;
  EXPECT_EQ(small->find("BVH"), std::string::npos) << *small;
  const auto tall = md::io::implausibleSizeWarning(line(12, {300, 200, 17000}, "bvh"));
  ASSERT_TRUE(tall);
  EXPECT_EQ(tall->rfind("the skeleton is 17.00 m tall (median frame) with its unit taken as cm", 0),
            0u)
      << *tall;
  EXPECT_NE(tall->find("give it as the BVH unit"), std::string::npos) << *tall;
}

TEST(PlausibleSize, AGhostMarkerInAFewFramesAndSmallSetsChangeNothing) {
  md::Take t = line(12, {300, 200, 1700});
  t.positions(0, 2) = 50000;  // a ghost 50 m up in one of three frames
  EXPECT_DOUBLE_EQ(md::io::medianFrameSize(t).height_mm, 1700);
  EXPECT_FALSE(md::io::implausibleSizeWarning(t));
  // A gap is no marker, wherever its (stale) coordinates say it is.
  md::Take gap = line(12, {300, 200, 1700});
  for (int f = 0; f < 3; ++f) {
    gap.positions(f, 2) = 90000;
    gap.valid(f, 0) = false;
  }
  EXPECT_NEAR(md::io::medianFrameSize(gap).height_mm, 1700.0 * 10 / 11, 1e-9);
  EXPECT_FALSE(md::io::implausibleSizeWarning(gap));
  // Fewer than ten markers may be a hand or a prop; no frame, no size.
  EXPECT_FALSE(md::io::implausibleSizeWarning(line(9, {30, 20, 170})));
  md::Take empty = line(12, {30, 20, 170});
  empty.resize(0, 12);
  EXPECT_FALSE(md::io::implausibleSizeWarning(empty));
}
