// The reduced local cost matrix of an aligned pair (analysis/CostMatrix.h):
// against a brute-force per-cell computation of every criterion, block
// averaging, zero diagonal of a take against itself, the DTW path through
// low-cost cells, NaN blocks, cancellation and bad input.
#include "../body/Synthetic.h"
#include "analysis/Alignment.h"
#include "analysis/CostMatrix.h"
#include "analysis/PreparedTake.h"
#include "features/Attention.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>

namespace md::analysis {
namespace {

using features::Criterion;
using features::SegmentFeatures;

const PreparedTake& reference() {
  static const PreparedTake p =
      prepareTake(test::syntheticDance({.frames = 60, .rate_hz = 80.0}), MatchSettings{});
  return p;
}

const PreparedTake& target() {
  static const PreparedTake p =
      prepareTake(test::syntheticDance({.frames = 47, .rate_hz = 80.0, .limb_amplitude = 1.6}),
                  MatchSettings{});
  return p;
}

SegmentFeatures features(const PreparedTake& p) {
  return features::computeFeatures(p.take, p.model, 0, p.take.frameCount() - 1);
}

// One marker's (joint's) cost at (i, j), written out cell by cell.
double cellCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion base, int r, int t,
                int i, int j) {
  switch (base) {
    case Criterion::Distance: {
      double s = 0;
      for (int a = 0; a < 3; ++a) {
        const double d = R.pos(i, 3 * r + a) - T.pos(j, 3 * t + a);
        s += d * d;
      }
      return std::sqrt(s);
    }
    case Criterion::Velocity:
      return std::abs(R.speed(i, r) - T.speed(j, t));
    case Criterion::Acceleration:
      return std::abs(R.accel(i, r) - T.accel(j, t));
    default:
      return std::abs(R.angle(i, r) - T.angle(j, t));
  }
}

// The criterion's d(i, j), brute force: the per-marker values, then their sum
// or population variance (method.md).
double bruteCost(const SegmentFeatures& R, const SegmentFeatures& T, Criterion c,
                 const std::vector<int>& attention, int i, int j) {
  const bool joints = features::usesJoints(c);
  std::vector<double> x;
  for (int k : attention) {
    const auto& name = (joints ? R.joint_names : R.marker_names)[static_cast<size_t>(k)];
    const int t = joints ? T.jointIndex(name) : T.markerIndex(name);
    x.push_back(cellCost(R, T, features::baseQuantity(c), k, t, i, j));
  }
  const double sum = std::accumulate(x.begin(), x.end(), 0.0);
  if (!features::isVariance(c)) return sum;
  const double mean = sum / static_cast<double>(x.size());
  double v = 0;
  for (double e : x) v += (e - mean) * (e - mean);
  return v / static_cast<double>(x.size());
}

class CostMatrixCriterion : public ::testing::TestWithParam<Criterion> {};

TEST_P(CostMatrixCriterion, EqualsTheBruteForceCostPerCell) {
  const auto R = features(reference()), T = features(target());
  features::CriterionOptions o;
  o.criterion = GetParam();
  o.markers = 4;
  const auto m = reducedCostMatrix(R, T, o, {.max_side = 512});
  ASSERT_EQ(m.rows, R.frames);  // smaller than max_side: one frame per cell
  ASSERT_EQ(m.cols, T.frames);
  const auto attention = features::selectAttention(R, o.criterion, o);
  ASSERT_EQ(attention.size(), 4u);
  double worst = 0, top = 0;
  for (int i = 0; i < R.frames; ++i)
    for (int j = 0; j < T.frames; ++j) {
      const double want = bruteCost(R, T, o.criterion, attention, i, j);
      worst = std::max(worst, std::abs(m.at(i, j) - want));
      top = std::max(top, want);
    }
  ASSERT_GT(top, 0.0);
  EXPECT_LE(worst, 1e-5 * top) << features::criterionName(o.criterion);
  EXPECT_NEAR(m.max, top, 1e-5 * top);
}

INSTANTIATE_TEST_SUITE_P(AllBase, CostMatrixCriterion, ::testing::ValuesIn(features::kBaseCriteria),
                         [](const auto& info) {
                           std::string n(features::criterionName(info.param));
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(CostMatrix, CombinedIsTheScaledSumOfItsTerms) {
  const auto R = features(reference()), T = features(target());
  features::CriterionOptions o;
  o.criterion = Criterion::Combined;
  o.markers = 3;
  const auto scales = features::estimateScales({R}, o);
  const auto m = reducedCostMatrix(R, T, o, {}, &scales);
  const Eigen::MatrixXd want = features::segmentCost(R, T, o, &scales);
  ASSERT_EQ(m.rows, want.rows());
  ASSERT_EQ(m.cols, want.cols());
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j) ASSERT_NEAR(m.at(i, j), want(i, j), 1e-5 * want.maxCoeff());
  EXPECT_THROW(reducedCostMatrix(R, T, o), std::invalid_argument);  // no scales
}

TEST(CostMatrix, ReducesByAveragingBlocksOfFrames) {
  const auto R = features(reference()), T = features(target());  // 60 x 47
  features::CriterionOptions o;
  o.criterion = Criterion::Distance;
  o.markers = 5;
  const Eigen::MatrixXd full = features::segmentCost(R, T, o);
  const auto m = reducedCostMatrix(R, T, o, {.max_side = 7});
  ASSERT_EQ(m.rows, 7);
  ASSERT_EQ(m.cols, 7);
  EXPECT_EQ(m.cells.size(), 49u);
  // Block (r, c) holds frames with floor(7 i / N) == r: 8 or 9 of 60 rows, 6 or 7 of 47.
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(7, 7), n = Eigen::MatrixXd::Zero(7, 7);
  for (int i = 0; i < R.frames; ++i)
    for (int j = 0; j < T.frames; ++j) {
      sum(i * 7 / R.frames, j * 7 / T.frames) += full(i, j);
      n(i * 7 / R.frames, j * 7 / T.frames) += 1;
    }
  EXPECT_GE(n.minCoeff(), 8 * 6);
  EXPECT_LE(n.maxCoeff(), 9 * 7);
  float lo = std::numeric_limits<float>::infinity(), hi = 0;
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 7; ++c) {
      const double want = sum(r, c) / n(r, c);
      EXPECT_NEAR(m.at(r, c), want, 1e-5 * want) << r << "," << c;
      lo = std::min(lo, m.at(r, c));
      hi = std::max(hi, m.at(r, c));
    }
  EXPECT_EQ(m.min, lo);
  EXPECT_EQ(m.max, hi);
  EXPECT_EQ(m.rowOf(0), 0);
  EXPECT_EQ(m.rowOf(R.frames - 1), 6);
  EXPECT_EQ(m.colOf(T.frames - 1), 6);
  // A single cell is the mean of the whole matrix.
  const auto one = reducedCostMatrix(R, T, o, {.max_side = 1});
  ASSERT_EQ(one.cells.size(), 1u);
  EXPECT_NEAR(one.at(0, 0), full.mean(), 1e-5 * full.mean());
}

TEST(CostMatrix, ATakeAgainstItselfHasAZeroDiagonalAndAlignsAlongIt) {
  const PreparedTake& p = reference();
  const Segment s = wholeTake(p);
  MatchSettings settings;
  settings.criterion.criterion = Criterion::Distance;
  settings.criterion.markers = 4;
  const auto m = reducedCostMatrix(p, s, p, s, settings);
  ASSERT_EQ(m.rows, 60);
  ASSERT_EQ(m.cols, 60);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(m.at(i, i), 0.0f) << i;
  EXPECT_EQ(m.min, 0.0f);
  EXPECT_GT(m.at(0, 59), 10.0f);  // the dancer has moved: far cells cost something
  const Alignment a = align(p, s, p, s, settings);
  for (auto [i, j] : a.path) EXPECT_EQ(i, j);
}

TEST(CostMatrix, TheAlignmentPathRunsThroughLowCostCells) {
  // The target plays the reference's (cleaned) frames on a warped clock:
  // frames repeat early and are skipped late, so the true path is not diagonal.
  const PreparedTake& ref = reference();
  PreparedTake tgt = ref;
  const int64_t N = ref.take.frameCount(), M = 50;
  tgt.take.resize(M, ref.take.markerCount());
  for (int64_t j = 0; j < M; ++j) {
    const double u = static_cast<double>(j) / (M - 1);
    const auto i = static_cast<int64_t>(std::lround(u * u * static_cast<double>(N - 1)));
    tgt.take.positions.row(j) = ref.take.positions.row(i);
    tgt.take.valid.row(j) = ref.take.valid.row(i);
  }
  MatchSettings settings;
  settings.criterion.criterion = Criterion::Distance;
  settings.criterion.markers = 6;
  const Alignment a = align(ref, wholeTake(ref), tgt, wholeTake(tgt), settings);
  const auto m =
      reducedCostMatrix(ref, wholeTake(ref), tgt, wholeTake(tgt), settings, {.max_side = 512});
  ASSERT_EQ(m.rows, N);
  ASSERT_EQ(m.cols, M);
  std::vector<float> all(m.cells);
  std::sort(all.begin(), all.end());
  const float tenth = all[all.size() / 10];
  double along = 0;
  for (auto [i, j] : a.path) along += m.at(m.rowOf(i), m.colOf(j));
  along /= static_cast<double>(a.path.size());
  EXPECT_LT(along, 0.2 * tenth) << "mean on the path " << along << ", 10th percentile " << tenth;
  // Reduced to a coarse grid the path still crosses the cheapest cells of its rows.
  const auto c =
      reducedCostMatrix(ref, wholeTake(ref), tgt, wholeTake(tgt), settings, {.max_side = 10});
  int cheapest = 0, rows = 0;
  for (int r = 0; r < c.rows; ++r) {
    const float* row = &c.cells[static_cast<size_t>(r * c.cols)];
    const int best = static_cast<int>(std::min_element(row, row + c.cols) - row);
    bool hit = false;
    for (auto [i, j] : a.path) hit |= c.rowOf(i) == r && c.colOf(j) == best;
    cheapest += hit;
    ++rows;
  }
  EXPECT_GE(cheapest, rows - 1);
}

TEST(CostMatrix, BlocksWithoutFiniteCostsAreNaN) {
  // Two markers; the second has no data in reference frames 0..3.
  SegmentFeatures R, T;
  R.frames = 8;
  T.frames = 4;
  R.markers = T.markers = 2;
  R.marker_names = T.marker_names = {"A", "B"};
  R.pos.setZero(8, 6);
  T.pos.setZero(4, 6);
  for (int i = 0; i < 8; ++i) R.pos(i, 0) = i;  // marker A at x = i
  R.pos.block(0, 3, 4, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
  features::CriterionOptions o;
  o.criterion = Criterion::Distance;
  o.attention = {"A", "B"};
  const auto m = reducedCostMatrix(R, T, o, {.max_side = 2});
  ASSERT_EQ(m.rows, 2);
  ASSERT_EQ(m.cols, 2);
  EXPECT_TRUE(std::isnan(m.at(0, 0)));
  EXPECT_TRUE(std::isnan(m.at(0, 1)));
  EXPECT_FLOAT_EQ(m.at(1, 0), 5.5f);  // rows 4..7: |x| = 4..7, B adds 0
  EXPECT_FLOAT_EQ(m.min, 5.5f);
  EXPECT_FLOAT_EQ(m.max, 5.5f);
}

TEST(CostMatrix, StopsWhenCancelled) {
  const auto R = features(reference()), T = features(target());
  features::CriterionOptions o;
  o.criterion = Criterion::Velocity;
  std::atomic<bool> cancel{true};
  EXPECT_THROW(reducedCostMatrix(R, T, o, {.max_side = 16, .cancel = &cancel}), match::Cancelled);
  cancel = false;
  EXPECT_NO_THROW(reducedCostMatrix(R, T, o, {.max_side = 16, .cancel = &cancel}));
}

TEST(CostMatrix, RefusesBadInput) {
  const PreparedTake& p = reference();
  const MatchSettings settings;
  Segment out = wholeTake(p);
  out.end += 1;  // one frame past the take
  EXPECT_THROW(reducedCostMatrix(p, out, p, wholeTake(p), settings), std::invalid_argument);
  EXPECT_THROW(reducedCostMatrix(p, wholeTake(p), p, wholeTake(p), settings, {.max_side = 0}),
               std::invalid_argument);
  features::CriterionOptions o;
  o.criterion = Criterion::Distance;
  o.attention = {"NOSUCH"};
  const auto R = features(p);
  EXPECT_THROW(reducedCostMatrix(R, R, o), std::invalid_argument);
}

}  // namespace
}  // namespace md::analysis
