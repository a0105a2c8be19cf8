#include "RandomFeatures.h"
#include "features/Attention.h"
#include "features/Criterion.h"
#include "features/LocalCost.h"
#include "features/SegmentCost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace md::features;

using test::randomFeatures;

namespace {

// The per-marker quantity x_m(i, j) by definition, with plain loops.
double quantity(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c, int m, int i,
                int j) {
  switch (baseQuantity(c)) {
    case Criterion::Distance: {
      double s = 0;
      for (int a = 0; a < 3; ++a) {
        const double d = R.pos(i, 3 * m + a) - T.pos(j, 3 * m + a);
        s += d * d;
      }
      return std::sqrt(s);
    }
    case Criterion::Velocity:
      return std::abs(R.speed(i, m) - T.speed(j, m));
    case Criterion::Acceleration:
      return std::abs(R.accel(i, m) - T.accel(j, m));
    case Criterion::Angle:
      return std::abs(R.angle(i, m) - T.angle(j, m));
    default:
      return NAN;
  }
}

// Brute force: sum, or two-pass population variance.
Eigen::MatrixXd bruteForce(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                           const std::vector<int>& att) {
  Eigen::MatrixXd out(R.frames, T.frames);
  for (int i = 0; i < R.frames; ++i)
    for (int j = 0; j < T.frames; ++j) {
      double sum = 0;
      for (int m : att) sum += quantity(R, T, c, m, i, j);
      if (!isVariance(c)) {
        out(i, j) = sum;
        continue;
      }
      const double mean = sum / att.size();
      double v = 0;
      for (int m : att) v += std::pow(quantity(R, T, c, m, i, j) - mean, 2);
      out(i, j) = v / att.size();
    }
  return out;
}

}  // namespace

TEST(FeaturesLocalCost, EveryCriterionMatchesBruteForce) {
  const SegmentFeatures R = randomFeatures(7, 6, 5, 1), T = randomFeatures(9, 6, 5, 2);
  for (Criterion c : kBaseCriteria) {
    const std::vector<int> att =
        usesJoints(c) ? std::vector<int>{4, 0, 2} : std::vector<int>{5, 1, 3, 0};
    const Eigen::MatrixXd fast = localCost(R, T, c, att);
    const Eigen::MatrixXd slow = bruteForce(R, T, c, att);
    ASSERT_EQ(fast.rows(), 7);
    ASSERT_EQ(fast.cols(), 9);
    EXPECT_LE((fast - slow).cwiseAbs().maxCoeff(), 1e-9 * slow.cwiseAbs().maxCoeff())
        << criterionName(c);
    for (int m : att) {
      Eigen::MatrixXd one;
      markerCost(R, T, c, m, one);
      EXPECT_LE((one - bruteForce(R, T, baseQuantity(c), {m})).cwiseAbs().maxCoeff(),
                1e-9 * one.cwiseAbs().maxCoeff());
    }
  }
}

TEST(FeaturesLocalCost, AccumulatorWalksNestedTopNLists) {
  const SegmentFeatures R = randomFeatures(11, 8, 6, 3), T = randomFeatures(5, 8, 6, 4);
  for (Criterion c : kBaseCriteria) {
    const auto rank = ranking(R, c);
    CostAccumulator acc(R, T, c);
    EXPECT_EQ(acc.cost().cwiseAbs().maxCoeff(), 0.0);
    for (int n = 1; n <= (usesJoints(c) ? 6 : 8); ++n) {
      acc.add(rank[static_cast<size_t>(n - 1)]);
      const Eigen::MatrixXd slow = bruteForce(R, T, c, topN(rank, n));
      EXPECT_LE((acc.cost() - slow).cwiseAbs().maxCoeff(), 1e-9 * (1 + slow.cwiseAbs().maxCoeff()))
          << criterionName(c) << " n=" << n;
      if (isVariance(c) && n == 1) {
        EXPECT_EQ(acc.cost().cwiseAbs().maxCoeff(), 0.0);
      }
      EXPECT_GE(acc.cost().minCoeff(), 0.0);
    }
  }
}

