// The difference table as CSV (analysis/DifferenceTable.h): header, one row per
// path point, reference time from the frame, empty fields for NaN, quoting,
// atomic writing and refusal of inconsistent input.
#include "TestData.h"
#include "analysis/DifferenceTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace md::analysis {
namespace {

DifferenceTable small() {
  DifferenceTable t;
  t.markers = {"left elbow", "right knee"};
  t.frames = {{100, 40}, {101, 40}, {101, 41}};
  t.reference_rate_hz = 80.0;
  t.values = {12.5, 3.25, 13.0, std::nan(""), 14.126, 0.0};
  return t;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

TEST(DifferenceTable, OneRowPerPathPointAfterTheHeader) {
  const auto l = lines(formatDifferenceTable(small()));
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0],
            "path_index,reference_frame,target_frame,reference_time_s,left elbow (mm),right knee "
            "(mm)");
  EXPECT_EQ(l[1], "0,100,40,1.2500,12.50,3.25");
  EXPECT_EQ(l[2], "1,101,40,1.2625,13.00,");  // NaN: not compared, an empty field
  EXPECT_EQ(l[3], "2,101,41,1.2625,14.13,0.00");
}

TEST(DifferenceTable, QuotesNamesThatNeedItAndNamesTheUnit) {
  DifferenceTable t = small();
  t.markers = {"a,b", "say \"hi\""};
  t.unit = "mm/s";
  const auto l = lines(formatDifferenceTable(t));
  EXPECT_EQ(l[0],
            "path_index,reference_frame,target_frame,reference_time_s,\"a,b (mm/s)\","
            "\"say \"\"hi\"\" (mm/s)\"");
}

TEST(DifferenceTable, RefusesInconsistentInput) {
  DifferenceTable t = small();
  t.values.pop_back();
  EXPECT_THROW(formatDifferenceTable(t), std::invalid_argument);
  t = small();
  t.reference_rate_hz = 0;
  EXPECT_THROW(formatDifferenceTable(t), std::invalid_argument);
  t.reference_rate_hz = std::nan("");
  EXPECT_THROW(formatDifferenceTable(t), std::invalid_argument);
  // An empty path is a header alone, not an error.
  t = small();
  t.frames.clear();
  t.values.clear();
  EXPECT_EQ(lines(formatDifferenceTable(t)).size(), 1u);
}

TEST(DifferenceTable, WritesTheFileAtomically) {
  const auto dir = test::tempDir("difftable");
  const auto path = dir / "table.csv";
  {
    std::ofstream old(path);
    old << "old content\n";
  }
  writeDifferenceTable(path, small());
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), formatDifferenceTable(small()));
  // Nothing but the table is left in the folder (no temporary file).
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  // A bad table leaves the old file as it was.
  DifferenceTable bad = small();
  bad.values.clear();
  EXPECT_THROW(writeDifferenceTable(path, bad), std::invalid_argument);
  EXPECT_EQ(std::filesystem::file_size(path), ss.str().size());
  EXPECT_THROW(writeDifferenceTable(dir / "no" / "such" / "dir.csv", small()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace md::analysis
