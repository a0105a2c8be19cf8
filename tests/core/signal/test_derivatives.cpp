#include "SignalTestUtil.h"
#include "signal/Derivatives.h"

#include <gtest/gtest.h>

#include <cmath>

namespace md::signal {
namespace {

using test::makeGap;
using test::makeTake;

// p(s) = c0 + c1 s + c2 s^2 per axis, s in seconds.
struct Quad {
  double c0, c1, c2;
  double p(double s) const { return c0 + c1 * s + c2 * s * s; }
  double v(double s) const { return c1 + 2 * c2 * s; }
  double acc() const { return 2 * c2; }
};
const Quad kQuad[3] = {{10, 300, -450}, {-5, -120, 800}, {1000, 0, 4900}};

TEST(SignalDerivatives, ExactForQuadraticsInsideRunsAndAsDocumentedAtTheEnds) {
  const double rate = 100.0, dt = 1.0 / rate;
  Take t = makeTake(60, 1, rate, [&](int64_t f, int, int a) { return kQuad[a].p(f * dt); });
  makeGap(t, 0, 30, 33);  // runs [0,30) and [33,60)
  const Kinematics k = differentiate(t);
  for (int64_t f = 0; f < 60; ++f) {
    const bool valid = f < 30 || f >= 33;
    EXPECT_EQ(k.velocity_valid(f, 0), valid);
    EXPECT_EQ(k.acceleration_valid(f, 0), valid);
    for (int a = 0; a < 3; ++a) {
      if (!valid) {
        EXPECT_TRUE(std::isnan(k.velocity(f, a)));
        EXPECT_TRUE(std::isnan(k.acceleration(f, a)));
        continue;
      }
      const double s = f * dt;
      // One-sided first differences at run ends: v(s) + c2 dt forward, v(s) - c2 dt backward.
      double v = kQuad[a].v(s);
      if (f == 0 || f == 33) v += kQuad[a].c2 * dt;
      if (f == 29 || f == 59) v -= kQuad[a].c2 * dt;
      EXPECT_NEAR(k.velocity(f, a), v, 1e-7) << f << " " << a;
      EXPECT_NEAR(k.acceleration(f, a), kQuad[a].acc(), 1e-5) << f << " " << a;
    }
  }
  const MarkerScalars speed = magnitudes(k.velocity);
  EXPECT_NEAR(speed(10, 0),
              std::sqrt(std::pow(kQuad[0].v(0.1), 2) + std::pow(kQuad[1].v(0.1), 2) +
                        std::pow(kQuad[2].v(0.1), 2)),
              1e-7);
}

TEST(SignalDerivatives, CubicInteriorErrorIsTheKnownTruncationTerm) {
  // p = s^3: central difference gives 3 s^2 + dt^2, the second difference 6 s exactly.
  const double rate = 50.0, dt = 1.0 / rate;
  Take t = makeTake(20, 1, rate, [&](int64_t f, int, int) { return std::pow(f * dt, 3) * 1e3; });
  const Kinematics k = differentiate(t);
  for (int64_t f = 1; f < 19; ++f) {
    const double s = f * dt;
    EXPECT_NEAR(k.velocity(f, 0), 1e3 * (3 * s * s + dt * dt), 1e-8);
    EXPECT_NEAR(k.acceleration(f, 0), 1e3 * 6 * s, 1e-6);
  }
}

TEST(SignalDerivatives, TinyRunsHaveNoDerivativesTheyCannotSupport) {
  Take t = makeTake(10, 1, 100.0, [](int64_t f, int, int) { return 3.0 * f; });
  makeGap(t, 0, 1, 2);  // run [0,1): one sample
  makeGap(t, 0, 4, 5);  // run [2,4): two samples
  const Kinematics k = differentiate(t);
  EXPECT_FALSE(k.velocity_valid(0, 0));
  EXPECT_TRUE(k.velocity_valid(2, 0));
  EXPECT_NEAR(k.velocity(2, 0), 300.0, 1e-9);
  EXPECT_FALSE(k.acceleration_valid(2, 0));
  EXPECT_TRUE(k.acceleration_valid(5, 0));
}

}  // namespace
}  // namespace md::signal
