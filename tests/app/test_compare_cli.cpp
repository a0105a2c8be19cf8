// `motiondiff-cli compare` through the real binary: what the GUI's Match
// reports (ranking, pair, mirroring, cost, top differences in mm by display
// name), agreeing with `align` on the same pair, and clear errors.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

using md::test::runCli;
namespace json = md::json;

namespace {
std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }
}  // namespace

TEST(cli_Compare, ReportsTheRankingThePairTheMirroringAndTheTopDifferences) {
  const auto r = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                         "--criterion", "distance", "--markers", "4", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  EXPECT_EQ(v.at("mode").asString(), "ranked");
  EXPECT_EQ(v.at("reference").at("label").asString(), "C-10");
  EXPECT_EQ(v.at("reference").at("start_frame").asInt(), 3032);
  EXPECT_EQ(v.at("mirror").at("decided_by").asString(), "take pair");
  const auto& ranking = v.at("ranking").asArray();
  ASSERT_GT(ranking.size(), 5u);
  for (size_t k = 1; k < ranking.size(); ++k)
    EXPECT_LE(ranking[k - 1].at("cost").asNumber(), ranking[k].at("cost").asNumber());
  EXPECT_EQ(v.at("target").at("start_frame").asInt(), ranking[0].at("start_frame").asInt());
  EXPECT_DOUBLE_EQ(v.at("cost").asNumber(), ranking[0].at("cost").asNumber());
  EXPECT_EQ(v.at("target").at("mirrored").asBool(), ranking[0].at("mirrored").asBool());
  const auto& top = v.at("top_differences").asArray();
  ASSERT_EQ(top.size(), 5u);
  for (size_t k = 0; k < top.size(); ++k) {
    EXPECT_FALSE(top[k].at("marker").asString().empty());
    EXPECT_NE(top[k].at("marker").asString(), top[k].at("label").asString())
        << "display names, not labels";
    EXPECT_GE(top[k].at("max_mm").asNumber(), top[k].at("mean_mm").asNumber());
    if (k) {
      EXPECT_GE(top[k - 1].at("mean_mm").asNumber(), top[k].at("mean_mm").asNumber());
    }
  }
  EXPECT_NE(v.at("summary").asString().find("matched C-10 3032..3178 with"), std::string::npos);

  // The text report carries the same summary line and the ranking.
  const auto t = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                         "--criterion", "distance", "--markers", "4"});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find(v.at("summary").asString()), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("ranking (cost, lowest first)"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("markers that differ most"), std::string::npos) << t.out;
}

TEST(cli_Compare, AlignOfTheChosenPairGivesTheSameCostAndPath) {
  const auto c = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-11",
                         "--criterion", "velocity", "--json"});
  ASSERT_EQ(c.code, 0) << c.err;
  const auto v = json::parse(c.out);
  const auto& tgt = v.at("target");
  const std::string range = std::to_string(tgt.at("start_frame").asInt()) + ".." +
                            std::to_string(tgt.at("end_frame").asInt());
  const auto a = runCli({"align", demo("15.c3d"), "--segment", "C-11", demo("ll_qq_02_2.c3d"),
                         "--segment", range, "--criterion", "velocity", "--json"});
  ASSERT_EQ(a.code, 0) << a.err;
  const auto av = json::parse(a.out);
  EXPECT_DOUBLE_EQ(av.at("normalized_cost").asNumber(), v.at("normalized_cost").asNumber());
  EXPECT_EQ(av.at("mirrored").asBool(), tgt.at("mirrored").asBool());
  EXPECT_EQ(av.at("path").asArray().size(), static_cast<size_t>(v.at("path_length").asInt()));
}

TEST(cli_Compare, WholeTakesAndAnUnsegmentedTarget) {
  const auto w = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--whole",
                         "--criterion", "distance", "--markers", "2", "--mirror", "off", "--json"});
  ASSERT_EQ(w.code, 0) << w.err;
  const auto wv = json::parse(w.out);
  EXPECT_EQ(wv.at("mode").asString(), "whole takes");
  EXPECT_DOUBLE_EQ(wv.at("band_percent").asNumber(), 10.0);
  EXPECT_EQ(wv.at("reference").at("start_frame").asInt(), 0);

  // A copy of the novice's take without its segment file: searched.
  const auto dir = md::test::tempDir("compare-search");
  std::filesystem::copy_file(md::test::demoFile("ll_qq_02_2.c3d"), dir / "plain.c3d");
  const auto s =
      runCli({"compare", demo("15.c3d"), (dir / "plain.c3d").string(), "--segment", "C-10",
              "--criterion", "distance", "--mirror", "on", "--count", "3", "--json"});
  ASSERT_EQ(s.code, 0) << s.err;
  const auto sv = json::parse(s.out);
  EXPECT_EQ(sv.at("mode").asString(), "searched");
  EXPECT_EQ(sv.at("cost_name").asString(), "search cost");
  ASSERT_EQ(sv.at("ranking").asArray().size(), 3u);
  EXPECT_EQ(sv.at("target").at("label").asString(), "found 1");
  std::filesystem::remove_all(dir);
}

