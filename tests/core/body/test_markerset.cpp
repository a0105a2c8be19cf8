#include "Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/MarkerSet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

using namespace md::body;

namespace {

std::filesystem::path setsDir() { return md::test::sourceDir() / "resources" / "markersets"; }

const std::vector<MarkerSet>& sets() {
  static const std::vector<MarkerSet> s = loadMarkerSets(setsDir());
  return s;
}

const MarkerSet& setNamed(const std::string& n) {
  for (const auto& s : sets())
    if (s.name == n) return s;
  throw std::runtime_error("no set " + n);
}

md::Take takeWithNames(const std::vector<std::string>& names, int frames = 3) {
  md::Take t;
  t.name = "named";
  t.rate_hz = 100;
  t.names = names;
  t.labels = names;
  t.resize(frames, static_cast<int>(names.size()));
  // A plausible pelvis so the waist frame can be built: marker k at a distinct point.
  for (int f = 0; f < frames; ++f)
    for (size_t k = 0; k < names.size(); ++k) {
      t.positions.row(f).segment<3>(3 * static_cast<Eigen::Index>(k)) =
          Eigen::RowVector3d(37.0 * k + f, 11.0 * (k % 5), 7.0 * (k % 3) + 900);
      t.valid(f, static_cast<Eigen::Index>(k)) = true;
    }
  return t;
}

std::string messageOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(BodyMarkerSet, LoadsTheShippedDefinitions) {
  ASSERT_EQ(sets().size(), 10u);
  std::vector<std::string> names;
  for (const auto& s : sets()) names.push_back(s.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"art", "bvh", "dance41", "davis", "helenhayes", "humanoid",
                                      "isb", "motive", "opensim", "plugingait"}));
  const MarkerSet& d = setNamed("dance41");
  EXPECT_EQ(d.markers.size(), 41u);
  EXPECT_EQ(d.angles.size(), 13u);
  EXPECT_EQ(d.waist.size(), 1u);
  EXPECT_EQ(d.waist[0].kind, WaistKind::Four);
  EXPECT_EQ(d.markers[11].display, "left elbow");
  EXPECT_GT(d.standard_size_mm, 0);
  EXPECT_EQ(setNamed("plugingait").waist.size(), 2u);
  EXPECT_EQ(setNamed("plugingait").waist[1].kind, WaistKind::Sacral);
  EXPECT_EQ(setNamed("bvh").waist[0].kind, WaistKind::Hips);
  for (const auto& s : sets()) {
    EXPECT_FALSE(s.links.empty()) << s.name;
    EXPECT_FALSE(s.lr_pairs.empty()) << s.name;
    EXPECT_FALSE(s.head.empty()) << s.name;
    EXPECT_FALSE(s.feet.empty()) << s.name;
    const std::map<std::string, size_t> angles = {
        {"opensim", 11}, {"dance41", 13}, {"plugingait", 13}, {"bvh", 13},      {"helenhayes", 11},
        {"davis", 6},    {"isb", 12},     {"motive", 13},     {"humanoid", 11}, {"art", 9}};
    EXPECT_EQ(s.angles.size(), angles.at(s.name)) << s.name;
    for (const auto& g : s.rigid_groups) EXPECT_GE(g.size(), 3u) << s.name;
  }
}

TEST(BodyMarkerSet, SyntaxErrorNamesFileLineAndColumn) {
  try {
    parseMarkerSet("{\n  \"name\": \"x\",\n  \"markers\": {\"A\": }\n}", "broken.json");
    FAIL() << "no error";
  } catch (const MarkerSetError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_GT(e.column(), 0);
    EXPECT_EQ(e.file(), "broken.json");
    EXPECT_NE(std::string(e.what()).find("broken.json: line 3, column"), std::string::npos)
        << e.what();
  }
}

