#include "ReferenceJson.h"
#include "SignalTestUtil.h"
#include "TestData.h"
#include "signal/Butterworth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace md::signal {
namespace {

std::filesystem::path referenceFile(const std::string& name) {
  return test::sharedData("reference/" + name);
}

void expectCoefficients(const FilterCoefficients& got, const std::vector<double>& b,
                        const std::vector<double>& a, const std::string& what) {
  ASSERT_EQ(got.b.size(), static_cast<Eigen::Index>(b.size())) << what;
  ASSERT_EQ(got.a.size(), static_cast<Eigen::Index>(a.size())) << what;
  for (size_t i = 0; i < b.size(); ++i)
    EXPECT_NEAR(got.b[i], b[i], 1e-13 * std::abs(b[i]) + 1e-16) << what << " b[" << i << "]";
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(got.a[i], a[i], 1e-13 * std::abs(a[i]) + 1e-16) << what << " a[" << i << "]";
}

TEST(SignalButterworth, MatchesScipyCoefficients) {
  const auto path = referenceFile("butter_coefficients.json");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (skipped)";
  const json::Value j = test::readJsonFile(path);
  const json::Value& filters = j.at("filters");
  ASSERT_GT(filters.asArray().size(), 0u);
  for (const json::Value& f : filters.asArray()) {
    const int order = static_cast<int>(f.at("order").asNumber());
    const std::string what = "order " + std::to_string(order) + " cutoff " +
                             std::to_string(f.at("cutoff").asNumber()) + " fs " +
                             std::to_string(f.at("fs").asNumber());
    expectCoefficients(butterworthLowpass(order, f.at("cutoff").asNumber(), f.at("fs").asNumber()),
                       test::numbers(f.at("b")), test::numbers(f.at("a")), what);
    expectCoefficients(butter(order, f.at("Wn").asNumber()), test::numbers(f.at("b")),
                       test::numbers(f.at("a")), what);
  }
}

TEST(SignalButterworth, MatchesScipyCoefficientsOfFiltfiltCases) {
  const auto path = referenceFile("butterworth_filtfilt.json");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (skipped)";
  const json::Value j = test::readJsonFile(path);
  for (const json::Value& c : j.at("cases").asArray())
    expectCoefficients(butterworthLowpass(static_cast<int>(c.at("order").asNumber()),
                                          c.at("cutoff").asNumber(), c.at("fs").asNumber()),
                       test::numbers(c.at("b")), test::numbers(c.at("a")), c.at("name").asString());
}

// The bilinear-transformed Butterworth has the closed-form response
// |H|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2N)): check any order and cutoff.
TEST(SignalButterworth, ClosedFormMagnitudeForAnyOrder) {
  const double pi = std::numbers::pi;
  for (int order = 1; order <= 8; ++order)
    for (double fs : {60.0, 100.0, 200.0, 1000.0})
      for (double fc : {1.0, 6.0, 0.3 * fs, 0.45 * fs}) {
        // Poles crowding z = 1 (low fc/fs, high order) make the b, a form ill-conditioned, in
        // SciPy as here (use second-order sections there); such designs are not checked.
        const double conditioning = std::pow(fs / fc, order);
        if (conditioning > 1e10) continue;
        const FilterCoefficients c = butterworthLowpass(order, fc, fs);
        EXPECT_EQ(c.b.size(), order + 1);
        EXPECT_DOUBLE_EQ(c.a[0], 1.0);
        for (double f : {0.0, 0.5 * fc, fc, 1.7 * fc, 0.49 * fs}) {
          if (f >= fs / 2) continue;
          const double r = std::tan(pi * f / fs) / std::tan(pi * fc / fs);
          const double expected = 1.0 / std::sqrt(1.0 + std::pow(r, 2 * order));
          const double tol = 1e-10 + 1e-15 * conditioning;
          EXPECT_NEAR(test::gain(c, f, fs), expected, tol)
              << "order " << order << " fs " << fs << " fc " << fc << " f " << f;
        }
      }
}

TEST(SignalButterworth, RejectsBadArguments) {
  EXPECT_THROW(butter(0, 0.1), std::invalid_argument);
  EXPECT_THROW(butter(2, 0.0), std::invalid_argument);
  EXPECT_THROW(butter(2, 1.0), std::invalid_argument);
  EXPECT_THROW(butterworthLowpass(2, 50.0, 100.0), std::invalid_argument);
  EXPECT_THROW(butterworthLowpass(2, 6.0, 0.0), std::invalid_argument);
}

// Winter's correction puts the -3 dB point of the forward-backward pair (|H|^2 per pair)
// at the requested cutoff; without it, the pair is -6 dB there.
TEST(SignalButterworth, WinterCorrectionMakesDoublePassMinus3dBAtCutoff) {
  for (int order : {1, 2, 3, 4})
    for (double fs : {80.0, 100.0, 200.0}) {
      const double fc = 6.0;
      FilterOptions o;
      o.order = order;
      o.cutoff_hz = fc;
      o.winter_correction = true;
      const FilterCoefficients corrected = designLowpass(o, fs);
      const double g = test::gain(corrected, fc, fs);
      EXPECT_NEAR(g * g, 1.0 / std::sqrt(2.0), 1e-9) << order << " " << fs;
      o.winter_correction = false;
      const double g0 = test::gain(designLowpass(o, fs), fc, fs);
      EXPECT_NEAR(g0 * g0, 0.5, 1e-9);
    }
  // Winter's figure for order 2, two passes: C = 0.802, 6 Hz -> 7.48 Hz (small fc / fs).
  EXPECT_NEAR(winterCorrectedCutoff(6.0, 2, 10000.0), 6.0 / std::pow(std::sqrt(2.0) - 1, 0.25),
              1e-3);
  EXPECT_GT(winterCorrectedCutoff(6.0, 2, 100.0), 6.0);
}

}  // namespace
}  // namespace md::signal
