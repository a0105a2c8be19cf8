// CSV export: exact text for a small take (header, frame numbers, time,
// gaps), column-name quoting, and atomic writing.
#include "TestData.h"
#include "io/CsvExport.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

using md::Take;

Take small() {
  Take t;
  t.name = "small";
  t.rate_hz = 100.0;
  t.first_frame = 10;
  t.labels = {"S:LASI", "RTOE"};
  t.names = {"LASI", "RTOE"};
  t.resize(3, 2);
  t.positions.row(0) << 1, 2, 3, 4, 5, 6;
  t.positions.row(1) << 1.5, -2.25, 3, 0, 0, 0;
  t.positions.row(2) << 1e-7, 2, 3, 4, 5, 6.0000004;
  t.valid << true, true, true, false, true, true;
  t.positions.block(1, 3, 1, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
  return t;
}

TEST(CsvExport, WritesHeaderFramesTimesAndGaps) {
  const std::string expected =
      "frame,time_s,S:LASI_x,S:LASI_y,S:LASI_z,RTOE_x,RTOE_y,RTOE_z\n"
      "10,0.090000,1.000000,2.000000,3.000000,4.000000,5.000000,6.000000\n"
      "11,0.100000,1.500000,-2.250000,3.000000,,,\n"
      "12,0.110000,0.000000,2.000000,3.000000,4.000000,5.000000,6.000000\n";
  EXPECT_EQ(md::io::formatCsv(small()), expected);
}

TEST(CsvExport, QuotesAwkwardNamesAndNamesBlankLabels) {
  Take t = small();
  t.labels = {"a,b", ""};
  t.rate_hz = 0;  // unknown rate: empty time cells
  const std::string csv = md::io::formatCsv(t);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header, "frame,time_s,\"a,b_x\",\"a,b_y\",\"a,b_z\",marker2_x,marker2_y,marker2_z");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 4), "10,,");
  t.labels = {"say \"hi\"", "x"};
  EXPECT_EQ(md::io::formatCsv(t).substr(13, 14), "\"say \"\"hi\"\"_x\"");
}

TEST(CsvExport, WritesAtomically) {
  const auto dir = md::test::tempDir("csv");
  const auto p = dir / "out.csv";
  std::ofstream(p) << "old content";
  md::io::writeCsv(small(), p);
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), md::io::formatCsv(small()));
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "no temporary file left behind";
  EXPECT_THROW(md::io::writeCsv(small(), dir / "no" / "such" / "dir.csv"), std::runtime_error);
  Take bad = small();
  bad.valid.resize(2, 2);
  EXPECT_THROW(md::io::writeCsv(bad, dir / "bad.csv"), std::invalid_argument);
}

}  // namespace
