// Merging and splitting proposals: the spans, what each part keeps, and a
// split outside the proposal refused.
#include "analysis/ProposalEdit.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace md;
using namespace md::analysis;

namespace {

Proposal proposal(const char* label, int64_t start, int64_t end, double score, double cost) {
  Proposal p;
  p.segment.label = label;
  p.segment.start = start;
  p.segment.end = end;
  p.score = score;
  p.cost = cost;
  return p;
}

TEST(ProposalEdit, MergeSpansBothKeepsTheEarliersLabelTheLowerScoreAndWeighsTheCost) {
  Proposal a = proposal("C-3", 100, 149, 0.9, 10.0);  // 50 frames
  a.figure = 3;
  a.mirrored = true;
  a.segment.extra = {{"take", "x"}};
  const Proposal b = proposal("C-7", 160, 309, 0.4, 2.0);  // 150 frames
  for (const Proposal& m : {mergeProposals(a, b), mergeProposals(b, a)}) {
    EXPECT_EQ(m.segment.label, "C-3");
    EXPECT_EQ(m.segment.start, 100);
    EXPECT_EQ(m.segment.end, 309);
    EXPECT_EQ(m.score, 0.4);
    EXPECT_DOUBLE_EQ(m.cost, (10.0 * 50 + 2.0 * 150) / 200);
    EXPECT_EQ(m.figure, 3);
    EXPECT_TRUE(m.mirrored);
    ASSERT_EQ(m.segment.extra.size(), 1u);
  }
  // One inside the other: the outer span.
  const Proposal inner = proposal("A", 120, 130, 1.0, 0.0);
  const Proposal m = mergeProposals(inner, a);
  EXPECT_EQ(m.segment.start, 100);
  EXPECT_EQ(m.segment.end, 149);
  EXPECT_EQ(m.segment.label, "C-3");
}

TEST(ProposalEdit, SplitGivesTwoTouchingHalvesThatKeepEverythingElse) {
  Proposal p = proposal("C-10", 200, 299, 0.7, 5.0);
  p.figure = 9;
  const auto [first, second] = splitProposal(p, 250);
  EXPECT_EQ(first.segment.start, 200);
  EXPECT_EQ(first.segment.end, 249);
  EXPECT_EQ(second.segment.start, 250);
  EXPECT_EQ(second.segment.end, 299);
  for (const Proposal& h : {first, second}) {
    EXPECT_EQ(h.segment.label, "C-10");
    EXPECT_EQ(h.score, 0.7);
    EXPECT_EQ(h.cost, 5.0);
    EXPECT_EQ(h.figure, 9);
  }
  // The extremes that still leave a frame on each side.
  EXPECT_EQ(splitProposal(p, 201).first.segment.length(), 1);
  EXPECT_EQ(splitProposal(p, 299).second.segment.length(), 1);
}

TEST(ProposalEdit, SplitOutsideOrAtTheFirstFrameIsRefused) {
  const Proposal p = proposal("C-10", 200, 299, 0.7, 5.0);
  for (int64_t at : {int64_t{200}, int64_t{199}, int64_t{300}, int64_t{-1}}) {
    try {
      splitProposal(p, at);
      ADD_FAILURE() << "split at " << at << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("C-10"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
