// LocalCostRows (the DTW's local costs, a row at a time) against the per-cell
// definition of every criterion, on random and real data, for every
// instruction set of the row kernel; and the same bits however a row is cut.
#include "RandomFeatures.h"
#include "TestData.h"
#include "body/MarkerSet.h"
#include "features/Attention.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"
#include "features/detail/CostKernels.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

using namespace md::features;

using test::randomFeatures;

namespace {

// x_m(i, j) as method.md defines it, written out (markers matched by name).
double perMarker(const SegmentFeatures& R, const SegmentFeatures& T, Criterion base, int r, int i,
                 int j) {
  if (base == Criterion::Angle) {
    const int t = T.jointIndex(R.joint_names[static_cast<size_t>(r)]);
    return std::abs(R.angle(i, r) - T.angle(j, t));
  }
  const int t = T.markerIndex(R.marker_names[static_cast<size_t>(r)]);
  if (base == Criterion::Distance) {
    double s = 0;
    for (int a = 0; a < 3; ++a) s += std::pow(R.pos(i, 3 * r + a) - T.pos(j, 3 * t + a), 2);
    return std::sqrt(s);
  }
  const auto& q = base == Criterion::Velocity ? R.speed : R.accel;
  const auto& p = base == Criterion::Velocity ? T.speed : T.accel;
  return std::abs(q(i, r) - p(j, t));
}

// The terms' d(i, j): each a sum, or the two-pass population variance.
double perCell(const SegmentFeatures& R, const SegmentFeatures& T,
               const std::vector<CostTerm>& terms, int i, int j) {
  double total = 0;
  for (const CostTerm& t : terms) {
    std::vector<double> x;
    for (int m : t.attention) x.push_back(perMarker(R, T, baseQuantity(t.criterion), m, i, j));
    double sum = 0;
    for (double v : x) sum += v;
    double c = sum;
    if (isVariance(t.criterion)) {
      const double mean = x.empty() ? 0.0 : sum / static_cast<double>(x.size());
      c = 0;
      for (double v : x) c += (v - mean) * (v - mean);
      if (!x.empty()) c /= static_cast<double>(x.size());
    }
    total += t.weight * c;
  }
  return total;
}

// Worst |got - want| / |want| over all cells (0 / 0 counts as exact), for
// every instruction set; also checks that every set gives the same bits.
double worstRelative(const SegmentFeatures& R, const SegmentFeatures& T,
                     const std::vector<CostTerm>& terms, const std::string& what) {
  LocalCostRows rows(R, T, terms);
  std::vector<double> first(static_cast<size_t>(T.frames));
  double worst = 0;
  for (detail::Isa isa : detail::availableIsas()) {
    rows.useIsa(isa);
    std::vector<double> row(static_cast<size_t>(T.frames));
    for (int i = 0; i < R.frames; ++i) {
      rows.fill(i, 0, T.frames - 1, row.data());
      if (isa == detail::Isa::Sse2 && i == 0) first = row;
      if (i == 0) {
        for (int j = 0; j < T.frames; ++j)
          EXPECT_EQ(row[static_cast<size_t>(j)], first[static_cast<size_t>(j)])
              << what << " " << detail::isaName(isa) << " j=" << j;
      }
      for (int j = 0; j < T.frames; ++j) {
        const double want = perCell(R, T, terms, i, j), got = row[static_cast<size_t>(j)];
        if (want == got) continue;
        worst = std::max(worst, std::abs(got - want) / std::abs(want));
      }
    }
  }
  return worst;
}

std::vector<CostTerm> single(Criterion c, std::vector<int> att) {
  return {{c, std::move(att), 1.0}};
}

}  // namespace