TEST(BodyMarkerSet, ContentErrorsNameTheProblem) {
  const std::string head = R"({"name": "t", "markers": {"A": "a", "B": "b", "C": "c", "D": "d"},
    "waist": {"right_front": "A", "left_front": "B", "right_back": "C", "left_back": "D"})";
  auto parse = [&](const std::string& tail) { parseMarkerSet(head + tail + "}", "t.json"); };
  EXPECT_NO_THROW(parse(R"J(, "angles": {"elbow": ["A", "B", "mid(C,D)"]})J"));
  std::string m = messageOf([&] { parse(R"J(, "angles": {"elbow": ["A", "B", "mid(C,X)"]})J"); });
  EXPECT_NE(m.find("t.json: angles.elbow[2]: unknown marker 'X'"), std::string::npos) << m;
  m = messageOf([&] { parse(R"(, "angles": {"elbow": ["A", "B"]})"); });
  EXPECT_NE(m.find("expected 3 points, got 2"), std::string::npos) << m;
  m = messageOf([&] { parse(R"J(, "links": [["A", "mid(B,C)"]])J"); });
  EXPECT_NE(m.find("must be a marker name"), std::string::npos) << m;
  m = messageOf([&] { parse(R"(, "rigid_groups": [["A", "B"]])"); });
  EXPECT_NE(m.find("rigid_groups[0]: expected at least 3 points"), std::string::npos) << m;
  m = messageOf([&] { parseMarkerSet(R"({"name": "t", "markers": {"A": "a"}})", "t.json"); });
  EXPECT_NE(m.find("missing key 'waist'"), std::string::npos) << m;
  m = messageOf([&] { parse(R"(, "angles": {"e": ["A", "mid(B", "C"]})"); });
  EXPECT_NE(m.find("unbalanced"), std::string::npos) << m;
  m = messageOf([] { loadMarkerSets("/nonexistent/markersets"); });
  EXPECT_NE(m.find("/nonexistent/markersets: marker-set directory not found"), std::string::npos);
  m = messageOf([] { loadMarkerSet("/nonexistent/x.json"); });
  EXPECT_NE(m.find("/nonexistent/x.json: cannot open the file"), std::string::npos);
}

TEST(BodyMarkerSet, LoaderReportsTheBadFileOfADirectory) {
  auto dir = md::test::tempDir("markersets");
  std::ofstream(dir / "a.json") << R"({"name": "a", "markers": {"A": "a"}, "waist": 3})";
  const std::string m = messageOf([&] { loadMarkerSets(dir); });
  EXPECT_NE(m.find((dir / "a.json").string()), std::string::npos) << m;
  EXPECT_NE(m.find("waist: expected an object"), std::string::npos) << m;
}

TEST(BodyPointExpr, ParsesAndResolvesVirtualPointsAndAlternatives) {
  md::Take t = takeWithNames({"A", "B", "C"});
  BodyPoint p = resolve(parsePointExpr("mid(A, X|C)"), t);
  ASSERT_EQ(p.terms.size(), 2u);
  Eigen::Vector3d expect = 0.5 * (t.positions.row(1).segment<3>(0).transpose() +
                                  t.positions.row(1).segment<3>(6).transpose());
  EXPECT_TRUE(p.at(t.positions, 1).isApprox(expect));
  EXPECT_TRUE(resolve(parsePointExpr("X|Y"), t).empty());
  EXPECT_TRUE(resolve(parsePointExpr("mid(A,X)"), t).empty());
  EXPECT_EQ(resolve(parsePointExpr("X|B"), t).terms.at(0).first, 1);
  // Nested: mid(A, mid(B, C)) weights 1/2, 1/4, 1/4.
  BodyPoint q = resolve(parsePointExpr("mid(A,mid(B,C))"), t);
  ASSERT_EQ(q.terms.size(), 3u);
  EXPECT_DOUBLE_EQ(q.terms[2].second, 0.25);
  EXPECT_THROW(parsePointExpr("mid(A,B"), std::invalid_argument);
  EXPECT_THROW(parsePointExpr("A,B"), std::invalid_argument);
}

TEST(BodyRecognition, ChoosesDance41ForTheDanceMarkers) {
  md::Take t = md::test::syntheticDance({.frames = 4});
  Recognition r = recognise(sets(), t);
  EXPECT_EQ(sets()[r.set_index].name, "dance41");
  EXPECT_EQ(r.matched, 41);
  EXPECT_EQ(r.model.markers.size(), 41u);
  EXPECT_EQ(r.model.joints.size(), 13u);
  EXPECT_TRUE(r.model.missing.empty());
  EXPECT_EQ(r.model.lr_pairs.size(), 18u);
  EXPECT_EQ(r.model.waist.kind, WaistKind::Four);
  EXPECT_EQ(r.model.waist.right_back.terms.at(0).first, t.find("RBWT"));
}

