// Finding the body of any take (body/FindBody.h): each naming convention
// resolves to its set, a take without a pelvis gets a body frame made from
// itself, non-body markers stay out, and takes with different sets keep only
// the landmarks they share (body/CommonLandmarks.h).
#include "Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/CommonLandmarks.h"
#include "body/FindBody.h"
#include "body/MarkerSet.h"
#include "body/WaistFrame.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace md::body;

namespace {

const std::vector<MarkerSet>& sets() { return md::test::shippedSets(); }
using md::test::takeWithLabels;

// pattern with {S} and {W}: each word for both sides, e.g. "{S}_{W}"; `sides`
// the way the convention writes them.
std::vector<std::string> sided(const std::string& pattern, const std::vector<std::string>& words,
                               std::vector<const char*> sides = {"L", "R"}) {
  std::vector<std::string> out;
  for (const char* s : sides)
    for (const auto& w : words) {
      std::string p = pattern;
      p.replace(p.find("{S}"), 3, s);
      p.replace(p.find("{W}"), 3, w);
      out.push_back(p);
    }
  return out;
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string setOf(const Recognition& r) { return r.set_index < 0 ? "" : sets()[r.set_index].name; }

// The take labels of the waist frame's points, as the frame string lists them.
std::vector<std::string> waistLabels(const md::Take& t, const BodyModel& m) {
  std::vector<std::string> out;
  for (int k : m.waist.markers()) out.push_back(t.names[static_cast<size_t>(k)]);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(BodyFindBody, EachNamingConventionResolvesToItsSet) {
  struct Case {
    const char* convention;
    std::vector<std::string> labels;
    const char* set;
    WaistKind kind;
    std::vector<std::string> waist;  // sorted clean names
  };
  const std::vector<Case> cases = {
      {"Vicon Nexus, subject prefix, shoulder model",
       std::vector<std::string>{"Nexus:LASI", "Nexus:RASI", "Nexus:LPSI", "Nexus:RPSI",
                                "Nexus:LSHO", "Nexus:RSHO", "Nexus:LELB", "Nexus:RELB", "Nexus:C7",
                                "Nexus:CLAV", "Nexus:LKNE", "Nexus:RKNE", "Nexus:LANK",
                                "Nexus:RANK"},
       "plugingait",
       WaistKind::Four,
       {"LASI", "LPSI", "RASI", "RPSI"}},
      {"Plug-in Gait with VSAC",
       std::vector<std::string>{"RASI", "LASI", "VSAC"} +
           sided("{S}{W}", {"THI", "KNE", "TIB", "ANK", "HEE", "TOE"}),
       "plugingait",
       WaistKind::Sacral,
       {"LASI", "RASI", "VSAC"}},
      {"Qualisys / ISB",
       sided("{S}_{W}", {"IAS", "IPS", "FLE", "FME", "FAL", "TAM", "FCC", "FM2"}),
       "isb",
       WaistKind::Four,
       {"L_IAS", "L_IPS", "R_IAS", "R_IPS"}},
      {"BTS / Davis",
       std::vector<std::string>{"sacrum", "c7"} +
           sided("{S} {W}", {"asis", "should", "thigh", "knee 1", "mall", "met"}, {"l", "r"}),
       "davis",
       WaistKind::Sacral,
       {"l asis", "r asis", "sacrum"}},
      {"Helen Hayes, Cortex dotted",
       std::vector<std::string>{"V.Sacral"} +
           sided("{S}.{W}", {"ASIS", "Thigh", "Knee", "Tibia", "Ankle", "Heel", "Toe"}),
       "helenhayes",
       WaistKind::Sacral,
       {"L.ASIS", "R.ASIS", "V.Sacral"}},
      {"OptiTrack Motive with a skeleton prefix",
       std::vector<std::string>{"Skel:WaistLFront", "Skel:WaistRFront", "Skel:WaistLBack",
                                "Skel:WaistRBack", "Skel:LKneeOut", "Skel:RKneeOut",
                                "Skel:LAnkleOut", "Skel:RAnkleOut", "Skel:HeadTop"},
       "motive",
       WaistKind::Four,
       {"WaistLBack", "WaistLFront", "WaistRBack", "WaistRFront"}},
      {"Mixamo",
       std::vector<std::string>{"mixamorig:Hips", "mixamorig:Spine", "mixamorig:LeftUpLeg",
                                "mixamorig:RightUpLeg", "mixamorig:LeftLeg", "mixamorig:RightLeg",
                                "mixamorig:LeftArm", "mixamorig:LeftForeArm"},
       "bvh",
       WaistKind::Hips,
       {"Hips", "LeftUpLeg", "RightUpLeg", "Spine"}},
      {"Bandai / humanoid",
       std::vector<std::string>{"Hips", "Spine", "Chest"} +
           sided("{W}_{S}", {"UpperLeg", "LowerLeg", "Foot", "UpperArm", "LowerArm", "Hand"}),
       "humanoid",
       WaistKind::Hips,
       {"Hips", "Spine", "UpperLeg_L", "UpperLeg_R"}},
      {"3ds Max Biped",
       std::vector<std::string>{"Bip01 Pelvis", "Bip01 Spine", "Bip01 L Thigh", "Bip01 R Thigh",
                                "Bip01 L Calf", "Bip01 R Calf", "Bip01 L Foot", "Bip01 R Foot"},
       "bvh",
       WaistKind::Hips,
       {"Bip01 L Thigh", "Bip01 Pelvis", "Bip01 R Thigh", "Bip01 Spine"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.convention);
    const md::Take t = takeWithLabels(c.labels);
    const Recognition r = findBody(sets(), t);
    EXPECT_EQ(r.fit, Recognition::Fit::Set);
    EXPECT_EQ(setOf(r), c.set);
    EXPECT_EQ(r.model.waist.kind, c.kind);
    EXPECT_EQ(waistLabels(t, r.model), c.waist);
    EXPECT_FALSE(r.model.frame.empty());
    EXPECT_GE(firstValidWaistFrame(t, r.model, 0, t.frameCount() - 1), 0);
  }
}

TEST(BodyFindBody, AnUpperBodyTakeUsesItsSetInAFrameMadeFromTheTake) {
  const md::Take t =
      takeWithLabels(std::vector<std::string>{"C7", "CLAV", "T10", "STRN"} +
                     sided("{S}{W}", {"SHO", "UPA", "ELB", "FRM", "WRA", "WRB", "FIN"}));
  const Recognition r = findBody(sets(), t);
  EXPECT_EQ(r.fit, Recognition::Fit::PartialSet);
  EXPECT_EQ(setOf(r), "plugingait");
  EXPECT_TRUE(r.model.takeFrame());
  EXPECT_EQ(r.model.markers.size(), t.names.size());
  EXPECT_NE(r.model.frame.find("made from the take"), std::string::npos) << r.model.frame;
  // Angles that need no pelvis are offered; the shoulders (against the pelvis) are not.
  std::vector<std::string> joints;
  for (const auto& j : r.model.joints) joints.push_back(j.name);
  for (const char* j : {"left elbow", "right elbow", "left wrist", "right wrist"})
    EXPECT_NE(std::find(joints.begin(), joints.end(), j), joints.end()) << j;
  EXPECT_EQ(std::find(joints.begin(), joints.end(), "left shoulder"), joints.end());
  EXPECT_EQ(r.model.lr_pairs.size(), 7u);
  EXPECT_GE(firstValidWaistFrame(t, r.model, 0, t.frameCount() - 1), 0);
}

TEST(BodyFindBody, UnknownLabelsAreComparedInAFrameMadeFromTheTake) {
  std::vector<std::string> labels;
  for (int k = 1; k <= 9; ++k) labels.push_back("NewMarker" + std::to_string(k));
  const md::Take t = takeWithLabels(labels);
  const Recognition r = findBody(sets(), t);
  EXPECT_EQ(r.fit, Recognition::Fit::TakeOnly);
  EXPECT_EQ(r.set_index, -1);
  EXPECT_EQ(r.model.markers.size(), 9u);
  EXPECT_EQ(r.model.landmarks[3], "NewMarker4");
  EXPECT_TRUE(r.model.takeFrame());
  EXPECT_TRUE(r.model.links.empty());
  EXPECT_GE(firstValidWaistFrame(t, r.model, 0, t.frameCount() - 1), 0);
}

TEST(BodyFindBody, NonBodyMarkersStayOutOfTheBody) {
  // A recognised set keeps model outputs and props out ...
  md::Take t =
      takeWithLabels(std::vector<std::string>{"RASI", "LASI", "SACR", "Club", "LHipAngles"} +
                     sided("{S}{W}", {"KNE", "ANK"}));
  Recognition r = findBody(sets(), t);
  EXPECT_EQ(setOf(r), "plugingait");
  EXPECT_EQ(r.model.featureIndex(3), -1);
  EXPECT_EQ(r.model.featureIndex(4), -1);
  // ... and so does a body made from the take: non-body names, markers fixed
  // in the lab (a force-plate corner) and markers never tracked.
  t = takeWithLabels({"M1", "M2", "M3", "M4", "Club", "LKneeMoment", "Corner", "Lost"});
  for (int f = 0; f < t.frameCount(); ++f) t.positions.row(f).segment<3>(3 * 6) << 5, 5, 0;
  t.valid.col(7).setConstant(false);
  r = findBody(sets(), t);
  EXPECT_EQ(r.fit, Recognition::Fit::TakeOnly);
  EXPECT_EQ(r.model.markers, (std::vector<int>{0, 1, 2, 3}));
  // A take of one fixed object is still a take: its markers are all it has.
  md::Take still = takeWithLabels({"A", "B", "C"});
  for (int f = 0; f < still.frameCount(); ++f) still.positions.row(f) = still.positions.row(0);
  EXPECT_EQ(findBody(sets(), still).model.markers.size(), 3u);
  // Nothing to compare at all: refused, naming the take.
  md::Take none = takeWithLabels({"A", "B"});
  none.valid.setConstant(false);
  try {
    findBody(sets(), none);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'named': none of its 2 markers is ever tracked"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(findBody(sets(), takeWithLabels({})), std::runtime_error);
}

TEST(BodyFindBody, ASecondSubjectIsNotPartOfTheBody) {
  std::vector<std::string> labels;
  for (const char* s : {"A:", "B:"})
    for (const char* m : {"RASI", "LASI", "SACR", "LKNE", "RKNE"})
      labels.push_back(std::string(s) + m);
  const md::Take t = takeWithLabels(labels);
  const Recognition r = findBody(sets(), t);
  EXPECT_EQ(setOf(r), "plugingait");
  EXPECT_EQ(r.model.markers, (std::vector<int>{1, 0, 2, 3, 4}));
}

TEST(BodyCommonLandmarks, DifferentSetsKeepWhatBothHaveAndSayWhy) {
  // Plug-in Gait (with PSIS) against ISB names of the same landmarks, the ISB
  // take missing its right ankle.
  const md::Take pig = takeWithLabels(std::vector<std::string>{"C7", "CLAV"} +
                                      sided("{S}{W}", {"ASI", "PSI", "SHO", "ELB", "KNE", "ANK"}));
  std::vector<std::string> isbLabels = std::vector<std::string>{"CV7", "SJN"} +
                                       sided("{S}_{W}", {"IAS", "IPS", "SAE", "HLE", "FLE", "FAL"});
  isbLabels.erase(std::find(isbLabels.begin(), isbLabels.end(), "R_FAL"));
  const md::Take isb = takeWithLabels(isbLabels);
  BodyModel a = findBody(sets(), pig).model, b = findBody(sets(), isb).model;
  ASSERT_EQ(a.set_name, "plugingait");
  ASSERT_EQ(b.set_name, "isb");
  const auto left = keepCommonLandmarks({&a, &b}, {"pig.c3d", "isb.c3d"});
  EXPECT_EQ(a.landmarks.size(), 13u);
  EXPECT_EQ(a.landmarks.size(), b.landmarks.size());
  for (const auto& l : a.landmarks)
    EXPECT_NE(std::find(b.landmarks.begin(), b.landmarks.end(), l), b.landmarks.end()) << l;
  ASSERT_FALSE(left.empty());
  EXPECT_EQ(left[0].take, 0u);
  EXPECT_EQ(left[0].name, "RANK");
  EXPECT_EQ(left[0].why, "not in isb.c3d");
  // The same knee on both sides, defined alike (pelvis side, lateral knee,
  // lateral ankle): kept for the left, left out for the right (no ankle).
  auto joint = [](const BodyModel& m, const std::string& n) {
    return std::any_of(m.joints.begin(), m.joints.end(),
                       [&](const Joint& j) { return j.name == n; });
  };
  EXPECT_TRUE(joint(a, "left knee") && joint(b, "left knee"));
  EXPECT_FALSE(joint(a, "right knee"));
  const auto lines = describeLeftOut(left, {"pig.c3d", "isb.c3d"});
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "pig.c3d: 1 marker left out (not in isb.c3d): RANK");
}

TEST(BodyCommonLandmarks, AJointDefinedFromOtherLandmarksIsNotPaired) {
  // Same set, one take with PSIS, the other with a sacrum: the knee angles use
  // different pelvis points, so they are not compared.
  const md::Take four = takeWithLabels(sided("{S}{W}", {"ASI", "PSI", "KNE", "ANK"}));
  const md::Take sacral =
      takeWithLabels(std::vector<std::string>{"SACR"} + sided("{S}{W}", {"ASI", "KNE", "ANK"}));
  BodyModel a = findBody(sets(), four).model, b = findBody(sets(), sacral).model;
  const auto left = keepCommonLandmarks({&a, &b}, {"four", "sacral"});
  EXPECT_TRUE(a.joints.empty() ||
              std::none_of(a.joints.begin(), a.joints.end(),
                           [](const Joint& j) { return j.name == "left knee"; }));
  bool said = false;
  for (const auto& l : left)
    if (l.joint && l.name == "left knee" && l.take == 0)
      said = l.why.find("defined from other landmarks in sacral") != std::string::npos;
  EXPECT_TRUE(said);
  // The ankles (knee, ankle, toe) are not defined in either; the markers the
  // two share all stay.
  EXPECT_EQ(a.landmarks.size(), 6u);
  // Said once per take, not once per joint: one line naming every joint left
  // out for that reason, with one joint's two definitions as the example.
  size_t differing = 0;
  for (const auto& l : left)
    if (l.joint && l.take == 0 && l.why.find("defined from other") != std::string::npos)
      ++differing;
  ASSERT_GE(differing, 2u);
  const auto lines = describeLeftOut(left, {"four", "sacral"});
  std::vector<std::string> about;
  for (const auto& l : lines)
    if (l.rfind("four: ", 0) == 0 && l.find("joint") != std::string::npos) about.push_back(l);
  ASSERT_EQ(about.size(), 1u) << (lines.empty() ? "" : lines[0]);
  EXPECT_EQ(about[0].rfind("four: " + std::to_string(differing) +
                               " joints left out (defined from other landmarks in sacral): ",
                           0),
            0u)
      << about[0];
  EXPECT_NE(about[0].find("left knee"), std::string::npos) << about[0];
  EXPECT_NE(about[0].find("(e.g. the "), std::string::npos) << about[0];
  EXPECT_NE(about[0].find(" in sacral and "), std::string::npos) << about[0];
  EXPECT_NE(about[0].find("SACR"), std::string::npos) << about[0];
}

TEST(BodyCommonLandmarks, TakesWithTheSameMarkersAreLeftAlone) {
  const md::Take t = md::test::syntheticDance({.frames = 4});
  BodyModel a = findBody(sets(), t).model, b = a;
  const BodyModel before = a;
  EXPECT_TRUE(keepCommonLandmarks({&a, &b}, {"a", "b"}).empty());
  EXPECT_EQ(a.markers, before.markers);
  EXPECT_EQ(a.joints.size(), before.joints.size());
}
