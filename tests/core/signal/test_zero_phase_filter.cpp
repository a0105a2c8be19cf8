#include "ReferenceJson.h"
#include "SignalTestUtil.h"
#include "TestData.h"
#include "signal/ZeroPhaseFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace md::signal {
namespace {

// Every case of the SciPy reference: our filtfilt (with coefficients designed here, not read
// from the file) within 1e-9 of max|signal|.
TEST(SignalFiltFilt, MatchesScipyFiltfiltOnAllReferenceCases) {
  const auto path = test::sharedData("reference/butterworth_filtfilt.json");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (skipped)";
  const json::Value j = test::readJsonFile(path);
  ASSERT_GE(j.at("cases").asArray().size(), 5u);
  double worst = 0.0;
  for (const json::Value& c : j.at("cases").asArray()) {
    const std::vector<double> x = test::numbers(c.at("input"));
    const std::vector<double> expected = test::numbers(c.at("output"));
    ASSERT_EQ(x.size(), expected.size());
    const FilterCoefficients coefs =
        butterworthLowpass(static_cast<int>(c.at("order").asNumber()), c.at("cutoff").asNumber(),
                           c.at("fs").asNumber());
    ZeroPhaseFilter f(coefs);
    EXPECT_EQ(f.defaultPadlen(), static_cast<int>(c.at("padlen").asNumber()))
        << c.at("name").asString();
    const std::vector<double> y = filtfilt(coefs, x);
    const double scale = test::maxAbs(x);
    const double rel = test::maxAbsDiff(y, expected) / scale;
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-9) << c.at("name").asString();
    // The plainly written version agrees too (checks the reference reading and the brute force).
    const std::vector<double> brute = test::bruteFiltfilt(coefs, x, f.defaultPadlen());
    EXPECT_LE(test::maxAbsDiff(brute, expected) / scale, 1e-9) << c.at("name").asString();
  }
  RecordProperty("max_relative_error", std::to_string(worst));
  std::printf("[ reference ] max |filtfilt - scipy| / max|x| = %.3g\n", worst);
}

TEST(SignalFiltFilt, LfilterZiIsTheStepSteadyState) {
  for (int order : {1, 2, 4, 6}) {
    const FilterCoefficients c = butterworthLowpass(order, 8.0, 100.0);
    const Eigen::VectorXd zi = lfilterZi(c);
    ASSERT_EQ(zi.size(), order);
    // Filtering ones from state zi must give ones and leave the state at zi.
    std::vector<double> ones(50, 1.0), y(50);
    std::vector<double> z(zi.data(), zi.data() + zi.size());
    lfilter(c, ones, y, z);
    for (double v : y) EXPECT_NEAR(v, 1.0, 1e-12);
    for (int k = 0; k < order; ++k) EXPECT_NEAR(z[k], zi[k], 1e-12);
  }
}

TEST(SignalFiltFilt, AgreesWithBruteForceForManyFiltersAndPaddings) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 10.0);
  std::vector<double> x(137);
  for (size_t i = 0; i < x.size(); ++i) x[i] = 500.0 + 80.0 * std::sin(0.07 * i) + noise(rng);
  for (int order : {1, 2, 3, 5})
    for (double fc : {3.0, 6.0, 20.0}) {
      const FilterCoefficients c = butterworthLowpass(order, fc, 100.0);
      for (int pad : {-1, 0, 1, 7, 136}) {
        const int eff = pad < 0 ? 3 * (order + 1) : pad;
        const auto y = filtfilt(c, x, pad);
        const auto ref = test::bruteFiltfilt(c, x, eff);
        EXPECT_LE(test::maxAbsDiff(y, ref), 1e-10 * test::maxAbs(x))
            << "order " << order << " fc " << fc << " pad " << pad;
      }
    }
}

TEST(SignalFiltFilt, ThreeInterleavedChannelsEqualThreeSingleOnes) {
  const FilterCoefficients c = butterworthLowpass(2, 6.0, 200.0);
  const int n = 300;
  std::vector<double> xyz(3 * n), ch[3];
  for (int a = 0; a < 3; ++a) ch[a].resize(n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      ch[a][i] = xyz[3 * i + a] = std::cos(0.01 * i * (a + 1)) * (a + 3) + i % 7;
  ZeroPhaseFilter f(c);
  f.apply3(xyz.data(), n);
  for (int a = 0; a < 3; ++a) {
    f.apply(ch[a]);
    for (int i = 0; i < n; ++i) EXPECT_EQ(xyz[3 * i + a], ch[a][i]);
  }
}

TEST(SignalFiltFilt, RejectsSignalsNotLongerThanPadlen) {
  const FilterCoefficients c = butterworthLowpass(2, 6.0, 80.0);
  std::vector<double> x(9, 1.0);
  EXPECT_THROW(filtfilt(c, x), std::invalid_argument);  // 9 samples, padlen 9
  x.push_back(1.0);
  EXPECT_NO_THROW(filtfilt(c, x));
  EXPECT_NO_THROW(filtfilt(c, std::vector<double>(5, 1.0), 4));
}

TEST(SignalFiltFilt, ConstantStaysConstantAndRampStaysRampInTheInterior) {
  const FilterCoefficients c = butterworthLowpass(4, 10.0, 100.0);
  std::vector<double> k(64, 123.25);
  for (double v : filtfilt(c, k)) EXPECT_NEAR(v, 123.25, 1e-10);
  // A zero-phase low-pass passes straight lines once the start-up transient (zi assumes a
  // constant signal) has decayed: check the interior.
  std::vector<double> ramp(400);
  for (int i = 0; i < 400; ++i) ramp[i] = 3.0 * i - 40.0;
  const auto y = filtfilt(c, ramp);
  for (int i = 100; i < 300; ++i) EXPECT_NEAR(y[i], ramp[i], 1e-6) << i;
}

}  // namespace
}  // namespace md::signal
