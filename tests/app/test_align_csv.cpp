// `motiondiff-cli align --csv FILE` through the real binary: the GUI's
// difference table (every marker by display name, mm), a row per path point
// matching the JSON path, and a bad destination fails cleanly.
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

TEST(cli_AlignCsv, WritesTheGuisDifferenceTableOneRowPerPathPoint) {
  const auto dir = md::test::tempDir("align-csv");
  const auto csv = dir / "table.csv";
  auto r = runCli({"align", demo("15.c3d"), "--segment", "3032..3178", demo("ll_qq_02_2.c3d"),
                   "--segment", "C-10", "--criterion", "distance", "--markers", "3", "--json",
                   "--csv", csv.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  const auto& path = v.at("path").asArray();
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), path.size() + 1);  // header + one per path point
  // Every marker of the novice's take (41), by display name and label, in mm:
  // the table File > Export difference table writes, not the attention markers.
  ASSERT_EQ(rows[0].size(), 4u + 41u);
  EXPECT_EQ(rows[0][0], "path_index");
  EXPECT_EQ(rows[0][3], "reference_time_s");
  int lwrb = -1;
  for (size_t k = 4; k < rows[0].size(); ++k) {
    EXPECT_NE(rows[0][k].find(" (mm)"), std::string::npos) << rows[0][k];
    if (rows[0][k].rfind("left wrist (ulnar) [LWRB", 0) == 0) lwrb = static_cast<int>(k);
  }
  ASSERT_GE(lwrb, 0) << "display names with the label in brackets";
  const int64_t refStart = v.at("reference").at("start_frame").asInt();
  const int64_t tgtStart = v.at("target").at("start_frame").asInt();
  for (size_t p : {size_t{0}, path.size() / 2, path.size() - 1}) {
    const auto& row = rows[p + 1];
    ASSERT_EQ(row.size(), rows[0].size());
    EXPECT_EQ(std::stoll(row[0]), static_cast<long long>(p));
    const int64_t i = path[p].asArray()[0].asInt(), j = path[p].asArray()[1].asInt();
    EXPECT_EQ(std::stoll(row[1]), refStart + i);
    EXPECT_EQ(std::stoll(row[2]), tgtStart + j);
    EXPECT_NEAR(std::stod(row[3]), (refStart + i) / 80.0, 1e-4);  // the demo takes: 80 Hz
  }
  // The column means are the markers that differ most, as `compare` lists them.
  const auto c =
      runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "3032..3178",
              "--target-segment", "C-10", "--criterion", "distance", "--markers", "3", "--json"});
  ASSERT_EQ(c.code, 0) << c.err;
  const json::Value cv = json::parse(c.out);
  const auto& top = cv.at("top_differences").asArray().at(0);
  size_t col = 0;
  for (size_t k = 4; k < rows[0].size(); ++k)
    if (rows[0][k] == top.at("title").asString() + " (mm)") col = k;
  ASSERT_GT(col, 0u) << top.at("title").asString();
  double sum = 0;
  size_t n = 0;
  for (size_t p = 1; p < rows.size(); ++p)
    if (!rows[p][col].empty()) sum += std::stod(rows[p][col]), ++n;
  ASSERT_GT(n, 0u);
  EXPECT_NEAR(sum / static_cast<double>(n), top.at("mean_mm").asNumber(), 0.006);
  // Without --json the text report still comes, and the file is rewritten.
  r = runCli({"align", demo("15.c3d"), "--segment", "3032..3178", demo("ll_qq_02_2.c3d"),
              "--segment", "C-10", "--criterion", "velocity", "--markers", "2", "--csv",
              csv.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("mean difference"), std::string::npos);
  const auto again = readCsv(csv);
  ASSERT_GT(again.size(), 1u);  // its own path
  EXPECT_EQ(again[0].size(), rows[0].size()) << "every marker whatever the criterion";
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
