// The shipped marker sets on the real files of shared/data: every reader's
// output is recognised by the right set and gives an upright, right-handed
// waist frame (head above, feet below the pelvis; left markers at x'' < 0).
#include "Synthetic.h"
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/FindBody.h"
#include "body/MarkerSet.h"
#include "body/MarkerSwap.h"
#include "body/WaistFrame.h"
#include "io/BvhReader.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"
#include "io/TrcReader.h"
#include "io/VerticalAxis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

using namespace md::body;

namespace {

const std::vector<MarkerSet>& sets() { return md::test::shippedSets(); }

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Median waist-frame coordinate `axis` of a take marker over the take.
double medianCoord(const WaistCoordinates& w, int marker, int axis) {
  std::vector<double> v;
  for (Eigen::Index f = 0; f < w.pos.rows(); ++f) v.push_back(w.pos(f, 3 * marker + axis));
  return median(v);
}

void checkUpright(const md::Take& take, const std::string& set, const std::string& left,
                  const std::string& right) {
  SCOPED_TRACE(take.name);
  const Recognition r = recognise(sets(), take);
  EXPECT_EQ(sets()[r.set_index].name, set);
  const auto w = toWaistFrame(take, r.model, 0, take.frameCount() - 1);
  ASSERT_FALSE(r.model.head.empty());
  ASSERT_FALSE(r.model.feet.empty());
  EXPECT_GT(medianCoord(w, r.model.head[0], 2), 0.0);
  EXPECT_LT(medianCoord(w, r.model.feet[0], 2), 0.0);
  const int l = take.find(left), rr = take.find(right);
  ASSERT_GE(l, 0);
  ASSERT_GE(rr, 0);
  EXPECT_LT(medianCoord(w, l, 0), 0.0) << left;
  EXPECT_GT(medianCoord(w, rr, 0), 0.0) << right;
  EXPECT_TRUE(detectSwaps(take, r.model).empty());
}

}  // namespace

TEST(BodyRealData, DanceCapturesAreDance41) {
  MD_REQUIRE_SHARED_DATA();
  for (const char* f : {"choreonet/c3d/15.c3d", "choreonet/c3d/ll_qq_02_2.c3d"}) {
    const md::Take t = md::io::readTake(md::test::sharedData(f));
    checkUpright(t, "dance41", "LSHO", "RSHO");
    EXPECT_EQ(recognise(sets(), t).matched, 41);
  }
}

TEST(BodyRealData, PlugInGaitWithSacrum) {
  MD_REQUIRE_SHARED_DATA();
  const md::Take t =
      md::io::readTake(md::test::sharedData("c3d-org/sample_03/gait-pig.c3d"));  // A22: prefix
  const Recognition r = recognise(sets(), t);
  EXPECT_EQ(sets()[r.set_index].name, "plugingait");
  EXPECT_EQ(r.model.waist.kind, WaistKind::Sacral);
  EXPECT_GE(firstValidWaistFrame(t, r.model, 0, t.frameCount() - 1), 0);
}

TEST(BodyRealData, OpenSimTrc) {
  MD_REQUIRE_SHARED_DATA();
  for (const char* f : {"trc/Pipelines/Gait2354_Simbody/subject01_walk1.trc",
                        "trc/Pipelines/Rajagopal/ExpData/motion_capture_walk.trc"}) {
    md::Take t = md::io::readTrc(md::test::sharedData(f));
    if (t.vertical == md::Axis::Y) md::io::rotateYUpToZUp(t);
    const Recognition r = recognise(sets(), t);
    EXPECT_EQ(r.model.waist.kind, std::string(f).find("Rajagopal") != std::string::npos
                                      ? WaistKind::Four
                                      : WaistKind::Sacral);
    if (!r.model.head.empty()) checkUpright(t, "opensim", "L.Heel", "R.Heel");
    EXPECT_GE(r.model.joints.size(), 10u);
  }
}

TEST(BodyRealData, BvhSkeletonsOfBothNamings) {
  MD_REQUIRE_SHARED_DATA();
  for (const char* f : {"bvh/example-processing-alternate/stefang_MocapBVH/data/05_20-mb.bvh",
                        "bvh/example-processing-alternate/stefang_MocapBVH/data/94_01.bvh",
                        "bvh/example-processing-alternate/stefang_MocapBVH/data/05_20-daz.bvh",
                        "bvh/data/walk-cycle.bvh"}) {
    md::Take t = md::io::readBvh(md::test::sharedData(f));
    if (t.vertical == md::Axis::Y) md::io::rotateYUpToZUp(t);
    const Recognition r = recognise(sets(), t);
    EXPECT_EQ(r.model.waist.kind, WaistKind::Hips) << f;
    const bool daz = std::string(f).find("daz") != std::string::npos;
    const bool walk = std::string(f).find("walk") != std::string::npos;
    const bool mb = std::string(f).find("-mb") != std::string::npos;
    checkUpright(t, "bvh",
                 daz  ? "lShldr"
                 : mb ? "LeftArm"
                      : "LeftShoulder",
                 daz  ? "rShldr"
                 : mb ? "RightArm"
                      : "RightShoulder");
    EXPECT_GE(r.model.joints.size(), walk ? 9u : 11u) << f;
  }
}

