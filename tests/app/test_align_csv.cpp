// `motiondiff-cli align --csv FILE` through the real binary: the difference
// table has a row per path point matching the JSON path and per_marker
// values, and a bad destination fails cleanly.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using md::test::runCli;
namespace json = md::json;

namespace {

std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(std::move(cells));
  }
  return rows;
}

}  // namespace

TEST(cli_AlignCsv, WritesOneRowPerPathPointWithEachMarkersDifference) {
  const auto dir = md::test::tempDir("align-csv");
  const auto csv = dir / "table.csv";
  auto r = runCli({"align", demo("15.c3d"), "--segment", "3032..3178", demo("ll_qq_02_2.c3d"),
                   "--segment", "C-10", "--criterion", "distance", "--markers", "3", "--json",
                   "--csv", csv.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  const auto& path = v.at("path").asArray();
  const auto& markers = v.at("markers").asArray();
  ASSERT_EQ(markers.size(), 3u);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), path.size() + 1);  // header + one per path point
  ASSERT_EQ(rows[0].size(), 4u + markers.size());
  EXPECT_EQ(rows[0][0], "path_index");
  EXPECT_EQ(rows[0][3], "reference_time_s");
  EXPECT_EQ(rows[0][4], markers[0].asString() + " (mm)");
  const int64_t refStart = v.at("reference").at("start_frame").asInt();
  const int64_t tgtStart = v.at("target").at("start_frame").asInt();
  const auto& first = v.at("per_marker").at(markers[0].asString()).asArray();
  for (size_t p : {size_t{0}, path.size() / 2, path.size() - 1}) {
    const auto& row = rows[p + 1];
    ASSERT_EQ(row.size(), 4u + markers.size());
    EXPECT_EQ(std::stoll(row[0]), static_cast<long long>(p));
    const int64_t i = path[p].asArray()[0].asInt(), j = path[p].asArray()[1].asInt();
    EXPECT_EQ(std::stoll(row[1]), refStart + i);
    EXPECT_EQ(std::stoll(row[2]), tgtStart + j);
    EXPECT_NEAR(std::stod(row[3]), (refStart + i) / 80.0, 1e-4);  // the demo takes: 80 Hz
    EXPECT_NEAR(std::stod(row[4]), first[p].asNumber(), 0.006);   // two decimals
  }
  // Without --json the text report still comes, and the file is rewritten.
  r = runCli({"align", demo("15.c3d"), "--segment", "3032..3178", demo("ll_qq_02_2.c3d"),
              "--segment", "C-10", "--criterion", "velocity", "--markers", "2", "--csv",
              csv.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("mean difference"), std::string::npos);
  const auto again = readCsv(csv);
  ASSERT_GT(again.size(), 1u);
  ASSERT_EQ(again[0].size(), 6u);
  EXPECT_NE(again[0][4].find("(mm/s)"), std::string::npos) << again[0][4];
  std::filesystem::remove_all(dir);
}

TEST(cli_AlignCsv, AnUnwritableFileFailsWithItsName) {
  auto r = runCli({"align", demo("15.c3d"), "--segment", "3032..3100", demo("ll_qq_02_2.c3d"),
                   "--segment", "C-10", "--csv", "/nonexistent/dir/table.csv"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir/table.csv"), std::string::npos) << r.err;
  EXPECT_EQ(md::test::lineCount(r.err), 1) << r.err;
  EXPECT_EQ(runCli({"align", demo("15.c3d"), demo("15.c3d"), "--csv"}).code, 1);
}
