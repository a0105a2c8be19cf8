#include "SignalTestUtil.h"
#include "signal/Clean.h"
#include "signal/ZeroPhaseFilter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace md::signal {
namespace {

using test::makeGap;
using test::makeTake;

double smooth(int64_t f, int m, int a) {
  const double s = f / 100.0;
  return 100.0 * m + 50.0 * a + 200.0 * std::sin(1.3 * s + m + a) + 30.0 * s;
}

TEST(SignalClean, DefaultsAreTheDocumentedOnes) {
  const CleanOptions o;
  EXPECT_EQ(o.filter.order, 2);
  EXPECT_EQ(o.filter.cutoff_hz, 6.0);
  EXPECT_FALSE(o.filter.winter_correction);
  EXPECT_EQ(o.spikes.max_speed_mm_s, 20000.0);
  EXPECT_EQ(o.gaps.max_gap_s, 0.2);
  EXPECT_EQ(o.gaps.spline_end, SplineEnd::NotAKnot);
  EXPECT_TRUE(o.derivatives);
}

// The one-call pipeline equals the steps applied by hand in the documented order, and the
// report says what happened.
TEST(SignalClean, RunsSpikesGapsFilterDerivativesInOrderAndReports) {
  Take t = makeTake(300, 2, 100.0, smooth);
  t.positions(50, 1) += 900.0;  // spike: marker 0, y, frame 50
  makeGap(t, 1, 100, 110);      // short gap: spline
  makeGap(t, 1, 200, 260);      // long gap, no groups: stays
  Take manual = t;

  const CleanReport r = clean(t);
  EXPECT_EQ(r.spikes.removed_per_marker, (std::vector<int64_t>{1, 0}));
  ASSERT_EQ(r.gaps.filled.size(), 2u);  // the spike's hole and the short gap
  EXPECT_EQ(r.gaps.filled[0].marker, 0);
  EXPECT_EQ(r.gaps.filled[0].frames, (FrameRange{50, 51}));
  EXPECT_EQ(r.gaps.filled[1].frames, (FrameRange{100, 110}));
  ASSERT_EQ(r.gaps.unfilled.size(), 1u);
  EXPECT_EQ(r.gaps.unfilled[0], (MarkerRange{1, {200, 260}}));
  EXPECT_EQ(r.filter.runs_filtered, 3);  // marker 0 whole, marker 1 two runs
  ASSERT_TRUE(r.kinematics);

  const auto per = r.perMarker();
  ASSERT_EQ(per.size(), 2u);
  EXPECT_EQ(per[0].spikes_removed, 1);
  EXPECT_EQ(per[0].samples_filled, 1);
  EXPECT_EQ(per[1].samples_filled, 10);
  EXPECT_EQ(per[1].samples_unfilled, 60);
  EXPECT_NE(r.summary(t).find("M1: 0 spike samples, 10 filled in 1 runs, 60 missing"),
            std::string::npos)
      << r.summary(t);

  removeSpikes(manual);
  fillGaps(manual);
  lowPass(manual);
  const Kinematics k = differentiate(manual);
  for (int64_t f = 0; f < 300; ++f)
    for (int c = 0; c < 6; ++c) {
      const double a = t.positions(f, c), b = manual.positions(f, c);
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << f << " " << c;
      const double va = r.kinematics->velocity(f, c), vb = k.velocity(f, c);
      EXPECT_TRUE((std::isnan(va) && std::isnan(vb)) || va == vb);
    }
  // The spike was not smeared into its neighbours: the cleaned track is close to the truth.
  for (int64_t f = 40; f < 60; ++f) EXPECT_NEAR(t.positions(f, 1), smooth(f, 0, 1), 1.0) << f;
}

TEST(SignalClean, EverythingOffLeavesTheTakeAlone) {
  Take t = makeTake(100, 1, 100.0, smooth);
  t.positions(30, 0) += 5000.0;
  makeGap(t, 0, 60, 62);
  const Take before = t;
  CleanOptions o;
  o.spikes.enabled = o.gaps.enabled = o.filter.enabled = o.derivatives = false;
  const CleanReport r = clean(t, o);
  EXPECT_EQ(r.spikes.total(), 0);
  EXPECT_EQ(r.gaps.filledSamples(), 0);
  EXPECT_EQ(r.gaps.unfilledSamples(), 2);
  EXPECT_FALSE(r.kinematics);
  EXPECT_TRUE((t.valid == before.valid).all());
  for (int64_t f = 0; f < 100; ++f)
    if (t.valid(f, 0)) {
      EXPECT_EQ(t.positions(f, 0), before.positions(f, 0));
    }
}

}  // namespace
}  // namespace md::signal