TEST(cli_Compare, BadArgumentsSayWhatIsWrongAndWhatIsValid) {
  auto r = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10",
                   "--criterion", "speed"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("'speed' is not a criterion"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("distance, distance-variance"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("usage:"), std::string::npos) << "the value error, not the whole help";
  r = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--segment"), std::string::npos) << r.err;
  r = runCli({"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-99"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("C-99"), std::string::npos) << r.err;
  r = runCli(
      {"compare", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--segment", "C-10", "--markers", "0"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("criterion.markers"), std::string::npos) << r.err;
  r = runCli({"compare", "/nonexistent/a.c3d", demo("ll_qq_02_2.c3d"), "--whole"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/a.c3d"), std::string::npos) << r.err;
}

TEST(cli_Compare, ALabelWithAnIndexPicksThatRepeat) {
  // 15.csv has C-10 twice (3032..3178 and 3339..3488): C-10#2 is the second.
  const auto two = runCli({"compare", demo("15.c3d"), demo("15.c3d"), "--segment", "C-10#2",
                           "--criterion", "distance", "--json"});
  ASSERT_EQ(two.code, 0) << two.err;
  const auto v = json::parse(two.out);
  EXPECT_EQ(v.at("reference").at("start_frame").asInt(), 3339);
  // Against its own take it finds itself, never reflected.
  EXPECT_EQ(v.at("target").at("start_frame").asInt(), 3339);
  EXPECT_EQ(v.at("mirror").at("decided_by").asString(), "same take");
  const auto three = runCli({"compare", demo("15.c3d"), demo("15.c3d"), "--segment", "C-10#3"});
  EXPECT_EQ(three.code, 1);
  EXPECT_NE(three.err.find("labelled 'C-10', not 3"), std::string::npos) << three.err;
}

TEST(cli_Compare, AutoNamesTheCriterionItUsed) {
  // Text and JSON give the criterion and n the alignment used, as identify
  // does; the "auto:" line says why.
  const md::test::ScratchDir dir("auto-names");
  const auto repeats = dir.path / "15-repeats.csv";
  md::test::keepSegments(demo("15.csv"), repeats, {"C-1", "C-10"});  // the least that calibrates
  const std::vector<std::string> args = {"compare",
                                         demo("15.c3d"),
                                         demo("ll_qq_02_2.c3d"),
                                         "--reference-segments",
                                         repeats.string(),
                                         "--segment",
                                         "C-1",
                                         "--criterion",
                                         "auto"};
  const auto text = runCli(args);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_EQ(text.out.find("criterion auto"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nauto: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("chosen from 4 repeated reference motions of 2 figures"),
            std::string::npos)
      << text.out;
  auto withJson = args;
  withJson.push_back("--json");
  const auto j = runCli(withJson);
  ASSERT_EQ(j.code, 0) << j.err;
  const auto v = md::json::parse(j.out);
  EXPECT_NE(v.at("criterion").asString(), "auto");
  const std::string first = text.out.substr(0, text.out.find('\n'));
  EXPECT_EQ(first, "criterion " + v.at("criterion").asString() + ", " +
                       std::to_string(v.at("markers").asInt()) + " attention markers");
}

TEST(cli_Compare, TheBvhUnitScalesEveryDistanceAndOnlyThat) {
  // Two game-rig BVH takes read in inches instead of centimetres: the same
  // path, every distance and the distance cost 2.54 times larger.
  MD_REQUIRE_SHARED_DATA();
  const std::string a =
      md::test::sharedData("bandai/bvh/dataset-2_raise-up-both-hands_masculine_001.bvh").string();
  const std::string b =
      md::test::sharedData("bandai/bvh/dataset-2_raise-up-both-hands_masculine_002.bvh").string();
  const std::vector<std::string> args = {"compare",     a,          b,       "--whole",
                                         "--criterion", "distance", "--json"};
  auto inches = args;
  inches.insert(inches.end(), {"--bvh-unit", "in"});
  const auto rc = runCli(args), ri = runCli(inches);
  ASSERT_EQ(rc.code, 0) << rc.err;
  ASSERT_EQ(ri.code, 0) << ri.err;
  const auto c = md::json::parse(rc.out), i = md::json::parse(ri.out);
  EXPECT_EQ(i.at("path_length").asInt(), c.at("path_length").asInt());
  EXPECT_NEAR(i.at("cost").asNumber(), 2.54 * c.at("cost").asNumber(),
              1e-9 * i.at("cost").asNumber());
  const auto& dc = c.at("top_differences").asArray();
  const auto& di = i.at("top_differences").asArray();
  ASSERT_EQ(dc.size(), di.size());
  ASSERT_FALSE(dc.empty());
  for (size_t k = 0; k < dc.size(); ++k) {
    EXPECT_EQ(di[k].at("label").asString(), dc[k].at("label").asString());
    EXPECT_NEAR(di[k].at("mean_mm").asNumber(), 2.54 * dc[k].at("mean_mm").asNumber(), 1e-6);
  }
}

TEST(cli_Compare, AnAngleCriterionWithoutCommonJointsIsRefusedBriefly) {
  // Two OpenSim gait takes of different marker sets (a PSIS pelvis against a
  // sacrum): every joint is defined from other landmarks, so none is kept. An
  // angle match would cost 0 ("identical"); it is refused, in one short line
  // per reason, and the marker criteria still work.
  MD_REQUIRE_SHARED_DATA();
  const std::string a =
      md::test::sharedData("trc/Pipelines/Rajagopal/ExpData/motion_capture_walk.trc").string();
  const std::string b =
      md::test::sharedData("trc/Pipelines/Gait2354_Simbody/subject01_walk1.trc").string();
  auto r = runCli({"compare", a, b, "--whole", "--criterion", "angle"});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("criterion angle: the takes have no joint angle in common"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("usage:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("motion_capture_walk.trc: 10 joints left out (defined from other "
                       "landmarks in subject01_walk1.trc): "),
            std::string::npos)
      << r.err;
  r = runCli({"align", a, b, "--criterion", "angle-variance"});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("no joint angle in common"), std::string::npos) << r.err;
  r = runCli({"compare", a, b, "--whole", "--criterion", "distance"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("matched the whole takes"), std::string::npos) << r.out;
}
