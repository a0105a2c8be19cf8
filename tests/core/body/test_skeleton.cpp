// A body from a BVH hierarchy alone (body/SkeletonModel.h): the real
// skeletons of shared/data with every joint renamed J0, J1, ... still get
// their bones, their hips (left and right from the rest pose) and an upright
// hip frame.
#include "Synthetic.h"
#include "TestData.h"
#include "body/FindBody.h"
#include "body/MarkerSet.h"
#include "body/Mirror.h"
#include "body/SkeletonModel.h"
#include "body/WaistFrame.h"
#include "io/BvhReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace md::body;

namespace {

md::Take anonymous(md::Take t) {
  for (size_t k = 0; k < t.labels.size(); ++k) {
    std::string n = "J";  // appended: g++ 12 warns falsely (-Wrestrict) on "J" + to_string
    n.append(std::to_string(k));
    t.labels[k] = t.names[k] = n;
  }
  return t;
}

double medianCoord(const WaistCoordinates& w, int marker, int axis) {
  std::vector<double> v;
  for (Eigen::Index f = 0; f < w.pos.rows(); ++f)
    if (std::isfinite(w.pos(f, 3 * marker + axis))) v.push_back(w.pos(f, 3 * marker + axis));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST(BodySkeleton, HipsFromTheHierarchyAndSidesFromTheRestPose) {
  MD_REQUIRE_SHARED_DATA();
  struct Case {
    const char* file;
    const char* left_hip;
    const char* right_hip;
    const char* root;
  };
  for (const Case& c : {
           Case{"bvh/example-processing-alternate/stefang_MocapBVH/data/05_20-mb.bvh", "LeftUpLeg",
                "RightUpLeg", "Hips"},
           Case{"bvh/example-processing-alternate/stefang_MocapBVH/data/94_01.bvh", "LeftHip",
                "RightHip", "Hips"},
           Case{"bvh/example-processing-alternate/stefang_MocapBVH/data/05_20-daz.bvh", "lButtock",
                "rButtock", "hip"},
           Case{"bvh/data/walk-cycle.bvh", "LeftHip", "RightHip", "Hips"},
       }) {
    SCOPED_TRACE(c.file);
    const md::Take named = md::io::readBvh(md::test::sharedData(c.file));
    const md::Take t = anonymous(named);
    std::string why;
    const auto m = skeletonModel(t, &why);
    ASSERT_TRUE(m) << why;
    EXPECT_EQ(m->waist.kind, WaistKind::Hips);
    EXPECT_EQ(m->waist.left_hip.terms.at(0).first, named.find(c.left_hip));
    EXPECT_EQ(m->waist.right_hip.terms.at(0).first, named.find(c.right_hip));
    EXPECT_EQ(m->waist.root.terms.at(0).first, named.find(c.root));
    // One bone per joint but the root; every joint a body point.
    EXPECT_EQ(m->links.size(), static_cast<size_t>(t.markerCount() - 1));
    EXPECT_EQ(m->markers.size(), static_cast<size_t>(t.markerCount()));
    EXPECT_GE(m->joints.size(), 10u);
    // Upright and right-handed: head above and feet below the pelvis (the CMU
    // files' unit is not centimetres, so signs only), the left hip at x'' < 0.
    const auto w = toWaistFrame(t, *m, 0, t.frameCount() - 1);
    ASSERT_FALSE(m->head.empty());
    EXPECT_GT(medianCoord(w, m->head[0], 2), 0.0);
    EXPECT_LT(medianCoord(w, m->feet[0], 2), 0.0);
    EXPECT_LT(medianCoord(w, m->waist.left_hip.terms[0].first, 0), 0.0);
    EXPECT_EQ(m->size_chains.size(), 2u);
    // Without names, findBody falls back to this model.
    EXPECT_EQ(findBody({}, t).fit, Recognition::Fit::Skeleton);
  }
}

TEST(BodySkeleton, NamesDecideTheSidesWhenTheyCan) {
  MD_REQUIRE_SHARED_DATA();
  // Bandai's rest pose lies on its side; the _L/_R names still tell left from right.
  const md::Take t =
      md::io::readBvh(md::test::sharedData("bandai/bvh/dataset-2_walk_masculine_001.bvh"));
  const auto m = skeletonModel(t);
  ASSERT_TRUE(m);
  EXPECT_EQ(t.names[static_cast<size_t>(m->waist.left_hip.terms.at(0).first)], "UpperLeg_L");
  EXPECT_EQ(t.names[static_cast<size_t>(m->waist.root.terms.at(0).first)], "Hips");
  // The placement root joint_Root is no body point and no bone end.
  EXPECT_EQ(m->featureIndex(t.find("joint_Root")), -1);
  for (const auto& [a, b] : m->links) EXPECT_NE(a, t.find("joint_Root"));
  EXPECT_FALSE(m->lr_pairs.empty());
}

TEST(BodySkeleton, NoLegsNoHipFrame) {
  const md::Take t = md::io::readBvh(md::test::testData("bvh/three_joints.bvh"));
  std::string why;
  EXPECT_FALSE(skeletonModel(t, &why));
  EXPECT_FALSE(why.empty());
  md::Take markers = t;
  markers.joint_parent.clear();
  EXPECT_FALSE(skeletonModel(markers, &why));
  EXPECT_EQ(why, "the take has no joint hierarchy");
  EXPECT_TRUE(skeletonBones(markers).empty());
  // Still a body: its joints in a frame made from the take, its bones drawn.
  const Recognition r = findBody({}, t);
  EXPECT_EQ(r.fit, Recognition::Fit::TakeOnly);
  EXPECT_EQ(r.model.links.size(), 2u);  // the root A has one child: a placement node
}

TEST(BodySkeleton, AMirroredSkeletonStaysWhole) {
  MD_REQUIRE_SHARED_DATA();
  // The bvh set names the hand but not the fingers; the hierarchy draws them.
  // Their pairs come from the names, so mirroring moves each finger with its
  // hand: no bone stretches across the body.
  const md::Take t = md::io::readBvh(
      md::test::sharedData("bvh/example-processing-alternate/stefang_MocapBVH/data/05_20-daz.bvh"));
  const Recognition r = findBody(md::test::shippedSets(), t);
  ASSERT_EQ(r.model.set_name, "bvh");
  EXPECT_EQ(r.model.links.size(), static_cast<size_t>(t.markerCount() - 1));
  const auto perm = mirrorPermutation(r.model);
  EXPECT_EQ(perm[static_cast<size_t>(t.find("lThumb1"))], t.find("rThumb1"));
  EXPECT_EQ(perm[static_cast<size_t>(t.find("leftEye"))], t.find("rightEye"));
  const md::Take m = mirrored(t, r.model);
  auto longest = [&](const md::Take& x) {
    double d = 0;
    for (const auto& [a, b] : r.model.links)
      d = std::max(
          d, (x.positions.row(0).segment<3>(3 * a) - x.positions.row(0).segment<3>(3 * b)).norm());
    return d;
  };
  EXPECT_NEAR(longest(m), longest(t), 1e-6 * longest(t));
}
