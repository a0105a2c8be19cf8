// Which take column each marker of a set is. Two passes:
//  1. exact: every name the set declares is looked up as stored or as clean
//     name (Take::find, case-sensitive), so every take an exact set fitted
//     before binds exactly as before;
//  2. readings: each marker still open is matched by the readings (Label.h)
//     of its names and synonyms against the readings of the columns still
//     free. A pair counts when side and words agree; the pair's score is the
//     sum of the two readings' ranks. Pairs are taken greedily, best first by
//     (alternative index of the set's name, score, set order, take order), each
//     marker and each column at most once, so two landmarks are never paired
//     with one column.
#pragma once

#include "body/MarkerSet.h"
#include "io/Take.h"

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace md::body {

struct LabelMatch {
  std::vector<int> column;  // per marker entry of the set: take column, -1 when absent
  std::vector<bool> exact;  // per entry: found by one of its own names, exactly
  std::unordered_map<std::string, int> names;  // declared name -> take column (PointExpr)
  int matched = 0;                             // entries found
  int exact_count = 0;                         // of which exactly
};

// Matches `set` against the given take columns only (a subject's columns, or
// every column).
LabelMatch matchLabels(const MarkerSet& set, const Take& take, const std::vector<int>& columns);

// Every column 0..markerCount-1.
std::vector<int> allColumns(const Take& take);

// Left/right pairs among the given columns from their names (Label.h:
// sidePairs), as (left column, right column).
std::vector<std::pair<int, int>> pairsByLabel(const Take& take, const std::vector<int>& columns);

// The take's columns grouped by subject prefix (the stored label up to its
// last ':'): one group when the take holds one subject or none.
std::vector<std::vector<int>> subjectGroups(const Take& take);

}  // namespace md::body
