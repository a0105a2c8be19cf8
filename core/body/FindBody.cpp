#include "body/FindBody.h"

#include "body/Label.h"
#include "body/LabelMatch.h"
#include "body/SkeletonModel.h"
#include "body/TakeFrame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace md::body {

namespace {

constexpr double kFixedMm = 10.0;    // a marker moving less than this ...
constexpr double kMovingMm = 100.0;  // ... while the median marker moves more is fixed in the lab
constexpr int kPartialMinimum = 3;   // a set without its waist needs this many markers
constexpr double kPartialShare = 1.0 / 3.0;  // ... and this share of the body markers
constexpr double kGhostShare = 0.1;          // tracked in fewer frames than this share: a ghost

// Largest coordinate range of a marker over the take (0 when never tracked).
double movement(const Take& t, int m) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  bool any = false;
  for (int64_t f = 0; f < t.frameCount(); ++f) {
    if (!t.valid(f, m)) continue;
    const Eigen::Vector3d p = t.positions.row(f).segment<3>(3 * m).transpose();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    any = true;
  }
  return any ? (hi - lo).maxCoeff() : 0.0;
}

std::string nameOf(const Take& t, int m) {
  const std::string& n = t.names[static_cast<size_t>(m)];
  if (!n.empty()) return n;
  std::string s = "marker ";
  return s.append(std::to_string(m + 1));
}

BodyModel takeOnlyModel(const std::vector<MarkerSet>& sets, const Take& take) {
  BodyModel m;
  m.take_markers = take.markerCount();
  m.markers = bodyMarkers(sets, take);
  for (int k : m.markers) {
    m.display.push_back(nameOf(take, k));
    m.landmarks.push_back(nameOf(take, k));
  }
  m.lr_pairs = pairsByLabel(take, m.markers);
  return m;
}

}  // namespace

std::vector<int> bodyMarkers(const std::vector<MarkerSet>& sets, const Take& take) {
  std::vector<int> tracked, kept;
  std::vector<double> move;
  for (int k = 0; k < take.markerCount(); ++k) {
    if (!take.valid.col(k).any()) continue;
    tracked.push_back(k);
    move.push_back(movement(take, k));
  }
  const double frames = static_cast<double>(take.frameCount());
  std::vector<double> sorted = move;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double medianMove = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  for (size_t i = 0; i < tracked.size(); ++i) {
    const int k = tracked[i];
    const std::string& n = take.names[static_cast<size_t>(k)];
    if (std::any_of(sets.begin(), sets.end(), [&](const MarkerSet& s) { return isNonBody(s, n); }))
      continue;
    if (medianMove > kMovingMm && move[i] < kFixedMm) continue;
    if (static_cast<double>(take.valid.col(k).count()) < kGhostShare * frames) continue;
    kept.push_back(k);
  }
  return kept.empty() ? tracked : kept;
}

Recognition findBody(const std::vector<MarkerSet>& sets, const Take& take) {
  if (take.markerCount() == 0) throw std::runtime_error("take '" + take.name + "' has no markers");
  // Names alone make no body: without one tracked sample there is nothing to compare.
  if (!take.valid.any())
    throw std::runtime_error("take '" + take.name + "': none of its " +
                             std::to_string(take.markerCount()) + " markers is ever tracked");
  try {
    Recognition r = recognise(sets, take);
    r.fit = Recognition::Fit::Set;
    drawHierarchy(r.model, take);
    return r;
  } catch (const std::runtime_error&) {
    // no set builds its waist: the fallbacks below
  }
  if (auto s = skeletonModel(take)) {
    Recognition r;
    r.fit = Recognition::Fit::Skeleton;
    r.matched = static_cast<int>(s->markers.size());
    r.model = std::move(*s);
    return r;
  }

  const std::vector<int> body = bodyMarkers(sets, take);
  if (body.empty())
    throw std::runtime_error("take '" + take.name + "': none of its " +
                             std::to_string(take.markerCount()) + " markers is ever tracked");
  Recognition best;
  int bestExact = -1;
  auto groups = subjectGroups(take);
  if (groups.size() > 1) groups.push_back(allColumns(take));
  for (size_t i = 0; i < sets.size(); ++i)
    for (const auto& g : groups) {
      const LabelMatch match = matchLabels(sets[i], take, g);
      if (match.matched < kPartialMinimum ||
          match.matched < kPartialShare * static_cast<double>(body.size()))
        continue;
      const int total = static_cast<int>(sets[i].markers.size());
      if (best.set_index < 0 ||
          betterFit(match.matched, match.exact_count, total, best.matched, bestExact, best.total)) {
        best.set_index = static_cast<int>(i);
        best.matched = match.matched;
        best.total = total;
        best.model = bindWithoutWaist(sets[i], take, match);
        bestExact = match.exact_count;
      }
    }
  if (best.set_index >= 0) {
    best.fit = Recognition::Fit::PartialSet;
  } else {
    best.fit = Recognition::Fit::TakeOnly;
    best.model = takeOnlyModel(sets, take);
    best.matched = 0;
  }
  // Markers never tracked give no frame; the take-only model already left them out.
  std::vector<int> cloud;
  for (int k : best.model.markers)
    if (take.valid.col(k).any()) cloud.push_back(k);
  if (cloud.empty()) cloud = body;
  best.model.waist = takeFrame(take, cloud);
  best.model.frame = describeWaist(best.model.waist, take);
  drawHierarchy(best.model, take);
  return best;
}

}  // namespace md::body
