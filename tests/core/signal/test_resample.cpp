#include "SignalTestUtil.h"
#include "signal/Resample.h"

#include <gtest/gtest.h>

#include <cmath>

namespace md::signal {
namespace {

using test::makeGap;
using test::makeTake;

// A cubic in time (seconds), which the not-a-knot spline reproduces exactly.
double cubicAt(double s, int m, int a) {
  return 10.0 * m + (a + 1) * (5.0 + 300.0 * s - 120.0 * s * s + 40.0 * s * s * s);
}

TEST(SignalResample, CubicSignalIsReproducedExactlyAtTheNewRate) {
  const double in_rate = 80.0, out_rate = 200.0;
  Take t = makeTake(161, 2, in_rate,
                    [&](int64_t f, int m, int a) { return cubicAt(f / in_rate, m, a); });
  t.events.push_back({"Foot Strike", "Left", 1.0, t.first_frame + 80});
  const Take r = resample(t, out_rate);
  EXPECT_EQ(r.rate_hz, out_rate);
  EXPECT_EQ(r.frameCount(), 401);  // 2 s at 200 Hz, both ends included
  EXPECT_EQ(r.labels, t.labels);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].frame, r.first_frame + 200);
  EXPECT_EQ(r.events[0].time_s, 1.0);
  for (int64_t k = 0; k < r.frameCount(); ++k)
    for (int m = 0; m < 2; ++m) {
      EXPECT_TRUE(r.valid(k, m));
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(r.positions(k, 3 * m + a), cubicAt(k / out_rate, m, a), 1e-9) << k;
    }
}

TEST(SignalResample, SineIsCloseAndDownsamplingWorksToo) {
  const double f0 = 1.5;
  auto sine = [&](double s, int a) { return 400.0 * std::sin(2 * M_PI * f0 * s + a); };
  Take t = makeTake(400, 1, 200.0, [&](int64_t f, int, int a) { return sine(f / 200.0, a); });
  // Cubic spline interpolation error bound 5/384 h^4 max|f(4)|, doubled as margin.
  auto bound = [&](double h) {
    return 2.0 * 5.0 / 384.0 * std::pow(h, 4) * 400.0 * std::pow(2 * M_PI * f0, 4);
  };
  const Take down = resample(t, 80.0);
  EXPECT_EQ(down.frameCount(), 160);  // t <= 399/200 s -> k <= 159.6
  for (int64_t k = 0; k < down.frameCount(); ++k)
    EXPECT_NEAR(down.positions(k, 0), sine(k / 80.0, 0), bound(1 / 200.0));
  const Take up = resample(down, 200.0);
  for (int64_t k = 0; k < up.frameCount(); ++k)
    EXPECT_NEAR(up.positions(k, 1), sine(k / 200.0, 1), bound(1 / 200.0) + bound(1 / 80.0));
}

TEST(SignalResample, ValidityIsConservativeAroundGaps) {
  const double in_rate = 100.0, out_rate = 250.0;  // output every 0.4 input frames
  Take t = makeTake(100, 1, in_rate, [](int64_t f, int, int a) { return f * 1.0 + a; });
  makeGap(t, 0, 40, 43);  // frames 40, 41, 42 missing; 39 and 43 valid
  const Take r = resample(t, out_rate);
  for (int64_t k = 0; k < r.frameCount(); ++k) {
    const double pos = k * in_rate / out_rate;  // in input frames
    const int64_t lo = static_cast<int64_t>(std::floor(pos + 1e-9));
    const bool on_sample = std::abs(pos - std::round(pos)) < 1e-9;
    const bool expect = on_sample ? t.valid(static_cast<int64_t>(std::round(pos)), 0)
                                  : t.valid(lo, 0) && t.valid(lo + 1, 0);
    EXPECT_EQ(r.valid(k, 0), expect) << "k " << k << " at input frame " << pos;
    if (expect)
      EXPECT_NEAR(r.positions(k, 0), pos, 1e-9);  // a line stays a line
    else
      EXPECT_TRUE(std::isnan(r.positions(k, 0)));
  }
  // Input 39 -> output 97.5, 43 -> 107.5: outputs 98..107 lie between 39 and 43.
  EXPECT_TRUE(r.valid(97, 0));
  EXPECT_FALSE(r.valid(98, 0));
  EXPECT_FALSE(r.valid(107, 0));
  EXPECT_TRUE(r.valid(108, 0));
}

}  // namespace
}  // namespace md::signal
