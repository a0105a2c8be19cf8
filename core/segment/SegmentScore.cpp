#include "segment/SegmentScore.h"

#include <algorithm>
#include <cstdlib>
#include <tuple>

namespace md::segment {

MatchCount scoreSegments(const std::vector<Segment>& proposed, const std::vector<Segment>& truth,
                         int64_t tolerance, bool compareLabels) {
  MatchCount m;
  m.proposed = static_cast<int>(proposed.size());
  m.truth = static_cast<int>(truth.size());
  std::vector<std::tuple<int64_t, size_t, size_t>> pairs;  // (offset, proposal, truth)
  for (size_t p = 0; p < proposed.size(); ++p)
    for (size_t t = 0; t < truth.size(); ++t) {
      if (compareLabels && proposed[p].label != truth[t].label) continue;
      const int64_t ds = std::llabs(proposed[p].start - truth[t].start);
      const int64_t de = std::llabs(proposed[p].end - truth[t].end);
      if (ds <= tolerance && de <= tolerance) pairs.emplace_back(ds + de, p, t);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> usedP(proposed.size()), usedT(truth.size());
  for (const auto& [off, p, t] : pairs) {
    if (usedP[p] || usedT[t]) continue;
    usedP[p] = usedT[t] = true;
    ++m.correct;
  }
  return m;
}

std::vector<int64_t> boundariesOf(const std::vector<Segment>& segments, int64_t frameCount,
                                  int64_t merge) {
  std::vector<int64_t> all;
  for (const Segment& s : segments) {
    all.push_back(s.start);
    all.push_back(s.end + 1);
  }
  std::sort(all.begin(), all.end());
  std::vector<int64_t> out;
  for (int64_t b : all) {
    if (b <= 0 || b >= frameCount) continue;
    if (!out.empty() && b - out.back() <= merge) continue;
    out.push_back(b);
  }
  return out;
}

MatchCount scoreBoundaries(const std::vector<int64_t>& proposed, const std::vector<int64_t>& truth,
                           int64_t tolerance) {
  MatchCount m;
  m.proposed = static_cast<int>(proposed.size());
  m.truth = static_cast<int>(truth.size());
  std::vector<int64_t> p = proposed, t = truth;
  std::sort(p.begin(), p.end());
  std::sort(t.begin(), t.end());
  size_t i = 0, j = 0;
  while (i < p.size() && j < t.size()) {
    if (std::llabs(p[i] - t[j]) <= tolerance) {
      ++m.correct;
      ++i;
      ++j;
    } else if (p[i] < t[j]) {
      ++i;
    } else {
      ++j;
    }
  }
  return m;
}

}  // namespace md::segment