// E[x^2] - E[x]^2 cancels badly when the spread is tiny against the mean: it must
// still agree with the two-pass variance to round-off and never go negative.
TEST(FeaturesLocalCost, VarianceAccumulatorEqualsTwoPassVariance) {
  SegmentFeatures R = randomFeatures(4, 3, 4, 5), T = randomFeatures(4, 3, 4, 6);
  T.angle = R.angle.array() + 100.0;  // every |dtheta| = 100 exactly: variance 0
  for (int j = 0; j < 4; ++j) T.angle(j, 2) += 1e-7;
  CostAccumulator acc(R, T, Criterion::AngleVariance);
  acc.add({0, 1, 2, 3});
  const Eigen::MatrixXd v = acc.cost();
  const Eigen::MatrixXd slow = bruteForce(R, T, Criterion::AngleVariance, {0, 1, 2, 3});
  EXPECT_GE(v.minCoeff(), 0.0);
  EXPECT_LE((v - slow).cwiseAbs().maxCoeff(), 1e-9);
  // Direct check of one cell against the definition.
  std::vector<double> x;
  for (int m = 0; m < 4; ++m) x.push_back(std::abs(R.angle(1, m) - T.angle(3, m)));
  double mean = 0, var = 0;
  for (double e : x) mean += e / 4;
  for (double e : x) var += (e - mean) * (e - mean) / 4;
  EXPECT_NEAR(v(1, 3), var, 1e-9);
}

TEST(FeaturesLocalCost, MatchesMarkersByNameAndRejectsBadIndices) {
  SegmentFeatures R = randomFeatures(3, 3, 2, 7), T = randomFeatures(4, 3, 2, 8);
  // The target stores its markers in another order (a take with a different layout).
  SegmentFeatures T2 = T;
  T2.marker_names = {"M2", "M0", "M1"};
  for (int f = 0; f < 4; ++f) {
    T2.pos.row(f) << T.pos.row(f).segment<3>(6), T.pos.row(f).segment<3>(0),
        T.pos.row(f).segment<3>(3);
    T2.speed.row(f) << T.speed(f, 2), T.speed(f, 0), T.speed(f, 1);
  }
  EXPECT_LE(
      (localCost(R, T, Criterion::Distance, {0, 1}) - localCost(R, T2, Criterion::Distance, {0, 1}))
          .cwiseAbs()
          .maxCoeff(),
      1e-12);
  EXPECT_LE((localCost(R, T, Criterion::Velocity, {2}) - localCost(R, T2, Criterion::Velocity, {2}))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  T2.marker_names[0] = "other";
  EXPECT_THROW(localCost(R, T2, Criterion::Distance, {2}), std::invalid_argument);
  EXPECT_THROW(localCost(R, T, Criterion::Distance, {3}), std::invalid_argument);
  EXPECT_THROW(localCost(R, T, Criterion::Angle, {2}), std::invalid_argument);
  EXPECT_THROW(CostAccumulator(R, T, Criterion::Combined), std::invalid_argument);
}

TEST(FeaturesLocalCost, NaNPropagates) {
  SegmentFeatures R = randomFeatures(3, 2, 1, 9), T = randomFeatures(3, 2, 1, 10);
  R.speed(1, 0) = NAN;
  const Eigen::MatrixXd d = localCost(R, T, Criterion::Velocity, {0, 1});
  EXPECT_TRUE(std::isnan(d(1, 2)));
  EXPECT_TRUE(std::isfinite(d(0, 2)));
  R.pos(2, 0) = NAN;
  const Eigen::MatrixXd v = localCost(R, T, Criterion::DistanceVariance, {0, 1});
  EXPECT_TRUE(std::isnan(v(2, 0)));
}

TEST(FeaturesCriterion, NamesRoundTrip) {
  for (Criterion c : kBaseCriteria) EXPECT_EQ(parseCriterion(criterionName(c)), c);
  EXPECT_EQ(parseCriterion("combined"), Criterion::Combined);
  EXPECT_EQ(criterionName(Criterion::DistanceVariance), "distance-variance");
  EXPECT_EQ(criterionName(Criterion::AngleVariance), "angle-variance");
  EXPECT_FALSE(tryParseCriterion("Angle"));
  try {
    parseCriterion("speed");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown criterion 'speed'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("angle-variance"), std::string::npos);
  }
  EXPECT_TRUE(usesJoints(Criterion::AngleVariance));
  EXPECT_FALSE(usesJoints(Criterion::Acceleration));
  const CriterionOptions d;
  EXPECT_EQ(d.criterion, Criterion::Acceleration);
  EXPECT_EQ(d.markers, 8);
}

