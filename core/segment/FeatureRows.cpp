#include "segment/FeatureRows.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace md::segment {

namespace {

// Row r: the mean of rows first + r*step .. first + r*step + step - 1 (those
// that exist up to `last`): a box low-pass before thinning, so that where the
// thinning grid falls (its phase) changes the result little.
template <class M>
M pick(const M& m, int first, int last, int count, int step) {
  if (m.rows() == 0) return M(0, m.cols());
  M out(count, m.cols());
  for (int r = 0; r < count; ++r) {
    const int a = first + r * step, b = std::min(last, a + step - 1);
    out.row(r) = m.middleRows(a, b - a + 1).colwise().mean();
  }
  return out;
}

}  // namespace

features::SegmentFeatures featureRows(const features::SegmentFeatures& f, int first, int last,
                                      int step) {
  if (step < 1 || first < 0 || last >= f.frames || first > last)
    throw std::out_of_range("feature rows " + std::to_string(first) + ".." + std::to_string(last) +
                            " outside 0.." + std::to_string(f.frames - 1));
  features::SegmentFeatures out;  // field by field: copying f whole would copy a take's matrices
  out.markers = f.markers;
  out.joints = f.joints;
  out.reference_frame = f.reference_frame;
  out.scale = f.scale;
  out.bridged = f.bridged;
  out.take_markers = f.take_markers;
  out.marker_names = f.marker_names;
  out.joint_names = f.joint_names;
  const int count = (last - first) / step + 1;
  out.frames = count;
  out.rate_hz = f.rate_hz / step;
  out.first = f.first + first;
  out.last = f.first + first + static_cast<int64_t>(count - 1) * step;
  out.pos = pick(f.pos, first, last, count, step);
  out.speed = pick(f.speed, first, last, count, step);
  out.accel = pick(f.accel, first, last, count, step);
  out.angle = pick(f.angle, first, last, count, step);
  return out;
}

int decimationStep(double rate_hz, double targetHz) {
  if (!(rate_hz > 0) || !(targetHz > 0)) return 1;
  return std::max(1, static_cast<int>(std::floor(rate_hz / targetHz)));
}

}  // namespace md::segment
