#include "segment/Grouping.h"

#include <limits>
#include <stdexcept>

namespace md::segment {

std::vector<int> groupByDistance(const Eigen::MatrixXd& distance, double threshold) {
  const Eigen::Index n = distance.rows();
  if (distance.cols() != n) throw std::invalid_argument("a distance matrix must be square");
  std::vector<std::vector<int>> groups(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) groups[static_cast<size_t>(i)] = {static_cast<int>(i)};
  // Sums of pairwise distances between live groups; n is a take's segment
  // count (tens), so the O(n^3) merge loop is instant.
  Eigen::MatrixXd sum = distance;
  std::vector<bool> live(static_cast<size_t>(n), true);
  while (true) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index ba = -1, bb = -1;
    for (Eigen::Index a = 0; a < n; ++a) {
      if (!live[static_cast<size_t>(a)]) continue;
      for (Eigen::Index b = a + 1; b < n; ++b) {
        if (!live[static_cast<size_t>(b)]) continue;
        const double mean =
            sum(a, b) / (static_cast<double>(groups[static_cast<size_t>(a)].size()) *
                         static_cast<double>(groups[static_cast<size_t>(b)].size()));
        if (mean < best) {
          best = mean;
          ba = a;
          bb = b;
        }
      }
    }
    if (ba < 0 || !(best < threshold)) break;
    auto& ga = groups[static_cast<size_t>(ba)];
    auto& gb = groups[static_cast<size_t>(bb)];
    ga.insert(ga.end(), gb.begin(), gb.end());
    gb.clear();
    live[static_cast<size_t>(bb)] = false;
    for (Eigen::Index c = 0; c < n; ++c) {
      sum(ba, c) += sum(bb, c);
      sum(c, ba) = sum(ba, c);
    }
  }
  std::vector<int> out(static_cast<size_t>(n), -1);
  int next = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (out[static_cast<size_t>(i)] >= 0) continue;
    for (const auto& g : groups) {
      if (g.empty() || g.front() > i) continue;
      bool has = false;
      for (int k : g) has = has || k == i;
      if (!has) continue;
      for (int k : g) out[static_cast<size_t>(k)] = next;
    }
    ++next;
  }
  return out;
}

std::string groupName(int group) {
  if (group < 0) throw std::invalid_argument("a group number is not negative");
  std::string name;
  int g = group;
  do {
    name.insert(name.begin(), static_cast<char>('A' + g % 26));
    g = g / 26 - 1;
  } while (g >= 0);
  return name;
}

}  // namespace md::segment
