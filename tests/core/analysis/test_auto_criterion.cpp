// Criterion auto (analysis/AutoCriterion.h): the setting that identifies the
// expert's own repeats best, found by brute force with identify(); never a
// function of the target's labels; the fixed default without repeats; the
// same choice in compare() as in identify().
#include "analysis/AutoCriterion.h"
#include "analysis/Comparison.h"
#include "analysis/ComparisonFindings.h"
#include "analysis/Identification.h"
#include "analysis/MotionSearch.h"
#include "analysis/SettingNames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "AnalysisTestUtil.h"

using namespace md;
using namespace md::analysis;
using features::Criterion;
using Mirror = MatchSettings::Mirror;

namespace {

// Performer B's repeated figures (C-1, C-2, C-10, C-11, two clips each) and
// two single ones: small enough for a fast brute force.
PreparedTake expertTake() {
  PreparedTake t = test::demoTake("15");
  std::vector<Segment> keep;
  for (const auto& s : t.segments)
    if (s.label == "C-1" || s.label == "C-2" || s.label == "C-10" || s.label == "C-11" ||
        s.label == "C-3" || s.label == "C-12")
      keep.push_back(s);
  t.segments = keep;
  return t;
}

// Two repeated figures (C-1, C-10) and one single (C-3): the least that
// calibrates, for the tests that only compare auto with the fixed run of its
// choice (a fifth of expertTake's leave-one-out work; ASan runs them too).
PreparedTake twoFigureTake() {
  PreparedTake t = test::demoTake("15");
  std::vector<Segment> keep;
  for (const auto& s : t.segments)
    if (s.label == "C-1" || s.label == "C-10" || s.label == "C-3") keep.push_back(s);
  t.segments = keep;
  return t;
}

MatchSettings autoSettings() {
  MatchSettings s;
  s.criterion.criterion = Criterion::Auto;
  return s;
}

}  // namespace

TEST(AutoCriterion, ChoosesTheSettingThatFindsTheExpertsOwnRepeatsBest) {
  const std::vector<PreparedTake> refs = {expertTake()};
  const AutoChoice choice = chooseAuto(refs, autoSettings());
  ASSERT_TRUE(choice.calibrated);
  EXPECT_EQ(choice.repeats, 8);
  EXPECT_EQ(choice.figures, 4);
  // Brute force: identify() of the references against themselves for every
  // candidate; the best rate (then top-1) wins, ties keeping the fixed default.
  const features::CriterionOptions fixed;
  double bestRate = -1, bestTop1 = -1, defaultRate = -1;
  MatchSettings s;
  for (Mirror m : {MatchSettings{}.mirror, Mirror::Off})
    for (Criterion c : autoCriteria())
      for (int n : autoMarkerCounts()) {
        s.criterion.criterion = c;
        s.criterion.markers = n;
        s.mirror = m;
        const auto sc = identify(refs, refs, s).score;
        if (c == fixed.criterion && n == fixed.markers && m == MatchSettings{}.mirror)
          defaultRate = sc.rate;
        if (sc.rate > bestRate || (sc.rate == bestRate && sc.top1 > bestTop1)) {
          bestRate = sc.rate;
          bestTop1 = sc.top1;
        }
      }
  EXPECT_DOUBLE_EQ(choice.rate, bestRate);
  EXPECT_GE(choice.rate, defaultRate);
  MatchSettings chosen = test::settingsWith(choice.criterion, choice.markers);
  chosen.mirror = choice.mirror;
  EXPECT_DOUBLE_EQ(identify(refs, refs, chosen).score.rate, bestRate);
  // The reason names what was used and from what.
  EXPECT_NE(choice.reason.find(std::string(nameOf(choice.criterion)) +
                               " n=" + std::to_string(choice.markers)),
            std::string::npos)
      << choice.reason;
  EXPECT_NE(choice.reason.find("8 repeated reference motions of 4 figures"), std::string::npos)
      << choice.reason;
}

TEST(AutoCriterion, NeverReadsTheTargetsLabels) {
  const std::vector<PreparedTake> refs = {twoFigureTake()};
  PreparedTake target = test::demoTake("ll_qq_02_2");
  const IdentifyResult before = identify(refs, {target}, autoSettings());
  // Calibrated (not the fixed default's fallback), as the tests below on this take rely on.
  ASSERT_NE(before.choice.find("chosen from 4 repeated reference motions of 2 figures"),
            std::string::npos)
      << before.choice;
  // Shuffled target labels (and labels no reference has): the same choice and
  // the same costs; only the score may change.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2; ++trial) {
    std::vector<std::string> labels;
    for (const auto& s : target.segments) labels.push_back(s.label);
    std::shuffle(labels.begin(), labels.end(), rng);
    if (trial == 1)
      for (auto& l : labels) l = "X-" + l;
    for (size_t k = 0; k < labels.size(); ++k) target.segments[k].label = labels[k];
    const IdentifyResult after = identify(refs, {target}, autoSettings());
    EXPECT_EQ(after.choice, before.choice);
    EXPECT_EQ(after.criterion, before.criterion);
    EXPECT_EQ(after.markers, before.markers);
    ASSERT_EQ(after.ranking.size(), before.ranking.size());
    for (size_t r = 0; r < after.ranking.size(); ++r) {
      std::vector<double> a, b;
      for (const auto& t : after.ranking[r].targets) a.push_back(t.cost);
      for (const auto& t : before.ranking[r].targets) b.push_back(t.cost);
      EXPECT_EQ(a, b);
    }
  }
}