TEST(BodyRecognition, PlugInGaitWithPsisOrSacrum) {
  std::vector<std::string> pig = {"LFHD", "RFHD", "C7",   "LSHO", "RSHO", "LELB", "RELB",
                                  "LASI", "RASI", "LKNE", "RKNE", "LANK", "RANK", "LHipAngles"};
  auto withPsis = pig;
  withPsis.insert(withPsis.end(), {"LPSI", "RPSI"});
  Recognition r = recognise(sets(), takeWithNames(withPsis));
  EXPECT_EQ(sets()[r.set_index].name, "plugingait");
  EXPECT_EQ(r.model.waist.kind, WaistKind::Four);
  // Model outputs stored as points are not markers of the set.
  EXPECT_EQ(r.model.featureIndex(13), -1);
  auto withSacr = pig;
  withSacr.push_back("SACR");
  r = recognise(sets(), takeWithNames(withSacr));
  EXPECT_EQ(sets()[r.set_index].name, "plugingait");
  EXPECT_EQ(r.model.waist.kind, WaistKind::Sacral);
  EXPECT_EQ(r.model.waist.right_back.terms, r.model.waist.left_back.terms);
}

TEST(BodyRecognition, OpenSimSacralAndBvhSkeletons) {
  Recognition r = recognise(sets(), takeWithNames({"R.ASIS", "L.ASIS", "V.Sacral", "R.Elbow",
                                                   "L.Elbow", "R.Heel", "L.Heel", "Top.Head"}));
  EXPECT_EQ(sets()[r.set_index].name, "opensim");
  EXPECT_EQ(r.model.waist.kind, WaistKind::Sacral);

  r = recognise(
      sets(), takeWithNames({"Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg",
                             "RightLeg", "RightFoot", "LowerBack", "Spine", "Neck", "Head",
                             "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand"}));
  EXPECT_EQ(sets()[r.set_index].name, "bvh");
  EXPECT_EQ(r.model.waist.kind, WaistKind::Hips);
  // "LeftShoulder" is the clavicle of this skeleton: the shoulder is LeftArm.
  const md::Take mb = takeWithNames({"Hips", "LeftUpLeg", "RightUpLeg", "Spine", "LeftShoulder",
                                     "LeftArm", "LeftForeArm", "LeftHand"});
  r = recognise(sets(), mb);
  bool found = false;
  for (const auto& j : r.model.joints)
    if (j.name == "left elbow") {
      found = true;
      EXPECT_EQ(j.a.terms.at(0).first, mb.find("LeftArm"));
    }
  EXPECT_TRUE(found);

  r = recognise(sets(), takeWithNames({"hip", "abdomen", "chest", "neck", "head", "lThigh", "lShin",
                                       "lFoot", "rThigh", "rShin", "rFoot"}));
  EXPECT_EQ(sets()[r.set_index].name, "bvh");
  EXPECT_EQ(r.model.size_chains.size(), 2u);
}

TEST(BodyRecognition, NoFitNamesTheMissingWaistMarkers) {
  const std::string m = messageOf([] {
    recognise(sets(), takeWithNames({"LELB", "RELB", "LKNE", "RKNE"}));
  });
  EXPECT_NE(m.find("no marker set fits take 'named'"), std::string::npos) << m;
  EXPECT_NE(m.find("dance41 lacks the waist markers RFWT, LFWT, RBWT, LBWT"), std::string::npos)
      << m;
  EXPECT_NE(m.find("RASI, LASI, SACR"), std::string::npos) << m;
}

TEST(BodyModel, HeadAboveFeetOnAnUprightTake) {
  md::Take t = md::test::syntheticDance({.frames = 20});
  BodyModel m = bind(setNamed("dance41"), t);
  EXPECT_GT(headAboveFeet(t, m), 1400.0);
  md::test::transformTake(t, Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
                          Eigen::Vector3d::Zero());
  EXPECT_LT(headAboveFeet(t, m), -1400.0);
}

