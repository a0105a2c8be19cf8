#include "analysis/Alignment.h"
#include "analysis/Identification.h"
#include "analysis/PreparedTake.h"
#include "match/Cancelled.h"
#include "match/WarpingPath.h"

#include <gtest/gtest.h>

#include <chrono>

#include "AnalysisTestUtil.h"
#include "TestData.h"

using namespace md;
using namespace md::analysis;
using features::Criterion;

namespace {

// The bundled demo takes (performer B and performer C, Cha-cha), always in the tree.
const std::vector<PreparedTake>& demoTakes() {
  static std::vector<PreparedTake> takes = [] {
    MatchSettings s;
    auto dir = test::sourceDir() / "resources/demo";
    std::vector<PreparedTake> t;
    t.push_back(loadPreparedTake(dir / "15.c3d", dir / "15.csv", s));
    t.push_back(loadPreparedTake(dir / "ll_qq_02_2.c3d", dir / "ll_qq_02_2.csv", s));
    return t;
  }();
  return takes;
}

MatchSettings with(Criterion c, int n) { return test::settingsWith(c, n); }

}  // namespace

TEST(Identification, LeavesEachClipOutOfItsOwnRanking) {
  const auto& takes = demoTakes();
  std::vector<PreparedTake> b = {takes[0]};
  auto res = identify(b, b, with(Criterion::Distance, 2));
  ASSERT_EQ(res.ranking.size(), takes[0].segments.size());
  for (const auto& r : res.ranking) {
    EXPECT_EQ(r.targets.size(), takes[0].segments.size() - 1);
    for (const auto& t : r.targets) {
      EXPECT_FALSE(t.segment.start == r.reference.start && t.segment.end == r.reference.end);
      EXPECT_TRUE(std::isfinite(t.cost));
    }
    for (size_t i = 1; i < r.targets.size(); ++i)
      EXPECT_LE(r.targets[i - 1].cost, r.targets[i].cost);
    EXPECT_EQ(r.attention.size(), 2u);
  }
  // performer B dances C-1, C-2, C-10 and C-11 twice each: 4 labels x 2 clips score.
  EXPECT_EQ(res.score.references, 8);
  EXPECT_EQ(res.score.slots, 8);
}

TEST(Identification, SweepAccumulationEqualsDirectIdentification) {
  // The sweep adds one marker at a time to nested attention lists; a direct
  // identify computes each n from scratch. Both must give the same scores.
  const auto& takes = demoTakes();
  std::vector<PreparedTake> b = {takes[0]};
  auto sw = sweep(b, b, MatchSettings{}, {Criterion::Velocity, Criterion::AngleVariance}, 3);
  ASSERT_EQ(sw.rows.size(), 3u + 2u);  // velocity n=1..3, angle-variance n=2..3
  for (const auto& row : sw.rows) {
    auto direct = identify(b, b, with(row.criterion, row.markers));
    EXPECT_DOUBLE_EQ(row.score.rate, direct.score.rate)
        << features::criterionName(row.criterion) << " n=" << row.markers;
    EXPECT_DOUBLE_EQ(row.score.top1, direct.score.top1);
  }
}

TEST(Identification, SweepLeavesOutMarkerCountsBeyondTheSet) {
  const auto& takes = demoTakes();
  std::vector<PreparedTake> b = {takes[0]};
  auto sw = sweep(b, b, MatchSettings{}, {Criterion::Angle}, 20);
  const int joints = static_cast<int>(b[0].model.joints.size());
  ASSERT_GT(joints, 0);
  ASSERT_LT(joints, 20);
  EXPECT_EQ(static_cast<int>(sw.rows.size()), joints);
  for (const auto& row : sw.rows) EXPECT_LE(row.markers, joints);
}

TEST(Identification, MirroringTheFollowerFindsTheSharedFigures) {
  // B and C dance C-1, C-10 and C-11 as partners: mirror images of each other.
  const auto& takes = demoTakes();
  std::vector<PreparedTake> b = {takes[0]}, c = {takes[1]};
  auto s = with(Criterion::Distance, 8);
  s.mirror = MatchSettings::Mirror::Off;
  auto plain = identify(b, c, s);
  s.mirror = MatchSettings::Mirror::On;
  auto mirrored = identify(b, c, s);
  EXPECT_EQ(mirrored.score.references, 6);
  EXPECT_GT(mirrored.score.rate, plain.score.rate + 30.0);
  s.mirror = MatchSettings::Mirror::Either;
  s.mirror_choice = MatchSettings::MirrorChoice::PerSegment;
  auto either = identify(b, c, s);
  EXPECT_GE(either.score.rate, plain.score.rate);
}

