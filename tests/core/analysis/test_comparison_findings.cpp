// The findings of a comparison (analysis/ComparisonFindings.h), as the GUI's
// Findings panel and `motiondiff-cli report` compute them: the same as
// computeFindings on the take compare() aligned with the expert's repeats of
// the motion, the repeats taken from the segments given (the coach's edits),
// and the take markers a finding highlights on each dancer.
#include "analysis/ComparisonFindings.h"

#include <gtest/gtest.h>

#include "FindingsPairs.h"

using namespace md;
using namespace md::analysis;

namespace {

// The expert's motion against one target motion, as the GUI's picked row.
Comparison comparePicked(const PreparedTake& ref, const PreparedTake& tgt, const Segment& motion,
                         const Segment& target, const MatchSettings& s) {
  ComparisonRequest rq = requestFor(ref, tgt, s, motion);
  rq.target_motion = target;
  rq.cost_matrix_side = 0;
  return compare(rq);
}

const Finding* angleFinding(const Findings& r, const std::string& expertJoint) {
  for (const auto& f : r.findings)
    if (f.quantity == Quantity::Angle && f.expert_name == expertJoint) return &f;
  return nullptr;
}

}  // namespace

TEST(ComparisonFindings, AreComputeFindingsOnTheAlignedTakeWithTheExpertsRepeats) {
  const auto& e = test::demoExpert();
  const Segment m = test::segmentOf(e, "C-10");
  ASSERT_FALSE(repeatsOf(e, m).empty()) << "the demo take dances C-10 twice";
  const int64_t first = m.start + 30, last = m.start + 90;
  // The novice dances the figure mirrored with the (mirror) elbow bent 40°.
  const auto novice = test::bentElbow(mirroredCopy(e), "R", first, last, 40.0);
  MatchSettings s = test::findingsSettings();
  s.mirror = MatchSettings::Mirror::On;
  const Comparison c = comparePicked(e, novice, m, m, s);
  ASSERT_TRUE(c.mirrored);
  const PreparedTake compared = mirroredCopy(novice);

  const Findings r = comparisonFindings(e, compared, c, s, e.segments);
  const Findings direct = computeFindings(e, compared, c.alignment, true, s, alignRepeats(e, m, s));
  ASSERT_TRUE(r.corridor);
  EXPECT_EQ(r.corridor->performances, 2);
  ASSERT_EQ(r.findings.size(), direct.findings.size());
  for (size_t k = 0; k < r.findings.size(); ++k)
    EXPECT_EQ(r.findings[k].text, direct.findings[k].text);
  EXPECT_EQ(r.quantities.angle, direct.quantities.angle);

  const Finding* f = angleFinding(r, "left elbow");
  ASSERT_NE(f, nullptr) << "the 40° bend leaves the corridor";
  EXPECT_EQ(f->novice_name, "right elbow");
  EXPECT_NEAR(f->value, -40.0, 1.0);
  EXPECT_NEAR(static_cast<double>(f->reference_first), static_cast<double>(first), 2.0);
  EXPECT_NEAR(static_cast<double>(f->reference_last), static_cast<double>(last), 2.0);
}

TEST(ComparisonFindings, TakeTheRepeatsFromTheSegmentsGiven) {
  const auto& e = test::demoExpert();
  const Segment m = test::segmentOf(e, "C-10");
  const MatchSettings s = test::findingsSettings();
  const Comparison c = comparePicked(e, e, m, m, s);
  // The coach removed the other C-10: no corridor, the thresholds judge.
  std::vector<Segment> edited;
  for (const auto& seg : e.segments)
    if (seg.label != m.label || seg == m) edited.push_back(seg);
  const Findings none = comparisonFindings(e, e, c, s, edited);
  EXPECT_FALSE(none.corridor);
  const Findings with = comparisonFindings(e, e, c, s, e.segments);
  EXPECT_TRUE(with.corridor);
  // A take against itself: nothing either way.
  EXPECT_TRUE(none.findings.empty());
  EXPECT_TRUE(with.findings.empty());
}

TEST(ComparisonFindings, WholeTakesHaveNoCorridor) {
  const auto& e = test::demoExpert();
  MatchSettings s = test::findingsSettings();
  s.whole_take_band_percent = 5;
  // A short take of its own: the whole-take DTW stays small.
  const Segment m = test::segmentOf(e, "C-10");
  PreparedTake part = e;
  part.take.positions = e.take.positions.middleRows(m.start, m.length());
  part.take.valid = e.take.valid.middleRows(m.start, m.length());
  part.segments = {};
  ComparisonRequest rq = requestFor(part, part, s);
  rq.cost_matrix_side = 0;
  const Comparison c = compare(rq);
  ASSERT_TRUE(c.wholeTakes());
  // A segment with the whole take's label is no repeat of it.
  const Findings r =
      comparisonFindings(part, part, c, s, {Segment{c.alignment.reference.label, 0, 40, {}}});
  EXPECT_FALSE(r.corridor);
  EXPECT_TRUE(r.findings.empty());
}

TEST(ComparisonFindings, HighlightTheMarkersOfEachDancersLimb) {
  const auto& e = test::demoExpert();
  const Segment m = test::segmentOf(e, "C-10");
  const auto novice = test::bentElbow(mirroredCopy(e), "R", m.start + 30, m.start + 90, 40.0);
  MatchSettings s = test::findingsSettings();
  s.mirror = MatchSettings::Mirror::On;
  const Comparison c = comparePicked(e, novice, m, m, s);
  const PreparedTake compared = mirroredCopy(novice);
  const Findings r = comparisonFindings(e, compared, c, s, {});
  const Finding* f = angleFinding(r, "left elbow");
  ASSERT_NE(f, nullptr);
  const FindingMarkers hl = findingMarkers(r, *f, e, compared);
  // The expert's left arm, the novice's right arm (as recorded).
  ASSERT_FALSE(hl.reference.empty());
  ASSERT_EQ(hl.reference.size(), hl.novice.size());
  EXPECT_NE(std::find(hl.reference.begin(), hl.reference.end(), e.take.find("LELB")),
            hl.reference.end());
  EXPECT_NE(std::find(hl.novice.begin(), hl.novice.end(), novice.take.find("RELB")),
            hl.novice.end());
  for (int k : hl.reference) EXPECT_EQ(e.take.names[static_cast<size_t>(k)][0], 'L');
  for (int k : hl.novice) EXPECT_EQ(novice.take.names[static_cast<size_t>(k)][0], 'R');

  // A marker finding: its own marker on each side.
  for (const auto& p : r.findings) {
    if (p.quantity != Quantity::Position) continue;
    const FindingMarkers one = findingMarkers(r, p, e, compared);
    ASSERT_EQ(one.reference.size(), 1u);
    ASSERT_EQ(one.novice.size(), 1u);
    EXPECT_EQ(one.reference[0], r.quantities.markers[static_cast<size_t>(p.item)].reference_marker);
    EXPECT_EQ(one.novice[0], r.quantities.markers[static_cast<size_t>(p.item)].novice_marker);
  }
  // Timing and tempo are about no marker.
  Finding timing;
  timing.quantity = Quantity::Timing;
  EXPECT_TRUE(findingMarkers(r, timing, e, compared).reference.empty());
}
