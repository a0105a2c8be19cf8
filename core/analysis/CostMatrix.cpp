#include "analysis/CostMatrix.h"

#include "analysis/Alignment.h"

#include "features/LocalCost.h"
#include "match/Cancelled.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace md::analysis {

namespace {

using Eigen::Index;
using features::Criterion;

// The frames of a block sampled when the matrix is too large to compute
// whole: up to `per` evenly spread over the block.
std::vector<Index> sampleFrames(Index frames, int blocks, Index per) {
  std::vector<Index> out;
  for (int b = 0; b < blocks; ++b) {
    // Block b holds frames f with floor(f * blocks / frames) == b.
    const Index first = (static_cast<Index>(b) * frames + blocks - 1) / blocks;
    const Index last = (static_cast<Index>(b + 1) * frames + blocks - 1) / blocks - 1;
    const Index len = last - first + 1, k = std::min(per, len);
    for (Index q = 0; q < k; ++q) out.push_back(first + (2 * q + 1) * len / (2 * k));
  }
  return out;
}

}  // namespace

ReducedCostMatrix reducedCostMatrix(const features::SegmentFeatures& R,
                                    const features::SegmentFeatures& T,
                                    const features::CriterionOptions& opts,
                                    const CostMatrixOptions& options,
                                    const features::CriterionScales* scales) {
  if (options.max_side < 1)
    throw std::invalid_argument("cost matrix: max_side must be at least 1, not " +
                                std::to_string(options.max_side));
  if (R.frames < 1 || T.frames < 1)
    throw std::invalid_argument("cost matrix: both ranges need at least one frame");
  // The same local costs as align()'s DTW, a row at a time.
  const features::LocalCostRows costs(R, T, features::criterionTerms(R, opts, scales));

  ReducedCostMatrix out;
  out.ref_frames = R.frames;
  out.tgt_frames = T.frames;
  out.rows = std::min(R.frames, options.max_side);
  out.cols = std::min(T.frames, options.max_side);
  const auto cells = static_cast<size_t>(out.rows) * static_cast<size_t>(out.cols);
  std::vector<double> sum(cells, 0.0);
  std::vector<int> count(cells, 0);
  auto add = [&](size_t base, int col, double v) {
    if (!std::isfinite(v)) return;
    sum[base + static_cast<size_t>(col)] += v;
    ++count[base + static_cast<size_t>(col)];
  };
  auto poll = [&] {
    if (options.cancel && options.cancel->load()) throw match::Cancelled();
  };

  if (static_cast<double>(R.frames) * T.frames <= options.exact_cells) {
    std::vector<int> colOf(static_cast<size_t>(T.frames));
    for (int64_t j = 0; j < T.frames; ++j) colOf[static_cast<size_t>(j)] = out.colOf(j);
    std::vector<double> row(static_cast<size_t>(T.frames));
    for (Index i = 0; i < R.frames; ++i) {
      poll();
      costs.fill(i, 0, T.frames - 1, row.data());
      const size_t base = static_cast<size_t>(out.rowOf(i)) * static_cast<size_t>(out.cols);
      for (Index j = 0; j < T.frames; ++j) add(base, colOf[static_cast<size_t>(j)], row[j]);
    }
  } else {
    // Too large to compute every cell: each block's mean over an evenly
    // spread grid of its frames (at most samples x samples).
    const std::vector<Index> is = sampleFrames(R.frames, out.rows, options.samples);
    const std::vector<Index> js = sampleFrames(T.frames, out.cols, options.samples);
    for (Index i : is) {
      poll();
      const size_t base = static_cast<size_t>(out.rowOf(i)) * static_cast<size_t>(out.cols);
      for (Index j : js) {
        double v;
        costs.fill(i, j, j, &v);
        add(base, out.colOf(j), v);
      }
    }
  }

  out.cells.resize(cells);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (size_t c = 0; c < cells; ++c) {
    if (count[c] == 0) {
      out.cells[c] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const auto v = static_cast<float>(sum[c] / count[c]);
    out.cells[c] = v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo <= hi) {
    out.min = lo;
    out.max = hi;
  }
  return out;
}

ReducedCostMatrix reducedCostMatrix(const PreparedTake& reference, const Segment& referenceRange,
                                    const PreparedTake& target, const Segment& targetRange,
                                    const MatchSettings& settings,
                                    const CostMatrixOptions& options) {
  requireInside(reference, referenceRange);
  requireInside(target, targetRange);
  if (options.max_side < 1)
    throw std::invalid_argument("cost matrix: max_side must be at least 1, not " +
                                std::to_string(options.max_side));
  // The same features and, for combined, the same scales as align().
  const auto R = features::computeFeatures(reference.take, reference.model, referenceRange.start,
                                           referenceRange.end, settings.features);
  if (options.cancel && options.cancel->load()) throw match::Cancelled();
  const auto T = features::computeFeatures(target.take, target.model, targetRange.start,
                                           targetRange.end, settings.features);
  if (settings.criterion.criterion == Criterion::Combined) {
    const features::CriterionScales scales =
        features::estimateScales(std::vector{&R}, settings.criterion);
    return reducedCostMatrix(R, T, settings.criterion, options, &scales);
  }
  return reducedCostMatrix(R, T, settings.criterion, options);
}

}  // namespace md::analysis
