// Scores an identification experiment: for each query (a reference segment)
// the costs to every candidate (target segment). k = the number of candidates
// sharing the query's label; the query is identified correctly as far as its
// top-k holds same-label candidates. Ties never count as correct by luck:
// a tie straddling the top-k boundary counts its expected value.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace md::analysis {

struct Candidate {
  std::string label;
  double cost = 0.0;
};

struct Query {
  std::string label;
  std::vector<Candidate> candidates;
};

struct IdentificationScore {
  double rate = 0.0;      // Σ expected correct in top-k / Σ k × 100
  double top1 = 0.0;      // mean over scored queries of P(top-1 is same label) × 100
  double balanced = 0.0;  // mean over labels of the per-label rate × 100
  int references = 0;     // queries scored (k > 0)
  int skipped = 0;        // queries with k = 0
  double correct = 0.0;   // Σ expected correct in top-k
  int slots = 0;          // Σ k
  std::map<std::string, double> perLabelRate;  // label -> rate in %
  // confusion[query label][top-1 label] = expected count (ties split evenly)
  std::map<std::string, std::map<std::string, double>> confusion;
};

// Expected number of same-label candidates among the k cheapest, ties at the
// boundary counted at their expected value. NaN costs rank last.
double expectedCorrectInTopK(const Query& q, int k);

IdentificationScore score(const std::vector<Query>& queries);

}  // namespace md::analysis