TEST(BodyMarkerSet, BadFilesNameTheFileTheKeyAndTheLabel) {
  const std::string waist = R"("waist": {"right_front": "A", "left_front": "B", "sacral": "C"})";
  auto error = [](const std::string& text) {
    return messageOf([&] { parseMarkerSet(text, "lab.json"); });
  };
  // Unknown keys, at the top level, in a marker and in a waist.
  std::string m = error(R"({"name": "t", "markers": {"A": "a", "B": "b", "C": "c"}, )" + waist +
                        R"(, "lr_pair": [["A", "B"]]})");
  EXPECT_NE(m.find("lab.json: lr_pair: unknown key 'lr_pair' (valid: name,"), std::string::npos)
      << m;
  m = error(
      R"({"name": "t", "markers": {"A": {"display": "a", "synonym": ["X"]}, "B": "b", "C": "c"}, )" +
      waist + "}");
  EXPECT_NE(m.find("lab.json: markers.A.synonym: unknown key 'synonym'"), std::string::npos) << m;
  m = error(R"({"name": "t", "markers": {"A": "a", "B": "b", "C": "c"},
      "waist": {"right_front": "A", "left_front": "B", "sacral": "C", "left_back": "B"}})");
  EXPECT_NE(m.find("lab.json: waist.left_back: unknown key 'left_back'"), std::string::npos) << m;
  // A label listed twice: as two markers, as a marker and a synonym, as two synonyms.
  m = error(R"({"name": "t", "markers": {"A": "a", "B": "b", "C": "c", "A": "again"}, )" + waist +
            "}");
  EXPECT_NE(m.find("lab.json: markers.A: marker 'A' declared twice"), std::string::npos) << m;
  m = error(
      R"({"name": "t", "markers": {"A": {"display": "a", "synonyms": ["B"]}, "B": "b", "C": "c"}, )" +
      waist + "}");
  EXPECT_NE(m.find("lab.json: markers.A.synonyms[0]: label 'B' is listed twice"), std::string::npos)
      << m;
  m = error(R"({"name": "t", "markers": {"A": {"display": "a", "synonyms": ["X"]},
      "B": {"display": "b", "synonyms": ["X"]}, "C": "c"}, )" +
            waist + "}");
  EXPECT_NE(m.find("lab.json: markers.B.synonyms[0]: label 'X' is listed twice"), std::string::npos)
      << m;
  // A waist naming markers the file does not declare.
  m = error(R"({"name": "t", "markers": {"A": "a", "B": "b"}, )" + waist + "}");
  EXPECT_NE(m.find("lab.json: waist.sacral: unknown marker 'C' (not in \"markers\")"),
            std::string::npos)
      << m;
  // A synonym is one label, not alternatives.
  m = error(
      R"({"name": "t", "markers": {"A": {"display": "a", "synonyms": ["X|Y"]}, "B": "b", "C": "c"}, )" +
      waist + "}");
  EXPECT_NE(m.find("markers.A.synonyms[0]: 'X|Y' must be one label"), std::string::npos) << m;
}

TEST(BodyMarkerSet, WritesAFileThatReadsBackTheSame) {
  for (const auto& s : sets()) {
    SCOPED_TRACE(s.name);
    const MarkerSet back = parseMarkerSet(markerSetJson(s), "again.json");
    EXPECT_EQ(markerSetJson(back), markerSetJson(s));
    ASSERT_EQ(back.markers.size(), s.markers.size());
    for (size_t k = 0; k < s.markers.size(); ++k) {
      EXPECT_EQ(back.markers[k].landmark, s.markers[k].landmark);
      EXPECT_EQ(back.markers[k].synonyms, s.markers[k].synonyms);
    }
    EXPECT_EQ(back.angles.size(), s.angles.size());
    EXPECT_EQ(back.waist.size(), s.waist.size());
    EXPECT_EQ(back.non_body, s.non_body);
  }
  EXPECT_TRUE(isNonBody(setNamed("plugingait"), "LHipAngles"));
  EXPECT_TRUE(isNonBody(setNamed("plugingait"), "rfeo"));
  EXPECT_FALSE(isNonBody(setNamed("plugingait"), "LASI"));
}
