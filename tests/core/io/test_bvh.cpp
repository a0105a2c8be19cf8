// BVH reader: forward kinematics against hand-computed positions, channel
// orders, units, the y-up to z-up rotation, malformed input, and conformance
// (counts, rates, rigid bones) with the shared BVH files.
#include "IoTestUtil.h"
#include "TestData.h"
#include "io/BvhReader.h"
#include "io/detail/TextParse.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <iostream>

namespace {

using md::Take;
using md::io::BvhOptions;
using md::io::BvhSkeleton;
using md::io::parseBvh;
using md::io::readBvh;
using md::test::catchReadError;

BvhOptions millimetres() {
  BvhOptions o;
  o.unit_mm = 1.0;
  return o;
}

// Position of marker m at frame f, mapped back to the file's y-up frame:
// the reader maps (x, y, z) -> (x, -z, y), so (x, y, z) = (X, Z, -Y).
Eigen::Vector3d fileFrame(const Take& t, int f, int m) {
  return {t.positions(f, 3 * m), t.positions(f, 3 * m + 2), -t.positions(f, 3 * m + 1)};
}

Eigen::Vector3d at(const Take& t, int f, int m) {
  return {t.positions(f, 3 * m), t.positions(f, 3 * m + 1), t.positions(f, 3 * m + 2)};
}

void expectNear(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LE((got - want).norm(), 1e-9)
      << what << ": got " << got.transpose() << ", want " << want.transpose();
}

bool anyWarningHas(const Take& t, const std::string& s) {
  for (const auto& w : t.warnings)
    if (w.find(s) != std::string::npos) return true;
  return false;
}

TEST(BvhReader, ForwardKinematicsMatchesHandComputedPositions) {
  // tests/data/bvh/three_joints.bvh: A (root, ZXY rotations), B (XYZ), C (ZXY), C_end.
  const Take t = readBvh(md::test::testData("bvh/three_joints.bvh"), millimetres());
  EXPECT_EQ(t.format, "bvh");
  ASSERT_EQ(t.frameCount(), 2);
  ASSERT_EQ(t.markerCount(), 4);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"A", "B", "C", "C_end"}));
  EXPECT_DOUBLE_EQ(t.rate_hz, 25.0);
  EXPECT_EQ(t.first_frame, 1);
  EXPECT_EQ(t.vertical, md::Axis::Z);
  EXPECT_TRUE(t.valid.all());
  // Frame 1: root translated by (1, 2, 3), no rotation: offsets add up.
  expectNear(fileFrame(t, 0, 0), {1, 2, 3}, "f0 A");
  expectNear(fileFrame(t, 0, 1), {1, 12, 3}, "f0 B");
  expectNear(fileFrame(t, 0, 2), {6, 12, 3}, "f0 C");
  expectNear(fileFrame(t, 0, 3), {6, 14, 3}, "f0 C_end");
  // Frame 2 (by hand): R_A = Rz(90) Rx(90) = M maps x->y, y->z, z->x.
  // B (XYZ) = Rx(90) Ry(90) = M as well, so R_B = M^2 (x->z, y->x, z->y).
  // C (ZXY) = Ry(90). B = M (0,10,0) = (0,0,10); C = B + M^2 (5,0,0) = (0,0,15);
  // C_end = C + M^2 Ry(90) (0,2,0) = C + M^2 (0,2,0) = (2,0,15).
  expectNear(fileFrame(t, 1, 0), {0, 0, 0}, "f1 A");
  expectNear(fileFrame(t, 1, 1), {0, 0, 10}, "f1 B");
  expectNear(fileFrame(t, 1, 2), {0, 0, 15}, "f1 C");
  expectNear(fileFrame(t, 1, 3), {2, 0, 15}, "f1 C_end");
}

