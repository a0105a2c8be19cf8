// The shipped marker sets on the real files of shared/data: every reader's
// output is recognised by the right set and gives an upright, right-handed
// waist frame (head above, feet below the pelvis; left markers at x'' < 0).
#include "TestData.h"
#include "body/BodyModel.h"
#include "body/MarkerSet.h"
#include "body/MarkerSwap.h"
#include "body/WaistFrame.h"
#include "io/BvhReader.h"
#include "io/ReadTake.h"
#include "io/TrcReader.h"
#include "io/VerticalAxis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace md::body;

namespace {

const std::vector<MarkerSet>& sets() {
  static const std::vector<MarkerSet> s =
      loadMarkerSets(md::test::sourceDir() / "resources" / "markersets");
  return s;
}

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
