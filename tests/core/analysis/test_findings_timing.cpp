// Timing findings: the lag against a uniform stretch on hand-made paths
// (closed form), a copy delayed by a known time, ahead by a known time, and
// uniformly slower.
#include "analysis/Findings.h"
#include "analysis/Timing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "FindingsPairs.h"

using namespace md;
using namespace md::analysis;

namespace {

Alignment pathOnly(int64_t N, int64_t M, match::WarpingPath path) {
  Alignment a;
  a.reference = {"m", 0, N - 1, {}};
  a.target = {"m", 0, M - 1, {}};
  a.path = std::move(path);
  return a;
}

std::vector<const Finding*> timingFindings(const Findings& r) {
  std::vector<const Finding*> out;
  for (const auto& f : r.findings)
    if (f.quantity == Quantity::Timing) out.push_back(&f);
  return out;
}

}  // namespace

TEST(FindingsTiming, LagAgainstTheUniformStretchOnAHandMadePath) {
  // Equal lengths: the novice holds at reference frame 1 for one extra frame
  // and catches up at frame 3. j(i) = 0, 1.5, 3, 3, 4 against j = i.
  const Timing t =
      timing(pathOnly(5, 5, {{0, 0}, {1, 1}, {1, 2}, {2, 3}, {3, 3}, {4, 4}}), 100, 100);
  ASSERT_EQ(t.lag_ms.size(), 5u);
  const std::vector<double> expected = {0, 5, 10, 0, 0};  // (j(i) - i) frames at 100 Hz
  for (size_t i = 0; i < 5; ++i) EXPECT_NEAR(t.lag_ms[i], expected[i], 1e-12) << i;
  EXPECT_DOUBLE_EQ(t.tempo_ratio, 1.0);

  // Twice as long at the same rate, danced uniformly: no lag, tempo 2 (by
  // durations, 8 frames against 4 at 50 Hz and 100 Hz: equal seconds).
  const Alignment slow = pathOnly(4, 7, {{0, 0}, {0, 1}, {1, 2}, {1, 3}, {2, 4}, {2, 5}, {3, 6}});
  const Timing u = timing(slow, 100, 100);
  EXPECT_DOUBLE_EQ(u.tempo_ratio, 7.0 / 4.0);
  // j(i) = 0.5, 2.5, 4.5, 6 against s i = 2 i: half a frame late except at the end.
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(u.lag_ms[i], 1000.0 * (0.5 / 2.0) / 100, 1e-12);
  EXPECT_NEAR(u.lag_ms[3], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(timing(slow, 100, 200).tempo_ratio, 7.0 / 8.0);

  EXPECT_THROW(timing(pathOnly(3, 3, {}), 100, 100), std::invalid_argument);
  EXPECT_THROW(timing(pathOnly(3, 3, {{0, 0}, {1, 5}}), 100, 100), std::invalid_argument);
  EXPECT_THROW(timing(pathOnly(3, 3, {{0, 0}}), 0, 100), std::invalid_argument);
}

TEST(FindingsTiming, ADelayedCopyNamesTheDelay) {
  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  const Segment m = test::segmentOf(e, "C-10");
  const double rate = e.take.rate_hz;
  for (const double delayMs : {140.0, -140.0, 250.0}) {
    const double frames = delayMs / 1000.0 * rate;
    const int64_t a = 20, L = 100;  // the bump peaks at frame 70 of the motion
    const auto novice = test::delayedCopy(e, m, a, L, frames);
    const Findings r = computeFindings(e, novice, align(e, m, novice, m, s), false, s);
    const auto found = timingFindings(r);
    ASSERT_EQ(found.size(), 1u) << delayMs;
    const Finding& f = *found.front();
    EXPECT_NEAR(f.peak, delayMs, 1000.0 / rate) << f.text;
    EXPECT_EQ(f.direction, delayMs > 0 ? "late" : "early");
    // The peak is at the bump's top: novice frame a + L / 2 shows reference
    // frame a + L / 2 - delay. Within a frame (the path's resolution) of the
    // top the lag is flat for +-L/pi * asin(sqrt(1 / |delay|)) frames (10 for
    // 140 ms): the tolerance.
    const double top = static_cast<double>(a + L / 2) - frames;
    const double flat = L / std::numbers::pi * std::asin(std::sqrt(1.0 / std::abs(frames)));
    EXPECT_NEAR(f.peak_percent, 100.0 * top / (m.length() - 1),
                100.0 * (flat + 1) / (m.length() - 1))
        << f.text;
    EXPECT_GE(f.reference_first, m.start + a);
    EXPECT_LE(f.reference_last, m.start + a + L);
    char num[16];
    std::snprintf(num, sizeof num, "%.0f ms", std::abs(f.peak));
    EXPECT_NE(f.text.find(num), std::string::npos) << f.text;
    EXPECT_EQ(f.text.rfind("Reaches ", 0), 0u) << f.text;
    // Same length: no tempo finding.
    EXPECT_DOUBLE_EQ(r.timing.tempo_ratio, 1.0);
    for (const auto& g : r.findings) EXPECT_NE(g.quantity, Quantity::Tempo);
  }
}

TEST(FindingsTiming, AUniformlySlowerCopyNamesTheTempoNotALag) {
  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  const Segment m = test::segmentOf(e, "C-10");
  for (const double factor : {1.25, 0.8}) {
    const auto novice = test::stretchedMotion(e, m, factor);
    const Segment t = novice.segments.front();
    const Findings r = computeFindings(e, novice, align(e, m, novice, t, s), false, s);
    EXPECT_NEAR(r.timing.tempo_ratio, static_cast<double>(t.length()) / m.length(), 1e-12);
    const Finding* tempo = nullptr;
    for (const auto& f : r.findings) {
      EXPECT_NE(f.quantity, Quantity::Timing) << f.text;
      if (f.quantity == Quantity::Tempo) tempo = &f;
    }
    ASSERT_NE(tempo, nullptr);
    EXPECT_NEAR(tempo->value, 100.0 * (factor - 1.0), 1.0);
    EXPECT_EQ(tempo->direction, factor > 1 ? "slower" : "faster");
    EXPECT_EQ(tempo->first_point, 0u);
    EXPECT_EQ(tempo->last_point, r.quantities.points() - 1);
    EXPECT_EQ(tempo->text.rfind(factor > 1 ? "Overall 25 % slower" : "Overall 20 % faster", 0), 0u)
        << tempo->text;
    const double lag =
        *std::max_element(r.timing.lag_ms.begin(), r.timing.lag_ms.end(),
                          [](double x, double y) { return std::abs(x) < std::abs(y); });
    EXPECT_LT(std::abs(lag), FindingsOptions{}.threshold.timing_ms) << lag;
  }
}
