// identify, sweep and align through the real binary on the bundled demo takes.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>

using md::test::runCli;
namespace json = md::json;

namespace {
std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }
}  // namespace

TEST(cli_Identify, JsonHoldsScoresAndRanking) {
  auto r =
      runCli({"identify", "--reference", demo("15.c3d"), "--reference-segments", demo("15.csv"),
              "--target", demo("15.c3d"), "--criterion", "velocity", "--markers", "3", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto v = json::parse(r.out);
  for (const char* k :
       {"rate", "top1", "balanced", "references", "skipped", "criterion", "markers", "ranking"})
    EXPECT_NE(v.find(k), nullptr) << k;
  EXPECT_EQ(v.at("criterion").asString(), "velocity");
  EXPECT_EQ(v.at("markers").asInt(), 3);
  const auto& ranking = v.at("ranking").asArray();
  ASSERT_EQ(ranking.size(), 21u);  // 15.csv: 21 clips; the sibling 15.csv is used for the target
  const auto& first = ranking[0];
  EXPECT_EQ(first.at("label").asString(), "C-1");
  EXPECT_EQ(first.at("start_frame").asInt(), 1105);
  const auto& targets = first.at("targets").asArray();
  ASSERT_EQ(targets.size(), 20u);
  for (size_t i = 1; i < targets.size(); ++i)
    EXPECT_LE(targets[i - 1].at("cost").asNumber(), targets[i].at("cost").asNumber());
  EXPECT_EQ(v.at("references").asInt() + v.at("skipped").asInt(), 21);
  const double rate = v.at("rate").asNumber();
  EXPECT_GE(rate, 0.0);
  EXPECT_LE(rate, 100.0);
}

TEST(cli_Identify, BadArgumentsExitOneAndRefusedFilesExitTwo) {
  EXPECT_EQ(runCli({"identify"}).code, 1);
  EXPECT_EQ(runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"),
                    "--criterion", "nonsense"})
                .code,
            1);
  EXPECT_EQ(runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"),
                    "--markers", "0"})
                .code,
            1);
  auto r = runCli({"identify", "--reference", "/nonexistent/a.c3d", "--reference-segments",
                   demo("15.csv"), "--target", demo("15.c3d")});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/a.c3d"), std::string::npos) << r.err;
  EXPECT_EQ(md::test::lineCount(r.err), 1) << r.err;
}

TEST(cli_Identify, AutoSaysWhatItChoseAndWhy) {
  // The expert's repeated figures only: the calibration's work, not its wording, grows with the
  // rest.
  const md::test::ScratchDir dir("auto-says");
  const auto repeats = dir.path / "15-repeats.csv";
  md::test::keepSegments(demo("15.csv"), repeats, {"C-1", "C-2", "C-10", "C-11"});
  const std::vector<std::string> args = {"identify",
                                         "--reference",
                                         demo("15.c3d"),
                                         "--reference-segments",
                                         repeats.string(),
                                         "--target",
                                         demo("ll_qq_02_2.c3d"),
                                         "--criterion",
                                         "auto"};
  const auto text = runCli(args);
  ASSERT_EQ(text.code, 0) << text.err;
  // Learnt from performer B's own repeats: C-1, C-2, C-10 and C-11, twice each.
  const auto at = text.out.find("\nauto: ");
  ASSERT_NE(at, std::string::npos) << text.out;
  const std::string line = text.out.substr(at + 1, text.out.find('\n', at + 1) - at - 1);
  EXPECT_NE(line.find("chosen from 8 repeated reference motions of 4 figures"), std::string::npos)
      << line;
  auto withJson = args;
  withJson.push_back("--json");
  const auto j = runCli(withJson);
  ASSERT_EQ(j.code, 0) << j.err;
  const auto v = json::parse(j.out);
  EXPECT_EQ(v.at("choice").asString(), line);
  EXPECT_NE(v.at("criterion").asString(), "auto");  // the criterion used
  EXPECT_EQ(runCli({"sweep", "--reference", demo("15.c3d"), "--target", demo("15.c3d"),
                    "--criteria", "distance,auto"})
                .code,
            1);
}