// The naming conventions of shared/data, the set each resolves to and the
// markers of its waist frame (the table of docs/body.md).
TEST(BodyRealData, EachConventionResolvesToItsSet) {
  MD_REQUIRE_SHARED_DATA();
  struct Row {
    const char* file;
    const char* set;  // "" for a frame made from the take
    std::vector<std::string> waist;
  };
  const std::vector<Row> rows = {
      {"choreonet/c3d/15.c3d", "dance41", {"RFWT", "LFWT", "RBWT", "LBWT"}},
      {"c3d-org/sample_32/vicon_zerowire.c3d", "plugingait", {"RASI", "LASI", "RPSI", "LPSI"}},
      {"c3d-org/sample_03/gait-pig.c3d", "plugingait", {"RASI", "LASI", "SACR"}},
      {"c3d-org/sample_00/Innovative Sports Training/Gait with EMG.c3d",
       "plugingait",
       {"RASI", "LASI", "RPSI", "LPSI"}},
      {"c3d-org/sample_34/AlbertoINT.c3d", "plugingait", {"pRightASI", "pLeftASI", "pSacrum"}},
      {"c3d-org/sample_11/evart.c3d", "helenhayes", {"RASI", "LASI", "VSAC"}},
      {"c3d-org/sample_26/Capture0002.c3d", "helenhayes", {"r_asis", "l_asis", "sacrum"}},
      {"trc/Pipelines/Gait2354_Simbody/subject01_walk1.trc",
       "opensim",
       {"R.ASIS", "L.ASIS", "V.Sacral"}},
      {"trc/Pipelines/Rajagopal/ExpData/motion_capture_walk.trc",
       "opensim",
       {"R.ASIS", "L.ASIS", "R.PSIS", "L.PSIS"}},
      {"c3d-org/sample_00/Codamotion/codamotion_gaitwands_19970212.c3d",
       "opensim",
       {"R.ASIS", "L.ASIS", "R.PSIS", "L.PSIS"}},
      {"c3d-org/sample_28/dynamic.C3D", "davis", {"r asis", "l asis", "sacrum"}},
      {"c3d-org/sample_28/type1.C3D", "davis", {"RASI", "LASI", "SACR"}},
      {"c3d-org/sample_26/Walking_Hybrid_1_1.c3d", "isb", {"R_ASIS", "L_ASIS", "SACRUM"}},
      {"c3d-org/sample_37/ART-Human_2persons_integer.c3d", "art", {"LULE", "RULE", "PELV", "LLSP"}},
      {"bvh/example-processing-alternate/stefang_MocapBVH/data/05_20-mb.bvh",
       "bvh",
       {"LeftUpLeg", "RightUpLeg", "Hips", "Spine"}},
      {"bvh/example-processing-alternate/stefang_MocapBVH/data/94_01.bvh",
       "bvh",
       {"LeftHip", "RightHip", "Hips", "Chest"}},
      {"bvh/example-threejs/bvh/pirouette.bvh", "bvh", {"lThigh", "rThigh", "hip", "abdomen"}},
      {"bandai/bvh/dataset-2_walk_masculine_001.bvh",
       "humanoid",
       {"UpperLeg_L", "UpperLeg_R", "Hips", "Spine"}},
      {"c3d-org/sample_06/MACsample.c3d", "helenhayes", {}},
      {"c3d-org/sample_13/Dance.c3d", "", {}},
      {"trc/Tutorials/Computed_Muscle_Control/InverseKinematics/arm26_elbow_flex.trc", "", {}},
  };
  for (const auto& row : rows) {
    SCOPED_TRACE(row.file);
    md::Take t = md::io::readTake(md::test::sharedData(row.file));
    if (t.vertical == md::Axis::Y) md::io::rotateYUpToZUp(t);
    const Recognition r = findBody(sets(), t);
    EXPECT_EQ(r.set_index < 0 ? std::string() : sets()[r.set_index].name, row.set);
    if (row.waist.empty()) {
      EXPECT_TRUE(r.model.takeFrame());
      continue;
    }
    std::vector<std::string> waist;
    for (int k : r.model.waist.markers()) waist.push_back(t.names[static_cast<size_t>(k)]);
    EXPECT_EQ(waist, row.waist);
  }
}

// Every take of the shared folders opens: with a set whose waist it builds, a
// BVH hierarchy, a set without its pelvis or no set, the last two in a body
// frame made from the take. Only takes without one tracked marker are refused.
// Prints the count per folder (docs/body.md).
TEST(BodyRealData, EveryTakeOpens) {
  MD_REQUIRE_SHARED_DATA();
  namespace fs = std::filesystem;
  for (const char* folder : {"c3d-org", "trc", "bvh", "choreonet", "bandai"}) {
    std::map<std::string, int> count;
    const std::vector<fs::path> files = md::test::sharedTakes(folder);
    for (const auto& f : files) {
      SCOPED_TRACE(f.string());
      md::Take t;
      try {
        t = md::io::readTake(f);
      } catch (const md::ReadError&) {
        ++count["unreadable"];
        continue;
      }
      if (t.vertical == md::Axis::Y) md::io::rotateYUpToZUp(t);
      const bool tracked = t.markerCount() > 0 && t.valid.any();
      if (!tracked) {
        EXPECT_THROW(findBody(sets(), t), std::runtime_error);
        ++count[t.markerCount() == 0 ? "no markers" : "no tracked sample"];
        continue;
      }
      Recognition r;
      ASSERT_NO_THROW(r = findBody(sets(), t));
      ASSERT_FALSE(r.model.markers.empty());
      EXPECT_EQ(r.model.markers.size(), r.model.landmarks.size());
      EXPECT_FALSE(r.model.frame.empty());
      EXPECT_GE(firstValidWaistFrame(t, r.model, 0, t.frameCount() - 1), 0);
      const char* fit[] = {"set", "hierarchy", "set without pelvis", "no set"};
      ++count[fit[static_cast<int>(r.fit)]];
    }
    std::string line = std::string(folder) + ": " + std::to_string(files.size()) + " files";
    for (const auto& [k, v] : count) line += ", " + k + " " + std::to_string(v);
    std::printf("%s\n", line.c_str());
  }
}
