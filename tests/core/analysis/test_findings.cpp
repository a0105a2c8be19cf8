// Findings on constructed pairs: a take against itself, against a copy with
// one elbow bent by a known angle over known frames (as recorded and
// mirrored), with size normalisation, and the options' rules.
#include "analysis/FindingText.h"
#include "analysis/Findings.h"

#include <gtest/gtest.h>

#include <cmath>

#include "FindingsPairs.h"

using namespace md;
using namespace md::analysis;

namespace {

std::vector<const Finding*> ofQuantity(const Findings& r, Quantity q) {
  std::vector<const Finding*> out;
  for (const auto& f : r.findings)
    if (f.quantity == q) out.push_back(&f);
  return out;
}

Findings compare(const PreparedTake& ref, const Segment& motion, const PreparedTake& target,
                 const Segment& range, bool mirrored = false,
                 const MatchSettings& s = test::findingsSettings(), const FindingsOptions& o = {}) {
  return computeFindings(ref, target, align(ref, motion, target, range, s), mirrored, s, {}, o);
}

}  // namespace

TEST(Findings, ATakeAgainstItselfHasNone) {
  const auto& e = test::demoExpert();
  for (const char* label : {"C-10", "C-1", "C-3"}) {
    const Segment m = test::segmentOf(e, label);
    const Findings r = compare(e, m, e, m);
    EXPECT_TRUE(r.findings.empty()) << label << ": " << r.findings.front().text;
    EXPECT_EQ(r.quantities.points(), static_cast<size_t>(m.length()));
    EXPECT_EQ(r.quantities.markers.size(), e.model.markers.size());
    EXPECT_EQ(r.quantities.joints.size(), e.model.joints.size());
    EXPECT_EQ(r.quantities.distance.maxCoeff(), 0.0);
    EXPECT_EQ(r.quantities.angle.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(r.timing.tempo_ratio, 1.0);
    for (double l : r.timing.lag_ms) EXPECT_EQ(l, 0.0);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.front().find("fixed thresholds"), std::string::npos);
  }
}

TEST(Findings, ABentElbowIsNamedWithItsAngleAndFrames) {
  const auto& e = test::demoExpert();
  const Segment m = test::segmentOf(e, "C-10");
  const int64_t first = m.start + 40, last = m.start + 100;
  const double bend = 21.0;
  const auto novice = test::bentElbow(e, "L", first, last, bend);

  // The construction changes the left elbow's angle by exactly the bend.
  const auto before = features::computeFeatures(e.take, e.model, m.start, m.end);
  const auto after = features::computeFeatures(novice.take, novice.model, m.start, m.end);
  const int elbow = before.jointIndex("left elbow");
  for (int64_t f = 0; f < m.length(); ++f)
    for (int j = 0; j < before.joints; ++j) {
      const double expected = j == elbow && f >= first - m.start && f <= last - m.start ? -bend : 0;
      ASSERT_NEAR(after.angle(f, j) - before.angle(f, j), expected, 1e-6) << f << " " << j;
    }

  const Findings r = compare(e, m, novice, m);
  const auto angles = ofQuantity(r, Quantity::Angle);
  ASSERT_EQ(angles.size(), 1u) << (angles.size() > 1 ? angles[1]->text : "");
  const Finding& f = *angles.front();
  EXPECT_EQ(f.name, "left elbow");
  EXPECT_EQ(f.expert_name, "left elbow");
  EXPECT_EQ(f.novice_name, "left elbow");
  EXPECT_NEAR(f.value, -bend, 1.0);
  EXPECT_EQ(f.direction, "more bent");
  EXPECT_NEAR(static_cast<double>(f.reference_first), static_cast<double>(first), 2.0);
  EXPECT_NEAR(static_cast<double>(f.reference_last), static_cast<double>(last), 2.0);
  EXPECT_NEAR(static_cast<double>(f.target_first), static_cast<double>(first), 2.0);
  EXPECT_NEAR(static_cast<double>(f.target_last), static_cast<double>(last), 2.0);
  EXPECT_NEAR(f.start_percent, 100.0 * 40 / (m.length() - 1), 100.0 * 2 / (m.length() - 1));
  EXPECT_DOUBLE_EQ(f.reference_start_s, static_cast<double>(f.reference_first) / e.take.rate_hz);
  EXPECT_FALSE(f.against_corridor);
  EXPECT_EQ(f.text.rfind("Left elbow: 21\u00b0 more bent than the expert from ", 0), 0u) << f.text;
  // The moved hand is found too, and only on the left arm.
  for (const auto* p : ofQuantity(r, Quantity::Position)) {
    EXPECT_EQ(p->name.front(), 'L') << p->text;
    EXPECT_GE(p->reference_first, first - 2) << p->text;
    EXPECT_LE(p->reference_last, last + 2) << p->text;
  }
  EXPECT_FALSE(ofQuantity(r, Quantity::Position).empty());
  // Ranked: severities never increase.
  for (size_t k = 1; k < r.findings.size(); ++k)
    EXPECT_GE(r.findings[k - 1].severity, r.findings[k].severity);

  // The threshold is the rule: above the bend, no angle finding.
  FindingsOptions o;
  o.threshold.angle_deg = bend + 3;
  EXPECT_TRUE(
      ofQuantity(compare(e, m, novice, m, false, test::findingsSettings(), o), Quantity::Angle)
          .empty());
}

