// analysis::compare, the one comparison the GUI and the CLI make: modes,
// the mirroring rule (the same decision identify() takes for the pair), the
// whole-take band, and the differences' naming in mirrored pairs.
#include "analysis/Comparison.h"
#include "analysis/Differences.h"
#include "analysis/Identification.h"
#include "analysis/PreparedTake.h"
#include "body/Mirror.h"
#include "body/WaistFrame.h"
#include "io/ReadTake.h"
#include "match/Band.h"
#include "match/Cancelled.h"

#include <gtest/gtest.h>

#include "AnalysisTestUtil.h"
#include "TestData.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <map>

using namespace md;
using namespace md::analysis;
using features::Criterion;

namespace {

const PreparedTake& expert() { return test::demoTake("15"); }
const PreparedTake& novice() { return test::demoTake("ll_qq_02_2"); }

Segment firstLabelled(const PreparedTake& t, const std::string& label) {
  for (const Segment& s : t.segments)
    if (s.label == label) return s;
  throw std::runtime_error("no " + label);
}

MatchSettings with(Criterion c, int n) { return test::settingsWith(c, n); }

}  // namespace

TEST(Comparison, RanksEveryTargetMotionAndAlignsTheBest) {
  const MatchSettings s = with(Criterion::Distance, 4);
  auto rq = requestFor(expert(), novice(), s, firstLabelled(expert(), "C-10"));
  const Comparison c = compare(rq);
  EXPECT_EQ(c.mode, ComparisonMode::Ranked);
  ASSERT_EQ(c.ranking.size(), novice().segments.size());
  for (size_t k = 1; k < c.ranking.size(); ++k) EXPECT_LE(c.ranking[k - 1].cost, c.ranking[k].cost);
  EXPECT_EQ(c.alignment.target, c.ranking.front().segment);
  EXPECT_EQ(c.cost, c.ranking.front().cost);
  EXPECT_EQ(c.cost_name, "cost");
  // The winner's cost is the pair's own DTW cost, in the version chosen.
  const PreparedTake reflected = mirroredCopy(novice());
  const Alignment direct = align(expert(), c.alignment.reference, c.mirrored ? reflected : novice(),
                                 c.alignment.target, s);
  EXPECT_DOUBLE_EQ(c.cost, direct.normalized);
  EXPECT_EQ(c.alignment.path, direct.path);
  // Every ranked motion keeps the version the take pair chose.
  for (const auto& r : c.ranking) EXPECT_EQ(r.mirrored, c.mirrored);
  // Differences: one row per path point, every target marker.
  EXPECT_EQ(c.differences.points(), c.alignment.path.size());
  EXPECT_EQ(c.differences.markers, novice().take.markerCount());
  EXPECT_FALSE(c.cost_matrix.empty());
  const auto top = topDifferences(c, 5);
  ASSERT_EQ(top.size(), 5u);
  for (size_t k = 1; k < top.size(); ++k) EXPECT_GE(top[k - 1].mean_mm, top[k].mean_mm);
}

TEST(Comparison, TakesTheTakePairMirrorDecisionThatIdentifyTakes) {
  for (Criterion crit : {Criterion::Distance, Criterion::Acceleration}) {
    const MatchSettings s = with(crit, 8);  // default mirror: either, per take pair
    ASSERT_EQ(s.mirror, MatchSettings::Mirror::Either);
    ASSERT_EQ(s.mirror_choice, MatchSettings::MirrorChoice::PerTakePair);
    const IdentifyResult id = identify({expert()}, {novice()}, s);
    ASSERT_EQ(id.mirror_decisions.size(), 1u);
    const Comparison c = compare(requestFor(expert(), novice(), s, expert().segments.front()));
    EXPECT_EQ(c.mirror.decided_by, "take pair");
    EXPECT_EQ(c.mirror.reflected, id.mirror_decisions[0].reflected) << criterionName(crit);
    EXPECT_EQ(c.mirrored, id.mirror_decisions[0].reflected) << criterionName(crit);
    EXPECT_EQ(c.mirror.motions, expert().segments.size());
  }
}

