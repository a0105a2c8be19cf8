#include "segment/TakeRows.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace md::segment {

Take takeRows(const Take& take, int64_t first, int64_t last, int step) {
  if (step < 1 || first < 0 || last >= take.frameCount() || first > last)
    throw std::out_of_range("frames " + std::to_string(first) + ".." + std::to_string(last) +
                            " outside " + take.name + " (0.." +
                            std::to_string(take.frameCount() - 1) + ")");
  Take out;
  out.name = take.name;
  out.source = take.source;
  out.format = take.format;
  out.rate_hz = take.rate_hz / step;
  out.first_frame = take.first_frame + first;
  out.labels = take.labels;
  out.names = take.names;
  out.original_unit = take.original_unit;
  out.vertical = take.vertical;
  const int64_t count = (last - first) / step + 1;
  const Eigen::Index cols = take.positions.cols();
  out.positions.resize(count, cols);
  out.valid.resize(count, take.markerCount());
  for (int64_t r = 0; r < count; ++r) {
    const int64_t a = first + r * step, b = std::min(last, a + step - 1);
    const auto n = static_cast<Eigen::Index>(b - a + 1);
    out.positions.row(r) = take.positions.middleRows(a, n).colwise().mean();
    out.valid.row(r) = take.valid.middleRows(a, n).colwise().all();
  }
  // Invalid samples are NaN, as everywhere (a mean over a gap would be NaN anyway).
  for (int64_t r = 0; r < count; ++r)
    for (int m = 0; m < take.markerCount(); ++m)
      if (!out.valid(r, m))
        out.positions.row(r).segment<3>(3 * m).setConstant(
            std::numeric_limits<double>::quiet_NaN());
  return out;
}

}  // namespace md::segment
