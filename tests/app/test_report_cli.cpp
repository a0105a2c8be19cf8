// `motiondiff-cli report` through the real binary: the files of the formats
// asked for, their paths printed; the flag spellings of the takes giving the
// same findings as the positional ones; LABEL#2 picking the second motion of
// that label; clear refusals. The files' contents are checked against the
// analysis, and against the GUI's export, in tests/ui/test_report.cpp.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using md::test::runCli;
namespace fs = std::filesystem;

namespace {

std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

// The report tool is built with the GUI; without it the command says so.
#define SKIP_WITHOUT_REPORT_TOOL(run)                                          \
  if ((run).code != 0 && (run).err.find("not installed") != std::string::npos) \
  GTEST_SKIP() << "the report tool is not built (MOTIONDIFF_BUILD_GUI=OFF)"

}  // namespace

TEST(cli_Report, WritesTheFormatsAskedForAndPrintsTheirPaths) {
  md::test::ScratchDir dir("report-formats");
  const auto r = runCli({"report", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                         "--out", (dir.path / "out").string(), "--formats", "csv, JSON,c3d"});
  SKIP_WITHOUT_REPORT_TOOL(r);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto printed = lines(r.out);
  ASSERT_EQ(printed.size(), 3u) << r.out;
  std::set<std::string> names;
  for (const auto& p : printed) {
    EXPECT_TRUE(fs::is_regular_file(p)) << p;
    EXPECT_GT(fs::file_size(p), 0u) << p;
    names.insert(fs::path(p).filename().string());
  }
  EXPECT_EQ(names, (std::set<std::string>{"values.csv", "findings.json", "aligned.c3d"}));
  // Only those files (no temporaries left), and the summary on stderr.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path / "out"), fs::directory_iterator{}), 3);
  EXPECT_NE(r.err.find("matched C-10 3032..3178"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("findings"), std::string::npos) << r.err;
}

TEST(cli_Report, FlagSpellingsOfTheTakesGiveTheSameFindings) {
  md::test::ScratchDir dir("report-flags");
  const auto a = runCli({"report", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                         "--out", (dir.path / "a").string(), "--formats", "json"});
  SKIP_WITHOUT_REPORT_TOOL(a);
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b =
      runCli({"report", "--reference", demo("15.c3d"), "--reference-segments", demo("15.csv"),
              "--target", demo("ll_qq_02_2.c3d"), "--target-segments", demo("ll_qq_02_2.csv"),
              "--segment", "C-10", "--out", (dir.path / "b").string(), "--formats", "json"});
  ASSERT_EQ(b.code, 0) << b.err;
  const std::string ja = slurp(dir.path / "a" / "findings.json");
  ASSERT_FALSE(ja.empty());
  EXPECT_EQ(ja, slurp(dir.path / "b" / "findings.json"));
  const auto v = md::json::parse(ja);
  EXPECT_FALSE(v.at("findings").asArray().empty());
}

TEST(cli_Report, LabelHashTwoPicksTheSecondMotionOfThatLabel) {
  md::test::ScratchDir dir("report-second");
  // 15.csv: C-10 at 3032..3178, then again at 3339..3488.
  const auto r = runCli({"report", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10#2",
                         "--out", dir.path.string(), "--formats", "csv"});
  SKIP_WITHOUT_REPORT_TOOL(r);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("3339..3488"), std::string::npos) << r.err;
  // The CSV's first row is the motion's first reference frame.
  const auto rows = lines(slurp(dir.path / "values.csv"));
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[1].substr(0, rows[1].find(',', rows[1].find(',') + 1)), "0,3339");
}

TEST(cli_Report, RefusesWhatItCannotDoWithAClearMessage) {
  md::test::ScratchDir dir("report-refusals");
  const std::string out = (dir.path / "out").string();
  const auto bad = runCli({"report", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                           "--out", out, "--formats", "png,bmp"});
  SKIP_WITHOUT_REPORT_TOOL(bad);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("'bmp' is not a format"), std::string::npos) << bad.err;
  const auto noOut =
      runCli({"report", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10"});
  EXPECT_EQ(noOut.code, 1);
  EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;
  const auto odd = runCli({"report", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                           "--out", out, "--formats", "mp4", "--video-width", "641"});
  EXPECT_EQ(odd.code, 1);
  EXPECT_NE(odd.err.find("641"), std::string::npos) << odd.err;
  const auto missing = runCli({"report", (dir.path / "nope.c3d").string(), demo("ll_qq_02_2.c3d"),
                               "--segment", "C-10", "--out", out});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.c3d"), std::string::npos) << missing.err;
  // Nothing was written by the refusals.
  EXPECT_FALSE(fs::exists(out));
}