TEST(Identification, SkipLabelsLeavesThemOut) {
  const auto& takes = demoTakes();
  std::vector<PreparedTake> c = {takes[1]};
  SegmentFilter f{{"C-0", "C-1"}};
  auto res = identify(c, c, with(Criterion::Distance, 1), f);
  EXPECT_EQ(res.ranking.size(), takes[1].segments.size() - 2);
  for (const auto& r : res.ranking) {
    EXPECT_NE(r.reference.label, "C-0");
    for (const auto& t : r.targets) EXPECT_NE(t.segment.label, "C-1");
  }
}

TEST(Identification, CancelStopsPromptly) {
  const auto& takes = demoTakes();
  std::atomic<bool> cancel{false};
  RunControl rc;
  rc.cancel = &cancel;
  rc.progress = [&](size_t, size_t) { cancel = true; };
  auto t0 = std::chrono::steady_clock::now();
  auto res = sweep(takes, takes, MatchSettings{}, {Criterion::Distance, Criterion::Acceleration}, 8,
                   {}, rc);
  auto ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(res.cancelled);
  RunControl none;
  auto t1 = std::chrono::steady_clock::now();
  sweep({takes[0]}, {takes[0]}, MatchSettings{}, {Criterion::Distance}, 1, {}, none);
  auto oneMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  // The full run would be many times the cheapest one; the cancelled run stops early.
  EXPECT_LT(ms, 20 * oneMs + 500) << "cancelled after " << ms << " ms";
}

TEST(Identification, RefusesTakesWithoutSegments) {
  const auto& takes = demoTakes();
  auto noSeg = takes[0];
  noSeg.segments.clear();
  EXPECT_THROW(identify({noSeg}, {takes[1]}, MatchSettings{}), std::runtime_error);
}

TEST(Alignment, PathCoversBothSegmentsAndReportsMarkers) {
  const auto& takes = demoTakes();
  const auto& ra = takes[0].segments.at(11);  // a C-10 of B
  Segment rb;
  for (const auto& s : takes[1].segments)
    if (s.label == "C-10") rb = s;
  ASSERT_EQ(ra.label, "C-10");
  auto al = align(takes[0], ra, takes[1], rb, with(Criterion::Distance, 4));
  ASSERT_FALSE(al.path.empty());
  EXPECT_EQ(al.path.front(), (match::PathPoint{0, 0}));
  EXPECT_EQ(al.path.back(), (match::PathPoint{ra.length() - 1, rb.length() - 1}));
  EXPECT_TRUE(match::isValidStepSequence(al.path, match::StepPattern::Symmetric2));
  EXPECT_NEAR(al.normalized, al.cost / (ra.length() + rb.length()), 1e-9 * al.cost);
  ASSERT_EQ(al.markers.size(), 4u);
  ASSERT_EQ(al.per_marker.size(), 4u);
  // Distance criterion: the local cost along the path is the sum of the per-marker
  // differences, so the weighted sum over the path reproduces the DTW cost.
  double recomputed = 0;
  for (size_t p = 0; p < al.path.size(); ++p) {
    double d = 0;
    for (const auto& m : al.per_marker) d += m[p];
    bool diag = p == 0 || (al.path[p].first != al.path[p - 1].first &&
                           al.path[p].second != al.path[p - 1].second);
    recomputed += (diag ? 2.0 : 1.0) * d;
  }
  EXPECT_NEAR(recomputed, al.cost, 1e-6 * al.cost);
  Segment bad = ra;
  bad.end = takes[0].take.frameCount() + 5;
  EXPECT_THROW(align(takes[0], bad, takes[1], rb, MatchSettings{}), std::invalid_argument);
}