TEST(FeaturesAttention, RanksByPathAndAngleChange) {
  SegmentFeatures R = randomFeatures(20, 4, 3, 11);
  // Marker 2 travels far, the others barely; joint 1 swings, the others are still.
  for (int f = 0; f < 20; ++f) {
    for (int m = 0; m < 4; ++m) R.pos.row(f).segment<3>(3 * m) << 10.0 * m + 0.1 * f * m, 0, 0;
    R.pos(f, 3 * 2 + 1) = 100.0 * std::sin(f);
    R.angle.row(f) << 10 + 0.01 * f, 90 + 40 * std::sin(0.5 * f), 30 + 0.5 * f;
  }
  const Eigen::VectorXd len = pathLengths(R);
  double expect2 = 0;
  for (int f = 0; f + 1 < 20; ++f)
    expect2 += std::hypot(0.2, 100.0 * (std::sin(f + 1) - std::sin(f)));
  EXPECT_NEAR(len(2), expect2, 1e-9);
  EXPECT_NEAR(len(0), 0.0, 1e-12);
  EXPECT_NEAR(len(3), 19 * 0.3, 1e-9);
  EXPECT_EQ(ranking(R, Criterion::Distance), (std::vector<int>{2, 3, 1, 0}));
  EXPECT_EQ(ranking(R, Criterion::Velocity), ranking(R, Criterion::Distance));
  EXPECT_EQ(ranking(R, Criterion::Angle), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(topN(ranking(R, Criterion::Angle), 2), (std::vector<int>{1, 2}));
  EXPECT_EQ(topN(ranking(R, Criterion::Angle), 10).size(), 3u);
  // NaN paths go last.
  R.pos(3, 3 * 2) = NAN;
  EXPECT_EQ(ranking(R, Criterion::Distance).back(), 2);
  // Explicit lists by name.
  CriterionOptions o;
  o.attention = {"M3", "M0"};
  EXPECT_EQ(selectAttention(R, Criterion::Distance, o), (std::vector<int>{3, 0}));
  EXPECT_THROW(selectAttention(R, Criterion::Angle, o), std::invalid_argument);
  EXPECT_TRUE(selectAttention(R, Criterion::Angle, o, true).empty());
  o.attention.clear();
  o.markers = 2;
  EXPECT_EQ(selectAttention(R, Criterion::Angle, o), (std::vector<int>{1, 2}));
}

TEST(FeaturesCombined, ScalesFromReferencesAndWeightedSum) {
  std::vector<SegmentFeatures> refs = {randomFeatures(6, 5, 4, 20), randomFeatures(8, 5, 4, 21),
                                       randomFeatures(7, 5, 4, 22)};
  CriterionOptions o;
  o.criterion = Criterion::Combined;
  o.markers = 3;
  o.combined = {{Criterion::Distance, 1.0}, {Criterion::Angle, 2.0}};
  const CriterionScales s = estimateScales(refs, o, {.max_pairs = 100, .cells_per_pair = 1000000});
  EXPECT_EQ(s.markers, 3);
  // The distance scale is the median of all local distance costs among ordered reference pairs.
  std::vector<double> cells;
  for (size_t a = 0; a < 3; ++a)
    for (size_t b = 0; b < 3; ++b) {
      if (a == b) continue;
      const Eigen::MatrixXd d = localCost(refs[a], refs[b], Criterion::Distance,
                                          topN(ranking(refs[a], Criterion::Distance), 3));
      cells.insert(cells.end(), d.data(), d.data() + d.size());
    }
  std::nth_element(cells.begin(), cells.begin() + cells.size() / 2, cells.end());
  EXPECT_DOUBLE_EQ(s.of(Criterion::Distance), cells[cells.size() / 2]);
  EXPECT_GT(s.of(Criterion::Angle), 0.0);
  EXPECT_EQ(s.of(Criterion::Velocity), 1.0);  // not a term: untouched

  const SegmentFeatures T = randomFeatures(9, 5, 4, 30);
  const Eigen::MatrixXd got = segmentCost(refs[0], T, o, &s);
  const Eigen::MatrixXd want =
      localCost(refs[0], T, Criterion::Distance, topN(ranking(refs[0], Criterion::Distance), 3)) /
          s.of(Criterion::Distance) +
      2.0 * localCost(refs[0], T, Criterion::Angle, topN(ranking(refs[0], Criterion::Angle), 3)) /
          s.of(Criterion::Angle);
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 1e-12 * want.cwiseAbs().maxCoeff());
  EXPECT_THROW(segmentCost(refs[0], T, o), std::invalid_argument);
  CriterionOptions o4 = o;
  o4.markers = 4;
  EXPECT_THROW(segmentCost(refs[0], T, o4, &s), std::invalid_argument);
  // A single criterion needs no scales and equals localCost over its top n.
  CriterionOptions a;
  a.criterion = Criterion::Velocity;
  a.markers = 2;
  EXPECT_LE((segmentCost(refs[1], T, a) - localCost(refs[1], T, Criterion::Velocity,
                                                    topN(ranking(refs[1], Criterion::Velocity), 2)))
                .cwiseAbs()
                .maxCoeff(),
            0.0);
}
