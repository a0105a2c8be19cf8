#include "signal/Resample.h"

#include "signal/CubicSpline.h"
#include "signal/Ranges.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace md::signal {

Take resample(const Take& in, double rate_hz, SplineEnd end) {
  if (!(rate_hz > 0.0) || !(in.rate_hz > 0.0))
    throw std::invalid_argument("resample: rates must be positive");
  Take out;
  out.name = in.name;
  out.source = in.source;
  out.format = in.format;
  out.rate_hz = rate_hz;
  out.first_frame = in.first_frame;
  out.labels = in.labels;
  out.names = in.names;
  out.original_unit = in.original_unit;
  out.vertical = in.vertical;
  out.warnings = in.warnings;
  out.events = in.events;
  const double ratio = rate_hz / in.rate_hz;  // output frames per input frame
  for (Event& e : out.events)
    e.frame =
        in.first_frame +
        static_cast<int64_t>(std::llround(static_cast<double>(e.frame - in.first_frame) * ratio));

  const int64_t n_in = in.frameCount();
  const int markers = static_cast<int>(in.valid.cols());
  const int64_t n_out =
      n_in == 0
          ? 0
          : static_cast<int64_t>(std::floor(static_cast<double>(n_in - 1) * ratio + 1e-9)) + 1;
  out.resize(n_out, markers);
  if (n_out == 0) return out;

  // Output frame k sits at input position t = k / ratio (in input frames).
  auto position = [&](int64_t k) { return static_cast<double>(k) / ratio; };
  constexpr double kSnap = 1e-9;  // input-frame units: "exactly on a sample"
  CubicSpline spline;
  std::vector<double> kx, ky;
  kx.reserve(n_in);
  ky.reserve(3 * n_in);
  for (int m = 0; m < markers; ++m) {
    forEachRun(in.valid, m, true, [&](int64_t b, int64_t e) {
      // Output samples inside [b, e - 1] (within snapping distance of the ends).
      int64_t k0 = static_cast<int64_t>(std::ceil((static_cast<double>(b) - kSnap) * ratio));
      int64_t k1 = static_cast<int64_t>(std::floor((static_cast<double>(e - 1) + kSnap) * ratio));
      k0 = std::max<int64_t>(k0, 0);
      k1 = std::min<int64_t>(k1, n_out - 1);
      // Guard the rounding of the bounds themselves.
      while (k0 <= k1 && position(k0) < static_cast<double>(b) - kSnap) ++k0;
      while (k1 >= k0 && position(k1) > static_cast<double>(e - 1) + kSnap) --k1;
      if (k0 > k1) return;
      kx.clear();
      ky.clear();
      for (int64_t f = b; f < e; ++f) {
        kx.push_back(static_cast<double>(f));
        for (int c = 0; c < 3; ++c) ky.push_back(in.positions(f, 3 * m + c));
      }
      spline.fit(kx, ky, 3, end);
      for (int64_t k = k0; k <= k1; ++k) {
        double t = position(k);
        const double r = std::round(t);
        if (std::abs(t - r) <= kSnap) t = r;  // on an input sample: reproduce it exactly
        spline.evaluate(t, &out.positions(k, 3 * m));
        out.valid(k, m) = true;
      }
    });
  }
  return out;
}

}  // namespace md::signal
