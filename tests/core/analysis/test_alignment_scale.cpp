// align() with costs a row at a time: the same path and cost as the DTW over
// the explicit full matrix (band or none, one worker or several), the band
// honoured, memory in proportion to the band, a clear refusal when too large,
// differences along the path only; the reduced cost matrix sampled when large.
#include "../body/Synthetic.h"
#include "analysis/Alignment.h"
#include "analysis/CostMatrix.h"
#include "analysis/PreparedTake.h"
#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "match/Band.h"
#include "match/Dtw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace md::analysis {
namespace {

using features::Criterion;

const PreparedTake& expert() {
  static const PreparedTake p =
      prepareTake(test::syntheticDance({.frames = 900, .rate_hz = 200.0}), MatchSettings{});
  return p;
}

const PreparedTake& novice() {
  static const PreparedTake p =
      prepareTake(test::syntheticDance({.frames = 700, .rate_hz = 200.0, .limb_amplitude = 1.4}),
                  MatchSettings{});
  return p;
}

MatchSettings with(Criterion c, int n, double band) {
  MatchSettings s;
  s.criterion.criterion = c;
  s.criterion.markers = n;
  s.dtw.band_percent = band;
  return s;
}

features::SegmentFeatures featuresOf(const PreparedTake& p) {
  return features::computeFeatures(p.take, p.model, 0, p.take.frameCount() - 1);
}

TEST(AlignmentScale, SamePathAndCostAsTheFullMatrix) {
  const auto R = featuresOf(expert()), T = featuresOf(novice());
  for (Criterion c : {Criterion::Distance, Criterion::AngleVariance, Criterion::Acceleration,
                      Criterion::Combined})
    for (double band : {0.0, 10.0}) {
      const MatchSettings s = with(c, 6, band);
      const Alignment a = align(expert(), wholeTake(expert()), novice(), wholeTake(novice()), s);
      // The explicit N x M matrix, as a caller asking for it gets it.
      Eigen::MatrixXd full;
      if (c == Criterion::Combined) {
        const auto scales = features::estimateScales({R}, s.criterion);
        full = features::segmentCost(R, T, s.criterion, &scales);
      } else {
        full = features::segmentCost(R, T, s.criterion);
      }
      const match::CostMatrix rm = full;
      const match::DtwPathResult want = match::dtwPath(rm, s.dtw);
      const std::string what =
          std::string(features::criterionName(c)) + " band " + std::to_string(band);
      EXPECT_EQ(a.cost, want.cost) << what;
      EXPECT_EQ(a.path, want.path) << what;
      const match::Band b(R.frames, T.frames, band);
      for (auto [i, j] : a.path) ASSERT_TRUE(b.contains(i, j)) << what;
    }
}

TEST(AlignmentScale, WorkersAndPathMethodsDoNotChangeTheAlignment) {
  MatchSettings s = with(Criterion::Distance, 8, 20);
  AlignControl one;
  one.threads = 1;
  const Alignment a = align(expert(), wholeTake(expert()), novice(), wholeTake(novice()), s, one);
  AlignControl two;
  two.threads = 2;
  // Budgets that give crossings and divide and conquer on these takes.
  const int64_t n = expert().take.frameCount(), m = novice().take.frameCount();
  int methods = 0;
  for (std::size_t limit : {std::size_t{96} << 10, std::size_t{64} << 10, std::size_t{1} << 10}) {
    s.dtw.path_memory_limit = limit;
    const match::PathMethod method = estimateAlignment(n, m, s, two).path_method;
    if (method == match::PathMethod::DirectionMatrix) continue;
    methods |= method == match::PathMethod::Crossings ? 1 : 2;
    const Alignment b = align(expert(), wholeTake(expert()), novice(), wholeTake(novice()), s, two);
    EXPECT_EQ(a.cost, b.cost) << match::toString(method);
    EXPECT_EQ(a.path, b.path) << match::toString(method);
    EXPECT_EQ(a.per_marker, b.per_marker) << match::toString(method);
  }
  EXPECT_EQ(methods, 3);  // both were tried
}

TEST(AlignmentScale, DifferencesAlongThePathAreEachMarkersCost) {
  const auto R = featuresOf(expert()), T = featuresOf(novice());
  const MatchSettings s = with(Criterion::Velocity, 5, 10);
  int steps = 0;
  AlignControl control;
  control.step = [&] { ++steps; };
  const Alignment a =
      align(expert(), wholeTake(expert()), novice(), wholeTake(novice()), s, control);
  EXPECT_EQ(steps, 5);  // one progress tick per attention marker
  const auto idx = features::selectAttention(R, Criterion::Velocity, s.criterion);
  ASSERT_EQ(a.per_marker.size(), idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    EXPECT_EQ(a.markers[k], R.marker_names[static_cast<size_t>(idx[k])]);
    Eigen::MatrixXd m;
    features::markerCost(R, T, Criterion::Velocity, idx[k], m);
    ASSERT_EQ(a.per_marker[k].size(), a.path.size());
    for (size_t p = 0; p < a.path.size(); ++p)
      EXPECT_NEAR(a.per_marker[k][p], m(a.path[p].first, a.path[p].second),
                  1e-12 * std::max(1.0, m(a.path[p].first, a.path[p].second)));
  }
}

TEST(AlignmentScale, MemoryGrowsWithTheBandNotTheMatrix) {
  // Two 10-minute 200 Hz takes (nothing computed: the plan alone).
  const int64_t n = 120000;
  MatchSettings s;
  s.dtw.band_percent = 10;
  const AlignEstimate wide = estimateAlignment(n, n, s);
  s.dtw.band_percent = 1;
  const AlignEstimate narrow = estimateAlignment(n, n, s);
  EXPECT_NEAR(wide.cells / narrow.cells, 10.0, 0.5);  // cells: the band's area
  EXPECT_LT(wide.cells, 0.21 * static_cast<double>(n) * static_cast<double>(n));
  // The directions alone would be 0.7 GB: crossings.
  EXPECT_EQ(wide.path_method, match::PathMethod::Crossings);
  EXPECT_LE(wide.path_bytes, kAlignPathBudget);
  EXPECT_EQ(narrow.path_method, match::PathMethod::DirectionMatrix);
  EXPECT_LE(narrow.path_bytes, kAlignPathBudget);
  s.dtw.band_percent = 0;
  const AlignEstimate none = estimateAlignment(n, n, s);
  EXPECT_EQ(none.cells, static_cast<double>(n) * static_cast<double>(n));
  EXPECT_GT(none.cells, AlignControl{}.max_cells);  // align() refuses it (below)
  EXPECT_LE(none.path_bytes, kAlignPathBudget);
}

TEST(AlignmentScale, RefusesAnAlignmentOverItsCellLimitNamingTheSizes) {
  AlignControl control;
  control.max_cells = 1e5;  // 900 x 700 = 630,000 cells without a band
  try {
    align(expert(), wholeTake(expert()), novice(), wholeTake(novice()),
          with(Criterion::Distance, 4, 0), control);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("900 x 700 frames"), std::string::npos) << m;
    EXPECT_NE(m.find("no band"), std::string::npos) << m;
    EXPECT_NE(m.find("6.3e+05 DTW cells"), std::string::npos) << m;
    EXPECT_NE(m.find(" MB"), std::string::npos) << m;
  }
  // With a band the area is small enough.
  EXPECT_NO_THROW(align(expert(), wholeTake(expert()), novice(), wholeTake(novice()),
                        with(Criterion::Distance, 4, 5), control));
}

