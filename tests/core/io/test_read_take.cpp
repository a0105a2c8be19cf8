// Format dispatch of md::io::readTake.
#include "TestData.h"
#include "io/LengthUnit.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

namespace {
std::string refusal(const std::filesystem::path& p) {
  try {
    md::io::readTake(p);
  } catch (const md::ReadError& e) {
    return e.what();
  }
  return "(loaded)";
}
}  // namespace

TEST(io_ReadTake, ReadsC3dByExtensionAndByContent) {
  const auto local = md::test::testData("c3d/pc_real.c3d");
  const md::Take t = md::io::readTake(local);
  EXPECT_EQ(t.format, "c3d");
  EXPECT_EQ(t.frameCount(), 89);
  EXPECT_EQ(t.source, local);
  EXPECT_EQ(t.name, "pc_real");
  const auto dir = md::test::tempDir("read-take");
  std::filesystem::copy_file(local, dir / "noext");
  EXPECT_EQ(md::io::readTake(dir / "noext").frameCount(), 89);
  std::filesystem::remove_all(dir);
}

TEST(io_ReadTake, RefusesUnsupportedEmptyMissingAndDirectories) {
  const auto dir = md::test::tempDir("read-take-bad");
  std::ofstream(dir / "notes.txt") << "hello, not motion capture\n";
  EXPECT_NE(refusal(dir / "notes.txt").find("unsupported format"), std::string::npos);
  std::ofstream(dir / "empty.c3d").close();
  EXPECT_NE(refusal(dir / "empty.c3d").find("empty"), std::string::npos);
  EXPECT_NE(refusal(dir / "missing.c3d").find("no such file"), std::string::npos);
  EXPECT_NE(refusal(dir).find("directory"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(io_ReadTake, DemoFilesLoad) {
  for (const char* f : {"resources/demo/15.c3d", "resources/demo/ll_qq_02_2.c3d"}) {
    const md::Take t = md::io::readTake(md::test::sourceDir() / f);
    EXPECT_EQ(t.markerCount(), 41) << f;
    EXPECT_DOUBLE_EQ(t.rate_hz, 80.0);
    EXPECT_EQ(t.vertical, md::Axis::Z);
    EXPECT_GT(t.frameCount(), 4000);
  }
}

TEST(io_ReadTake, DispatchesTrcAndBvhByExtensionAndByContent) {
  const auto trc = md::test::testData("trc/small_cm.trc");
  const auto bvh = md::test::testData("bvh/three_joints.bvh");
  EXPECT_EQ(md::io::readTake(trc).format, "trc");
  EXPECT_EQ(md::io::readTake(bvh).format, "bvh");
  // Without a telling extension, the first bytes decide.
  const auto dir = md::test::tempDir("read-take-text");
  std::filesystem::copy_file(trc, dir / "take.dat");
  std::filesystem::copy_file(bvh, dir / "skeleton.txt");
  EXPECT_EQ(md::io::readTake(dir / "take.dat").format, "trc");
  EXPECT_EQ(md::io::readTake(dir / "skeleton.txt").format, "bvh");
  // A broken .trc gets the TRC reader's own message, with its line.
  EXPECT_NE(refusal(md::test::testData("trc/bad_number.trc")).find("line"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(io_ReadTake, TheBvhUnitIsTheOneGivenAndOtherFormatsKeepTheirOwn) {
  // BVH stores no unit: readTake reads it in the unit given (centimetres when
  // none is), so inches are 2.54 times the centimetre positions; a C3D states
  // its unit and ignores the option.
  const auto bvh = md::test::testData("bvh/three_joints.bvh");
  const md::Take cm = md::io::readTake(bvh);
  md::io::ReadOptions inches;
  inches.bvh_unit_mm = md::io::parseLengthUnit("in");
  const md::Take in = md::io::readTake(bvh, inches);
  EXPECT_EQ(cm.original_unit, "cm");
  EXPECT_EQ(in.original_unit, "in");
  ASSERT_EQ(in.positions.rows(), cm.positions.rows());
  ASSERT_GT(cm.positions.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(in.positions.isApprox(cm.positions * 2.54, 1e-12));
  EXPECT_EQ(md::io::summarizeTake(bvh, inches).original_unit, "in");
  const auto c3d = md::test::testData("c3d/pc_real.c3d");
  const md::Take a = md::io::readTake(c3d, inches), b = md::io::readTake(c3d);
  const auto& pa = a.positions.array();
  const auto& pb = b.positions.array();
  EXPECT_TRUE((pa == pb || (pa.isNaN() && pb.isNaN())).all());  // gaps are NaN in both
}

TEST(io_LengthUnit, NamesAndNumbersReadBackAndNonsenseIsRefused) {
  using md::io::lengthUnitName;
  using md::io::parseLengthUnit;
  EXPECT_EQ(parseLengthUnit("mm"), 1.0);
  EXPECT_EQ(parseLengthUnit("cm"), 10.0);
  EXPECT_EQ(parseLengthUnit(" M "), 1000.0);
  EXPECT_EQ(parseLengthUnit("in"), 25.4);
  EXPECT_EQ(parseLengthUnit("ft"), 304.8);
  // CMU's ASF unit, 1/0.45 inch, as millimetres per unit.
  EXPECT_EQ(parseLengthUnit("56.44"), 56.44);
  EXPECT_EQ(parseLengthUnit("56.44mm"), 56.44);
  for (const char* u : {"mm", "cm", "m", "in", "ft"})
    EXPECT_EQ(lengthUnitName(parseLengthUnit(u)), u);
  EXPECT_EQ(lengthUnitName(56.44), "56.44 mm");
  EXPECT_EQ(parseLengthUnit(lengthUnitName(56.44)), 56.44);
  EXPECT_EQ(parseLengthUnit(" 56.44 mm "), 56.44);
  EXPECT_EQ(parseLengthUnit("+25.4"), 25.4);
  for (const char* bad :
       {"", "yards", "0", "-10", "nan", "inf", "10 cm", "1 0", "1e400", "1e300", "100001"}) {
    try {
      parseLengthUnit(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("give mm, cm, m, in, ft"), std::string::npos)
          << e.what();
    }
  }
}
