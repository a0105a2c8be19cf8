#include "Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/BodySize.h"
#include "body/MarkerSet.h"
#include "body/MarkerSwap.h"
#include "body/Mirror.h"
#include "body/WaistFrame.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace md::body;
using Eigen::Vector3d;

namespace {

using md::test::dance41;

bool samePositions(const md::Positions& a, const md::Positions& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.data()[i], y = b.data()[i];
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
  }
  return true;
}

std::string mirrorName(const std::string& n) {
  if (n.empty() || (n[0] != 'L' && n[0] != 'R')) return n;
  return (n[0] == 'L' ? "R" : "L") + n.substr(1);
}

}  // namespace

TEST(BodyMirror, TwiceIsTheIdentity) {
  md::Take t = md::test::syntheticDance({.frames = 50});
  t.valid(7, 3) = false;
  t.positions.row(7).segment<3>(9).setConstant(NAN);
  BodyModel m = bind(dance41(), t);
  md::Take once = mirrored(t, m);
  EXPECT_FALSE(samePositions(once.positions, t.positions));
  EXPECT_EQ(once.name, "synthetic (mirrored)");
  md::Take twice = mirrored(once, m);
  EXPECT_TRUE(samePositions(twice.positions, t.positions));
  EXPECT_TRUE((twice.valid == t.valid).all());
  EXPECT_EQ(twice.name, t.name);
  EXPECT_EQ(twice.names, t.names);
}

TEST(BodyMirror, ReflectsAndSwapsLabels) {
  md::Take t = md::test::syntheticDance({.frames = 5});
  BodyModel m = bind(dance41(), t);
  md::Take u = mirrored(t, m);
  const int l = t.find("LELB"), r = t.find("RELB"), c7 = t.find("C7");
  EXPECT_EQ(u.positions(2, 3 * r), -t.positions(2, 3 * l));
  EXPECT_EQ(u.positions(2, 3 * r + 1), t.positions(2, 3 * l + 1));
  EXPECT_EQ(u.positions(2, 3 * r + 2), t.positions(2, 3 * l + 2));
  EXPECT_EQ(u.positions(2, 3 * c7), -t.positions(2, 3 * c7));
}

// The template pelvis is symmetric, so the mirrored take's waist coordinates
// are the original's with x negated and left/right exchanged.
TEST(BodyMirror, WaistCoordinatesAreMirroredAndSwapped) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  const auto a = toWaistFrame(t, m, 0, 239);
  const auto b = toWaistFrame(mirrored(t, m), m, 0, 239);
  double worst = 0;
  for (int k = 0; k < t.markerCount(); ++k) {
    int k2 = t.find(mirrorName(t.names[k]));
    if (k2 < 0) k2 = k;  // unpaired (RBAC): reflected in place
    for (Eigen::Index f = 0; f < a.pos.rows(); ++f) {
      worst = std::max(worst, std::abs(b.pos(f, 3 * k2) + a.pos(f, 3 * k)));
      worst = std::max(worst, std::abs(b.pos(f, 3 * k2 + 1) - a.pos(f, 3 * k + 1)));
      worst = std::max(worst, std::abs(b.pos(f, 3 * k2 + 2) - a.pos(f, 3 * k + 2)));
    }
  }
  EXPECT_LT(worst, 1e-9 * 1000);
}

TEST(BodySize, LegLengthOfTheTemplate) {
  md::Take t = md::test::syntheticDance({.frames = 20, .limb_amplitude = 0.0});
  BodyModel m = bind(dance41(), t);
  const auto& tpl = md::test::dance41Template();
  auto P = [&](const std::string& n) {
    for (const auto& [name, p] : tpl)
      if (name == n) return p;
    return Vector3d(NAN, NAN, NAN);
  };
  const double leg =
      (0.5 * (P("LFWT") + P("LBWT")) - P("LKNE")).norm() + (P("LKNE") - P("LANK")).norm();
  EXPECT_NEAR(bodySize(t, m), leg, 1e-9);
}

TEST(BodySize, ScalingATakeScalesTheMeasureAndNormalisationUndoesIt) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  md::Take big = t;
  big.positions *= 1.2;
  const double a = bodySize(t, m), b = bodySize(big, m);
  EXPECT_NEAR(b, 1.2 * a, 1e-9 * a);
  EXPECT_NEAR(sizeScale(a, 900.0) / sizeScale(b, 900.0), 1.2, 1e-12);
  EXPECT_EQ(sizeScale(NAN, 900.0), 1.0);
  // Gaps in a chain: those frames are left out, the measure stays.
  md::Take gappy = t;
  const int knee = t.find("LKNE");
  gappy.valid.block(0, knee, 100, 1).setConstant(false);
  EXPECT_GT(bodySize(gappy, m), 0.9 * a);
}

namespace {

void injectSwap(md::Take& t, int a, int b, int64_t first, int64_t last) {
  undoSwaps(t, {MarkerSwap{a, b, first, last, 0.0}});  // the same exchange
}

}  // namespace

TEST(BodyMarkerSwap, FindsAnInjectedLeftRightSwap) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  ASSERT_TRUE(detectSwaps(t, m).empty());  // no false positive on the clean take
  const int l = t.find("LELB"), r = t.find("RELB");
  md::Take s = t;
  injectSwap(s, l, r, 60, 119);
  auto found = detectSwaps(s, m);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].a, std::min(l, r));
  EXPECT_EQ(found[0].b, std::max(l, r));
  EXPECT_EQ(found[0].first, 60);
  EXPECT_EQ(found[0].last, 119);
  EXPECT_GT(found[0].jump_mm, 300.0);
  undoSwaps(s, found);
  EXPECT_TRUE(samePositions(s.positions, t.positions));
}

TEST(BodyMarkerSwap, FindsASwapInsideARigidGroupRunningToTheEnd) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  const int a = t.find("LWRA"), b = t.find("LWRB");
  md::Take s = t;
  injectSwap(s, a, b, 150, 239);
  auto found = detectSwaps(s, m);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].a, std::min(a, b));
  EXPECT_EQ(found[0].first, 150);
  EXPECT_EQ(found[0].last, 239);
}

TEST(BodyMarkerSwap, IgnoresASpikeAndTwoSeparateSwaps) {
  md::Take t = md::test::syntheticDance();
  BodyModel m = bind(dance41(), t);
  md::Take s = t;
  const int knee = t.find("RKNE");
  s.positions(100, 3 * knee) += 150.0;  // one marker's outlier: not a swap
  EXPECT_TRUE(detectSwaps(s, m).empty());
  const int la = t.find("LANK"), ra = t.find("RANK"), lf = t.find("LFHD"), rf = t.find("RFHD");
  md::Take s2 = t;
  injectSwap(s2, la, ra, 20, 40);
  injectSwap(s2, lf, rf, 30, 200);
  auto found = detectSwaps(s2, m);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].first, 20);
  EXPECT_EQ(found[0].last, 40);
  EXPECT_EQ(found[1].first, 30);
  EXPECT_EQ(found[1].last, 200);
}
