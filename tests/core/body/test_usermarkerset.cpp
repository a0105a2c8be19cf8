// The coach's own marker sets (body/UserMarkerSet.h): made from a mapping,
// saved in the folder the caller gives, found again for a take with those labels.
#include "Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/UserMarkerSet.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace md::body;

namespace {

using md::test::takeWithLabels;

MarkerMapping labMapping() {
  MarkerMapping m;
  m.name = "my lab";
  m.labels = {"P1",      "P2",    "P3",     "Hip_L",   "Knee_L",
              "Ankle_L", "Hip_R", "Knee_R", "Ankle_R", "Stick"};
  m.display = {"", "", "", "left hip", "left knee", "", "right hip", "right knee"};
  m.right_front = "P1";
  m.left_front = "P2";
  m.sacral = "P3";
  m.one_sacral = true;
  m.bones = {
      {"Hip_L", "Knee_L"}, {"Knee_L", "Ankle_L"}, {"Hip_R", "Knee_R"}, {"Knee_R", "Ankle_R"}};
  return m;
}

}  // namespace

TEST(BodyUserMarkerSet, AMappingBecomesASetSavedAndFoundAgain) {
  const MarkerSet s = markerSetFromMapping(labMapping());
  EXPECT_EQ(s.markers.size(), 10u);
  EXPECT_EQ(s.markers[4].display, "left knee");
  EXPECT_EQ(s.markers[5].display, "Ankle_L");  // no display name: the label
  ASSERT_EQ(s.waist.size(), 1u);
  EXPECT_EQ(s.waist[0].kind, WaistKind::Sacral);
  EXPECT_EQ(s.links.size(), 4u);
  // A marker joining two bones gets an angle, named by its display name.
  ASSERT_EQ(s.angles.size(), 2u);
  EXPECT_EQ(s.angles[0].name, "left knee");
  // Left/right pairs from the labels' sides.
  EXPECT_EQ(s.lr_pairs.size(), 3u);

  const auto dir = md::test::tempDir("usersets") / "markersets";  // created on saving
  const auto file = saveUserMarkerSet(s, dir);
  EXPECT_EQ(file, dir / "my_lab.json");
  std::vector<std::string> problems;
  const auto loaded = loadUserMarkerSets(dir, &problems);
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(loaded.size(), 1u);
  EXPECT_EQ(markerSetJson(loaded[0]), markerSetJson(s));

  // Offered for a take with these labels (in any order, with others beside them) ...
  const md::Take same = takeWithLabels({"Stick", "Ankle_R", "Knee_R", "Hip_R", "Ankle_L", "Knee_L",
                                        "Hip_L", "P3", "P2", "P1", "Extra"});
  const MarkerSet* found = findUserMarkerSet(loaded, same);
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->name, "my lab");
  const BodyModel model = bind(*found, same);
  EXPECT_EQ(model.waist.right_front.terms.at(0).first, 9);
  EXPECT_EQ(model.joints.size(), 2u);
  // ... and not for a take lacking one of them.
  EXPECT_EQ(findUserMarkerSet(loaded, takeWithLabels({"P1", "P2", "Hip_L"})), nullptr);
}

TEST(BodyUserMarkerSet, BadMappingsAndFilesNameTheKeyAndTheLabel) {
  MarkerMapping m = labMapping();
  m.sacral = "P9";
  try {
    markerSetFromMapping(m, "my lab.json");
    FAIL() << "no error";
  } catch (const MarkerSetError& e) {
    EXPECT_NE(std::string(e.what()).find("my lab.json: waist.sacral: unknown marker 'P9'"),
              std::string::npos)
        << e.what();
  }
  m = labMapping();
  m.bones.push_back({"Knee_L", "Toe_L"});
  EXPECT_THROW(markerSetFromMapping(m), MarkerSetError);
  m = labMapping();
  m.labels.push_back("P1");
  EXPECT_THROW(markerSetFromMapping(m), MarkerSetError);

  // A bad file in the folder is reported and left out; the good one loads.
  const auto dir = md::test::tempDir("usersets-bad");
  saveUserMarkerSet(markerSetFromMapping(labMapping()), dir);
  std::ofstream(dir / "broken.json")
      << R"({"name": "b", "markers": {"A": "a"}, "waist": {}, "bones": []})";
  std::vector<std::string> problems;
  const auto loaded = loadUserMarkerSets(dir, &problems);
  EXPECT_EQ(loaded.size(), 1u);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("broken.json: bones: unknown key 'bones'"), std::string::npos)
      << problems[0];
  EXPECT_TRUE(loadUserMarkerSets(dir / "absent").empty());
}
