// Label readings (body/Label.h) and the matching of set markers to take
// columns (body/LabelMatch.h): every spelling a lab writes reads as the same
// side and words, and different landmarks never read alike.
#include "Synthetic.h"
#include "body/Label.h"
#include "body/LabelMatch.h"
#include "body/MarkerSet.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace md::body;

namespace {

// True when some reading of `label` is (side, core) at rank <= max_rank.
bool reads(const std::string& label, Side side, const std::string& core, int max_rank = 2) {
  for (const auto& r : labelReadings(label))
    if (r.side == side && r.core == core && r.rank <= max_rank) return true;
  return false;
}

using md::test::takeWithLabels;

}  // namespace

TEST(BodyLabel, SplitsWordsAtSeparatorsAndCaseChanges) {
  EXPECT_EQ(labelWords("Nexus:L.ASIS"), (std::vector<std::string>{"l", "asis"}));
  EXPECT_EQ(labelWords("WaistLFront"), (std::vector<std::string>{"waist", "l", "front"}));
  EXPECT_EQ(labelWords("lThigh"), (std::vector<std::string>{"l", "thigh"}));
  EXPECT_EQ(labelWords("UpperLeg_L"), (std::vector<std::string>{"upper", "leg", "l"}));
  EXPECT_EQ(labelWords("pT12SpinalProcess"),
            (std::vector<std::string>{"p", "t12", "spinal", "process"}));
  EXPECT_EQ(labelWords("ASISl"), (std::vector<std::string>{"asisl"}));
  EXPECT_EQ(labelWords("r knee 1"), (std::vector<std::string>{"r", "knee", "1"}));
  EXPECT_TRUE(labelWords(" :: ").empty());
  EXPECT_TRUE(labelReadings("").empty());
}

TEST(BodyLabel, EverySpellingOfOneSideReadsAlike) {
  // Prefix, suffix, words, dots, underscores, case, a subject prefix, a
  // trailing small side letter: all the left ASIS.
  for (const char* l : {"L.ASIS", "L_ASIS", "l asis", "Left ASIS", "LeftASIS", "ASIS_L", "ASIS.L",
                        "asis left", "ASISl", "Subject1:L_ASIS", "LT_ASIS", "LASIS", "lasis"})
    EXPECT_TRUE(reads(l, Side::Left, "asis")) << l;
  for (const char* l : {"R.ASIS", "ASIS_R", "Right_ASIS", "ASISr", "r asis", "RASIS"})
    EXPECT_TRUE(reads(l, Side::Right, "asis")) << l;
  EXPECT_TRUE(reads("WaistLFront", Side::Left, "waistfront", 1));
  EXPECT_TRUE(reads("UpperLeg_L", Side::Left, "upperleg", 0));
  EXPECT_TRUE(reads("LeftUpperLeg", Side::Left, "upperleg", 0));
  EXPECT_TRUE(reads("Hand_L_end", Side::Left, "handend", 1));
  // Prefix words: a glued small letter, a numbered skeleton.
  EXPECT_TRUE(reads("pRightASI", Side::Right, "asi"));
  EXPECT_TRUE(reads("pSacrum", Side::None, "sacrum"));
  EXPECT_TRUE(reads("Bip01 L Thigh", Side::Left, "thigh"));
  EXPECT_TRUE(reads("Skeleton1_WaistLFront", Side::Left, "waistfront", 3));
}

TEST(BodyLabel, GluedLettersAreOnlyOneReading) {
  // "LASI" may be left "asi" or the word "lasi": both readings, neither at rank 0.
  EXPECT_TRUE(reads("LASI", Side::Left, "asi", 1));
  EXPECT_TRUE(reads("LASI", Side::None, "lasi", 1));
  EXPECT_FALSE(reads("LASI", Side::Left, "asi", 0));
  // A word ending in l is not a side: "Heel" is no left "hee", "Femoral" no left "femora".
  EXPECT_FALSE(reads("Heel", Side::Left, "hee"));
  EXPECT_FALSE(reads("Femoral", Side::Left, "femora"));
  // Sides for the frame's sign: only where the label's convention makes them plain.
  EXPECT_EQ(labelSide("LASI"), Side::Left);
  EXPECT_EQ(labelSide("r_acromion"), Side::Right);
  EXPECT_EQ(labelSide("Hand_L"), Side::Left);
  EXPECT_EQ(labelSide("Root"), Side::None);
  EXPECT_EQ(labelSide("lower"), Side::None);
  EXPECT_EQ(labelSide("C7"), Side::None);
  EXPECT_STREQ(sideName(Side::Right), "right");
}

TEST(BodyLabelMatch, ExactNamesFirstThenReadingsAndSynonyms) {
  const MarkerSet s = parseMarkerSet(R"({"name": "t", "markers": {
      "LASI": {"display": "left ASIS", "synonyms": ["L.IAS"]},
      "RASI": {"display": "right ASIS", "synonyms": ["R.IAS"]},
      "SACR": {"display": "sacrum", "synonyms": ["VSAC"]},
      "LKNE": "left knee", "Spine|Chest": "spine"},
    "waist": {"right_front": "RASI", "left_front": "LASI", "sacral": "SACR"}})",
                                     "t.json");
  const md::Take t =
      takeWithLabels({"X:R_IAS", "X:l ias", "X:V.SAC", "X:KNE_L", "X:Chest", "X:LKNE2"});
  const LabelMatch m = matchLabels(s, t, allColumns(t));
  EXPECT_EQ(m.column, (std::vector<int>{1, 0, 2, 3, 4}));
  EXPECT_EQ(m.exact, (std::vector<bool>{false, false, false, false, true}));
  EXPECT_EQ(m.matched, 5);
  EXPECT_EQ(m.exact_count, 1);
  // The bound name resolves the set's expressions; LKNE2 stays out (another landmark).
  EXPECT_EQ(m.names.at("LASI"), 1);
  EXPECT_EQ(m.names.at("Chest"), 4);
  EXPECT_EQ(m.names.count("Spine"), 0u);
}

TEST(BodyLabelMatch, OneColumnIsNeverTwoLandmarks) {
  // Both set markers read "left shoulder" through a synonym: the column goes to
  // one of them only.
  const MarkerSet s = parseMarkerSet(R"({"name": "t", "markers": {
      "LSHO": {"display": "a", "synonyms": ["L.Shoulder"]},
      "LCLAV": {"display": "b", "synonyms": ["Shoulder_L"]},
      "A": "a", "B": "b", "C": "c"},
    "waist": {"right_front": "A", "left_front": "B", "sacral": "C"}})",
                                     "t.json");
  const md::Take t = takeWithLabels({"Left Shoulder"});
  const LabelMatch m = matchLabels(s, t, allColumns(t));
  EXPECT_EQ(m.matched, 1);
  EXPECT_EQ(m.column[0], 0);
  EXPECT_EQ(m.column[1], -1);
}

TEST(BodyLabelMatch, SubjectsAreGroupedByPrefix) {
  const md::Take t =
      takeWithLabels({"Human1:PELV", "Human1:HEAD", "Human2:PELV", "TOOL", "Human2:HEAD"});
  const auto g = subjectGroups(t);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(g[1], (std::vector<int>{2, 4}));
  EXPECT_EQ(g[2], (std::vector<int>{3}));
  EXPECT_EQ(subjectGroups(takeWithLabels({"A", "B"})).size(), 1u);
}
