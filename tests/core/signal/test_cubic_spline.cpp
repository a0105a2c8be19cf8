#include "signal/CubicSpline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace md::signal {
namespace {

double cubic(double x) { return 2.0 - 0.5 * x + 0.25 * x * x - 0.03 * x * x * x; }

TEST(SignalCubicSpline, NotAKnotReproducesCubicsOnUnevenKnots) {
  const std::vector<double> x{0.0, 1.0, 2.5, 3.0, 7.0, 8.0, 9.5};
  std::vector<double> y;
  for (double v : x) {
    y.push_back(cubic(v));
    y.push_back(-cubic(v) * 2.0);
  }
  CubicSpline s;
  s.fit(x, y, 2, SplineEnd::NotAKnot);
  for (double t = -0.5; t <= 10.0; t += 0.125) {
    double out[2];
    s.evaluate(t, out);
    EXPECT_NEAR(out[0], cubic(t), 1e-11) << t;
    EXPECT_NEAR(out[1], -2.0 * cubic(t), 1e-11) << t;
  }
}

TEST(SignalCubicSpline, NaturalEndsHaveZeroCurvatureAndInterpolate) {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> y{0.0, 1.0, 0.0, 2.0, 1.0};
  CubicSpline s;
  s.fit(x, y, 1, SplineEnd::Natural);
  for (size_t i = 0; i < x.size(); ++i) {
    double v;
    s.evaluate(x[i], &v);
    EXPECT_DOUBLE_EQ(v, y[i]);
  }
  // Second difference at the ends ~ 0 (curvature vanishes at the knot).
  const double h = 1e-4;
  double a, b, c;
  s.evaluate(0.0, &a);
  s.evaluate(h, &b);
  s.evaluate(2 * h, &c);
  EXPECT_NEAR((a - 2 * b + c) / (h * h), 0.0, 1e-3);
  // Natural spline of a straight line is the line; of a cubic it is not the cubic.
  std::vector<double> yc;
  for (double v : x) yc.push_back(cubic(v));
  s.fit(x, yc, 1, SplineEnd::Natural);
  double mid;
  s.evaluate(0.5, &mid);
  EXPECT_GT(std::abs(mid - cubic(0.5)), 1e-6);
}

TEST(SignalCubicSpline, FewKnotsDegradeToParabolaLineAndConstant) {
  CubicSpline s;
  double v;
  // 3 knots, not-a-knot: the parabola through them.
  s.fit(std::vector<double>{0.0, 1.0, 3.0}, std::vector<double>{1.0, 2.0, 10.0}, 1,
        SplineEnd::NotAKnot);
  auto parabola = [](double t) { return 1.0 + t * t * 1.0 - 0.0 * t; };  // 1 + t^2 fits all 3
  for (double t : {0.5, 2.0, 2.9}) {
    s.evaluate(t, &v);
    EXPECT_NEAR(v, parabola(t), 1e-12);
  }
  s.fit(std::vector<double>{2.0, 4.0}, std::vector<double>{1.0, 5.0}, 1, SplineEnd::NotAKnot);
  s.evaluate(3.0, &v);
  EXPECT_DOUBLE_EQ(v, 3.0);
  s.fit(std::vector<double>{2.0}, std::vector<double>{7.0}, 1, SplineEnd::NotAKnot);
  s.evaluate(100.0, &v);
  EXPECT_DOUBLE_EQ(v, 7.0);
  EXPECT_THROW(s.fit(std::vector<double>{}, std::vector<double>{}, 1, SplineEnd::Natural),
               std::invalid_argument);
}

}  // namespace
}  // namespace md::signal
