// The take-level mirroring decision: the rule on constructed cost tables, and
// on a real take against its own mirror image.
#include "analysis/Identification.h"
#include "analysis/MirrorDecision.h"
#include "analysis/PreparedTake.h"

#include <gtest/gtest.h>

#include <cmath>

#include "TestData.h"

using namespace md::analysis;
using md::features::Criterion;

namespace {
const double NaN = std::nan("");
}

TEST(MirrorDecision, FollowsTheMedianBestMatchNotOneSegment) {
  // Three reference segments: two fit better as recorded, one (a wrong figure
  // whose reflection happens to fit) much better reflected. The median decides.
  CostTable rec = {{1.0, 5.0}, {5.0, 1.0}, {9.0, 9.0}};
  CostTable refl = {{3.0, 6.0}, {6.0, 3.0}, {0.1, 0.1}};
  EXPECT_FALSE(reflectedFitsBetter(rec, refl));
  EXPECT_TRUE(reflectedFitsBetter(refl, rec));
  // Cells not compared (NaN) are ignored; no finite cell: as recorded.
  CostTable recGap = {{NaN, 4.0}, {NaN, 4.0}}, reflGap = {{0.0, 2.0}, {NaN, 2.0}};
  EXPECT_TRUE(reflectedFitsBetter(recGap, reflGap));
  EXPECT_FALSE(reflectedFitsBetter({{NaN}}, {{0.0}}));
  EXPECT_THROW(reflectedFitsBetter({{1.0}}, {{1.0, 2.0}}), std::invalid_argument);
}

TEST(MirrorDecision, AppliesOneDecisionToEveryCellOfATakePair) {
  // Rows: reference takes 0, 0, 1; columns: target takes 0, 1, 1.
  CostTable rec = {{NaN, 2.0, 2.0}, {1.0, 2.0, 2.0}, {5.0, 5.0, 5.0}};
  CostTable refl = {{NaN, 1.0, 9.0}, {3.0, 1.0, 9.0}, {4.0, 6.0, 6.0}};
  std::vector<TakePairMirror> d;
  auto out = choosePerTakePair(rec, refl, {0, 0, 1}, {0, 1, 1}, {}, &d);
  ASSERT_EQ(d.size(), 4u);
  // Pair (0, 1): best matches 1 and 1 reflected against 2 and 2: reflected, and
  // its cell (0, 2) takes the reflected 9 although 2 was cheaper there.
  EXPECT_TRUE(d[1].reflected);
  EXPECT_EQ(out[0][2], 9.0);
  EXPECT_EQ(out[1][1], 1.0);
  EXPECT_FALSE(d[3].reflected);  // pair (1, 1): 6 against 5
  EXPECT_EQ(out[2][1], 5.0);
  EXPECT_FALSE(d[0].reflected);  // pair (0, 0): 3 against 1
  EXPECT_TRUE(d[2].reflected);   // pair (1, 0): 4 against 5
  EXPECT_EQ(out[2][0], 4.0);
  EXPECT_TRUE(std::isnan(out[0][0]));
  // The same take is never reflected against itself.
  auto same = choosePerTakePair(
      rec, refl, {0, 0, 1}, {0, 1, 1}, [](size_t a, size_t b) { return a == 1 && b == 0; }, &d);
  EXPECT_FALSE(d[2].reflected);
  EXPECT_EQ(same[2][0], 5.0);
  EXPECT_THROW(choosePerTakePair(rec, refl, {0, 0}, {0, 1, 1}), std::invalid_argument);
}

TEST(MirrorDecision, AMirroredTakeIsDetectedAndItsSegmentsFound) {
  // Performer B's demo take against its own mirror image under another name:
  // the partner of every clip is its reflected copy.
  MatchSettings s;
  s.criterion.criterion = Criterion::Distance;
  s.criterion.markers = 8;
  s.mirror = MatchSettings::Mirror::Either;
  s.mirror_choice = MatchSettings::MirrorChoice::PerTakePair;
  const auto dir = md::test::sourceDir() / "resources/demo";
  const auto b = loadPreparedTake(dir / "15.c3d", dir / "15.csv", s);
  auto mirrored = mirroredCopy(b);
  mirrored.file = "mirrored-15.c3d";
  auto copy = b;
  copy.file = "copy-15.c3d";

  const auto found = identify({b}, {mirrored}, s);
  ASSERT_EQ(found.mirror_decisions.size(), 1u);
  EXPECT_TRUE(found.mirror_decisions[0].reflected);
  EXPECT_EQ(found.mirror_decisions[0].target_file, "mirrored-15.c3d");
  for (const auto& r : found.ranking) {
    ASSERT_FALSE(r.targets.empty());
    EXPECT_EQ(r.targets.front().segment.start, r.reference.start) << r.reference.label;
    EXPECT_NEAR(r.targets.front().cost, 0.0, 1e-6);
  }
  EXPECT_DOUBLE_EQ(found.score.top1, 100.0);

  // As recorded the mirrored clips are not themselves; an unmirrored copy is
  // decided as recorded.
  auto off = s;
  off.mirror = MatchSettings::Mirror::Off;
  EXPECT_LT(identify({b}, {mirrored}, off).score.top1, 100.0);
  const auto same = identify({b}, {copy}, s);
  ASSERT_EQ(same.mirror_decisions.size(), 1u);
  EXPECT_FALSE(same.mirror_decisions[0].reflected);
}
