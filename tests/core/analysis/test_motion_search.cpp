#include "analysis/MotionSearch.h"
#include "analysis/PreparedTake.h"
#include "match/Cancelled.h"

#include <gtest/gtest.h>

#include "AnalysisTestUtil.h"
#include "TestData.h"

using namespace md;
using namespace md::analysis;
using features::Criterion;

namespace {

const PreparedTake& performerB() {
  static PreparedTake t = [] {
    auto dir = test::sourceDir() / "resources/demo";
    return loadPreparedTake(dir / "15.c3d", dir / "15.csv", MatchSettings{});
  }();
  return t;
}

MatchSettings with(Criterion c, int n) { return test::settingsWith(c, n); }

bool overlap(const Segment& a, const Segment& b) { return a.start <= b.end && b.start <= a.end; }

}  // namespace

TEST(MotionSearch, FindsACutMotionInItsOwnUnsegmentedTake) {
  const PreparedTake& b = performerB();
  // The same take with its segments forgotten: the search must find each cut
  // motion where it was cut, up to a frame or two (the derivatives at the ends
  // of a segment are one-sided, inside the whole take central).
  PreparedTake plain = b;
  plain.segments.clear();
  for (size_t s : {size_t{3}, size_t{11}}) {
    const Segment& ref = b.segments.at(s);
    SearchOptions o;
    o.k = 2;
    const auto found = searchMotion(b, ref, plain, with(Criterion::Velocity, 8), o);
    ASSERT_EQ(found.size(), 2u) << ref.label;
    EXPECT_NEAR(static_cast<double>(found[0].span.start), static_cast<double>(ref.start), 3.0)
        << ref.label;
    EXPECT_NEAR(static_cast<double>(found[0].span.end), static_cast<double>(ref.end), 3.0)
        << ref.label;
    EXPECT_EQ(found[0].span.label, ref.label);
    // Best first, not overlapping, each aligned over exactly its span.
    EXPECT_LE(found[0].search_cost, found[1].search_cost);
    EXPECT_FALSE(overlap(found[0].span, found[1].span));
    for (const auto& f : found) {
      EXPECT_EQ(f.alignment.target, f.span);
      EXPECT_EQ(f.alignment.reference, ref);
      ASSERT_FALSE(f.alignment.path.empty());
      EXPECT_EQ(f.alignment.path.back().second, f.span.length() - 1);
    }
    // Its own place is (nearly) free of cost; the next best span is not.
    EXPECT_LT(found[0].alignment.normalized, 0.2 * found[1].alignment.normalized) << ref.label;
  }
}

TEST(MotionSearch, WorksForTheCombinedCriterionAndVarianceCriteria) {
  const PreparedTake& b = performerB();
  PreparedTake plain = b;
  plain.segments.clear();
  const Segment& ref = b.segments.at(5);
  for (Criterion c : {Criterion::Combined, Criterion::AngleVariance}) {
    SearchOptions o;
    o.k = 1;
    const auto found = searchMotion(b, ref, plain, with(c, 4), o);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_TRUE(overlap(found[0].span, ref)) << features::criterionName(c);
  }
}

TEST(MotionSearch, RefusesARangeOutsideTheReferenceAndStopsWhenCancelled) {
  const PreparedTake& b = performerB();
  Segment bad{"x", 10, b.take.frameCount() + 10, {}};
  EXPECT_THROW(searchMotion(b, bad, b, MatchSettings{}), std::invalid_argument);
  std::atomic<bool> cancel{true};
  SearchOptions o;
  o.cancel = &cancel;
  EXPECT_THROW(searchMotion(b, b.segments.at(0), b, MatchSettings{}, o), match::Cancelled);
}

TEST(MotionSearch, FindsTheMirroredTwinOnlyWhenMirroringIsAsked) {
  const PreparedTake& b = performerB();
  // The take reflected left<->right: as recorded a cut motion is no longer
  // itself, reflected back it is again (at its own place, found "mirrored").
  PreparedTake twin = mirroredCopy(b);
  twin.segments.clear();
  const Segment& ref = b.segments.at(11);
  SearchOptions o;
  o.k = 1;
  auto s = with(Criterion::Distance, 8);
  s.mirror = MatchSettings::Mirror::On;
  const auto on = searchMotion(b, ref, twin, s, o);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_TRUE(on[0].mirrored);
  EXPECT_NEAR(static_cast<double>(on[0].span.start), static_cast<double>(ref.start), 3.0);
  s.mirror = MatchSettings::Mirror::Either;
  const auto either = searchMotion(b, ref, twin, s, o);
  ASSERT_EQ(either.size(), 1u);
  EXPECT_TRUE(either[0].mirrored);
  EXPECT_DOUBLE_EQ(either[0].search_cost, on[0].search_cost);
  s.mirror = MatchSettings::Mirror::Off;
  const auto off = searchMotion(b, ref, twin, s, o);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_FALSE(off[0].mirrored);
  EXPECT_GT(off[0].search_cost, 2.0 * on[0].search_cost);
}
