// `motiondiff-cli convert` through the real binary: every output format reads
// back with the same shape and the same coordinates.
#include "CliRun.h"
#include "TestData.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <fstream>

using md::test::runCli;

TEST(cli_Convert, WritesC3dTrcAndCsvThatReadBack) {
  const auto in = md::test::testData("c3d/pc_real.c3d");
  const auto dir = md::test::tempDir("convert");
  const md::Take original = md::io::readTake(in);
  for (const char* ext : {".c3d", ".trc"}) {
    const auto out = dir / (std::string("out") + ext);
    auto r = runCli({"convert", in.string(), out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const md::Take back = md::io::readTake(out);
    ASSERT_EQ(back.frameCount(), original.frameCount()) << ext;
    ASSERT_EQ(back.markerCount(), original.markerCount()) << ext;
    EXPECT_NEAR(back.rate_hz, original.rate_hz, 1e-6) << ext;
    EXPECT_TRUE((back.valid == original.valid).all()) << ext;
    for (int64_t f = 0; f < original.frameCount(); ++f) {
      for (int m = 0; m < original.markerCount(); ++m) {
        if (!original.valid(f, m)) continue;
        for (int a = 0; a < 3; ++a) {
          ASSERT_NEAR(back.positions(f, 3 * m + a), original.positions(f, 3 * m + a), 1e-3)
              << ext << " frame " << f << " marker " << m;
        }
      }
    }
  }
  const auto csv = dir / "out.csv";
  ASSERT_EQ(runCli({"convert", in.string(), csv.string()}).code, 0);
  std::ifstream is(csv);
  std::string header;
  std::getline(is, header);
  EXPECT_EQ(header.rfind("frame,time_s,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(is, line);) rows += !line.empty();
  EXPECT_EQ(rows, original.frameCount());
  std::filesystem::remove_all(dir);
}

TEST(cli_Convert, RefusesUnknownFormatsAndBadInput) {
  const auto dir = md::test::tempDir("convert-bad");
  EXPECT_EQ(
      runCli({"convert", md::test::testData("c3d/pc_real.c3d").string(), (dir / "x.xyz").string()})
          .code,
      1);
  EXPECT_EQ(runCli({"convert"}).code, 1);
  auto r = runCli({"convert", (dir / "missing.c3d").string(), (dir / "o.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o.csv"));
  std::filesystem::remove_all(dir);
}

TEST(cli_Convert, ABvhIsWrittenInMillimetresOfTheUnitGiven) {
  // BVH stores no unit: the same file given in metres is 100 times its
  // centimetre reading once written out in millimetres.
  const auto in = md::test::testData("bvh/three_joints.bvh");
  const md::test::ScratchDir dir("convert-bvh-unit");
  const auto cm = dir.path / "cm.trc", m = dir.path / "m.trc";
  ASSERT_EQ(runCli({"convert", in.string(), cm.string()}).code, 0);
  const auto r = runCli({"convert", in.string(), m.string(), "--bvh-unit", "m"});
  ASSERT_EQ(r.code, 0) << r.err;
  const md::Take a = md::io::readTake(cm), b = md::io::readTake(m);
  ASSERT_EQ(a.positions.rows(), b.positions.rows());
  ASSERT_GT(a.positions.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_TRUE(b.positions.isApprox(a.positions * 100, 1e-6));
  EXPECT_EQ(runCli({"convert", in.string(), m.string(), "--bvh-unit", "0"}).code, 1);
}