const char* kOrderTemplate = R"(HIERARCHY
ROOT A
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT B
  {
    OFFSET 0 10 0
    CHANNELS 3 @ORDER@
    JOINT C
    {
      OFFSET 5 0 0
      CHANNELS 3 Zrotation Xrotation Yrotation
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.04
0 0 0 90 90 0 90 90 0 0 0 90
)";

std::string withOrder(const std::string& order) {
  std::string s = kOrderTemplate;
  s.replace(s.find("@ORDER@"), 7, order);
  return s;
}

TEST(BvhReader, RecognisesItsFirstBytes) {
  auto bytes = [](std::string_view s) {
    return std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  };
  EXPECT_TRUE(md::io::looksLikeBvh(bytes("HIERARCHY\r\nROOT Hips")));
  EXPECT_TRUE(md::io::looksLikeBvh(bytes("\n  HIERARCHY")));
  EXPECT_FALSE(md::io::looksLikeBvh(bytes("PathFileType")));
  EXPECT_FALSE(md::io::looksLikeBvh(bytes("HIER")));
}

TEST(BvhReader, RotationOrderFollowsTheChannelOrder) {
  // The same values (first two channels 90 degrees) in XYZ and YXZ order: R = Rx Ry vs Ry Rx.
  const Take xyz = parseBvh(withOrder("Xrotation Yrotation Zrotation"), "xyz.bvh", millimetres());
  const Take yxz = parseBvh(withOrder("Yrotation Xrotation Zrotation"), "yxz.bvh", millimetres());
  expectNear(fileFrame(xyz, 0, 2), {0, 0, 15}, "XYZ: C");
  // Ry(90) Rx(90) maps x -> -z: C = (0,0,10) + M (0,0,-5) = (-5, 0, 10).
  expectNear(fileFrame(yxz, 0, 2), {-5, 0, 10}, "YXZ: C");
}

TEST(BvhReader, UnitsDefaultToCentimetresAndCanBeOverridden) {
  const auto path = md::test::testData("bvh/three_joints.bvh");
  const Take cm = readBvh(path);
  EXPECT_EQ(cm.original_unit, "cm");
  expectNear(fileFrame(cm, 0, 1), {10, 120, 30}, "default 10 mm per unit");
  BvhOptions inches;
  inches.unit_mm = 25.4;
  const Take in = readBvh(path, inches);
  EXPECT_EQ(in.original_unit, "in");
  expectNear(fileFrame(in, 0, 1), {25.4, 304.8, 76.2}, "25.4 mm per unit");
  BvhOptions bad;
  bad.unit_mm = 0;
  EXPECT_THROW(readBvh(path, bad), std::invalid_argument);
}

TEST(BvhReader, YUpBecomesZUpByAProperRotation) {
  // Three one-unit bones along the file's +x, +y and +z.
  const std::string text = R"(HIERARCHY
ROOT R
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zposition
  JOINT X { OFFSET 1 0 0 CHANNELS 0 }
  JOINT Y { OFFSET 0 1 0 CHANNELS 0 }
  JOINT Z { OFFSET 0 0 1 CHANNELS 0 }
}
MOTION
Frames: 1
Frame Time: 0.1
0 0 0
)";
  const Take t = parseBvh(text, "axes.bvh", millimetres());
  const Eigen::Vector3d x = at(t, 0, 1), y = at(t, 0, 2), z = at(t, 0, 3);
  expectNear(x, {1, 0, 0}, "file +x stays +x");
  expectNear(y, {0, 0, 1}, "file +y (up) becomes +z (up)");
  expectNear(z, {0, -1, 0}, "file +z becomes -y");
  EXPECT_NEAR(x.cross(y).dot(z), 1.0, 1e-12) << "handedness kept (det = +1)";
}

TEST(BvhReader, EndSitesAreNamedAfterTheirParent) {
  const std::string text = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 3 Zrotation Xrotation Yrotation
  End Site
  {
    OFFSET 0 1 0
  }
  End Site
  {
    OFFSET 1 0 0
  }
  JOINT Left Up Leg{
    OFFSET 0 -1 0
    CHANNELS 1 Xrotation
    End Site { OFFSET 0 -1 0 }
  }
}
MOTION
Frames: 1
Frame Time: .0083333
0 0 0 0
)";
  const Take t = parseBvh(text, "ends.bvh");
  EXPECT_EQ(t.labels, (std::vector<std::string>{"Hips", "Hips_end", "Hips_end2", "Left Up Leg",
                                                "Left Up Leg_end"}));
  EXPECT_DOUBLE_EQ(t.rate_hz, 120.0) << "1 / .0083333 snapped to whole hertz";
}

TEST(BvhReader, ManyEndSitesUnderOneJointStayLinear) {
  // Found while reviewing for the fuzzer: naming must not rescan all previous names.
  std::string text = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 0; i < 20000; ++i) text += "End Site { OFFSET 0 1 0 }\n";
  text += "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0\n";
  const Take t = parseBvh(text, "ends.bvh");
  ASSERT_EQ(t.markerCount(), 20001);
  EXPECT_EQ(t.labels.back(), "A_end20000");
}

