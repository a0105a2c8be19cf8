// The expert corridor: its statistics in closed form, the repeats of a
// figure in the demo take, and findings judged against it: the expert's own
// repeat and a copy changed within the corridor give none, a change beyond it
// is still named.
#include "analysis/ExpertCorridor.h"
#include "analysis/Findings.h"

#include <gtest/gtest.h>

#include <cmath>

#include "FindingsPairs.h"

using namespace md;
using namespace md::analysis;

TEST(FindingsCorridor, BandIsMeanAndSampleSdWidenedToEveryValue) {
  const double nan = std::nan("");
  // {0, 2, 4}: mean 2, SD 2: mean +- SD = [0, 4] holds every value.
  CorridorBand b = corridorBand({0.0, 2.0, 4.0}, 1.0);
  EXPECT_EQ(b.count, 3);
  EXPECT_DOUBLE_EQ(b.mean, 2.0);
  EXPECT_DOUBLE_EQ(b.sd, 2.0);
  EXPECT_DOUBLE_EQ(b.lo, 0.0);
  EXPECT_DOUBLE_EQ(b.hi, 4.0);
  b = corridorBand({0.0, 2.0, 4.0}, 2.0);
  EXPECT_DOUBLE_EQ(b.lo, -2.0);
  EXPECT_DOUBLE_EQ(b.hi, 6.0);
  // {0, 0, 0, 9}: mean 2.25, SD 4.5: mean + SD = 6.75 < 9, so hi = 9.
  b = corridorBand({0.0, 0.0, nan, 0.0, 9.0}, 1.0);
  EXPECT_EQ(b.count, 4);
  EXPECT_DOUBLE_EQ(b.sd, 4.5);
  EXPECT_DOUBLE_EQ(b.lo, 2.25 - 4.5);
  EXPECT_DOUBLE_EQ(b.hi, 9.0);
  // SD factor 0: the range of the values.
  b = corridorBand({0.0, 2.0, 4.0}, 0.0);
  EXPECT_DOUBLE_EQ(b.lo, 0.0);
  EXPECT_DOUBLE_EQ(b.hi, 4.0);
  EXPECT_TRUE(std::isnan(corridorBand({1.0, nan}, 1.0).lo));
  EXPECT_TRUE(std::isnan(corridorBand({}, 1.0).hi));
}

TEST(FindingsCorridor, RepeatsAreTheOtherSegmentsOfTheLabel) {
  const auto& e = test::demoExpert();
  const Segment first = test::segmentOf(e, "C-10"), second = test::segmentOf(e, "C-10", 2);
  const auto r = repeatsOf(e, first);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], second);
  EXPECT_EQ(repeatsOf(e, second).front(), first);
  EXPECT_TRUE(repeatsOf(e, test::segmentOf(e, "C-3")).empty());
  EXPECT_THROW(expertCorridor(e, {}, {}), std::invalid_argument);

  // The corridor holds the reference (0) and the repeat at every frame.
  const auto s = test::findingsSettings();
  const auto aligned = alignRepeats(e, first, s);
  ASSERT_EQ(aligned.size(), 1u);
  EXPECT_EQ(aligned[0].target, second);
  const ExpertCorridor c = expertCorridor(e, aligned, s.features);
  EXPECT_EQ(c.performances, 2);
  const auto N = static_cast<Eigen::Index>(first.length());
  ASSERT_EQ(c.angle.lo.rows(), N);
  ASSERT_EQ(c.angle.lo.cols(), static_cast<Eigen::Index>(e.model.joints.size()));
  ASSERT_EQ(c.offset.lo.cols(), 3 * static_cast<Eigen::Index>(e.model.markers.size()));
  const auto q = alignedQuantities(e, e, aligned[0], false, s.features);
  const Eigen::MatrixXd repeat = meanPerReferenceFrame(aligned[0].path, N, q.angle);
  const Eigen::MatrixXd own = meanPerReferenceFrame(aligned[0].path, N, q.reference_angle);
  for (Eigen::Index i = 0; i < N; ++i)
    for (Eigen::Index j = 0; j < c.angle.lo.cols(); ++j) {
      if (!std::isfinite(repeat(i, j))) continue;
      EXPECT_LE(c.angle.lo(i, j), std::min(0.0, repeat(i, j)));
      EXPECT_GE(c.angle.hi(i, j), std::max(0.0, repeat(i, j)));
      // Two performances: mean +- SD already holds both.
      EXPECT_NEAR(c.angle.hi(i, j) - c.angle.lo(i, j), std::sqrt(2.0) * std::abs(repeat(i, j)),
                  1e-9);
      // The absolute curve is the reference's angle plus the mean difference.
      EXPECT_NEAR(c.angle_mean_deg(i, j), own(i, j) + c.angle.mean(i, j), 1e-9);
    }
}