TEST(Alignment, WholeTakesCancelPromptlyAndSkipPerMarkerWhenAsked) {
  const auto& takes = demoTakes();
  Segment ra{"", 0, 1999, {}}, rb{"", 0, 1799, {}};
  auto s = with(Criterion::Velocity, 3);
  s.dtw.band_percent = 10;
  std::atomic<bool> cancel{false};
  int steps = 0;
  auto lean = align(takes[0], ra, takes[1], rb, s, {&cancel, false, [&] { ++steps; }});
  EXPECT_EQ(steps, 3);
  EXPECT_TRUE(lean.per_marker.empty());
  EXPECT_EQ(lean.markers.size(), 3u);
  auto full = align(takes[0], ra, takes[1], rb, s);
  EXPECT_DOUBLE_EQ(lean.cost, full.cost);  // same alignment, with or without per_marker
  EXPECT_EQ(lean.path, full.path);
  // Raised after the first marker: stops there instead of finishing.
  cancel = false;
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(align(takes[0], ra, takes[1], rb, s, {&cancel, false, [&] { cancel = true; }}),
               match::Cancelled);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(Identification, ReproducesTheIndependentBaselineOnTheChaChaPool) {
  MD_REQUIRE_SHARED_DATA();
  // method.md's independent implementation, same decisions: pool of all labelled
  // Cha-cha clips, each against all others. Its table: distance n=1 38.7,
  // velocity n=1 46.8 and n=4 54.8, acceleration n=4 66.1 and n=8 67.7.
  // The baseline compares the takes as recorded.
  MatchSettings s;
  s.mirror = MatchSettings::Mirror::Off;
  std::vector<PreparedTake> pool;
  for (const char* f : {"15", "ll_qq_02_2", "ll_qq_03_1", "ll_qq_03_2", "ll_qq_03_3", "ll_qq_03_4",
                        "ll_qq_04_2", "ll_qq_4_1"})
    pool.push_back(
        loadPreparedTake(test::sharedData(std::string("choreonet/c3d/") + f + ".c3d"),
                         test::sharedData(std::string("choreonet/segments/") + f + ".csv"), s));
  auto sw =
      sweep(pool, pool, s, {Criterion::Distance, Criterion::Velocity, Criterion::Acceleration}, 8);
  auto rate = [&](Criterion c, int n) {
    for (const auto& r : sw.rows)
      if (r.criterion == c && r.markers == n) return r.score;
    return IdentificationScore{};
  };
  EXPECT_EQ(rate(Criterion::Distance, 1).references, 18);
  EXPECT_EQ(rate(Criterion::Distance, 1).slots, 62);
  EXPECT_NEAR(rate(Criterion::Distance, 1).rate, 38.7, 0.06);
  EXPECT_NEAR(rate(Criterion::Velocity, 1).rate, 46.8, 0.06);
  EXPECT_NEAR(rate(Criterion::Velocity, 4).rate, 54.8, 0.06);
  EXPECT_NEAR(rate(Criterion::Acceleration, 4).rate, 66.1, 0.06);
  EXPECT_NEAR(rate(Criterion::Acceleration, 8).rate, 67.7, 0.06);
}

TEST(Identification, DefaultBeatsTheIndependentBaselineOnBothPoolMeasures) {
  MD_REQUIRE_SHARED_DATA();
  // The program default (docs/evaluation.md section 6) must stay above the
  // baseline's best, 67.7 % on the pool and 45.0 % without the C-0 intro clips.
  const MatchSettings s;
  std::vector<PreparedTake> pool;
  for (const char* f : {"15", "ll_qq_02_2", "ll_qq_03_1", "ll_qq_03_2", "ll_qq_03_3", "ll_qq_03_4",
                        "ll_qq_04_2", "ll_qq_4_1"})
    pool.push_back(
        loadPreparedTake(test::sharedData(std::string("choreonet/c3d/") + f + ".c3d"),
                         test::sharedData(std::string("choreonet/segments/") + f + ".csv"), s));
  const auto all = identify(pool, pool, s);
  const auto noIntro = identify(pool, pool, s, SegmentFilter{{"C-0"}});
  EXPECT_EQ(all.score.slots, 62);
  EXPECT_EQ(noIntro.score.slots, 20);
  EXPECT_GT(all.score.rate, 67.7 + 0.06);
  EXPECT_GT(noIntro.score.rate, 45.0 + 0.06);
  EXPECT_FALSE(all.mirror_decisions.empty());
}