TEST(CostRows, EveryCriterionEqualsThePerCellDefinition) {
  // 37 columns: whole vectors of every width and a partial one.
  const SegmentFeatures R = randomFeatures(13, 9, 7, 1), T = randomFeatures(37, 9, 7, 2);
  for (Criterion c : kBaseCriteria)
    for (const std::vector<int>& att :
         {std::vector<int>{4}, std::vector<int>{6, 0, 3}, std::vector<int>{0, 1, 2, 3, 4, 5, 6}}) {
      const std::string what = std::string(criterionName(c)) + " n=" + std::to_string(att.size());
      EXPECT_LE(worstRelative(R, T, single(c, att), what), 1e-12) << what;
    }
  // Combined: weighted terms in two index spaces.
  const std::vector<CostTerm> combined = {{Criterion::Distance, {1, 2}, 0.25},
                                          {Criterion::AngleVariance, {0, 5, 6}, 3.0},
                                          {Criterion::Acceleration, {8}, 1e-3}};
  EXPECT_LE(worstRelative(R, T, combined, "combined"), 1e-12);
}

TEST(CostRows, VarianceStaysExactWhenTheSpreadIsTinyAgainstTheMean) {
  // Every |dtheta| is 100 degrees give or take 1e-7: E[x^2] - E[x]^2 would
  // lose all digits; the two passes keep them.
  SegmentFeatures R = randomFeatures(5, 2, 6, 3), T = randomFeatures(5, 2, 6, 4);
  T.angle = R.angle.array() + 100.0;
  for (int j = 0; j < 5; ++j) T.angle(j, 2) += 1e-7 * (j + 1);
  const auto terms = single(Criterion::AngleVariance, {0, 1, 2, 3, 4, 5});
  EXPECT_LE(worstRelative(R, T, terms, "tiny spread"), 1e-12);
  const LocalCostRows rows(R, T, terms);
  double v;
  rows.fill(0, 4, 4, &v);
  EXPECT_GT(v, 0.0);
}

TEST(CostRows, APieceOfARowHasTheSameBitsAsTheWholeRow) {
  // The band, the tiles and the two passes of path recovery cut rows anywhere.
  const SegmentFeatures R = randomFeatures(6, 8, 8, 5), T = randomFeatures(301, 8, 8, 6);
  std::mt19937 g(7);
  std::uniform_int_distribution<int> at(0, 300);
  for (Criterion c : kBaseCriteria) {
    LocalCostRows rows(R, T, single(c, {7, 1, 3, 2}));
    for (detail::Isa isa : detail::availableIsas()) {
      rows.useIsa(isa);
      std::vector<double> whole(301), piece(301);
      for (int i = 0; i < 6; ++i) {
        rows.fill(i, 0, 300, whole.data());
        for (int trial = 0; trial < 20; ++trial) {
          int a = at(g), b = at(g);
          if (a > b) std::swap(a, b);
          rows.fill(i, a, b, piece.data());
          for (int j = a; j <= b; ++j)
            ASSERT_EQ(piece[static_cast<size_t>(j - a)], whole[static_cast<size_t>(j)])
                << criterionName(c) << " " << detail::isaName(isa) << " [" << a << "," << b
                << "] j=" << j;
        }
      }
    }
  }
}

TEST(CostRows, FullMatricesAndCellsAgreeWithTheRows) {
  const SegmentFeatures R = randomFeatures(11, 5, 3, 8), T = randomFeatures(17, 5, 3, 9);
  for (Criterion c : kBaseCriteria) {
    const std::vector<int> att = usesJoints(c) ? std::vector<int>{2, 0} : std::vector<int>{4, 1, 3};
    const LocalCostRows rows(R, T, single(c, att));
    const Eigen::MatrixXd full = localCost(R, T, c, att);
    std::vector<double> row(17);
    for (int i = 0; i < 11; ++i) {
      rows.fill(i, 0, 16, row.data());
      for (int j = 0; j < 17; ++j) EXPECT_EQ(full(i, j), row[static_cast<size_t>(j)]);
    }
    // One marker's value, cell by cell (the differences align() reports).
    for (int i = 0; i < 11; ++i)
      for (int j = 0; j < 17; ++j) {
        const LocalCostRows one(R, T, single(baseQuantity(c), {att[0]}));
        double v;
        one.fill(i, j, j, &v);
        EXPECT_NEAR(markerValue(R, T, baseQuantity(c), att[0], att[0], i, j), v, 1e-12 * v);
      }
  }
}

