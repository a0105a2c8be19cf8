#include "analysis/Differences.h"

#include "body/Mirror.h"
#include "body/WaistFrame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace md::analysis {

std::vector<Differences::Entry> Differences::top(size_t point, int n) const {
  std::vector<Entry> all;
  if (point >= points()) return all;
  for (int m = 0; m < markers; ++m) {
    const float v = at(point, m);
    if (std::isfinite(v)) all.push_back({m, v});
  }
  const size_t k = std::min(all.size(), static_cast<size_t>(std::max(0, n)));
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end(),
                    [](const Entry& a, const Entry& b) { return a.mm > b.mm; });
  all.resize(k);
  return all;
}

double Differences::mean(size_t point) const {
  double s = 0.0;
  int n = 0;
  if (point >= points()) return std::nan("");
  for (int m = 0; m < markers; ++m)
    if (const float v = at(point, m); std::isfinite(v)) {
      s += v;
      ++n;
    }
  return n ? s / n : std::nan("");
}

std::vector<MarkerDifference> rankMarkers(const Differences& d) {
  std::vector<MarkerDifference> out(static_cast<size_t>(d.markers));
  std::vector<double> sum(out.size(), 0.0);
  for (int m = 0; m < d.markers; ++m) out[static_cast<size_t>(m)].marker = m;
  for (size_t p = 0; p < d.points(); ++p)
    for (int m = 0; m < d.markers; ++m)
      if (const float v = d.at(p, m); std::isfinite(v)) {
        auto& o = out[static_cast<size_t>(m)];
        sum[static_cast<size_t>(m)] += v;
        o.max_mm = o.compared ? std::max(o.max_mm, static_cast<double>(v)) : v;
        ++o.compared;
      }
  for (auto& o : out)
    if (o.compared)
      o.mean_mm = sum[static_cast<size_t>(o.marker)] / static_cast<double>(o.compared);
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const MarkerDifference& o) { return o.compared == 0; }),
            out.end());
  std::stable_sort(
      out.begin(), out.end(),
      [](const MarkerDifference& a, const MarkerDifference& b) { return a.mean_mm > b.mean_mm; });
  return out;
}

std::string markerTitle(const Differences& d, int m) {
  const auto k = static_cast<size_t>(m);
  const std::string& name = d.names.at(k);
  const std::string label = k < d.labels.size() ? d.labels[k] : std::string();
  const std::string other = k < d.compared_with.size() ? d.compared_with[k] : std::string();
  std::string s = name;
  if (label.empty() || label == name) return s;
  s += " [" + label;
  // No comma: the title is a CSV column name, read by spreadsheets whatever their delimiter.
  if (d.mirrored && !other.empty() && other != label) s += " against the expert's " + other;
  s += "]";
  return s;
}

DifferenceTable differenceTable(const Differences& d, const Alignment& a,
                                double reference_rate_hz) {
  if (d.points() != a.path.size())
    throw std::invalid_argument("the differences cover " + std::to_string(d.points()) + " of " +
                                std::to_string(a.path.size()) + " path points");
  DifferenceTable t;
  for (int m = 0; m < d.markers; ++m) t.markers.push_back(markerTitle(d, m));
  t.unit = "mm";
  t.reference_rate_hz = reference_rate_hz;
  t.frames.reserve(a.path.size());
  for (auto [i, j] : a.path) t.frames.emplace_back(a.reference.start + i, a.target.start + j);
  t.values.assign(d.mm.begin(), d.mm.end());
  return t;
}

Differences computeDifferences(const PreparedTake& reference, const PreparedTake& target,
                               const PreparedTake& compared, bool mirrored, const Alignment& a) {
  Differences d;
  d.mirrored = mirrored;
  d.markers = target.take.markerCount();
  d.names.resize(static_cast<size_t>(d.markers));
  d.labels.resize(static_cast<size_t>(d.markers));
  d.compared_with.resize(static_cast<size_t>(d.markers));
  for (int m = 0; m < d.markers; ++m) {
    const int k = target.model.featureIndex(m);
    d.labels[static_cast<size_t>(m)] = target.take.names[static_cast<size_t>(m)];
    d.names[static_cast<size_t>(m)] = k >= 0 ? target.model.display[static_cast<size_t>(k)]
                                             : target.take.names[static_cast<size_t>(m)];
  }
  d.mm.assign(a.path.size() * static_cast<size_t>(d.markers),
              std::numeric_limits<float>::quiet_NaN());
  if (a.path.empty()) return d;

  const auto R =
      body::toWaistFrame(reference.take, reference.model, a.reference.start, a.reference.end);
  const auto T = body::toWaistFrame(compared.take, compared.model, a.target.start, a.target.end);
  // Column c of the mirrored take holds the reflected data of original marker perm[c].
  std::vector<int> perm;
  if (mirrored) perm = body::mirrorPermutation(target.model);

  struct Pair {
    int ref, cmp, shown;
  };
  // Paired by landmark, as the criteria pair them (BodyModel::landmarks): the
  // two takes may spell one marker differently (another lab's set, a BVH
  // skeleton's bone names); by label only where a model has no landmarks.
  auto landmarkOf = [](const body::BodyModel& m, const Take& t, size_t k) {
    return k < m.landmarks.size() && !m.landmarks[k].empty()
               ? m.landmarks[k]
               : t.names[static_cast<size_t>(m.markers[k])];
  };
  std::map<std::string, int> comparedColumn;
  for (size_t k = 0; k < compared.model.markers.size(); ++k)
    comparedColumn.emplace(landmarkOf(compared.model, compared.take, k), compared.model.markers[k]);
  std::vector<Pair> pairs;
  for (size_t k = 0; k < reference.model.markers.size(); ++k) {
    const int mr = reference.model.markers[k];
    const std::string& name = reference.take.names[static_cast<size_t>(mr)];
    const auto found = comparedColumn.find(landmarkOf(reference.model, reference.take, k));
    if (found == comparedColumn.end()) continue;
    const int mc = found->second;
    const int shown =
        mirrored && mc < static_cast<int>(perm.size()) ? perm[static_cast<size_t>(mc)] : mc;
    if (shown >= d.markers) continue;
    pairs.push_back({mr, mc, shown});
    d.compared_with[static_cast<size_t>(shown)] = name;
  }
  std::vector<float> all;
  all.reserve(a.path.size() * pairs.size());
  for (size_t p = 0; p < a.path.size(); ++p) {
    const auto [i, j] = a.path[p];
    for (const Pair& q : pairs) {
      const Eigen::Vector3d r = R.pos.block<1, 3>(i, 3 * q.ref).transpose();
      const Eigen::Vector3d t = T.pos.block<1, 3>(j, 3 * q.cmp).transpose();
      const double dist = (r - t).norm();
      if (!std::isfinite(dist)) continue;
      d.mm[p * static_cast<size_t>(d.markers) + static_cast<size_t>(q.shown)] =
          static_cast<float>(dist);
      all.push_back(static_cast<float>(dist));
    }
  }
  // A fixed scale for the whole match, so a colour means the same at every frame.
  if (!all.empty()) {
    const auto at95 = all.begin() + static_cast<std::ptrdiff_t>(0.95 * (all.size() - 1));
    std::nth_element(all.begin(), at95, all.end());
    d.scale_mm = std::max(100.0, std::ceil(*at95 / 50.0) * 50.0);
  }
  return d;
}

}  // namespace md::analysis
