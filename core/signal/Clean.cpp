#include "signal/Clean.h"

#include <sstream>

namespace md::signal {

std::vector<CleanReport::MarkerSummary> CleanReport::perMarker() const {
  std::vector<MarkerSummary> out(spikes.removed_per_marker.size());
  if (out.size() < static_cast<size_t>(gaps.filled_mask.cols()))
    out.resize(gaps.filled_mask.cols());
  for (size_t m = 0; m < spikes.removed_per_marker.size(); ++m)
    out[m].spikes_removed = spikes.removed_per_marker[m];
  for (const FilledGap& g : gaps.filled) {
    ++out[g.marker].gaps_filled;
    out[g.marker].samples_filled += g.frames.size();
  }
  for (const MarkerRange& g : gaps.unfilled) {
    ++out[g.marker].gaps_unfilled;
    out[g.marker].samples_unfilled += g.frames.size();
  }
  return out;
}

std::string CleanReport::summary(const Take& take) const {
  std::ostringstream s;
  auto name = [&](int m) {
    if (m < static_cast<int>(take.names.size()) && !take.names[m].empty()) return take.names[m];
    std::string label(1, '#');  // appended, not operator+: g++ 12 warns falsely (-Wrestrict)
    label += std::to_string(m);
    return label;
  };
  s << "spikes removed: " << spikes.total() << " samples\n";
  int64_t spline = 0, rigid = 0;
  for (const FilledGap& g : gaps.filled)
    (g.method == FillMethod::Spline ? spline : rigid) += g.frames.size();
  s << "gaps filled: " << spline << " samples by spline, " << rigid << " by rigid body\n";
  s << "gaps left: " << gaps.unfilledSamples() << " samples in " << gaps.unfilled.size()
    << " runs\n";
  if (filter.runs_filtered > 0 || !filter.unfiltered.empty())
    s << "low-pass: " << filter.runs_filtered << " runs at " << filter.cutoff_used_hz
      << " Hz per pass (order " << filter.coefficients.a.size() - 1 << ", forward-backward), "
      << filter.unfiltered.size() << " runs too short to filter\n";
  const auto per = perMarker();
  for (size_t m = 0; m < per.size(); ++m) {
    const MarkerSummary& p = per[m];
    if (p.spikes_removed == 0 && p.samples_filled == 0 && p.samples_unfilled == 0) continue;
    s << "  " << name(static_cast<int>(m)) << ": " << p.spikes_removed << " spike samples, "
      << p.samples_filled << " filled in " << p.gaps_filled << " runs, " << p.samples_unfilled
      << " missing in " << p.gaps_unfilled << " runs\n";
  }
  return s.str();
}

CleanReport clean(Take& take, const CleanOptions& options, const RigidGroups& groups) {
  CleanReport r;
  r.spikes = removeSpikes(take, options.spikes);
  r.gaps = fillGaps(take, options.gaps, groups);
  r.filter = lowPass(take, options.filter);
  if (options.derivatives) r.kinematics = differentiate(take);
  return r;
}

}  // namespace md::signal
