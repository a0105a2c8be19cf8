#include "signal/LowPass.h"

#include "signal/ZeroPhaseFilter.h"

#include <algorithm>
#include <stdexcept>

namespace md::signal {

FilterReport lowPass(Positions& positions, const Validity& valid, double rate_hz,
                     const FilterOptions& options) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("lowPass: rate must be positive");
  if (positions.rows() != valid.rows() || positions.cols() != 3 * valid.cols())
    throw std::invalid_argument("lowPass: positions and validity disagree in shape");
  FilterReport report;
  if (!options.enabled) return report;
  report.cutoff_used_hz = options.winter_correction
                              ? winterCorrectedCutoff(options.cutoff_hz, options.order, rate_hz)
                              : options.cutoff_hz;
  report.coefficients = butterworthLowpass(options.order, report.cutoff_used_hz, rate_hz);
  ZeroPhaseFilter filter(report.coefficients);
  const int64_t default_pad = filter.defaultPadlen();
  const int64_t min_run = std::max(1, options.min_run_samples);

  const int markers = static_cast<int>(valid.cols());
  std::vector<double> run(static_cast<size_t>(3 * positions.rows()));
  for (int m = 0; m < markers; ++m) {
    forEachRun(valid, m, true, [&](int64_t b, int64_t e) {
      const int64_t len = e - b;
      if (len < min_run) {
        report.unfiltered.push_back({m, {b, e}});
        return;
      }
      const int64_t pad = std::min(default_pad, len - 1);
      if (pad < default_pad) report.reduced_padding.push_back({m, {b, e}});
      // Gather the marker's three coordinates (contiguous within a row) for cache-friendly,
      // interleaved filtering of the three axes.
      for (int64_t f = b; f < e; ++f) {
        const double* src = &positions(f, 3 * m);
        std::copy(src, src + 3, run.data() + 3 * (f - b));
      }
      filter.apply3(run.data(), len, static_cast<int>(pad));
      for (int64_t f = b; f < e; ++f) {
        const double* src = run.data() + 3 * (f - b);
        std::copy(src, src + 3, &positions(f, 3 * m));
      }
      ++report.runs_filtered;
    });
  }
  return report;
}

FilterReport lowPass(Take& take, const FilterOptions& options) {
  return lowPass(take.positions, take.valid, take.rate_hz, options);
}

}  // namespace md::signal
