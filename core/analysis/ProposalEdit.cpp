#include "analysis/ProposalEdit.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace md::analysis {

Proposal mergeProposals(const Proposal& a, const Proposal& b) {
  const bool aFirst = a.segment.start <= b.segment.start;
  Proposal m = aFirst ? a : b;
  m.segment.end = std::max(a.segment.end, b.segment.end);
  m.score = std::min(a.score, b.score);
  const auto la = static_cast<double>(a.segment.length());
  const auto lb = static_cast<double>(b.segment.length());
  m.cost = la + lb > 0 ? (a.cost * la + b.cost * lb) / (la + lb) : 0.5 * (a.cost + b.cost);
  return m;
}

std::pair<Proposal, Proposal> splitProposal(const Proposal& p, int64_t at) {
  if (!(p.segment.start < at && at <= p.segment.end))
    throw std::invalid_argument("cannot split " + p.segment.label + " (frames " +
                                std::to_string(p.segment.start) + ".." +
                                std::to_string(p.segment.end) + ") at frame " + std::to_string(at) +
                                ": it must be inside, after the first frame");
  std::pair<Proposal, Proposal> out{p, p};
  out.first.segment.end = at - 1;
  out.second.segment.start = at;
  return out;
}

}  // namespace md::analysis
