// Format dispatch of md::io::readTake.
#include "TestData.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <fstream>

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