TEST(BvhReader, RateFromFrameTime) {
  auto rate = [](const std::string& ft) {
    const std::string text =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\n"
        "MOTION\nFrames: 1\nFrame Time: " +
        ft + "\n0\n";
    return parseBvh(text, "r.bvh").rate_hz;
  };
  EXPECT_DOUBLE_EQ(rate("0.041667"), 24.0);
  EXPECT_DOUBLE_EQ(rate("0.00833333"), 120.0);
  EXPECT_DOUBLE_EQ(rate("0.01"), 100.0);
  EXPECT_NEAR(rate("0.0333667"), 29.97, 1e-3) << "a real fractional rate is kept";
}

TEST(BvhReader, JointTranslationChannelsAddToOrReplaceTheOffset) {
  // B's position channels repeat its OFFSET (as in walk-cycle.bvh).
  const std::string text = R"(HIERARCHY
ROOT A
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zposition
  JOINT B
  {
    OFFSET 0 10 0
    CHANNELS 3 Xposition Yposition Zposition
    End Site { OFFSET 0 4 0 }
  }
}
MOTION
Frames: 2
Frame Time: 0.1
0 0 0 0 10 0
0 0 0 0 10.5 0
)";
  BvhOptions o = millimetres();
  BvhSkeleton sk;
  const Take autoTake = parseBvh(text, "t.bvh", o, &sk);
  EXPECT_TRUE(sk.translation_replaces_offset);
  EXPECT_TRUE(anyWarningHas(autoTake, "full local translation"));
  expectNear(fileFrame(autoTake, 0, 1), {0, 10, 0}, "auto: replaced");
  expectNear(fileFrame(autoTake, 1, 2), {0, 14.5, 0}, "auto: replaced, frame 2");
  o.joint_translation = BvhOptions::JointTranslation::AddToOffset;
  const Take added = parseBvh(text, "t.bvh", o, &sk);
  EXPECT_FALSE(sk.translation_replaces_offset);
  expectNear(fileFrame(added, 0, 1), {0, 20, 0}, "added");
  // A channel that differs from the OFFSET in the first frame means "add" (the BVH rule).
  std::string moved = text;
  moved.replace(moved.find("0 0 0 0 10 0"), 12, "0 0 0 0 1 0");
  const Take m = parseBvh(moved, "t.bvh", millimetres(), &sk);
  EXPECT_FALSE(sk.translation_replaces_offset);
  expectNear(fileFrame(m, 0, 1), {0, 11, 0}, "auto: added");
  // A game rig (the shared Bandai set): a still root, the hips carrying the
  // body's travel in their channels, every joint below repeating its OFFSET.
  // The hips' channels are their translation too; adding the OFFSETs would
  // double every bone and lift the hips by their OFFSET.
  const std::string rig = R"(HIERARCHY
ROOT R
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zposition
  JOINT H
  {
    OFFSET 0 93 0
    CHANNELS 3 Xposition Yposition Zposition
    JOINT S
    {
      OFFSET 0 15 0
      CHANNELS 3 Xposition Yposition Zposition
      End Site { OFFSET 0 5 0 }
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.1
0 0 0 -200 89 190 0 15 0
)";
  const Take g = parseBvh(rig, "rig.bvh", millimetres(), &sk);
  EXPECT_TRUE(sk.translation_replaces_offset);
  expectNear(fileFrame(g, 0, 1), {-200, 89, 190}, "rig: the hips where their channels say");
  expectNear(fileFrame(g, 0, 2), {-200, 104, 190}, "rig: the spine one OFFSET above");
}

