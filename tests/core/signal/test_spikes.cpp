#include "SignalTestUtil.h"
#include "signal/Spikes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace md::signal {
namespace {

using test::makeTake;

// A marker walking at 1 m/s along x, sampled at 100 Hz (10 mm per frame).
Take walking(int64_t frames = 100, int markers = 2) {
  return makeTake(frames, markers, 100.0,
                  [](int64_t f, int m, int a) { return a == 0 ? 10.0 * f + 100.0 * m : 50.0 * a; });
}

TEST(SignalSpikes, SingleSampleSpikeRemovesThatSampleNotItsNeighbour) {
  Take t = walking();
  t.positions(40, 3 * 1 + 2) += 800.0;  // marker 1 jumps 0.8 m up for one frame: 80 m/s
  const SpikeReport r = removeSpikes(t);
  EXPECT_EQ(r.total(), 1);
  ASSERT_EQ(r.removed.size(), 1u);
  EXPECT_EQ(r.removed[0], (MarkerRange{1, {40, 41}}));
  EXPECT_EQ(r.removed_per_marker, (std::vector<int64_t>{0, 1}));
  EXPECT_FALSE(t.valid(40, 1));
  EXPECT_TRUE(std::isnan(t.positions(40, 5)));
  EXPECT_TRUE(t.valid(39, 1));
  EXPECT_TRUE(t.valid(41, 1));
  EXPECT_EQ(t.valid.count(), 2 * 100 - 1);
}

TEST(SignalSpikes, SpikeOnTheFirstAndLastSampleIsFound) {
  Take t = walking(50, 1);
  t.positions(0, 1) -= 1000.0;
  t.positions(49, 0) += 1000.0;
  const SpikeReport r = removeSpikes(t);
  ASSERT_EQ(r.removed.size(), 2u);
  EXPECT_EQ(r.removed[0], (MarkerRange{0, {0, 1}}));
  EXPECT_EQ(r.removed[1], (MarkerRange{0, {49, 50}}));
}

TEST(SignalSpikes, MultiSampleExcursionIsRemovedWhole) {
  Take t = walking(100, 1);
  for (int64_t f = 30; f < 33; ++f) t.positions(f, 1) += 600.0;  // 3 frames off by 0.6 m
  const SpikeReport r = removeSpikes(t);
  ASSERT_EQ(r.removed.size(), 1u);
  EXPECT_EQ(r.removed[0], (MarkerRange{0, {30, 33}}));
}

TEST(SignalSpikes, JumpAcrossAGapIsJudgedByTheElapsedTime) {
  Take t = walking(100, 1);
  test::makeGap(t, 0, 50, 60);  // 10 frames missing: up to 11 * 200 mm reachable
  // Moving 1.5 m during the gap (0.11 s -> 13.6 m/s) is plausible: not a spike.
  for (int64_t f = 60; f < 100; ++f) t.positions(f, 2) += 1500.0;
  EXPECT_EQ(removeSpikes(t).total(), 0);
  // The same step between adjacent frames (150 m/s) is not. The side away from the longest
  // steady stretch loses samples until it is reachable again from the last trusted sample
  // (frame 69): k frames later the offset is sqrt(1500^2 + (10 k)^2) <= 200 k first for k = 8.
  Take u = walking(100, 1);
  for (int64_t f = 70; f < 100; ++f) u.positions(f, 2) += 1500.0;
  const SpikeReport r = removeSpikes(u);
  ASSERT_EQ(r.removed.size(), 1u);
  EXPECT_EQ(r.removed[0], (MarkerRange{0, {70, 77}}));
}

TEST(SignalSpikes, LimitIsConfigurableAndFastButLegalMotionStays) {
  // 15 m/s (150 mm per frame at 100 Hz) stays with the default 20 m/s limit...
  Take t = makeTake(30, 1, 100.0, [](int64_t f, int, int a) { return a == 0 ? 150.0 * f : 0.0; });
  Take u = t;
  EXPECT_EQ(removeSpikes(t).total(), 0);
  // ...but not with a 10 m/s limit: every step is then fast, the trusted stretch is the first
  // sample, and no later sample is reachable from it at 100 mm per frame.
  SpikeOptions o;
  o.max_speed_mm_s = 10000.0;
  const SpikeReport r = removeSpikes(u, o);
  EXPECT_EQ(r.total(), 29);
  o.enabled = false;
  Take w = walking();
  w.positions(10, 0) += 5000.0;
  EXPECT_EQ(removeSpikes(w, o).total(), 0);
}

}  // namespace
}  // namespace md::signal
