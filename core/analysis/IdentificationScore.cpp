#include "analysis/IdentificationScore.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace md::analysis {

namespace {
double rankCost(double c) { return std::isnan(c) ? std::numeric_limits<double>::infinity() : c; }
}  // namespace

double expectedCorrectInTopK(const Query& q, int k) {
  if (k <= 0 || q.candidates.empty()) return 0.0;
  std::vector<std::pair<double, bool>> c;
  c.reserve(q.candidates.size());
  for (const auto& cand : q.candidates) c.emplace_back(rankCost(cand.cost), cand.label == q.label);
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  k = std::min<int>(k, static_cast<int>(c.size()));
  const double boundary = c[k - 1].first;
  double sure = 0;  // strictly cheaper than the boundary: certainly in the top k
  int less = 0;
  int tied = 0, tiedCorrect = 0;
  for (const auto& [cost, ok] : c) {
    if (cost < boundary) {
      ++less;
      sure += ok;
    } else if (cost == boundary) {
      ++tied;
      tiedCorrect += ok;
    }
  }
  const int slotsLeft = k - less;
  return sure + static_cast<double>(slotsLeft) * tiedCorrect / tied;
}

IdentificationScore score(const std::vector<Query>& queries) {
  IdentificationScore s;
  std::map<std::string, std::pair<double, int>> perLabel;  // correct, slots
  double top1Sum = 0;
  for (const auto& q : queries) {
    int k = 0;
    for (const auto& c : q.candidates) k += c.label == q.label;
    if (k == 0) {
      ++s.skipped;
      continue;
    }
    ++s.references;
    const double correct = expectedCorrectInTopK(q, k);
    s.correct += correct;
    s.slots += k;
    perLabel[q.label].first += correct;
    perLabel[q.label].second += k;
    top1Sum += expectedCorrectInTopK(q, 1);

    // Confusion: the top-1 candidates (all tied at the minimum share one vote).
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : q.candidates) best = std::min(best, rankCost(c.cost));
    int ties = 0;
    for (const auto& c : q.candidates) ties += rankCost(c.cost) == best;
    for (const auto& c : q.candidates)
      if (rankCost(c.cost) == best) s.confusion[q.label][c.label] += 1.0 / ties;
  }
  if (s.slots > 0) s.rate = 100.0 * s.correct / s.slots;
  if (s.references > 0) s.top1 = 100.0 * top1Sum / s.references;
  double balancedSum = 0;
  for (const auto& [label, cs] : perLabel) {
    const double r = 100.0 * cs.first / cs.second;
    s.perLabelRate[label] = r;
    balancedSum += r;
  }
  if (!perLabel.empty()) s.balanced = balancedSum / perLabel.size();
  return s;
}

}  // namespace md::analysis