TEST(BvhReader, MalformedFilesThrowReadErrorsNamingFileAndLine) {
  struct Case {
    std::string what, text;
    int64_t line;
    std::string message;
  };
  const std::string root =
      "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 2 Xposition Zrotation\n}\n";
  const std::vector<Case> cases = {
      {"empty", "", -1, "empty file"},
      {"not bvh", "PathFileType\t4\n", 1, "not a BVH file"},
      {"no root", "HIERARCHY\nMOTION\n", 2, "MOTION before any ROOT"},
      {"ends in hierarchy", "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n", 5, "missing '}'"},
      {"no brace after name", "HIERARCHY\nROOT A\nOFFSET 0 0 0\n", 3, "expected '{' after ROOT A"},
      {"motion inside joint", "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nMOTION\n", 5, "missing '}'"},
      {"extra brace", root + "}\nMOTION\n", 7, "expected ROOT or MOTION, found '}'"},
      {"no name", "HIERARCHY\nROOT\n{\n", 2, "ROOT without a name"},
      {"short offset", "HIERARCHY\nROOT A\n{\nOFFSET 0 0\nCHANNELS 0\n}\n", 4, "OFFSET needs 3"},
      {"bad channel", "HIERARCHY\nROOT A\n{\nCHANNELS 1 Wrotation\n", 4, "unknown channel"},
      {"too many channels", "HIERARCHY\nROOT A\n{\nCHANNELS 7\n", 4, "0 to 6"},
      {"twice", "HIERARCHY\nROOT A\n{\nCHANNELS 2 Xrotation Xrotation\n", 4, "listed twice"},
      {"end channels", "HIERARCHY\nROOT A\n{\nEnd Site\n{\nCHANNELS 0\n", 6, "no CHANNELS"},
      {"junk", "HIERARCHY\nROOT A\n{\nfoo\n", 4, "unexpected 'foo'"},
      {"no frames", root + "MOTION\n", 8, "file ends before 'Frames:'"},
      {"bad frames", root + "MOTION\nFrames: -1\n", 8, "whole number"},
      {"zero frame time", root + "MOTION\nFrames: 1\nFrame Time: 0\n0 0\n", 9, "positive"},
      {"no data", root + "MOTION\nFrames: 1\nFrame Time: 0.1\n", 10, "no motion data"},
      {"too few", root + "MOTION\nFrames: 2\nFrame Time: 0.1\n1 2\n3\n", 11,
       "expected 2 channel values, found 1"},
      {"too many", root + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n", 10,
       "expected 2 channel values, found 3"},
      {"bad number", root + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 x2\n", 10,
       "bad number 'x2' (value 2 of 2)"},
      {"nan", root + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 nan\n", 10, "bad number 'nan'"},
      {"no channels",
       "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n", 6,
       "no CHANNELS"},
  };
  for (const auto& c : cases) {
    const auto e = catchReadError([&] { parseBvh(c.text, "bad.bvh"); });
    ASSERT_TRUE(e.thrown) << c.what;
    EXPECT_NE(e.what.find("bad.bvh"), std::string::npos) << c.what << ": " << e.what;
    EXPECT_NE(e.what.find(c.message), std::string::npos) << c.what << ": " << e.what;
    if (c.line > 0) {
      EXPECT_EQ(e.where, md::ReadError::Where::Line) << c.what;
      EXPECT_EQ(e.at, c.line) << c.what << ": " << e.what;
    }
  }
}

TEST(BvhReader, MalformedFilesOnDisk) {
  auto e = catchReadError([] { readBvh(md::test::testData("bvh/missing_brace.bvh")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_EQ(e.at, 11);
  EXPECT_NE(e.what.find("MOTION inside joint 'A': missing '}'"), std::string::npos) << e.what;
  e = catchReadError([] { readBvh(md::test::testData("bvh/too_few_values.bvh")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_NE(e.what.find("too_few_values.bvh: line 15: expected 3 channel values, found 2"),
            std::string::npos)
      << e.what;
  e = catchReadError([] { readBvh(md::test::testData("bvh")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_NE(e.what.find("is a directory"), std::string::npos) << e.what;
}

TEST(BvhReader, SizesByTheLinesPresentNotTheFramesClaim) {
  const Take t = readBvh(md::test::testData("bvh/huge_frames.bvh"));
  EXPECT_EQ(t.frameCount(), 2);
  EXPECT_TRUE(anyWarningHas(t, "Frames: says 1000000000"));
}

// ---- shared suite -------------------------------------------------------------------------

std::vector<md::test::ConformanceRow> bvhRows() {
  std::vector<md::test::ConformanceRow> out;
  for (const auto& r : md::test::conformanceTable(md::test::sourceDir() / "docs/formats-text.md"))
    if (r.format == "bvh") out.push_back(r);
  return out;
}

TEST(BvhConformance, EverySharedBvhFileLoadsAsTabulated) {
  MD_REQUIRE_SHARED_DATA();
  const auto rows = bvhRows();
  ASSERT_EQ(rows.size(), 5u) << "conformance table in docs/formats-text.md";
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    BvhSkeleton sk;
    const Take t = parseBvh(md::io::detail::readTextFile(md::test::sharedData(r.file)),
                            md::test::sharedData(r.file), {}, &sk);
    EXPECT_EQ(t.frameCount(), r.frames);
    EXPECT_DOUBLE_EQ(t.rate_hz, r.rate_hz);
    EXPECT_EQ(t.markerCount(), r.markers);
    EXPECT_EQ(t.first_frame, r.first_frame);
    EXPECT_EQ(md::axisName(t.vertical), r.vertical);
    int joints = 0;
    for (bool end : sk.end_site) joints += !end;
    EXPECT_EQ(joints, r.joints);
    EXPECT_TRUE(t.valid.all());
    EXPECT_TRUE(t.positions.allFinite());
  }
}

TEST(BvhConformance, BonesKeepTheirLengthInEveryFrame) {
  MD_REQUIRE_SHARED_DATA();
  for (const auto& r : bvhRows()) {
    SCOPED_TRACE(r.file);
    BvhSkeleton sk;
    const auto path = md::test::sharedData(r.file);
    const Take t = parseBvh(md::io::detail::readTextFile(path), path, {}, &sk);
    int checked = 0;
    for (int j = 0; j < t.markerCount(); ++j) {
      const int p = sk.parent[j];
      if (p < 0) continue;
      const double rest = sk.offset_mm[j].norm();
      // Joints with position channels may stretch by their channels' jitter
      // (walk-cycle.bvh: ~5e-5 file units); rigid bones must not move at all.
      const double tol = sk.has_translation[j] ? 1e-4 : 1e-6;
      for (int f = 0; f < t.frameCount(); ++f) {
        const double len = (at(t, f, j) - at(t, f, p)).norm();
        ASSERT_NEAR(len, rest, tol * std::max(rest, 1.0))
            << t.labels[j] << " frame " << f << " (rest length " << rest << " mm)";
      }
      ++checked;
    }
    EXPECT_GT(checked, 0);
  }
}

TEST(BvhConformance, ForwardKinematicsIsFast) {
  MD_REQUIRE_SHARED_DATA();
  const auto path =
      md::test::sharedData("bvh/example-processing-alternate/stefang_MocapBVH/data/94_01.bvh");
  const std::string text = md::io::detail::readTextFile(path);
  const auto t0 = std::chrono::steady_clock::now();
  const Take t = parseBvh(text, path);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(t.frameCount(), 3602);
  RecordProperty("parse_and_fk_ms", static_cast<int>(s * 1000));
  std::cout << "94_01.bvh: parse + FK of " << t.frameCount() << " frames x " << t.markerCount()
            << " joints in " << s * 1000 << " ms\n";
  EXPECT_LT(s, 5.0) << "generous bound for a loaded debug build";
}

}  // namespace

TEST(BvhReader, TheTakeCarriesTheHierarchyAndTheRestPose) {
  // A, B under A, C under B, C's End Site under C; rest pose = summed OFFSETs,
  // turned like the positions from the file's y-up to z-up: (x, y, z) -> (x, -z, y).
  const Take t = readBvh(md::test::testData("bvh/three_joints.bvh"), millimetres());
  EXPECT_EQ(t.joint_parent, (std::vector<int>{-1, 0, 1, 2}));
  ASSERT_EQ(t.joint_rest.size(), 4u);
  EXPECT_TRUE(t.joint_rest[0].isZero());
  EXPECT_TRUE(t.joint_rest[1].isApprox(Eigen::Vector3d(0, 0, 10)));
  EXPECT_TRUE(t.joint_rest[2].isApprox(Eigen::Vector3d(5, 0, 10)));
  EXPECT_TRUE(t.joint_rest[3].isApprox(Eigen::Vector3d(5, 0, 12)));
  // The default unit (cm) scales the rest pose as it scales the positions.
  EXPECT_TRUE(readBvh(md::test::testData("bvh/three_joints.bvh"))
                  .joint_rest[3]
                  .isApprox(Eigen::Vector3d(50, 0, 120)));
}

TEST(BvhReader, ASkeletonOfNoPersonsSizeIsSaidToHaveAnotherUnit) {
  // Ten joints one unit apart, up: 10 cm tall if the unit is cm.
  std::string text =
      "HIERARCHY\nROOT J0\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition "
      "Zposition\n";
  for (int k = 1; k < 10; ++k) text += "JOINT J" + std::to_string(k) + "\n{\n  OFFSET 0 1 0\n";
  text += "End Site { OFFSET 0 1 0 }\n";
  for (int k = 1; k < 10; ++k) text += "}\n";
  text += "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n";
  const Take small = parseBvh(text, "small.bvh", BvhOptions{});
  EXPECT_TRUE(anyWarningHas(
      small, "the skeleton spans only 0.10 m (median frame) with its unit taken as cm"))
      << (small.warnings.empty() ? "" : small.warnings.front());
  // The same in millimetres per unit x 100 (1 m per unit): 10 m tall, said too.
  BvhOptions metres;
  metres.unit_mm = 1000;
  EXPECT_TRUE(anyWarningHas(parseBvh(text, "big.bvh", metres), "is 10.00 m tall"));
  // A person's size: nothing said.
  BvhOptions person;
  person.unit_mm = 170;  // 1.7 m
  for (const auto& w : parseBvh(text, "person.bvh", person).warnings)
    EXPECT_EQ(w.find("with its unit taken as"), std::string::npos) << w;
}
