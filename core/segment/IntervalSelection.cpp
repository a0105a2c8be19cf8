#include "segment/IntervalSelection.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace md::segment {

std::vector<std::size_t> selectNonOverlapping(const std::vector<Candidate>& candidates,
                                              std::size_t maxCount) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (candidates[i].gain > 0 && candidates[i].end >= candidates[i].start) order.push_back(i);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return candidates[a].end < candidates[b].end; });
  const std::size_t n = order.size();
  if (n == 0) return {};
  // prev[i]: how many of the first i sorted candidates end before candidate i starts.
  std::vector<std::size_t> prev(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int64_t s = candidates[order[i]].start;
    prev[i] = static_cast<std::size_t>(
        std::partition_point(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(i),
                             [&](std::size_t k) { return candidates[k].end < s; }) -
        order.begin());
  }
  const std::size_t K = maxCount == 0 ? n : std::min(maxCount, n);
  // best[k][i]: the largest gain using at most k of the first i candidates.
  // Without a limit only the k = K row matters, and at most n are ever chosen.
  const bool limited = maxCount != 0 && maxCount < n;
  const std::size_t rows = limited ? K + 1 : 2;
  std::vector<std::vector<double>> best(rows, std::vector<double>(n + 1, 0.0));
  std::vector<std::vector<char>> take(rows, std::vector<char>(n + 1, 0));
  for (std::size_t k = 1; k < rows; ++k) {
    const std::size_t below = limited ? k - 1 : k;  // unlimited: the same row
    for (std::size_t i = 1; i <= n; ++i) {
      const double with = candidates[order[i - 1]].gain + best[below][prev[i - 1]];
      if (with > best[k][i - 1]) {
        best[k][i] = with;
        take[k][i] = 1;
      } else {
        best[k][i] = best[k][i - 1];
      }
    }
  }
  std::vector<std::size_t> out;
  std::size_t k = rows - 1, i = n;
  while (i > 0 && k > 0) {
    if (take[k][i]) {
      out.push_back(order[i - 1]);
      i = prev[i - 1];
      if (limited) --k;
    } else {
      --i;
    }
  }
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace md::segment
