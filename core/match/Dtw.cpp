#include "match/Dtw.h"

namespace md::match {

namespace {
std::size_t sz(double x) { return static_cast<std::size_t>(x); }
}  // namespace

PathPlan planPath(Index n, Index m, const DtwOptions& o) {
  const Band band(n, m, o.band_percent);
  const std::size_t un = static_cast<std::size_t>(n), um = static_cast<std::size_t>(m);
  // Always: band bounds, two g rows, up to 8 cost rows (row fillers) and 8
  // direction byte rows of the strip kernel, the path itself.
  const std::size_t common = (band.full() ? 0 : 2 * un * sizeof(Index)) +
                             (2 * (um + 4) + 8 * um) * sizeof(double) + 8 * um +
                             (un + um) * sizeof(PathPoint);
  // Direction matrix: 2 bits per allowed cell + per-row offset and start.
  auto dirBytes = [&](double cells, std::size_t rows) {
    return sz((cells + 3) / 4) + rows * (sizeof(std::size_t) + sizeof(Index));
  };
  PathPlan p;
  const std::size_t direct = common + dirBytes(band.cells(), un);
  if (direct <= o.path_memory_limit) {
    p.method = PathMethod::DirectionMatrix;
    p.bytes = direct;
    return p;
  }
  // Divide and conquer: forward and backward row pairs, two extra cost rows,
  // plus one leaf direction matrix at a time.
  const std::size_t leaf = detail::leafCells(o);
  p.method = PathMethod::DivideAndConquer;
  p.bytes = common + (2 * (um + 4) + 3 * um) * sizeof(double) + um +
            dirBytes(static_cast<double>(leaf), un);
  return p;
}

DtwResult dtwCost(const CostRef& d, const DtwOptions& o) {
  return detail::costImpl(detail::MatrixRows{d.data(), d.outerStride()}, d.rows(), d.cols(), o,
                          detail::kInf);
}

DtwResult dtwCost(const CostView& d, const DtwOptions& o) {
  if (d.data)
    return detail::costImpl(detail::MatrixRows{d.data, d.stride}, d.rows, d.cols, o, detail::kInf);
  return detail::costImpl(detail::FillRows{&d.fill}, d.rows, d.cols, o, detail::kInf);
}

DtwResult dtwCostBounded(const CostView& d, double abandonAbove, const DtwOptions& o) {
  if (d.data)
    return detail::costImpl(detail::MatrixRows{d.data, d.stride}, d.rows, d.cols, o, abandonAbove);
  return detail::costImpl(detail::FillRows{&d.fill}, d.rows, d.cols, o, abandonAbove);
}

DtwPathResult dtwPath(const CostRef& d, const DtwOptions& o) {
  return detail::pathImpl(detail::MatrixRows{d.data(), d.outerStride()}, d.rows(), d.cols(), o);
}

DtwPathResult dtwPath(const CostView& d, const DtwOptions& o) {
  if (d.data) return detail::pathImpl(detail::MatrixRows{d.data, d.stride}, d.rows, d.cols, o);
  return detail::pathImpl(detail::FillRows{&d.fill}, d.rows, d.cols, o);
}

}  // namespace md::match