TEST(AutoCriterion, WithoutRepeatsTheFixedDefaultAndTheReasonSaysSo) {
  PreparedTake t = test::demoTake("ll_qq_02_2");  // every figure once
  const AutoChoice choice = chooseAuto({t}, autoSettings());
  const features::CriterionOptions fixed;
  EXPECT_FALSE(choice.calibrated);
  EXPECT_EQ(choice.criterion, fixed.criterion);
  EXPECT_EQ(choice.markers, fixed.markers);
  EXPECT_NE(choice.reason.find("no repeated figure"), std::string::npos) << choice.reason;
  EXPECT_EQ(withoutAuto(autoSettings()).criterion.criterion, fixed.criterion);
}

TEST(AutoCriterion, CompareUsesTheChoiceIdentifyMakes) {
  const PreparedTake expert = twoFigureTake();
  const PreparedTake& novice = test::demoTake("ll_qq_02_2");
  ComparisonRequest rq = requestFor(expert, novice, autoSettings(), expert.segments[0]);
  rq.cost_matrix_side = 0;
  const Comparison c = compare(rq);
  const AutoChoice choice = chooseAuto({expert}, autoSettings());
  EXPECT_EQ(c.choice, choice.reason);
  // The same ranking as a fixed comparison with the chosen setting.
  rq.settings = applyAuto(rq.settings, choice);
  const Comparison fixedRun = compare(rq);
  ASSERT_EQ(c.ranking.size(), fixedRun.ranking.size());
  for (size_t k = 0; k < c.ranking.size(); ++k)
    EXPECT_EQ(c.ranking[k].cost, fixedRun.ranking[k].cost);
}

TEST(AutoCriterion, FindingsAlignTheExpertsRepeatsWithTheChosenCriterion) {
  // The corridor's repeats are aligned as the pair was: with auto, the findings
  // equal those of a fixed run with the chosen setting.
  const PreparedTake expert = twoFigureTake();
  const PreparedTake& novice = test::demoTake("ll_qq_02_2");
  ComparisonRequest rq = requestFor(expert, novice, autoSettings(), expert.segments[0]);
  rq.cost_matrix_side = 0;
  const Comparison c = compare(rq);
  const MatchSettings chosen = applyAuto(autoSettings(), chooseAuto({expert}, autoSettings()));
  ASSERT_NE(chosen.criterion.criterion, Criterion::Auto);
  EXPECT_EQ(c.criterion.criterion, chosen.criterion.criterion);
  EXPECT_EQ(c.criterion.markers, chosen.criterion.markers);
  rq.settings = chosen;
  const Comparison fixedRun = compare(rq);
  ASSERT_EQ(c.mirrored, fixedRun.mirrored);
  const PreparedTake compared = c.mirrored ? mirroredCopy(novice) : novice;
  const Findings a = comparisonFindings(expert, compared, c, autoSettings(), expert.segments);
  const Findings b = comparisonFindings(expert, compared, fixedRun, chosen, expert.segments);
  ASSERT_EQ(a.corridor.has_value(), b.corridor.has_value());
  if (a.corridor) {
    EXPECT_EQ(a.corridor->performances, b.corridor->performances);
  }
  ASSERT_EQ(a.findings.size(), b.findings.size());
  for (size_t k = 0; k < a.findings.size(); ++k) {
    EXPECT_EQ(a.findings[k].text, b.findings[k].text);
    EXPECT_EQ(a.findings[k].severity, b.findings[k].severity);
  }
}

TEST(AutoCriterion, SearchingAMotionLearnsFromTheReferenceTakeAsCompareDoes) {
  const PreparedTake expert = twoFigureTake();
  const PreparedTake& novice = test::demoTake("ll_qq_02_2");
  SearchOptions o;
  o.k = 1;
  const auto found = searchMotion(expert, expert.segments[0], novice, autoSettings(), o);
  const auto fixedRun =
      searchMotion(expert, expert.segments[0], novice,
                   applyAuto(autoSettings(), chooseAuto({expert}, autoSettings())), o);
  ASSERT_EQ(found.size(), 1u);
  ASSERT_EQ(fixedRun.size(), 1u);
  EXPECT_EQ(found[0].span, fixedRun[0].span);
  EXPECT_EQ(found[0].search_cost, fixedRun[0].search_cost);
}

TEST(AutoCriterion, IsAWordOfTheCriterionVocabularyButNotASweepCriterion) {
  EXPECT_EQ(parseWord<Criterion>("auto", "--criterion"), Criterion::Auto);
  EXPECT_FALSE(meaningOf(Criterion::Auto).empty());
  const std::vector<PreparedTake> refs = {expertTake()};
  EXPECT_THROW(sweep(refs, refs, MatchSettings{}, {Criterion::Auto}, 4), std::invalid_argument);
}