TEST(Findings, AMirroredPairNamesWhoseSideIsCompared) {
  // The novice dances the expert's figure mirrored, with the right elbow
  // (which mirrors the expert's left) bent; the comparison reflects the
  // novice back, as the matcher does.
  const auto& e = test::demoExpert();
  const Segment m = test::segmentOf(e, "C-10");
  const int64_t first = m.start + 30, last = m.start + 90;
  const auto novice = test::bentElbow(mirroredCopy(e), "R", first, last, 25.0);
  const auto compared = mirroredCopy(novice);
  const Findings r = compare(e, m, compared, m, true);
  const auto angles = ofQuantity(r, Quantity::Angle);
  ASSERT_EQ(angles.size(), 1u);
  const Finding& f = *angles.front();
  EXPECT_EQ(f.expert_name, "left elbow");
  EXPECT_EQ(f.novice_name, "right elbow");
  EXPECT_NEAR(f.value, -25.0, 1.0);
  EXPECT_EQ(f.text.rfind("Novice's right elbow vs expert's left elbow: 25\u00b0 more bent", 0), 0u)
      << f.text;
  for (const auto* p : ofQuantity(r, Quantity::Position)) {
    EXPECT_EQ(p->expert_name.rfind("left ", 0), 0u) << p->text;
    EXPECT_EQ(p->novice_name.rfind("right ", 0), 0u) << p->text;
  }
  bool said = false;
  for (const auto& n : r.notes)
    said = said ||
           n.find("the novice's left is compared with the expert's right") != std::string::npos;
  EXPECT_TRUE(said);
  // Every compared marker and joint names the novice's mirror limb.
  // Items are named by landmark (docs/body.md); the take marker is the one
  // that marks it.
  auto landmarkOf = [](const md::analysis::PreparedTake& t, int takeMarker) {
    const int k = t.model.featureIndex(takeMarker);
    return k >= 0 ? t.model.landmarks[static_cast<size_t>(k)] : std::string();
  };
  for (const auto& c : r.quantities.markers) {
    EXPECT_EQ(landmarkOf(e, c.reference_marker), c.name);
    if (c.expert_name.rfind("left ", 0) == 0) {
      EXPECT_EQ(c.novice_name, "right " + c.expert_name.substr(5));
      EXPECT_EQ(landmarkOf(novice, c.novice_marker), "R" + c.name.substr(1)) << c.name;
    }
  }
  for (const auto& c : r.quantities.joints) {
    if (c.name == "neck") {
      EXPECT_EQ(c.novice_name, "neck");
    } else {
      EXPECT_NE(c.novice_name, c.expert_name);
    }
  }
}