TEST(cli_Sweep, JsonListsEveryCriterionAndMarkerCount) {
  auto r = runCli({"sweep", "--reference", demo("15.c3d"), "--target", demo("15.c3d"), "--criteria",
                   "distance,angle-variance", "--max-markers", "3", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = json::parse(r.out);
  const auto& rows = doc.at("results").asArray();
  ASSERT_EQ(rows.size(), 5u);  // distance n=1..3, angle-variance n=2..3
  EXPECT_EQ(rows[0].at("criterion").asString(), "distance");
  EXPECT_EQ(rows[0].at("markers").asInt(), 1);
  EXPECT_EQ(rows[3].at("criterion").asString(), "angle-variance");
  EXPECT_EQ(rows[3].at("markers").asInt(), 2);
  for (const auto& row : rows)
    for (const char* k : {"rate", "top1", "balanced"}) EXPECT_TRUE(row.at(k).isNumber());
}

TEST(cli_Align, JsonHasPathAndPerMarkerDifferences) {
  auto r = runCli({"align", demo("15.c3d"), "--segment", "3032..3178", demo("ll_qq_02_2.c3d"),
                   "--segment", "C-10", "--criterion", "distance", "--markers", "3", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto v = json::parse(r.out);
  const auto& path = v.at("path").asArray();
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front().asArray()[0].asInt(), 0);
  EXPECT_EQ(path.back().asArray()[0].asInt(), 3178 - 3032);
  EXPECT_EQ(path.back().asArray()[1].asInt(), 2520 - 2364);  // C-10 of ll_qq_02_2: 2364..2520
  const auto& markers = v.at("markers").asArray();
  ASSERT_EQ(markers.size(), 3u);
  for (const auto& m : markers)
    EXPECT_EQ(v.at("per_marker").at(m.asString()).asArray().size(), path.size());
  EXPECT_NEAR(v.at("normalized_cost").asNumber(),
              v.at("cost").asNumber() / ((3178 - 3032 + 1) + (2520 - 2364 + 1)), 1e-6);
  // Whole takes too (the per-marker quantities come with the one alignment).
  r = runCli({"align", demo("15.c3d"), demo("ll_qq_02_2.c3d"), "--markers", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  v = json::parse(r.out);
  const size_t wholePath = v.at("path").asArray().size();
  EXPECT_GT(wholePath, 5128u);
  ASSERT_EQ(v.at("markers").asArray().size(), 2u);
  for (const auto& m : v.at("markers").asArray()) {
    const auto& along = v.at("per_marker").at(m.asString()).asArray();
    ASSERT_EQ(along.size(), wholePath) << m.asString();
    EXPECT_TRUE(along[wholePath / 2].isNumber());
  }
  EXPECT_EQ(runCli({"align", demo("15.c3d"), "--segment", "10..5", demo("15.c3d")}).code, 1);
  EXPECT_EQ(runCli({"align", demo("15.c3d")}).code, 1);
}

TEST(cli_Identify, WeightsSetTheCombinedCriterionsTerms) {
  // combined with the single term distance=1 is distance divided by a constant
  // scale: the same ranking and rate as --criterion distance.
  const std::vector<std::string> base = {
      "identify",  "--reference", demo("15.c3d"), "--target", demo("ll_qq_02_2.c3d"),
      "--markers", "4",           "--mirror",     "on",       "--json"};
  auto run = [&](std::vector<std::string> extra) {
    auto args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    auto r = runCli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(r.out);
  };
  auto order = [](const json::Value& v) {
    std::vector<int64_t> starts;
    for (const auto& t : v.at("ranking").asArray()[0].at("targets").asArray())
      starts.push_back(t.at("start_frame").asInt());
    return starts;
  };
  const auto distance = run({"--criterion", "distance"});
  const auto single = run({"--criterion", "combined", "--weights", "distance=1"});
  EXPECT_EQ(single.at("criterion").asString(), "combined");
  EXPECT_DOUBLE_EQ(single.at("rate").asNumber(), distance.at("rate").asNumber());
  EXPECT_EQ(order(single), order(distance));
  // Another weighting is another criterion.
  const auto mixed =
      run({"--criterion", "combined", "--weights", "distance=1,acceleration=0.5,angle=2"});
  const auto defaults = run({"--criterion", "combined"});
  EXPECT_NE(order(mixed), order(single));
  EXPECT_NE(mixed.at("ranking").asArray()[0].at("targets").asArray()[0].at("cost").asNumber(),
            defaults.at("ranking").asArray()[0].at("targets").asArray()[0].at("cost").asNumber());
}

TEST(cli_Identify, BadWeightsAndMirrorChoiceNameTheOption) {
  for (const char* bad : {"distance", "speed=1", "distance=-1", "distance=x",
                          "distance=1,distance=2", "distance=0", "combined=1"}) {
    auto r = runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"),
                     "--criterion", "combined", "--weights", bad});
    EXPECT_EQ(r.code, 1) << bad;
    EXPECT_NE(r.err.find("--weights"), std::string::npos) << bad << ": " << r.err;
  }
  auto r = runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"),
                   "--mirror-choice", "frame"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--mirror-choice"), std::string::npos) << r.err;
  r = runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"), "--mirror",
              "on", "--mirror-choice", "take"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--mirror-choice applies only with --mirror either"), std::string::npos)
      << r.err;
}

TEST(cli_Identify, TakeLevelMirroringReportsItsDecisions) {
  auto r = runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("ll_qq_02_2.c3d"),
                   "--mirror", "either", "--mirror-choice", "take", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  const auto& d = v.at("mirror_decisions").asArray();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].at("reference_file").asString(), demo("15.c3d"));
  EXPECT_EQ(d[0].at("target_file").asString(), demo("ll_qq_02_2.c3d"));
  EXPECT_NO_THROW(d[0].at("reflected").asBool());
  auto plain = runCli({"identify", "--reference", demo("15.c3d"), "--target",
                       demo("ll_qq_02_2.c3d"), "--mirror", "off", "--json"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(json::parse(plain.out).find("mirror_decisions"), nullptr);
}
