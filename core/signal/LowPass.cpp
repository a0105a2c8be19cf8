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

  // Markers are processed in chunks: one sweep over the rows gathers the chunk's coordinates
  // (adjacent in each row, so few cache lines) into per-marker contiguous blocks, the runs
  // are filtered there, and one sweep scatters them back. Memory traffic stays near one read
  // and one write of the take, instead of one cache line per marker per row.
  constexpr int kChunk = 8;
  const int markers = static_cast<int>(valid.cols());
  const int64_t frames = positions.rows();
  std::vector<double> block(static_cast<size_t>(kChunk * 3 * frames));
  for (int m0 = 0; m0 < markers; m0 += kChunk) {
    const int count = std::min(kChunk, markers - m0);
    for (int64_t f = 0; f < frames; ++f) {
      const double* row = &positions(f, 3 * m0);
      for (int j = 0; j < count; ++j)
        std::copy(row + 3 * j, row + 3 * j + 3, block.data() + 3 * (j * frames + f));
    }
    for (int j = 0; j < count; ++j) {
      const int m = m0 + j;
      double* track = block.data() + 3 * j * frames;
      forEachRun(valid, m, true, [&](int64_t b, int64_t e) {
        const int64_t len = e - b;
        if (len < min_run) {
          report.unfiltered.push_back({m, {b, e}});
          return;
        }
        const int64_t pad = std::min(default_pad, len - 1);
        if (pad < default_pad) report.reduced_padding.push_back({m, {b, e}});
        filter.apply3(track + 3 * b, len, static_cast<int>(pad));
        ++report.runs_filtered;
      });
    }
    for (int64_t f = 0; f < frames; ++f) {
      double* row = &positions(f, 3 * m0);
      for (int j = 0; j < count; ++j) {
        const double* src = block.data() + 3 * (j * frames + f);
        std::copy(src, src + 3, row + 3 * j);
      }
    }
  }
  return report;
}

FilterReport lowPass(Take& take, const FilterOptions& options) {
  return lowPass(take.positions, take.valid, take.rate_hz, options);
}

}  // namespace md::signal