TEST(Findings, BodySizeNormalisationIsStated) {
  const auto& e = test::demoExpert();
  const Segment m = test::segmentOf(e, "C-10");
  auto s = test::findingsSettings();
  s.features.normalise_size = true;
  const Findings r = compare(e, m, e, m, false, s);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_TRUE(r.size_normalised);
  EXPECT_NE(r.quantities.reference_scale, 1.0);
  bool said = false;
  for (const auto& n : r.notes) said = said || n.rfind("Body size normalised", 0) == 0;
  EXPECT_TRUE(said);
  // Positions are scaled: the bent hand moves further on a body scaled up.
  const auto novice = test::bentElbow(e, "L", m.start + 40, m.start + 100, 21.0);
  const Findings plain = compare(e, m, novice, m);
  const Findings scaled = compare(e, m, novice, m, false, s);
  const auto k = static_cast<Eigen::Index>(e.model.featureIndex(e.take.find("LFIN")));
  EXPECT_NEAR(scaled.quantities.distance(60, k),
              plain.quantities.distance(60, k) * r.quantities.reference_scale,
              1e-6 * plain.quantities.distance(60, k));
}

TEST(Findings, OptionsAndInputsAreChecked) {
  FindingsOptions o;
  o.threshold.angle_deg = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = {};
  o.corridor_margin.timing_ms = std::nan("");
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = {};
  o.min_duration_s = -1;
  EXPECT_THROW(validate(o), std::invalid_argument);
  EXPECT_NO_THROW(validate(FindingsOptions{}));

  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  const Segment m = test::segmentOf(e, "C-10");
  Alignment a = align(e, m, e, m, s);
  // Repeats aligned to another motion do not make a corridor for this one.
  const Alignment other = align(e, test::segmentOf(e, "C-11"), e, test::segmentOf(e, "C-11", 2), s);
  EXPECT_THROW(computeFindings(e, e, a, false, s, {other}), std::invalid_argument);
  a.path.push_back({m.length(), m.length()});
  EXPECT_THROW(computeFindings(e, e, a, false, s), std::invalid_argument);
  a.path.clear();
  EXPECT_THROW(computeFindings(e, e, a, false, s), std::invalid_argument);
}

TEST(Findings, DirectionWordsFollowTheJoint) {
  EXPECT_EQ(angleDirection("left elbow", -3), "more bent");
  EXPECT_EQ(angleDirection("right knee", 3), "straighter");
  EXPECT_EQ(angleDirection("left shoulder", -3), "lower");
  EXPECT_EQ(angleDirection("right shoulder", 3), "higher");
  EXPECT_EQ(angleDirection("left ankle", 3), "more pointed");
  EXPECT_EQ(angleDirection("left ankle", -3), "more flexed");
  EXPECT_EQ(formatPercent(34.6), "35 %");
  EXPECT_EQ(formatSeconds(41.2049), "41.20 s");
}

TEST(Findings, ARealPairGivesConsistentFindings) {
  // Performer C's C-10 against performer B's: a real novice/expert pair.
  const auto s = test::findingsSettings();
  const auto& e = test::demoExpert();
  const auto c =
      loadPreparedTake(test::demoFile("ll_qq_02_2.c3d"), test::demoFile("ll_qq_02_2.csv"), s);
  const Segment m = test::segmentOf(e, "C-10"), t = test::segmentOf(c, "C-10");
  const Findings r = compare(e, m, c, t);
  ASSERT_FALSE(r.findings.empty());
  for (const auto& f : r.findings) {
    EXPECT_GE(f.severity, 1.0) << f.text;
    EXPECT_LE(f.first_point, f.last_point);
    EXPECT_GE(f.reference_first, m.start);
    EXPECT_LE(f.reference_last, m.end);
    EXPECT_GE(f.target_first, t.start);
    EXPECT_LE(f.target_last, t.end);
    EXPECT_LE(f.start_percent, f.end_percent);
    EXPECT_FALSE(f.text.empty());
    if (f.quantity == Quantity::Tempo) continue;
    // Significant for at least the minimum duration on the expert's clock.
    EXPECT_GE(
        f.reference_last - f.reference_first + 1,
        static_cast<int64_t>(std::ceil(FindingsOptions{}.min_duration_s * e.take.rate_hz - 1e-9)))
        << f.text;
  }
}
