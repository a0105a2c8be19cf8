#include "match/LocalCost.h"

#include <memory>
#include <stdexcept>

namespace md::match {

namespace {

// Coordinates of the target as rows over frames: soa.row(3m + c).
CostMatrix toSoa(const TrajRef& tgt) { return tgt.transpose(); }

void checkMarkers(const TrajRef& ref, const TrajRef& tgt) {
  if (ref.cols() != tgt.cols() || ref.cols() % 3 != 0)
    throw std::invalid_argument("marker distance: need the same markers, 3 columns each");
}

// out[0 .. j1-j0] (+)= distances of marker m between reference frame a and
// target frames j0..j1. Eigen's packet math vectorises the sqrt.
inline void markerRow(const double* a, const CostMatrix& soa, int m, Index j0, Index j1,
                      double* out, bool accumulate) {
  const Index len = j1 - j0 + 1;
  auto x = soa.row(3 * m).segment(j0, len).array();
  auto y = soa.row(3 * m + 1).segment(j0, len).array();
  auto z = soa.row(3 * m + 2).segment(j0, len).array();
  Eigen::Map<Eigen::ArrayXd> o(out, len);
  auto dist =
      ((x - a[3 * m]).square() + (y - a[3 * m + 1]).square() + (z - a[3 * m + 2]).square()).sqrt();
  if (accumulate)
    o += dist;
  else
    o = dist;
}

void fillRow(const double* a, const CostMatrix& soa, int markers, Index j0, Index j1, double* out) {
  if (markers == 0) {
    std::fill(out, out + (j1 - j0 + 1), 0.0);
    return;
  }
  for (int m = 0; m < markers; ++m) markerRow(a, soa, m, j0, j1, out, m > 0);
}

}  // namespace

CostMatrix markerDistanceMatrix(const TrajRef& ref, const TrajRef& tgt) {
  checkMarkers(ref, tgt);
  const CostMatrix soa = toSoa(tgt);
  const int markers = static_cast<int>(ref.cols() / 3);
  CostMatrix out(ref.rows(), tgt.rows());
  for (Index i = 0; i < ref.rows(); ++i)
    fillRow(ref.data() + i * ref.outerStride(), soa, markers, 0, tgt.rows() - 1, out.row(i).data());
  return out;
}

void accumulateMarkerDistance(const TrajRef& ref, const TrajRef& tgt, int marker, CostMatrix& out) {
  checkMarkers(ref, tgt);
  if (marker < 0 || 3 * marker >= ref.cols()) throw std::out_of_range("marker index");
  if (out.rows() != ref.rows() || out.cols() != tgt.rows()) out.setZero(ref.rows(), tgt.rows());
  const CostMatrix soa = toSoa(tgt);
  for (Index i = 0; i < ref.rows(); ++i)
    markerRow(ref.data() + i * ref.outerStride(), soa, marker, 0, tgt.rows() - 1, out.row(i).data(),
              true);
}

CostView markerDistanceView(const TrajRef& ref, const TrajRef& tgt) {
  checkMarkers(ref, tgt);
  auto soa = std::make_shared<const CostMatrix>(toSoa(tgt));
  const int markers = static_cast<int>(ref.cols() / 3);
  const double* r = ref.data();
  const Index rs = ref.outerStride();
  return CostView::rowFiller(ref.rows(), tgt.rows(),
                             [soa, markers, r, rs](Index i, Index j0, Index j1, double* out) {
                               fillRow(r + i * rs, *soa, markers, j0, j1, out);
                             });
}

}  // namespace md::match