TEST(AlignmentScale, LargeReducedMatricesAverageASampleOfEachBlock) {
  const auto R = featuresOf(expert()), T = featuresOf(novice());
  features::CriterionOptions o;
  o.criterion = Criterion::Distance;
  o.markers = 4;
  const Eigen::MatrixXd full = features::segmentCost(R, T, o);
  // Blocks of at most `samples` frames a side: the sample is every frame.
  const auto exact = reducedCostMatrix(R, T, o, {.max_side = 300});
  const auto every = reducedCostMatrix(R, T, o, {.max_side = 300, .exact_cells = 0, .samples = 8});
  EXPECT_EQ(every.cells, exact.cells);
  // Larger blocks: a mean of some of the block's cells, so within its range.
  const auto sampled = reducedCostMatrix(R, T, o, {.max_side = 20, .exact_cells = 0, .samples = 4});
  ASSERT_EQ(sampled.rows, 20);
  Eigen::MatrixXd lo = Eigen::MatrixXd::Constant(20, 20, INFINITY), hi = -lo;
  for (int i = 0; i < R.frames; ++i)
    for (int j = 0; j < T.frames; ++j) {
      const int r = sampled.rowOf(i), c = sampled.colOf(j);
      lo(r, c) = std::min(lo(r, c), full(i, j));
      hi(r, c) = std::max(hi(r, c), full(i, j));
    }
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) {
      EXPECT_GE(sampled.at(r, c), lo(r, c) * (1 - 1e-6));
      EXPECT_LE(sampled.at(r, c), hi(r, c) * (1 + 1e-6));
    }
}

}  // namespace
}  // namespace md::analysis
