// `motiondiff-cli info`: runs the real binary (MD_CLI) and checks its output,
// its JSON (parsed with a strict JSON parser) and its exit codes.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

using md::test::CliRun;
using md::test::runCli;
int lines(const std::string& s) { return md::test::lineCount(s); }

}  // namespace

TEST(cli_Info, JsonHasTheKeyFacts) {
  const auto file = md::test::testData("c3d/pc_real.c3d").string();
  const CliRun r = runCli({"info", file, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const md::json::Value v = md::json::parse(r.out);
  EXPECT_EQ(v.at("format").asString(), "c3d");
  EXPECT_DOUBLE_EQ(v.at("rate_hz").asNumber(), 50.0);
  EXPECT_EQ(v.at("first_frame").asInt(), 1);
  EXPECT_EQ(v.at("frames").asInt(), 89);
  EXPECT_NEAR(v.at("duration_s").asNumber(), 89 / 50.0, 1e-9);
  const auto& markers = v.at("markers").asArray();
  ASSERT_EQ(markers.size(), 36u);  // 75 labels stored, 36 used
  EXPECT_EQ(markers[0].asString(), "RFT1");
  ASSERT_EQ(v.at("gaps").asArray().size(), 36u);
  EXPECT_EQ(v.at("gaps").asArray()[0].asInt(), 28);  // RFT1 missing in 28 frames
  EXPECT_EQ(v.at("names").asArray().size(), 36u);
  EXPECT_EQ(v.at("units").asString(), "mm");
  EXPECT_EQ(v.at("vertical").asString(), "z");
  const auto& events = v.at("events").asArray();
  ASSERT_EQ(events.size(), 9u);  // header events (readme: header events)
  EXPECT_EQ(events[0].at("label").asString(), "RHS");
  EXPECT_NEAR(events[0].at("time_s").asNumber(), 0.38, 1e-6);
  EXPECT_EQ(events[0].at("frame").asInt(), 20);
  EXPECT_TRUE(events[0].at("context").isString());
  EXPECT_TRUE(v.at("warnings").isArray());
}

TEST(cli_Info, IntegerFileAgrees) {
  const CliRun a = runCli({"info", "--json", md::test::testData("c3d/pc_int.c3d").string()});
  ASSERT_EQ(a.code, 0) << a.err;
  const auto v = md::json::parse(a.out);
  EXPECT_EQ(v.at("frames").asInt(), 89);
  EXPECT_EQ(v.at("markers").asArray().size(), 36u);
}

TEST(cli_Info, TextOutput) {
  const CliRun r = runCli({"info", md::test::testData("c3d/pc_real.c3d").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"c3d", "50 Hz", "89", "RFT1", "mm", "RHS"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_TRUE(r.err.empty());
}

TEST(cli_Info, RefusedFilesExitTwoWithOneLine) {
  const auto dir = md::test::tempDir("cli-info-refused");
  std::ofstream(dir / "empty.c3d").close();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "missing.c3d").string(), "no such file"},
      {dir.string(), "directory"},
      {(dir / "empty.c3d").string(), "empty"},
      {md::test::testData("c3d/pc_real_truncated.c3d").string(),
       "truncated: header promises 89 frames, file holds 40"},
  };
  for (const auto& [file, problem] : cases) {
    const CliRun r = runCli({"info", file, "--json"});
    EXPECT_EQ(r.code, 2) << file;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  std::filesystem::remove_all(dir);
}

TEST(cli_Info, BadArgumentsExitOneWithUsage) {
  const auto file = md::test::testData("c3d/pc_real.c3d").string();
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"info"}, {"info", "--frobnicate", file}, {"info", file, file}}) {
    const CliRun r = runCli(args);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("usage: motiondiff-cli info"), std::string::npos) << r.err;
  }
  const CliRun help = runCli({"info", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
}

TEST(cli_Info, SharedFilesGapsAndBlankLabels) {
  MD_REQUIRE_SHARED_DATA();
  CliRun r =
      runCli({"info", "--json", md::test::sharedData("choreonet/c3d/mm_tg_03_1.c3d").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  auto v = md::json::parse(r.out);
  int64_t gaps = 0;
  for (const auto& g : v.at("gaps").asArray()) gaps += g.asInt();
  EXPECT_EQ(gaps, 74);
  EXPECT_EQ(v.at("markers").asArray()[0].asString(), "vskvsk:LFHD");
  EXPECT_EQ(v.at("names").asArray()[0].asString(), "LFHD");
  // MotionMonitor: a blank first label is kept as stored; duplicates are kept in order.
  r = runCli(
      {"info", "--json", md::test::sharedData("c3d-org/sample_24/MotionMonitorC3D.c3d").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  v = md::json::parse(r.out);
  EXPECT_EQ(v.at("markers").asArray()[0].asString(), "");
  EXPECT_EQ(v.at("units").asString(), "m");
  r = runCli({"info", "--json", md::test::sharedData("c3d-org/sample_16/giant.c3d").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  v = md::json::parse(r.out);
  EXPECT_EQ(v.at("markers").asArray().size(), 29u);
  // Events from the EVENT group carry contexts.
  r = runCli(
      {"info", "--json", md::test::sharedData("c3d-org/sample_23/Vicon_analysis.c3d").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  v = md::json::parse(r.out);
  ASSERT_FALSE(v.at("events").asArray().empty());
  EXPECT_FALSE(v.at("events").asArray()[0].at("context").asString().empty());
}

// info reads a C3D without its positions (io::summarizeC3d): what it prints
// must still be what the full reader's Take says, file by file, including
// the gap counts (against Take::gapCount) and, for takes without
// POINT:Y_SCREEN, the detected vertical axis.
TEST(cli_Info, JsonEqualsTheFullReadersTake) {
  std::vector<std::filesystem::path> files = {md::test::testData("c3d/pc_real.c3d"),
                                              md::test::testData("c3d/pc_int.c3d")};
  if (md::test::haveSharedData()) {
    files.push_back(md::test::sharedData("choreonet/c3d/15.c3d"));  // no Y_SCREEN, 5,128 frames
    files.push_back(md::test::sharedData("choreonet/c3d/mm_tg_03_1.c3d"));
    files.push_back(md::test::sharedData("c3d-org/sample_24/MotionMonitorC3D.c3d"));
  }
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const md::Take t = md::io::readTake(file);
    const CliRun r = runCli({"info", file.string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto v = md::json::parse(r.out);
    EXPECT_EQ(v.at("frames").asInt(), t.frameCount());
    EXPECT_EQ(v.at("rate_hz").asNumber(), t.rate_hz);
    EXPECT_EQ(v.at("first_frame").asInt(), t.first_frame);
    const auto& markers = v.at("markers").asArray();
    const auto& names = v.at("names").asArray();
    const auto& gaps = v.at("gaps").asArray();
    ASSERT_EQ(markers.size(), t.labels.size());
    ASSERT_EQ(gaps.size(), t.labels.size());
    for (int m = 0; m < t.markerCount(); ++m) {
      EXPECT_EQ(markers[m].asString(), t.labels[m]);
      EXPECT_EQ(names[m].asString(), t.names[m]);
      EXPECT_EQ(gaps[m].asInt(), t.gapCount(m)) << t.labels[m];
    }
    EXPECT_EQ(v.at("vertical").asString(), std::string(1, md::axisName(t.vertical)));
    EXPECT_EQ(v.at("events").asArray().size(), t.events.size());
    const auto& warnings = v.at("warnings").asArray();
    ASSERT_EQ(warnings.size(), t.warnings.size());
    for (size_t i = 0; i < warnings.size(); ++i) EXPECT_EQ(warnings[i].asString(), t.warnings[i]);
  }
}

TEST(cli_Info, TheBvhUnitGivenIsTheOneReadAndANonUnitIsRefusedBriefly) {
  const auto bvh = md::test::testData("bvh/three_joints.bvh").string();
  CliRun r = runCli({"info", bvh, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(md::json::parse(r.out).at("units").asString(), "cm");
  r = runCli({"info", bvh, "--bvh-unit", "in", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(md::json::parse(r.out).at("units").asString(), "in");
  r = runCli({"info", bvh, "--bvh-unit=56.44"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("56.44 mm"), std::string::npos) << r.out;
  r = runCli({"info", bvh, "--bvh-unit", "yards"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--bvh-unit: unknown length unit 'yards'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("usage:"), std::string::npos) << r.err;
}