TEST(Comparison, ATakeAgainstItselfIsNeverReflected) {
  const MatchSettings s = with(Criterion::Distance, 8);
  const Comparison c = compare(requestFor(expert(), expert(), s, firstLabelled(expert(), "C-10")));
  EXPECT_EQ(c.mirror.decided_by, "same take");
  EXPECT_FALSE(c.mirrored);
  // The motion finds itself at cost zero.
  EXPECT_EQ(c.alignment.target, firstLabelled(expert(), "C-10"));
  EXPECT_NEAR(c.cost, 0.0, 1e-9);
  for (size_t p = 0; p < c.differences.points(); ++p)
    for (int m = 0; m < c.differences.markers; ++m)
      if (std::isfinite(c.differences.at(p, m))) {
        EXPECT_NEAR(c.differences.at(p, m), 0.0, 1e-3);
      }
}

TEST(Comparison, OffAndOnAreTheSettingsAndEitherPerSegmentTakesTheCheaperVersion) {
  MatchSettings s = with(Criterion::Distance, 4);
  const Segment ref = firstLabelled(expert(), "C-10");
  s.mirror = MatchSettings::Mirror::Off;
  const Comparison off = compare(requestFor(expert(), novice(), s, ref));
  s.mirror = MatchSettings::Mirror::On;
  const Comparison on = compare(requestFor(expert(), novice(), s, ref));
  s.mirror = MatchSettings::Mirror::Either;
  s.mirror_choice = MatchSettings::MirrorChoice::PerSegment;
  const Comparison either = compare(requestFor(expert(), novice(), s, ref));
  EXPECT_EQ(off.mirror.decided_by, "setting");
  EXPECT_FALSE(off.mirrored);
  EXPECT_TRUE(on.mirrored);
  ASSERT_EQ(either.ranking.size(), off.ranking.size());
  // Per candidate: the smaller of the two versions' costs.
  for (const auto& row : either.ranking) {
    double a = 0, b = 0;
    for (const auto& r : off.ranking)
      if (r.segment == row.segment) a = r.cost;
    for (const auto& r : on.ranking)
      if (r.segment == row.segment) b = r.cost;
    EXPECT_DOUBLE_EQ(row.cost, std::min(a, b)) << row.segment.label;
    EXPECT_EQ(row.mirrored, b < a) << row.segment.label;
  }
}

TEST(Comparison, APickedMotionIsAlignedAloneInTheRankedVersion) {
  const MatchSettings s = with(Criterion::Distance, 4);
  auto rq = requestFor(expert(), novice(), s, firstLabelled(expert(), "C-10"));
  const Comparison ranked = compare(rq);
  rq.target_motion = ranked.ranking.at(2).segment;
  const Comparison picked = compare(rq);
  EXPECT_EQ(picked.mode, ComparisonMode::Picked);
  ASSERT_EQ(picked.ranking.size(), 1u);
  EXPECT_EQ(picked.alignment.target, ranked.ranking[2].segment);
  EXPECT_EQ(picked.mirrored, ranked.ranking[2].mirrored);
  EXPECT_DOUBLE_EQ(picked.cost, ranked.ranking[2].cost);
}

TEST(Comparison, AnUnsegmentedTargetIsSearchedAndRankedBySearchCost) {
  const MatchSettings s = with(Criterion::Velocity, 8);
  auto rq = requestFor(expert(), expert(), s, expert().segments.at(3));
  rq.target_segments.clear();
  rq.search_count = 3;
  const Comparison c = compare(rq);
  EXPECT_EQ(c.mode, ComparisonMode::Searched);
  EXPECT_EQ(c.cost_name, "search cost");
  ASSERT_EQ(c.ranking.size(), 3u);
  EXPECT_EQ(c.ranking[0].segment.label, "found 1");
  EXPECT_EQ(c.cost, c.ranking[0].cost);
  for (size_t k = 1; k < c.ranking.size(); ++k) EXPECT_LE(c.ranking[k - 1].cost, c.ranking[k].cost);
  // Its own place, within the search's few frames.
  EXPECT_NEAR(static_cast<double>(c.alignment.target.start),
              static_cast<double>(expert().segments[3].start), 3.0);
}

TEST(Comparison, WholeTakesUseTheWholeTakeBandAndOnlyIt) {
  MatchSettings s = with(Criterion::Distance, 2);
  s.mirror = MatchSettings::Mirror::Off;
  s.dtw.band_percent = 0;  // motions: no band; whole takes: their own
  s.whole_take_band_percent = 5;
  auto rq = requestFor(expert(), novice(), s);
  rq.cost_matrix_side = 0;
  const Comparison c = compare(rq);
  EXPECT_EQ(c.mode, ComparisonMode::WholeTakes);
  EXPECT_DOUBLE_EQ(c.whole_take_band_percent, 5);
  const match::Band band(expert().take.frameCount(), novice().take.frameCount(), 5);
  for (auto [i, j] : c.alignment.path) ASSERT_TRUE(band.contains(i, j)) << i << "," << j;
  EXPECT_EQ(c.alignment.path.front(), match::PathPoint(0, 0));
  EXPECT_TRUE(c.cost_matrix.empty());
  EXPECT_NE(summaryLine(c).find("whole takes"), std::string::npos) << summaryLine(c);
}

