// `motiondiff-cli project`: a saved project on the bundled demo takes is
// reported with the same numbers `align` gives for its pair (one engine),
// the closest target motion is found when none was picked, the project's own
// segments are used, notes are mapped along the path, and bad projects are
// refused naming the file.
#include "CliRun.h"
#include "TestData.h"
#include "analysis/Project.h"
#include "io/Json.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using md::test::runCli;
namespace json = md::json;

namespace {

fs::path demo(const std::string& f) { return md::test::demoFile(f); }

// The demo's partners dance mirror images: compare reflected, by distance
// (as `motiondiff --demo` does).
md::analysis::Project demoProject() {
  md::analysis::Project p;
  p.reference.file = demo("15.c3d");
  p.target.file = demo("ll_qq_02_2.c3d");
  p.settings.criterion.criterion = md::features::Criterion::Distance;
  p.settings.criterion.markers = 6;
  p.settings.mirror = md::analysis::MatchSettings::Mirror::On;
  p.reference.notes = {{10, "before the pair"}, {3100, "arms too low"}};
  p.target.notes = {{2400, "late turn"}};
  p.pair.reference = md::Segment{"C-10", 3032, 3178, {}};
  return p;
}

fs::path save(const md::analysis::Project& p, const std::string& tag) {
  const fs::path file = md::test::tempDir(tag) / "session.motiondiff";
  md::analysis::writeProject(file, p);
  return file;
}

}  // namespace

TEST(cli_Project, PickedPairMatchesAlignAndMapsNotes) {
  auto p = demoProject();
  p.pair.target = md::Segment{"C-10", 2364, 2520, {}};
  const fs::path file = save(p, "cli-project-picked");
  const auto r = runCli({"project", file.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  EXPECT_EQ(v.at("criterion").asString(), "distance");
  EXPECT_EQ(v.at("mirror").asString(), "on");
  EXPECT_EQ(v.at("target").at("start_frame").asInt(), 2364);
  EXPECT_TRUE(v.at("target").at("picked").asBool());
  EXPECT_EQ(v.at("top_markers").asArray().size(), 5u);
  const auto& top = v.at("top_markers").asArray();
  for (size_t i = 1; i < top.size(); ++i)
    EXPECT_GE(top[i - 1].at("mean").asNumber(), top[i].at("mean").asNumber());

  // `align` with the same pair and options: the same engine, the same numbers.
  const auto a = runCli({"align", demo("15.c3d").string(), "--segment", "3032..3178",
                         demo("ll_qq_02_2.c3d").string(), "--segment", "2364..2520", "--criterion",
                         "distance", "--markers", "6", "--mirror", "on", "--json"});
  ASSERT_EQ(a.code, 0) << a.err;
  const auto av = json::parse(a.out);
  EXPECT_DOUBLE_EQ(v.at("normalized_cost").asNumber(), av.at("normalized_cost").asNumber());
  EXPECT_EQ(static_cast<size_t>(v.at("path_length").asInt()), av.at("path").asArray().size());

  const auto& refNotes = v.at("notes").at("reference").asArray();
  ASSERT_EQ(refNotes.size(), 2u);
  EXPECT_TRUE(refNotes[0].at("aligned_frame").isNull()) << "frame 10 is outside the pair";
  const int64_t mapped = refNotes[1].at("aligned_frame").asInt();
  EXPECT_GE(mapped, 2364);
  EXPECT_LE(mapped, 2520);
  EXPECT_EQ(refNotes[1].at("text").asString(), "arms too low");
  const auto info = runCli({"info", demo("15.c3d").string(), "--json"});
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_NEAR(refNotes[1].at("time_s").asNumber(),
              3100.0 / json::parse(info.out).at("rate_hz").asNumber(), 1e-9);
  const auto& tgtNotes = v.at("notes").at("target").asArray();
  ASSERT_EQ(tgtNotes.size(), 1u);
  EXPECT_GE(tgtNotes[0].at("aligned_frame").asInt(), 3032);
  EXPECT_LE(tgtNotes[0].at("aligned_frame").asInt(), 3178);

  const auto t = runCli({"project", file.string()});
  ASSERT_EQ(t.code, 0) << t.err;
  for (const char* part : {"cost ", "path ", "markers that differ most", "arms too low",
                           "frame 3100", "late turn", "as picked", "mirrored"})
    EXPECT_NE(t.out.find(part), std::string::npos) << part << "\n" << t.out;
}

TEST(cli_Project, UnpickedTargetIsTheClosestOfTheTargetsSegments) {
  const fs::path file = save(demoProject(), "cli-project-ranked");
  const auto r = runCli({"project", file.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  EXPECT_FALSE(v.at("target").at("picked").asBool());
  // The best target motion comes from ll_qq_02_2.csv (the take's own file).
  std::ifstream csv(demo("ll_qq_02_2.csv"));
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on chained operator+.
  std::string range = ",";
  range.append(std::to_string(v.at("target").at("start_frame").asInt()));
  range.append(",");
  range.append(std::to_string(v.at("target").at("end_frame").asInt()));
  std::string line, all;
  while (std::getline(csv, line)) all.append(line).append("\n");
  EXPECT_NE(all.find(range), std::string::npos) << range;
  const auto t = runCli({"project", file.string()});
  EXPECT_NE(t.out.find("the closest of 14 target motions"), std::string::npos) << t.out;
}

TEST(cli_Project, ProjectSegmentsReplaceTheTakesFile) {
  auto p = demoProject();
  p.target.segments = std::vector<md::Segment>{{"mine", 1000, 1150, {}}};
  const auto r = runCli({"project", save(p, "cli-project-segments").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  EXPECT_EQ(v.at("target").at("label").asString(), "mine");
  EXPECT_EQ(v.at("target").at("start_frame").asInt(), 1000);
}

TEST(cli_Project, ATargetWithoutSegmentsIsSearchedAsInTheGui) {
  auto p = demoProject();
  p.settings.criterion.markers = 1;
  p.target.segments = std::vector<md::Segment>{};  // no segments: search the take
  const auto r = runCli({"project", save(p, "cli-project-search").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  // ll_qq_02_2.csv (not read here) has her C-10 at 2364..2520.
  const int64_t s = v.at("target").at("start_frame").asInt();
  const int64_t e = v.at("target").at("end_frame").asInt();
  EXPECT_TRUE(s <= 2520 && 2364 <= e) << s << ".." << e;
  EXPECT_LT(e - s, 400) << "the whole take was aligned instead of searched";
}

TEST(cli_Project, BadProjectsAreRefusedNamingTheFile) {
  EXPECT_EQ(runCli({"project"}).code, 1);
  const fs::path dir = md::test::tempDir("cli-project-bad");
  std::ofstream(dir / "broken.motiondiff") << "{\"version\": 1,";
  auto r = runCli({"project", (dir / "broken.motiondiff").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((dir / "broken.motiondiff").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not valid JSON"), std::string::npos) << r.err;

  auto p = demoProject();
  p.target.file = dir / "gone.c3d";
  r = runCli({"project", save(p, "cli-project-gone").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("gone.c3d"), std::string::npos) << r.err;

  p = demoProject();
  p.target.segments = std::vector<md::Segment>{{"late", 99000, 99100, {}}};
  const fs::path outside = save(p, "cli-project-outside");
  r = runCli({"project", outside.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(outside.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lies outside"), std::string::npos) << r.err;
}
