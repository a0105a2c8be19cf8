#include "analysis/Similarity.h"

#include <algorithm>
#include <cmath>

namespace md::analysis {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::optional<SimilarityScale> similarityScale(const PreparedTake& reference, const Segment& motion,
                                               const std::vector<Segment>& segments,
                                               const MatchSettings& settings,
                                               const std::atomic<bool>* cancel) {
  std::vector<double> repeats, others;
  for (const Segment& s : segments) {
    if (s.start == motion.start && s.end == motion.end) continue;  // the motion itself
    const double c =
        align(reference, motion, reference, s, settings, {cancel, false, {}}).normalized;
    if (!std::isfinite(c)) continue;
    (s.label == motion.label ? repeats : others).push_back(c);
  }
  if (others.empty()) return std::nullopt;
  SimilarityScale sc;
  sc.repeat = repeats.empty() ? 0.0 : median(repeats);
  sc.other = median(others);
  sc.repeats = static_cast<int>(repeats.size());
  sc.others = static_cast<int>(others.size());
  // A repeat that costs more than the other figures says the criterion cannot
  // tell this figure apart: no scale rather than an upside-down one.
  if (!(sc.other > sc.repeat)) return std::nullopt;
  return sc;
}

std::string similarityBand(double percent) {
  return percent >= 75 ? "very close" : percent >= 40 ? "close" : "different";
}

Similarity similarityOf(double cost, const SimilarityScale& scale) {
  Similarity s;
  s.scale = scale;
  s.percent = std::clamp(100.0 * (scale.other - cost) / (scale.other - scale.repeat), 0.0, 100.0);
  s.band = similarityBand(s.percent);
  return s;
}

}  // namespace md::analysis