TEST(Comparison, MirroredDifferencesNameTheNovicesSideAndTheExpertsPartner) {
  MatchSettings s = with(Criterion::Distance, 4);
  s.mirror = MatchSettings::Mirror::On;
  const Comparison c = compare(requestFor(expert(), novice(), s, firstLabelled(expert(), "C-10")));
  ASSERT_TRUE(c.mirrored);
  const int lwrb = novice().take.find("LWRB");
  ASSERT_GE(lwrb, 0);
  EXPECT_EQ(c.differences.labels[static_cast<size_t>(lwrb)], "LWRB");
  EXPECT_EQ(c.differences.compared_with[static_cast<size_t>(lwrb)], "RWRB");
  EXPECT_EQ(c.differences.names[static_cast<size_t>(lwrb)], "left wrist (ulnar)");
  EXPECT_EQ(markerTitle(c.differences, lwrb),
            "left wrist (ulnar) [LWRB against the expert's RWRB]");
  EXPECT_NE(summaryLine(c).find("C-10 3032..3178 with"), std::string::npos);
  EXPECT_NE(summaryLine(c).find(" (mirrored), cost "), std::string::npos) << summaryLine(c);
  // The value is the distance between the novice's reflected left wrist and
  // the expert's right wrist in their waist frames (the rule, not the label).
  const PreparedTake reflected = mirroredCopy(novice());
  const auto R = body::toWaistFrame(expert().take, expert().model, c.alignment.reference.start,
                                    c.alignment.reference.end);
  const auto T = body::toWaistFrame(reflected.take, reflected.model, c.alignment.target.start,
                                    c.alignment.target.end);
  const int rr = expert().take.find("RWRB"), tr = reflected.take.find("RWRB");
  const auto [i, j] = c.alignment.path[c.alignment.path.size() / 2];
  const double want = (R.pos.block<1, 3>(i, 3 * rr) - T.pos.block<1, 3>(j, 3 * tr)).norm();
  EXPECT_NEAR(c.differences.at(c.alignment.path.size() / 2, lwrb), want, 1e-3);
}

TEST(Comparison, RefusesMissingTakesAndRangesAndStopsWhenCancelled) {
  ComparisonRequest rq;
  EXPECT_THROW(compare(rq), std::invalid_argument);
  rq = requestFor(expert(), novice(), with(Criterion::Distance, 2), Segment{"x", 10, 999999, {}});
  EXPECT_THROW(compare(rq), std::invalid_argument);
  rq = requestFor(expert(), novice(), with(Criterion::Distance, 2), expert().segments.front());
  std::atomic<bool> cancel{true};
  EXPECT_THROW(compare(rq, {&cancel, {}}), match::Cancelled);
}

TEST(Similarity, ReadsTheCostBetweenTheExpertsRepeatAndAnotherFigure) {
  const SimilarityScale scale{200.0, 600.0, 1, 9};
  EXPECT_DOUBLE_EQ(similarityOf(200.0, scale).percent, 100.0);
  EXPECT_DOUBLE_EQ(similarityOf(600.0, scale).percent, 0.0);
  EXPECT_DOUBLE_EQ(similarityOf(400.0, scale).percent, 50.0);
  EXPECT_DOUBLE_EQ(similarityOf(100.0, scale).percent, 100.0);  // clamped
  EXPECT_DOUBLE_EQ(similarityOf(900.0, scale).percent, 0.0);
  EXPECT_EQ(similarityOf(250.0, scale).band, "very close");
  EXPECT_EQ(similarityOf(400.0, scale).band, "close");
  EXPECT_EQ(similarityOf(500.0, scale).band, "different");
}

