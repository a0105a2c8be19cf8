#include "match/Dtw.h"

#include <cstdint>
#include <limits>

namespace md::match {

namespace {

// Checkpoint bytes kept at once by divide and conquer: one level's rows plus,
// recursively, those of the block being solved.
std::size_t checkpointPeak(Index rows, Index width, double cells, std::size_t leaf,
                           std::size_t cp) {
  const detail::Split s = detail::splitRows(rows, width, cells, leaf, cp);
  if (s.blocks <= 1) return 0;
  const double share = static_cast<double>(s.rows) / static_cast<double>(rows);
  return static_cast<std::size_t>(s.blocks - 1) * static_cast<std::size_t>(width) * sizeof(double) +
         checkpointPeak(s.rows, width, cells * share, leaf, cp);
}

}  // namespace

PathPlan planPath(Index n, Index m, const DtwOptions& o) {
  const Band band(n, m, o.band_percent);
  const detail::Ranges rg{&band, 0, m - 1};
  const Index width = detail::widestRow(rg, 0, n - 1);
  const std::size_t un = static_cast<std::size_t>(n), uw = static_cast<std::size_t>(width);
  const std::size_t threads = static_cast<std::size_t>(detail::stripThreads(o.threads, n, width));
  constexpr std::size_t K = detail::StripWork::KMax;
  // Always: band bounds, the g rows, per worker one strip of cost rows (row
  // fillers) and of direction bytes, the path itself.
  const std::size_t common = (band.full() ? 0 : 2 * un * sizeof(Index)) +
                             (threads + 1) * (uw + 4) * sizeof(double) +
                             threads * K * uw * (sizeof(double) + 1) +
                             (un + static_cast<std::size_t>(m)) * sizeof(PathPoint);
  PathPlan p;
  const std::size_t direct = common + detail::PackedDirs::bytes(band.cells(), un);
  if (direct <= o.path_memory_limit) {
    p.method = PathMethod::DirectionMatrix;
    p.bytes = direct;
    return p;
  }
  if (m < std::numeric_limits<std::int32_t>::max()) {
    const detail::CrossingPlan c =
        detail::planCrossings(n, width, static_cast<int>(threads), common, o);
    if (c.period > 0) {
      p.method = PathMethod::Crossings;
      p.bytes = common + c.bytes;
      p.period = c.period;
      return p;
    }
  }
  const std::size_t leaf = detail::leafCells(o);
  const std::size_t leafRows = std::max<std::size_t>(8, leaf / std::max<std::size_t>(uw, 1));
  p.method = PathMethod::DivideAndConquer;
  p.bytes = common + detail::PackedDirs::bytes(static_cast<double>(leaf), leafRows) +
            checkpointPeak(n, width, band.cells(), leaf, detail::checkpointBytes(o));
  return p;
}

DtwResult dtwCost(const CostRef& d, const DtwOptions& o) {
  return detail::costImpl(detail::MatrixRows{d.data(), d.outerStride()}, d.rows(), d.cols(), o);
}

DtwResult dtwCost(const CostView& d, const DtwOptions& o) {
  if (d.data) return detail::costImpl(detail::MatrixRows{d.data, d.stride}, d.rows, d.cols, o);
  return detail::costImpl(detail::FillRows{&d.fill}, d.rows, d.cols, o);
}

DtwPathResult dtwPath(const CostRef& d, const DtwOptions& o) {
  return detail::pathImpl(detail::MatrixRows{d.data(), d.outerStride()}, d.rows(), d.cols(), o);
}

DtwPathResult dtwPath(const CostView& d, const DtwOptions& o) {
  if (d.data) return detail::pathImpl(detail::MatrixRows{d.data, d.stride}, d.rows, d.cols, o);
  return detail::pathImpl(detail::FillRows{&d.fill}, d.rows, d.cols, o);
}

}  // namespace md::match
