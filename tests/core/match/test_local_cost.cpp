// Marker-distance local costs: matrix, cell functor, row filler and the
// per-marker accumulation all agree with a plain loop.
#include "match/Dtw.h"
#include "match/LocalCost.h"

#include <gtest/gtest.h>

#include <random>

namespace md::match {
namespace {

Trajectories randomTraj(std::mt19937& rng, Index frames, int markers) {
  std::normal_distribution<double> g(0, 300);
  Trajectories t(frames, 3 * markers);
  for (Index i = 0; i < t.rows(); ++i)
    for (Index c = 0; c < t.cols(); ++c) t(i, c) = g(rng);
  return t;
}

double plain(const Trajectories& a, const Trajectories& b, Index i, Index j, int markers) {
  double s = 0;
  for (int m = 0; m < markers; ++m)
    s += (a.row(i).segment<3>(3 * m) - b.row(j).segment<3>(3 * m)).norm();
  return s;
}

template <int NM>
void checkMarkers() {
  std::mt19937 rng(NM);
  const Trajectories a = randomTraj(rng, 37, NM), b = randomTraj(rng, 53, NM);
  const CostMatrix full = markerDistanceMatrix(a, b);
  const auto f = markerDistance<NM>(a, b);
  const CostView view = markerDistanceView(a, b);
  CostMatrix acc;
  for (int m = 0; m < NM; ++m) accumulateMarkerDistance(a, b, m, acc);
  std::vector<double> row(53);
  for (Index i = 0; i < 37; ++i) {
    view.fill(i, 5, 40, row.data());
    for (Index j = 0; j < 53; ++j) {
      const double want = plain(a, b, i, j, NM);
      EXPECT_NEAR(full(i, j), want, 1e-9);
      EXPECT_NEAR(f(i, j), want, 1e-9);
      EXPECT_NEAR(acc(i, j), want, 1e-9);
      if (j >= 5 && j <= 40) {
        EXPECT_NEAR(row[static_cast<std::size_t>(j - 5)], want, 1e-9);
      }
    }
  }
  EXPECT_NEAR(dtwCost(37, 53, f).cost, dtwCost(full).cost, 1e-9 * dtwCost(full).cost);
  EXPECT_NEAR(dtwCost(view).cost, dtwCost(full).cost, 1e-9 * dtwCost(full).cost);
}

TEST(LocalCost, MarkerDistanceAgreesForOneTwoFourEightMarkers) {
  checkMarkers<1>();
  checkMarkers<2>();
  checkMarkers<4>();
  checkMarkers<8>();
}

TEST(LocalCost, RejectsMismatchedMarkers) {
  std::mt19937 rng(1);
  const Trajectories a = randomTraj(rng, 5, 2), b = randomTraj(rng, 5, 3);
  EXPECT_THROW(markerDistanceMatrix(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace md::match