TEST(Similarity, IsCalibratedOnTheExpertsOwnTake) {
  const MatchSettings s = with(Criterion::Distance, 4);
  const Segment c10 = firstLabelled(expert(), "C-10");
  const auto scale = similarityScale(expert(), c10, expert().segments, s);
  ASSERT_TRUE(scale);
  EXPECT_EQ(scale->repeats, 1);  // 15.csv has C-10 twice
  EXPECT_EQ(scale->others, static_cast<int>(expert().segments.size()) - 2);
  EXPECT_LT(scale->repeat, scale->other);
  // Against itself the expert is as close as can be; the comparison says so.
  const Comparison self = compare(requestFor(expert(), expert(), s, c10));
  ASSERT_TRUE(self.similarity);
  EXPECT_DOUBLE_EQ(self.similarity->percent, 100.0);
  EXPECT_NE(summaryLine(self).find("similarity 100 % (very close)"), std::string::npos)
      << summaryLine(self);
  // The novice lands somewhere on that scale; whole takes have none.
  const Comparison c = compare(requestFor(expert(), novice(), s, c10));
  ASSERT_TRUE(c.similarity);
  EXPECT_DOUBLE_EQ(c.similarity->percent, similarityOf(c.alignment.normalized, *scale).percent);
  auto whole = requestFor(expert(), novice(), s);
  whole.cost_matrix_side = 0;
  EXPECT_FALSE(compare(whole).similarity);
  // A take with one figure only has nothing to calibrate against.
  EXPECT_FALSE(similarityScale(expert(), c10, {c10}, s));
}

TEST(Comparison, DifferencesPairLandmarksNotSpellings) {
  // The novice's take with every label spelt in lower case ("lelb" for
  // "LELB"): the same markers, found by the same set, so the differences the
  // coach sees must be those of the take as spelt by the expert's lab.
  const auto raw = test::sourceDir() / "resources/demo/ll_qq_02_2.c3d";
  const MatchSettings s;
  PreparedTake plain = prepareTake(io::readTake(raw), s);
  Take lower = io::readTake(raw);
  for (auto* v : {&lower.names, &lower.labels})
    for (auto& n : *v)
      std::transform(n.begin(), n.end(), n.begin(),
                     [](unsigned char ch) { return std::tolower(ch); });
  PreparedTake renamed = prepareTake(lower, s);
  plain.segments = renamed.segments = novice().segments;
  ASSERT_EQ(renamed.model.landmarks, plain.model.landmarks);
  const Segment c10 = firstLabelled(expert(), "C-10");
  const Comparison a = compare(requestFor(expert(), plain, s, c10));
  const Comparison b = compare(requestFor(expert(), renamed, s, c10));
  ASSERT_EQ(a.alignment.path, b.alignment.path);
  ASSERT_EQ(a.differences.mm.size(), b.differences.mm.size());
  size_t finite = 0;
  for (size_t i = 0; i < a.differences.mm.size(); ++i) {
    const float x = a.differences.mm[i], y = b.differences.mm[i];
    ASSERT_EQ(std::isfinite(x), std::isfinite(y)) << i;
    if (!std::isfinite(x)) continue;
    ++finite;
    EXPECT_EQ(x, y) << i;
  }
  EXPECT_GT(finite, a.differences.mm.size() / 2);
  EXPECT_EQ(b.differences.labels.front(), lower.names.front());
}

TEST(Comparison, DifferencesOfTwoSkeletonsNamedTheirOwnWay) {
  // Real BVH: a "LeftShoulder / LeftElbow / LeftWrist" skeleton against a
  // game rig's "UpperArm_L / LowerArm_L / Hand_L". The criteria pair their
  // landmarks; the differences must too (they once paired only the three
  // labels both files spell alike: Hips, Neck, Head).
  MD_REQUIRE_SHARED_DATA();
  const MatchSettings s;
  const PreparedTake walk =
      loadPreparedTake(test::sharedData("bvh/data/walk-cycle.bvh"), std::nullopt, s);
  const PreparedTake turn = loadPreparedTake(
      test::sharedData("bandai/bvh/dataset-2_walk-turn-left_masculine_001.bvh"), std::nullopt, s);
  const Comparison c = compare(requestFor(walk, turn, s));
  const auto ranked = rankMarkers(c.differences);
  EXPECT_GE(ranked.size(), 15u);
  bool elbow = false;
  for (const auto& m : ranked)
    if (c.differences.labels[static_cast<size_t>(m.marker)] == "LowerArm_L") {
      elbow = true;
      EXPECT_EQ(c.differences.compared_with[static_cast<size_t>(m.marker)],
                c.mirrored ? "RightElbow" : "LeftElbow");
      EXPECT_GT(m.compared, c.alignment.path.size() / 2);
    }
  EXPECT_TRUE(elbow);
}
