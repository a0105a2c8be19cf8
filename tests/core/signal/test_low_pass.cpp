#include "SignalTestUtil.h"
#include "signal/LowPass.h"
#include "signal/ZeroPhaseFilter.h"

#include <gtest/gtest.h>
#include <Eigen/QR>

#include <cmath>
#include <numbers>

namespace md::signal {
namespace {

using test::makeGap;
using test::makeTake;

double noisyValue(int64_t f, int m, int a) {
  // Deterministic wiggle plus a slow trend, different per marker and axis.
  const double x = std::sin(0.37 * f * (a + 1) + m) * 7.0 + std::cos(0.011 * f + a) * 300.0;
  return 1000.0 * m + 100.0 * a + x;
}

std::vector<double> column(const Take& t, int m, int a, int64_t b, int64_t e) {
  std::vector<double> v;
  for (int64_t f = b; f < e; ++f) v.push_back(t.positions(f, 3 * m + a));
  return v;
}

struct RunSpan {
  int m;
  int64_t b, e;
};

// Each run must equal the plain filtfilt of that run alone with padlen min(default, L - 1).
void expectRunsMatchBruteForce(const Take& before, const Take& after, const FilterCoefficients& c,
                               const std::vector<RunSpan>& runs) {
  const int def = 3 * static_cast<int>(c.a.size());
  for (const RunSpan& run : runs)
    for (int a = 0; a < 3; ++a) {
      const auto in = column(before, run.m, a, run.b, run.e);
      const int pad = std::min<int>(def, static_cast<int>(in.size()) - 1);
      const auto ref = test::bruteFiltfilt(c, in, pad);
      const auto got = column(after, run.m, a, run.b, run.e);
      EXPECT_LE(test::maxAbsDiff(got, ref), 1e-10 * test::maxAbs(in))
          << "marker " << run.m << " axis " << a << " run " << run.b << ".." << run.e;
    }
}

TEST(SignalLowPass, FiltersEachValidRunSeparatelyLikeFiltfiltOnThatRun) {
  const double rate = 100.0;
  Take t = makeTake(400, 3, rate, noisyValue);
  makeGap(t, 0, 100, 110);  // marker 0: runs [0,100), [110,400)
  makeGap(t, 1, 0, 50);     // marker 1: run [50,400)
  const Take before = t;
  const FilterReport r = lowPass(t, FilterOptions{});
  EXPECT_EQ(r.runs_filtered, 4);
  EXPECT_TRUE(r.unfiltered.empty());
  EXPECT_TRUE(r.reduced_padding.empty());
  EXPECT_DOUBLE_EQ(r.cutoff_used_hz, 6.0);
  const FilterCoefficients c = butterworthLowpass(2, 6.0, rate);
  expectRunsMatchBruteForce(before, t, c, {{0, 0, 100}, {0, 110, 400}, {1, 50, 400}, {2, 0, 400}});
  // Gaps stay gaps, untouched.
  for (int64_t f = 100; f < 110; ++f) {
    EXPECT_FALSE(t.valid(f, 0));
    EXPECT_TRUE(std::isnan(t.positions(f, 0)));
  }
  // Filtering across the gap would differ: the run boundary matters.
  EXPECT_NE(t.positions(99, 0), before.positions(99, 0));
}

// More markers than one processing chunk, each with its own gap, still filtered run by run.
TEST(SignalLowPass, ManyMarkersWithDifferentGapsEachMatchTheBruteForce) {
  Take t = makeTake(120, 19, 100.0, noisyValue);
  std::vector<RunSpan> runs;
  for (int m = 0; m < 19; ++m) {
    const int64_t b = 5 * m, e = 5 * m + 1 + m % 4;  // gap [b, e)
    makeGap(t, m, b, e);
    if (b > 0) runs.push_back({m, 0, b});
    runs.push_back({m, e, 120});
  }
  const Take before = t;
  const FilterReport r = lowPass(t, FilterOptions{});
  EXPECT_EQ(r.runs_filtered + static_cast<int64_t>(r.unfiltered.size()),
            static_cast<int64_t>(runs.size()));
  expectRunsMatchBruteForce(before, t, butterworthLowpass(2, 6.0, 100.0), runs);
}

TEST(SignalLowPass, ShortRunsUseTheLongestPaddingAndTinyRunsStayAsTheyAre) {
  const double rate = 100.0;
  Take t = makeTake(60, 1, rate, noisyValue);
  // Runs: [0,5) (5 < padlen 9: padlen 4), [6,7) (1 sample), [8,10) (2 samples), [11,60).
  makeGap(t, 0, 5, 6);
  makeGap(t, 0, 7, 8);
  makeGap(t, 0, 10, 11);
  const Take before = t;
  const FilterReport r = lowPass(t, FilterOptions{});
  EXPECT_EQ(r.runs_filtered, 2);
  ASSERT_EQ(r.reduced_padding.size(), 1u);
  EXPECT_EQ(r.reduced_padding[0], (MarkerRange{0, {0, 5}}));
  ASSERT_EQ(r.unfiltered.size(), 2u);
  EXPECT_EQ(r.unfiltered[0], (MarkerRange{0, {6, 7}}));
  EXPECT_EQ(r.unfiltered[1], (MarkerRange{0, {8, 10}}));
  const FilterCoefficients c = butterworthLowpass(2, 6.0, rate);
  expectRunsMatchBruteForce(before, t, c, {{0, 0, 5}, {0, 11, 60}});
  for (int64_t f : {6, 8, 9})
    for (int a = 0; a < 3; ++a) EXPECT_EQ(t.positions(f, a), before.positions(f, a));
}

TEST(SignalLowPass, ConstantStaysConstant) {
  Take t = makeTake(300, 2, 200.0, [](int64_t, int m, int a) { return 10.0 * m - 3.5 * a + 1.25; });
  makeGap(t, 1, 40, 45);
  const Take before = t;
  lowPass(t, FilterOptions{});
  for (int64_t f = 0; f < 300; ++f)
    for (int m = 0; m < 2; ++m)
      if (t.valid(f, m)) {
        for (int a = 0; a < 3; ++a)
          EXPECT_NEAR(t.positions(f, 3 * m + a), before.positions(f, 3 * m + a), 1e-11);
      }
}

// Amplitude of the tone at frequency f fitted by least squares over rows [b, e) of one column.
double toneAmplitude(const Take& t, int col, double f, double rate, int64_t b, int64_t e) {
  Eigen::MatrixXd A(e - b, 3);
  Eigen::VectorXd y(e - b);
  for (int64_t i = b; i < e; ++i) {
    const double w = 2.0 * std::numbers::pi * f * static_cast<double>(i) / rate;
    A.row(i - b) << std::sin(w), std::cos(w), 1.0;
    y[i - b] = t.positions(i, col);
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(y);
  return std::hypot(x[0], x[1]);
}

// In the steady interior, forward-backward filtering scales a tone by |H(f)|^2 exactly, with
// |H|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fc/fs))^(2N)) for the digital Butterworth.
TEST(SignalLowPass, TonesAreScaledByTheSquaredMagnitudeResponse) {
  const double rate = 200.0, fc = 6.0, amp = 50.0;
  for (double f : {0.5, 6.0, 20.0, 45.0}) {
    Take t = makeTake(4000, 1, rate, [&](int64_t i, int, int a) {
      return 500.0 + amp * std::sin(2.0 * std::numbers::pi * f * i / rate + a);
    });
    lowPass(t, FilterOptions{});
    const double r = std::tan(std::numbers::pi * f / rate) / std::tan(std::numbers::pi * fc / rate);
    const double h2 = 1.0 / (1.0 + std::pow(r, 4));
    for (int a = 0; a < 3; ++a) {
      const double got = toneAmplitude(t, a, f, rate, 1000, 3000);
      EXPECT_NEAR(got / amp, h2, 1e-6 + 1e-6 * h2) << "f " << f << " axis " << a;
    }
    if (f == 0.5) {
      EXPECT_NEAR(toneAmplitude(t, 0, f, rate, 1000, 3000) / amp, 1.0, 1e-3);
    }
  }
}

TEST(SignalLowPass, WinterCorrectionRaisesTheCutoffAndDisabledDoesNothing) {
  Take t = makeTake(200, 1, 100.0, noisyValue);
  const Take before = t;
  FilterOptions o;
  o.enabled = false;
  const FilterReport none = lowPass(t, o);
  EXPECT_EQ(none.runs_filtered, 0);
  EXPECT_TRUE((t.positions.array() == before.positions.array()).all());
  o.enabled = true;
  o.winter_correction = true;
  const FilterReport r = lowPass(t, o);
  EXPECT_NEAR(r.cutoff_used_hz, winterCorrectedCutoff(6.0, 2, 100.0), 1e-12);
  EXPECT_GT(r.cutoff_used_hz, 7.0);
  expectRunsMatchBruteForce(before, t, butterworthLowpass(2, r.cutoff_used_hz, 100.0),
                            {{0, 0, 200}});
}

}  // namespace
}  // namespace md::signal