TEST(FindingsCorridor, TheExpertsOwnRepeatIsInsideIt) {
  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  for (const char* label : {"C-10", "C-11", "C-2"}) {
    const Segment m = test::segmentOf(e, label), other = test::segmentOf(e, label, 2);
    const auto repeats = alignRepeats(e, m, s);
    const Findings self = computeFindings(e, e, align(e, m, e, m, s), false, s, repeats);
    EXPECT_TRUE(self.findings.empty()) << label << ": " << self.findings.front().text;
    ASSERT_TRUE(self.corridor.has_value());
    EXPECT_NE(self.notes.front().find("expert's corridor"), std::string::npos)
        << self.notes.front();
    const Findings r = computeFindings(e, e, align(e, m, e, other, s), false, s, repeats);
    EXPECT_TRUE(r.findings.empty()) << label << ": " << r.findings.front().text;
  }
}

TEST(FindingsCorridor, ACopyChangedWithinItHasNoFindingsAndOneBeyondIsNamed) {
  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  const Segment m = test::segmentOf(e, "C-10");
  const auto repeats = alignRepeats(e, m, s);
  const ExpertCorridor c = expertCorridor(e, repeats, s.features);
  const auto elbow = static_cast<Eigen::Index>(
      std::find(c.joint_names.begin(), c.joint_names.end(), "left elbow") - c.joint_names.begin());

  // Bent by half the room the corridor leaves on the "more bent" side (the
  // forearm then moves by less than the position margin).
  const auto inside = test::bentElbow(e, "L", m.start, m.end, [&](int64_t f) {
    const double lo = c.angle.lo(f - m.start, elbow);
    return std::isfinite(lo) ? std::min(-0.5 * lo, 8.0) : 0.0;
  });
  const Findings r = computeFindings(e, inside, align(e, m, inside, m, s), false, s, repeats);
  EXPECT_TRUE(r.findings.empty()) << r.findings.front().text;
  EXPECT_LT(r.quantities.angle.minCoeff(), -1.0);  // the copy does differ

  // 40 degrees over 60 frames leaves it.
  const int64_t first = m.start + 40, last = m.start + 100;
  const auto beyond = test::bentElbow(e, "L", first, last, 40.0);
  const Findings b = computeFindings(e, beyond, align(e, m, beyond, m, s), false, s, repeats);
  const Finding* f = nullptr;
  for (const auto& x : b.findings) {
    if (x.quantity != Quantity::Angle) continue;
    EXPECT_EQ(x.name, "left elbow") << x.text;
    if (!f) f = &x;
  }
  ASSERT_NE(f, nullptr);
  EXPECT_TRUE(f->against_corridor);
  EXPECT_NEAR(f->value, -40.0, 1.0);
  EXPECT_GE(f->reference_first, first - 2);
  EXPECT_LE(f->reference_last, last + 2);
  // Without the corridor the threshold judges the same bend over all its frames.
  const Findings t = computeFindings(e, beyond, align(e, m, beyond, m, s), false, s);
  for (const auto& x : t.findings)
    if (x.quantity == Quantity::Angle) {
      EXPECT_FALSE(x.against_corridor);
      EXPECT_NEAR(static_cast<double>(x.reference_first), static_cast<double>(first), 2.0);
      EXPECT_NEAR(static_cast<double>(x.reference_last), static_cast<double>(last), 2.0);
    }
}
