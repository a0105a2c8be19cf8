// segment through the real binary: the demo take labelled from its own
// figures (which must come back exactly), written as a segment file that
// identify reads, cut automatically, and on the beats of given music.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"
#include "segment/SegmentFile.h"

#include <gtest/gtest.h>

#include <cmath>

using md::test::runCli;
namespace json = md::json;

namespace {
std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }
}  // namespace

TEST(cli_Segment, LabelsATakeFromItsOwnFiguresAndWritesASegmentFileIdentifyReads) {
  const auto dir = md::test::tempDir("segment-cli");
  const std::string out = (dir / "proposed.csv").string();
  auto r = runCli({"segment", demo("15.c3d"), "--like", demo("15.c3d"), "--json", "--out", out,
                   "--score-against", demo("15.csv")});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  const auto& segs = v.at("segments").asArray();
  const auto truth = md::segment::readSegments(demo("15.csv"));
  ASSERT_EQ(segs.size(), truth.size());
  for (size_t k = 0; k < segs.size(); ++k) {
    EXPECT_EQ(segs[k].at("label").asString(), truth[k].label);
    EXPECT_NEAR(double(segs[k].at("start_frame").asInt()), double(truth[k].start), 2.0);
    EXPECT_NEAR(double(segs[k].at("end_frame").asInt()), double(truth[k].end), 2.0);
    const double score = segs[k].at("score").asNumber();
    EXPECT_TRUE(score > 0 && score <= 1) << score;
    if (k > 0) {
      EXPECT_GT(segs[k].at("start_frame").asInt(), segs[k - 1].at("end_frame").asInt());
    }
  }
  EXPECT_DOUBLE_EQ(v.at("score").at("segments").at("f1").asNumber(), 1.0);
  EXPECT_EQ(v.at("score").at("tolerance_frames").asInt(), 20);  // 0.25 s at 80 Hz

  // The file is a segment file: identify takes it as the target's segments.
  const auto written = md::segment::readSegments(out);
  EXPECT_EQ(written.size(), truth.size());
  r = runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"),
              "--target-segments", out, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(json::parse(r.out).at("rate").asNumber(), 90.0);
}

TEST(cli_Segment, CutsAutomaticallyWithinMaxAndOnBeats) {
  auto r = runCli({"segment", demo("ll_qq_02_2.c3d"), "--auto", "--max", "6", "--json", "--bpm",
                   "124", "--first-beat", "0.2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  const auto& segs = v.at("segments").asArray();
  ASSERT_FALSE(segs.empty());
  EXPECT_LE(segs.size(), 6u);
  const double rate = v.at("rate_hz").asNumber(), period = 60.0 / 124.0;
  const int64_t frames = v.at("frames").asInt();
  for (const auto& s : segs) {
    EXPECT_FALSE(s.at("label").asString().empty());
    // Both ends on a beat: start, and the frame after the end (unless the
    // take ends first).
    EXPECT_LT(s.at("end_frame").asInt(), frames);
    for (int64_t f : {s.at("start_frame").asInt(), s.at("end_frame").asInt() + 1}) {
      if (f == frames) continue;
      const double beats = (double(f) / rate - 0.2) / period;
      EXPECT_NEAR(beats, std::round(beats), 0.5 / (rate * period) + 1e-9) << f;
    }
  }
  r = runCli({"segment", demo("ll_qq_02_2.c3d"), "--auto"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cut automatically"), std::string::npos);
}

TEST(cli_Segment, RefusesContradictoryOrIncompleteOptions) {
  auto r = runCli({"segment", demo("15.c3d")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--like"), std::string::npos) << r.err;
  r = runCli({"segment", demo("15.c3d"), "--auto", "--like", demo("15.c3d")});
  EXPECT_EQ(r.code, 1);
  r = runCli({"segment", demo("15.c3d"), "--auto", "--bpm", "120"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--first-beat"), std::string::npos) << r.err;
  r = runCli({"segment", demo("15.c3d"), "--auto", "--bpm", "-5", "--first-beat", "0"});
  EXPECT_EQ(r.code, 1);
  r = runCli({"segment", demo("15.c3d"), "--like", demo("15.c3d"), "--method", "guess"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;
  r = runCli({"segment", demo("15.c3d"), "--auto", "--max", "-1"});
  EXPECT_EQ(r.code, 1);
  // A reference without segments cannot label anything.
  r = runCli(
      {"segment", demo("15.c3d"), "--like", md::test::sharedData("choreonet/c3d/1.c3d").string()});
  EXPECT_NE(r.code, 0);
  r = runCli({"segment", "/nonexistent/take.c3d", "--auto"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/take.c3d"), std::string::npos) << r.err;
}
