#include "body/LabelMatch.h"

#include "body/Label.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

namespace md::body {

namespace {

std::string key(const LabelReading& r) {
  return std::string(1, r.side == Side::Left ? 'L' : r.side == Side::Right ? 'R' : '-') + r.core;
}

struct Spelling {
  int entry;
  int alternative;   // index into the entry's names; synonyms count as the first
  std::string name;  // the declared name a match binds (synonyms: the first)
  int rank;          // of the set-side reading
};

struct Candidate {
  int alternative, score, entry, column;
  std::string name;
};

}  // namespace

std::vector<int> allColumns(const Take& take) {
  std::vector<int> c(static_cast<size_t>(take.markerCount()));
  std::iota(c.begin(), c.end(), 0);
  return c;
}

std::vector<std::pair<int, int>> pairsByLabel(const Take& take, const std::vector<int>& columns) {
  std::vector<std::string> names;
  for (int k : columns) names.push_back(take.names[static_cast<size_t>(k)]);
  std::vector<std::pair<int, int>> out;
  for (const auto& [l, r] : sidePairs(names)) out.emplace_back(columns[l], columns[r]);
  return out;
}

std::vector<std::vector<int>> subjectGroups(const Take& take) {
  std::map<std::string, std::vector<int>> groups;
  std::vector<std::string> order;
  for (int c = 0; c < take.markerCount(); ++c) {
    const std::string& l = take.labels[static_cast<size_t>(c)];
    const auto colon = l.rfind(':');
    const std::string prefix = colon == std::string::npos ? std::string() : l.substr(0, colon);
    if (!groups.count(prefix)) order.push_back(prefix);
    groups[prefix].push_back(c);
  }
  std::vector<std::vector<int>> out;
  for (const auto& p : order) out.push_back(groups[p]);
  return out;
}

LabelMatch matchLabels(const MarkerSet& set, const Take& take, const std::vector<int>& columns) {
  LabelMatch m;
  const size_t E = set.markers.size();
  m.column.assign(E, -1);
  m.exact.assign(E, false);
  std::vector<bool> taken(static_cast<size_t>(take.markerCount()), false);

  // Pass 1: exact names, as Take::find would (clean name first, then label).
  auto exactColumn = [&](const std::string& n) {
    for (int c : columns)
      if (take.names[static_cast<size_t>(c)] == n) return c;
    for (int c : columns)
      if (take.labels[static_cast<size_t>(c)] == n) return c;
    return -1;
  };
  for (size_t e = 0; e < E; ++e)
    for (const auto& n : set.markers[e].label.names()) {
      const int c = exactColumn(n);
      if (c < 0) continue;
      m.names.emplace(n, c);
      taken[static_cast<size_t>(c)] = true;
      if (m.column[e] < 0) {
        m.column[e] = c;
        m.exact[e] = true;
      }
    }

  // Pass 2: readings of the open entries against the free columns.
  std::unordered_map<std::string, std::vector<Spelling>> byReading;
  for (size_t e = 0; e < E; ++e) {
    if (m.column[e] >= 0) continue;
    const auto names = set.markers[e].label.names();
    auto addSpelling = [&](const std::string& text, int alternative, const std::string& bound) {
      for (const auto& r : labelReadings(text))
        byReading[key(r)].push_back({static_cast<int>(e), alternative, bound, r.rank});
    };
    for (size_t k = 0; k < names.size(); ++k) addSpelling(names[k], static_cast<int>(k), names[k]);
    for (const auto& syn : set.markers[e].synonyms) addSpelling(syn, 0, names.front());
  }
  std::vector<Candidate> cand;
  if (!byReading.empty())
    for (int c : columns) {
      if (taken[static_cast<size_t>(c)]) continue;
      const std::string& label = take.labels[static_cast<size_t>(c)];
      for (const auto& r :
           labelReadings(label.empty() ? take.names[static_cast<size_t>(c)] : label)) {
        auto it = byReading.find(key(r));
        if (it == byReading.end()) continue;
        for (const auto& s : it->second)
          cand.push_back({s.alternative, s.rank + r.rank, s.entry, c, s.name});
      }
    }
  std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.alternative, a.score, a.entry, a.column) <
           std::tie(b.alternative, b.score, b.entry, b.column);
  });
  for (const auto& x : cand) {
    if (m.column[static_cast<size_t>(x.entry)] >= 0 || taken[static_cast<size_t>(x.column)])
      continue;
    m.column[static_cast<size_t>(x.entry)] = x.column;
    taken[static_cast<size_t>(x.column)] = true;
    m.names.emplace(x.name, x.column);
  }
  for (size_t e = 0; e < E; ++e) {
    m.matched += m.column[e] >= 0;
    m.exact_count += m.exact[e];
  }
  return m;
}

}  // namespace md::body
