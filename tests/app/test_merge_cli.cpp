// `motiondiff-cli merge`: the identify outputs for every ordered pair of the
// demo takes merge into what one identify run over both takes reports (same
// rates, same candidates and costs per reference), search outputs into one
// table of occurrences, and a bad input is refused naming the file.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <tuple>

namespace fs = std::filesystem;
using md::test::runCli;
namespace json = md::json;

namespace {

std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }

// Fast settings that still rank every clip: velocity on 3 markers.
const std::vector<std::string> kOptions = {"--criterion", "velocity", "--markers", "3"};

std::vector<std::string> identifyArgs(const std::vector<std::string>& refs,
                                      const std::vector<std::string>& tgts) {
  std::vector<std::string> a = {"identify"};
  for (const auto& r : refs) a.insert(a.end(), {"--reference", demo(r)});
  for (const auto& t : tgts) a.insert(a.end(), {"--target", demo(t)});
  a.insert(a.end(), kOptions.begin(), kOptions.end());
  a.push_back("--json");
  return a;
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// The identify outputs for each ordered pair of the demo takes, and the
// output of one run over both; computed once per test process.
struct PairOutputs {
  md::test::ScratchDir scratch{"merge-pairs"};
  const fs::path& dir = scratch.path;
  std::vector<fs::path> files;
  std::string whole;

  PairOutputs() {
    const std::vector<std::string> takes = {"15.c3d", "ll_qq_02_2.c3d"};
    for (size_t i = 0; i < takes.size(); ++i)
      for (size_t j = 0; j < takes.size(); ++j) {
        auto r = runCli(identifyArgs({takes[i]}, {takes[j]}));
        EXPECT_EQ(r.code, 0) << r.err;
        std::string name = "identify-";
        name += std::to_string(i) + "-" + std::to_string(j) + ".json";
        files.push_back(write(dir / name, r.out));
      }
    auto all = runCli(identifyArgs(takes, takes));
    EXPECT_EQ(all.code, 0) << all.err;
    whole = all.out;
  }
};

const PairOutputs& pairOutputs() {
  static const PairOutputs p;
  return p;
}

using Candidate = std::tuple<std::string, int64_t, int64_t, double>;  // file, start, end, cost
using Ranking = std::map<std::tuple<std::string, int64_t, int64_t>, std::multiset<Candidate>>;

// Per reference, its candidates as a set (ties may come in another order).
Ranking rankingOf(const json::Value& doc) {
  Ranking out;
  for (const auto& r : doc.at("ranking").asArray()) {
    auto& c =
        out[{r.at("file").asString(), r.at("start_frame").asInt(), r.at("end_frame").asInt()}];
    for (const auto& t : r.at("targets").asArray())
      c.insert({t.at("file").asString(), t.at("start_frame").asInt(), t.at("end_frame").asInt(),
                t.at("cost").asNumber()});
  }
  return out;
}

std::vector<std::string> pathStrings(const std::vector<fs::path>& files) {
  std::vector<std::string> s;
  for (const auto& f : files) s.push_back(f.string());
  return s;
}

}  // namespace

TEST(cli_Merge, PairOutputsMergeIntoTheRunOverAllTakes) {
  const auto& p = pairOutputs();
  auto args = pathStrings(p.files);
  args.insert(args.begin(), "merge");
  args.push_back("--json");
  auto r = runCli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto merged = json::parse(r.out);
  const auto whole = json::parse(p.whole);
  // The same ranking costs, bit for bit (JSON numbers round-trip), and so the
  // same scores.
  EXPECT_EQ(rankingOf(merged), rankingOf(whole));
  for (const char* k : {"rate", "top1", "balanced"})
    EXPECT_DOUBLE_EQ(merged.at(k).asNumber(), whole.at(k).asNumber()) << k;
  for (const char* k : {"references", "skipped"})
    EXPECT_EQ(merged.at(k).asInt(), whole.at(k).asInt());
  EXPECT_EQ(json::write(merged.at("per_label")), json::write(whole.at("per_label")));
  EXPECT_EQ(json::write(merged.at("settings")), json::write(whole.at("settings")));
  EXPECT_EQ(merged.at("criterion").asString(), "velocity");
  EXPECT_EQ(merged.at("markers").asInt(), 3);
  EXPECT_EQ(merged.at("inputs").asInt(), 4);
  // Each reference's targets cheapest first.
  for (const auto& ref : merged.at("ranking").asArray()) {
    const auto& t = ref.at("targets").asArray();
    for (size_t i = 1; i < t.size(); ++i)
      EXPECT_LE(t[i - 1].at("cost").asNumber(), t[i].at("cost").asNumber());
  }
  // One pair alone is not the whole: the test compares something.
  auto one = runCli({"merge", p.files[1].string(), "--json"});
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(rankingOf(json::parse(one.out)), rankingOf(whole));
}