TEST(CostRows, NoMarkersNaNAndMissingMarkers) {
  SegmentFeatures R = randomFeatures(4, 3, 2, 10), T = randomFeatures(5, 3, 2, 11);
  std::vector<double> row(5);
  LocalCostRows(R, T, single(Criterion::DistanceVariance, {})).fill(1, 0, 4, row.data());
  for (double v : row) EXPECT_EQ(v, 0.0);
  R.pos(2, 4) = NAN;  // marker 1, frame 2
  LocalCostRows(R, T, single(Criterion::Distance, {0, 1})).fill(2, 0, 4, row.data());
  for (double v : row) EXPECT_TRUE(std::isnan(v));
  LocalCostRows(R, T, single(Criterion::Distance, {0, 2})).fill(2, 0, 4, row.data());
  for (double v : row) EXPECT_TRUE(std::isfinite(v));
  T.marker_names[2] = "other";
  try {
    LocalCostRows(R, T, single(Criterion::Velocity, {2}), "novice.c3d");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("novice.c3d has no marker 'M2'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LocalCostRows(R, T, single(Criterion::Angle, {2})), std::invalid_argument);
  EXPECT_THROW(LocalCostRows(R, T, single(Criterion::Combined, {0})), std::invalid_argument);
}

TEST(CostRows, RealDanceSegmentsEqualThePerCellDefinition) {
  MD_REQUIRE_SHARED_DATA();
  const md::Take take = md::io::readTake(md::test::sharedData("choreonet/c3d/15.c3d"));
  const auto sets = md::body::loadMarkerSets(md::test::sourceDir() / "resources" / "markersets");
  const auto rec = md::body::recognise(sets, take);
  // Two figures of the take (frames as in choreonet/segments/15.csv, shortened).
  const SegmentFeatures R = computeFeatures(take, rec.model, 100, 219);
  const SegmentFeatures T = computeFeatures(take, rec.model, 900, 1003);
  for (Criterion c : kBaseCriteria) {
    const auto att = topN(ranking(R, c), 8);
    EXPECT_LE(worstRelative(R, T, single(c, att), std::string(criterionName(c))), 1e-12)
        << criterionName(c);
  }
  CriterionOptions o;
  o.criterion = Criterion::Combined;
  const CriterionScales s = estimateScales(std::vector<SegmentFeatures>{R, T}, o);
  EXPECT_LE(worstRelative(R, T, criterionTerms(R, o, &s), "combined"), 1e-12);
}

TEST(CostRows, NothingInCommonToCompareIsRefusedNotAZeroCost) {
  // Two takes whose joints are all defined differently keep no joint
  // (body/CommonLandmarks.h): an angle criterion would compare nothing and
  // call every pair a perfect match.
  const SegmentFeatures R = md::features::test::randomFeatures(20, 4, 0, 1);
  CriterionOptions o;
  o.criterion = Criterion::Angle;
  try {
    criterionTerms(R, o, nullptr);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("criterion angle: the takes have no joint angle in common"),
        std::string::npos)
        << e.what();
  }
  o.criterion = Criterion::AngleVariance;
  EXPECT_THROW(criterionTerms(R, o, nullptr), std::invalid_argument);
  // The marker criteria still have their markers.
  o.criterion = Criterion::Distance;
  EXPECT_EQ(criterionTerms(R, o, nullptr).front().attention.size(), 4u);
  // Combined: its angle term is empty but the others compare markers.
  o.criterion = Criterion::Combined;
  o.markers = 4;
  const SegmentFeatures T = md::features::test::randomFeatures(20, 4, 0, 2);
  const CriterionScales s = estimateScales(std::vector<SegmentFeatures>{R, T}, o);
  EXPECT_FALSE(criterionTerms(R, o, &s).empty());
  // No marker and no joint: refused too.
  const SegmentFeatures none = md::features::test::randomFeatures(20, 0, 0, 3);
  o.criterion = Criterion::Velocity;
  EXPECT_THROW(criterionTerms(none, o, nullptr), std::invalid_argument);
}
