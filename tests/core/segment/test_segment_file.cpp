#include "io/ReadError.h"
#include "segment/SegmentFile.h"

#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"

using md::ReadError;
using namespace md::segment;

namespace {
std::filesystem::path writeText(const std::string& name, const std::string& text) {
  auto p = md::test::tempDir("seg") / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}
}  // namespace

TEST(SegmentFile, ReadsLabelsFramesAndKeepsExtraColumns) {
  auto p = writeText("a.csv", "label,start_frame,end_frame,take\nC-1,10,20,C-1-1\n\nC-2,21,40,x\n");
  auto s = readSegments(p);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].label, "C-1");
  EXPECT_EQ(s[0].start, 10);
  EXPECT_EQ(s[0].end, 20);
  EXPECT_EQ(s[0].length(), 11);
  ASSERT_EQ(s[1].extra.size(), 1u);
  EXPECT_EQ(s[1].extra[0].first, "take");
  EXPECT_EQ(s[1].extra[0].second, "x");
}

TEST(SegmentFile, RoundTripsAtomically) {
  std::vector<md::Segment> segs = {{"a,b", 0, 5, {{"take", "t\"1"}}}, {"C", 6, 9, {}}};
  auto p = md::test::tempDir("seg") / "out.csv";
  writeSegments(p, segs);
  auto back = readSegments(p);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], segs[0]);
  EXPECT_EQ(back[0].extra[0].second, "t\"1");
  EXPECT_EQ(back[1], segs[1]);
  // no temporary files left beside it
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(p.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(SegmentFile, ErrorsNameFileAndLine) {
  auto p = writeText("bad.csv", "label,start_frame,end_frame\nA,1,2\nB,x,3\n");
  try {
    readSegments(p);
    FAIL();
  } catch (const ReadError& e) {
    EXPECT_EQ(e.at(), 3);
    EXPECT_NE(std::string(e.what()).find("bad.csv"), std::string::npos);
  }
  EXPECT_THROW(readSegments(writeText("h.csv", "a,b,c\n1,2,3\n")), ReadError);
  EXPECT_THROW(readSegments(writeText("e.csv", "")), ReadError);
  EXPECT_THROW(readSegments(writeText("r.csv", "label,start_frame,end_frame\nA,5,2\n")), ReadError);
  EXPECT_THROW(readSegments(writeText("f.csv", "label,start_frame,end_frame\nA,5\n")), ReadError);
  EXPECT_THROW(readSegments(writeText("o.csv", "label,start_frame,end_frame\nA,5,100\n"), 50),
               ReadError);
  EXPECT_THROW(readSegments(md::test::tempDir("segdir")), ReadError);
  EXPECT_THROW(readSegments("/nonexistent/x.csv"), ReadError);
}

TEST(SegmentFile, ReadsEverySharedSegmentFile) {
  MD_REQUIRE_SHARED_DATA();
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(md::test::sharedData("choreonet/segments"))) {
    auto s = readSegments(e.path());
    EXPECT_FALSE(s.empty()) << e.path();
    for (const auto& seg : s) EXPECT_FALSE(seg.label.empty());
    ++files;
  }
  EXPECT_EQ(files, 12);
  auto b = readSegments(md::test::sharedData("choreonet/segments/15.csv"));
  EXPECT_EQ(b.size(), 21u);
  EXPECT_EQ(b[0].label, "C-1");
  EXPECT_EQ(b[0].start, 1105);
  EXPECT_EQ(b[0].end, 1504);
}

TEST(SegmentFile, ParsesRanges) {
  auto s = parseRange("10..250");
  EXPECT_EQ(s.start, 10);
  EXPECT_EQ(s.end, 250);
  EXPECT_THROW(parseRange("10-250"), std::invalid_argument);
  EXPECT_THROW(parseRange("30..10"), std::invalid_argument);
}

TEST(SegmentFile, ATakesSegmentFileIsItsSiblingCsvWhenThereIsOne) {
  const auto dir = md::test::tempDir("sibling");
  const auto take = dir / "dance.c3d";
  EXPECT_EQ(md::segment::siblingSegmentPath(take), dir / "dance.csv");
  EXPECT_FALSE(md::segment::siblingSegmentFile(take));
  { std::ofstream(dir / "dance.csv") << "label,start_frame,end_frame\n"; }
  ASSERT_TRUE(md::segment::siblingSegmentFile(take));
  EXPECT_EQ(*md::segment::siblingSegmentFile(take), dir / "dance.csv");
  // A folder of that name is not a segment file; a CSV take has none.
  std::filesystem::create_directory(dir / "other.csv");
  EXPECT_FALSE(md::segment::siblingSegmentFile(dir / "other.trc"));
  EXPECT_FALSE(md::segment::siblingSegmentFile(dir / "dance.csv"));
  std::filesystem::remove_all(dir);
}