TEST(cli_Merge, AFolderIsItsJsonFilesAndTheTextTableIsIdentifys) {
  const auto& p = pairOutputs();
  auto r = runCli({"merge", p.dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  // identify's own text for the run over both takes, plus the count of files.
  std::vector<std::string> a =
      identifyArgs({"15.c3d", "ll_qq_02_2.c3d"}, {"15.c3d", "ll_qq_02_2.c3d"});
  a.pop_back();  // no --json
  auto whole = runCli(a);
  ASSERT_EQ(whole.code, 0) << whole.err;
  const auto rateLine = [](const std::string& s) {
    const auto at = s.find("identification rate");
    return at == std::string::npos ? std::string() : s.substr(at, s.find('\n', at) - at);
  };
  EXPECT_FALSE(rateLine(whole.out).empty()) << whole.out;
  EXPECT_EQ(rateLine(r.out), rateLine(whole.out));
  EXPECT_NE(r.out.find("(merged from 4 files)"), std::string::npos) << r.out;
}

TEST(cli_Merge, SearchOutputsMakeOneTableOfOccurrences) {
  const md::test::ScratchDir scratch("merge-search");
  const fs::path& dir = scratch.path;
  std::vector<std::string> files;
  for (const char* take : {"15.c3d", "ll_qq_02_2.c3d"}) {
    auto r = runCli({"search", demo("15.c3d"), "--segment", "C-10", demo(take), "--count", "2",
                     "--criterion", "distance", "--mirror", "on", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    files.push_back(write(dir / (std::string(take) + ".json"), r.out).string());
  }
  auto r = runCli({"merge", files[0], files[1], "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = json::parse(r.out);
  const auto& refs = doc.at("references").asArray();
  ASSERT_EQ(refs.size(), 1u);  // one reference motion, searched in two takes
  EXPECT_EQ(refs[0].at("label").asString(), "C-10");
  const auto& occ = refs[0].at("occurrences").asArray();
  ASSERT_EQ(occ.size(), 4u);  // two per take
  std::set<std::string> targets;
  for (size_t i = 0; i < occ.size(); ++i) {
    targets.insert(occ[i].at("target").asString());
    if (i > 0) {
      EXPECT_LE(occ[i - 1].at("normalized_cost").asNumber(),
                occ[i].at("normalized_cost").asNumber());
    }
  }
  EXPECT_EQ(targets, (std::set<std::string>{demo("15.c3d"), demo("ll_qq_02_2.c3d")}));
  auto text = runCli({"merge", files[0], files[1]});
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("C-10 " + demo("15.c3d")), std::string::npos) << text.out;
}

TEST(cli_Merge, BadInputsAreRefusedNamingTheFile) {
  const auto& p = pairOutputs();
  const md::test::ScratchDir scratch("merge-bad");
  const fs::path& dir = scratch.path;
  const std::string good = p.files[0].string();
  std::string text;
  {
    std::ifstream in(p.files[1]);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto refused = [&](const std::vector<std::string>& args, const std::string& file,
                     const std::string& what) {
    auto r = runCli(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_EQ(md::test::lineCount(r.err), 1) << r.err;
  };
  // A run cut short: half its output.
  const auto cut = write(dir / "cut.json", text.substr(0, text.size() / 2)).string();
  refused({"merge", good, cut}, cut, "not valid JSON");
  const auto empty = write(dir / "empty.json", "").string();
  refused({"merge", good, empty}, empty, "empty");
  refused({"merge", good, (dir / "absent.json").string()}, "absent.json", "cannot open");
  // Another command's output.
  auto info = runCli({"info", demo("15.c3d"), "--json"});
  ASSERT_EQ(info.code, 0);
  const auto other = write(dir / "info.json", info.out).string();
  refused({"merge", good, other}, other, "not the --json output of identify or search");
  // Other settings.
  auto dist = runCli({"identify", "--reference", demo("ll_qq_02_2.c3d"), "--target", demo("15.c3d"),
                      "--criterion", "distance", "--markers", "3", "--json"});
  ASSERT_EQ(dist.code, 0) << dist.err;
  const auto distance = write(dir / "distance.json", dist.out).string();
  refused({"merge", good, distance}, distance, "criterion distance, not velocity");
  // A pair given twice (a copy under another name).
  const auto again = write(dir / "again.json", text).string();
  refused({"merge", p.files[1].string(), again}, again, "is also in " + p.files[1].string());
  // identify and search outputs together.
  auto s = runCli({"search", demo("15.c3d"), "--segment", "C-10", demo("15.c3d"), "--criterion",
                   "velocity", "--markers", "3", "--json"});
  ASSERT_EQ(s.code, 0) << s.err;
  const auto search = write(dir / "search.json", s.out).string();
  refused({"merge", good, search}, search, "a search output among the others");
  // A folder without outputs.
  const auto none = dir / "none";
  fs::create_directories(none);
  refused({"merge", none.string()}, none.string(), "no *.json files");
  // Nothing to merge: bad arguments.
  auto r = runCli({"merge"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("usage: motiondiff-cli merge"), std::string::npos) << r.err;
}

TEST(cli_Merge, TheCombinedCriterionIsRefused) {
  auto r =
      runCli({"identify", "--reference", demo("15.c3d"), "--target", demo("15.c3d"), "--criterion",
              "combined", "--skip-label", "C-1,C-2,C-3,C-4,C-5,C-6,C-7,C-8", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const md::test::ScratchDir scratch("merge-combined");
  const auto file = write(scratch.path / "c.json", r.out).string();
  auto m = runCli({"merge", file});
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find("criterion combined"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find(file), std::string::npos) << m.err;
}
