#include "analysis/MirrorDecision.h"

#include "analysis/detail/Parallel.h"
#include "features/SegmentCost.h"
#include "features/SegmentFeatures.h"
#include "match/Cancelled.h"
#include "match/Dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

namespace md::analysis {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Per row, the smallest finite cost among `cols`; rows without one are skipped.
std::vector<double> bestMatches(const CostTable& c, const std::vector<size_t>& rows,
                                const std::vector<size_t>& cols) {
  std::vector<double> best;
  for (size_t r : rows) {
    double b = std::numeric_limits<double>::infinity();
    for (size_t t : cols)
      if (std::isfinite(c[r][t])) b = std::min(b, c[r][t]);
    if (std::isfinite(b)) best.push_back(b);
  }
  return best;
}

void checkShape(const CostTable& a, const CostTable& b) {
  if (a.size() != b.size()) throw std::invalid_argument("cost tables differ in rows");
  for (size_t r = 0; r < a.size(); ++r)
    if (a[r].size() != b[r].size()) throw std::invalid_argument("cost tables differ in columns");
}

struct Medians {
  double recorded, reflected;
  size_t motions;
  bool reflect() const {
    return std::isfinite(recorded) && std::isfinite(reflected) && reflected < recorded;
  }
};

Medians medians(const CostTable& recorded, const CostTable& reflected,
                const std::vector<size_t>& rows, const std::vector<size_t>& cols) {
  const auto rec = bestMatches(recorded, rows, cols);
  return {median(rec), median(bestMatches(reflected, rows, cols)), rec.size()};
}

bool decide(const CostTable& recorded, const CostTable& reflected, const std::vector<size_t>& rows,
            const std::vector<size_t>& cols) {
  return medians(recorded, reflected, rows, cols).reflect();
}

std::vector<size_t> iota(size_t n) {
  std::vector<size_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

}  // namespace

bool reflectedFitsBetter(const CostTable& recorded, const CostTable& reflected) {
  checkShape(recorded, reflected);
  return decide(recorded, reflected, iota(recorded.size()),
                iota(recorded.empty() ? 0 : recorded.front().size()));
}

CostTable choosePerTakePair(const CostTable& recorded, const CostTable& reflected,
                            const std::vector<size_t>& ref_take,
                            const std::vector<size_t>& target_take,
                            const std::function<bool(size_t, size_t)>& same_take,
                            std::vector<TakePairMirror>* decisions) {
  checkShape(recorded, reflected);
  if (ref_take.size() != recorded.size() ||
      (!recorded.empty() && target_take.size() != recorded.front().size()))
    throw std::invalid_argument("take indices do not match the cost tables");
  std::map<size_t, std::vector<size_t>> rowsOf, colsOf;
  for (size_t r = 0; r < ref_take.size(); ++r) rowsOf[ref_take[r]].push_back(r);
  for (size_t t = 0; t < target_take.size(); ++t) colsOf[target_take[t]].push_back(t);
  CostTable out = recorded;
  if (decisions) decisions->clear();
  for (const auto& [a, rows] : rowsOf)
    for (const auto& [b, cols] : colsOf) {
      bool any = false;
      for (size_t r : rows)
        for (size_t t : cols) any = any || std::isfinite(recorded[r][t]);
      if (!any) continue;
      const bool flip = !(same_take && same_take(a, b)) && decide(recorded, reflected, rows, cols);
      if (decisions) decisions->push_back({a, b, flip});
      if (flip)
        for (size_t r : rows)
          for (size_t t : cols) out[r][t] = reflected[r][t];
    }
  return out;
}

bool sameTakeFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(a, ea);
  const auto cb = std::filesystem::weakly_canonical(b, eb);
  return (ea ? a : ca) == (eb ? b : cb);
}

TakePairDecision decideTakePair(const PreparedTake& reference,
                                const std::vector<Segment>& reference_segments,
                                const PreparedTake& target, const PreparedTake& reflected_target,
                                const std::vector<Segment>& target_segments,
                                const MatchSettings& settings, const std::atomic<bool>* cancel) {
  using features::SegmentFeatures;
  auto featuresOf = [&](const PreparedTake& t, const std::vector<Segment>& segs) {
    std::vector<SegmentFeatures> out(segs.size());
    detail::parallelFor(segs.size(), 0, [&](size_t k) {
      out[k] =
          features::computeFeatures(t.take, t.model, segs[k].start, segs[k].end, settings.features);
    });
    return out;
  };
  const auto R = featuresOf(reference, reference_segments);
  const auto T = featuresOf(target, target_segments);
  const auto M = featuresOf(reflected_target, target_segments);
  std::unique_ptr<features::CriterionScales> scales;
  if (settings.criterion.criterion == features::Criterion::Combined)
    scales = std::make_unique<features::CriterionScales>(
        features::estimateScales(R, settings.criterion));
  match::DtwOptions dtw = settings.dtw;
  dtw.cancel = cancel;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CostTable recorded(R.size(), std::vector<double>(T.size(), nan)), reflected = recorded;
  detail::parallelFor(R.size(), 0, [&](size_t r) {
    for (size_t t = 0; t < T.size(); ++t) {
      if (cancel && cancel->load()) throw match::Cancelled();
      auto cost = [&](const SegmentFeatures& f) {
        const match::CostMatrix local =
            features::segmentCost(R[r], f, settings.criterion, scales.get());
        return match::dtwCost(match::CostRef(local), dtw).normalized;
      };
      recorded[r][t] = cost(T[t]);
      reflected[r][t] = cost(M[t]);
    }
  });
  const Medians m = medians(recorded, reflected, iota(R.size()), iota(T.size()));
  return {m.reflect(), m.recorded, m.reflected, m.motions};
}

}  // namespace md::analysis
