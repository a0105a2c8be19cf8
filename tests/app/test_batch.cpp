// The batch recipe of docs/batch.md on a small archive (four intro takes of
// ../shared/data/choreonet, two Cha-cha, two Tango): packaging/batch/tasks.sh
// writes the task list, GNU parallel runs it, `motiondiff-cli merge` makes
// one table, which equals one identify run over the whole archive; the Slurm
// script is valid bash and runs one array index here as Slurm would; the
// search recipe likewise.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
namespace json = md::json;

namespace {

const std::vector<std::string> kTakes = {"ll_qq_03_1", "ll_qq_03_2", "mm_tg_02_1", "mm_tg_03_1"};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `script` with bash in `dir`, with the built motiondiff-cli first on
// PATH (as an installed one would be); stdout and stderr to dir/log.
int shell(const fs::path& dir, const std::string& script) {
  const std::string bin = fs::path(MD_CLI).parent_path().string();
  std::string cmd = "cd " + quote(dir.string()) + " && PATH=" + quote(bin) + ":\"$PATH\" bash -c " +
                    quote(script) + " >>log 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string batchScript(const std::string& name) {
  return quote((md::test::sourceDir() / "packaging/batch" / name).string());
}

// A fresh archive of the four takes, each with its segment file beside it.
fs::path makeArchive(const fs::path& dir) {
  const fs::path archive = dir / "archive";
  fs::create_directories(archive);
  for (const auto& t : kTakes) {
    fs::create_symlink(md::test::sharedData("choreonet/c3d/" + t + ".c3d"), archive / (t + ".c3d"));
    fs::create_symlink(md::test::sharedData("choreonet/segments/" + t + ".csv"),
                       archive / (t + ".csv"));
  }
  return archive;
}

std::string takeList(const fs::path& archive) {
  std::string s;
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on " " + string.
  for (const auto& t : kTakes) {
    s += ' ';
    s += quote((archive / (t + ".c3d")).string());
  }
  return s;
}

#define MD_REQUIRE_BATCH_TOOLS()                                                               \
  do {                                                                                         \
    if (!fs::exists(md::test::sharedData("choreonet/c3d/ll_qq_03_1.c3d")))                     \
      GTEST_SKIP() << "the ChoreoNet takes are not at " << md::test::sharedData("choreonet")   \
                   << " (skipped)";                                                            \
    if (std::system("command -v parallel >/dev/null 2>&1") != 0)                               \
      GTEST_SKIP() << "GNU parallel is not installed (packaging/install-deps.sh installs it; " \
                      "skipped)";                                                              \
  } while (0)

}  // namespace

TEST(cli_Batch, ParallelRunsThePairsAndMergeEqualsOneRunOverTheArchive) {
  MD_REQUIRE_BATCH_TOOLS();
  const md::test::ScratchDir scratch("batch");
  const fs::path& dir = scratch.path;
  const fs::path archive = makeArchive(dir);
  const std::string options = " -- --criterion velocity --markers 3 --threads 1";
  ASSERT_EQ(shell(dir, "mkdir out && " + batchScript("tasks.sh") + " identify out" +
                           takeList(archive) + options + " > tasks.txt"),
            0)
      << slurp(dir / "log");
  EXPECT_EQ(md::test::lineCount(slurp(dir / "tasks.txt")), 16);  // 4 x 4 ordered pairs
  ASSERT_EQ(shell(dir, "parallel --jobs 2 --halt now,fail=1 --joblog jobs.log < tasks.txt"), 0)
      << slurp(dir / "log");
  ASSERT_EQ(shell(dir, "motiondiff-cli merge out --json > merged.json"), 0) << slurp(dir / "log");

  std::vector<std::string> whole = {"identify",  "--criterion", "velocity",
                                    "--markers", "3",           "--json"};
  for (const auto& t : kTakes)
    for (const char* side : {"--reference", "--target"})
      whole.insert(whole.end(), {side, (archive / (t + ".c3d")).string()});
  auto all = md::test::runCli(whole);
  ASSERT_EQ(all.code, 0) << all.err;
  const auto merged = json::parse(slurp(dir / "merged.json"));
  const auto one = json::parse(all.out);
  EXPECT_EQ(merged.at("inputs").asInt(), 16);
  for (const char* k : {"rate", "top1", "balanced"})
    EXPECT_DOUBLE_EQ(merged.at(k).asNumber(), one.at(k).asNumber()) << k;
  EXPECT_EQ(merged.at("references").asInt(), one.at("references").asInt());
  EXPECT_EQ(json::write(merged.at("per_label")), json::write(one.at("per_label")));
  // Every clip is ranked against the three others.
  const auto& ranking = merged.at("ranking").asArray();
  ASSERT_EQ(ranking.size(), 4u);
  for (const auto& r : ranking) EXPECT_EQ(r.at("targets").asArray().size(), 3u);
}

TEST(cli_Batch, SlurmScriptRunsOneArrayIndexAsSlurmWould) {
  MD_REQUIRE_BATCH_TOOLS();
  const md::test::ScratchDir scratch("batch-slurm");
  const fs::path& dir = scratch.path;
  const fs::path archive = makeArchive(dir);
  ASSERT_EQ(shell(dir, "bash -n " + batchScript("motiondiff-array.sbatch")), 0)
      << slurp(dir / "log");
  ASSERT_EQ(shell(dir, "mkdir out && " + batchScript("tasks.sh") + " identify out" +
                           takeList(archive) + " -- --criterion velocity --markers 3 > tasks.txt"),
            0)
      << slurp(dir / "log");
  // Index 2 with two tasks an index: lines 5 and 6 (ll_qq_03_2 against the
  // first two takes), and nothing else.
  ASSERT_EQ(shell(dir, "SLURM_ARRAY_TASK_ID=2 TASKS=tasks.txt PER_TASK=2 bash " +
                           batchScript("motiondiff-array.sbatch")),
            0)
      << slurp(dir / "log");
  std::vector<std::string> made;
  for (const auto& e : fs::directory_iterator(dir / "out"))
    made.push_back(e.path().filename().string());
  std::sort(made.begin(), made.end());
  EXPECT_EQ(made, (std::vector<std::string>{"identify-1-0.json", "identify-1-1.json"}));
  const auto doc = json::parse(slurp(dir / "out/identify-1-0.json"));
  EXPECT_EQ(doc.at("ranking").asArray()[0].at("file").asString(),
            (archive / "ll_qq_03_2.c3d").string());
  // Past the end of the list: an error naming it, not a silent success.
  EXPECT_NE(shell(dir, "SLURM_ARRAY_TASK_ID=9 TASKS=tasks.txt PER_TASK=2 bash " +
                           batchScript("motiondiff-array.sbatch")),
            0);
  EXPECT_NE(slurp(dir / "log").find("index 9 is past the 16 tasks of tasks.txt"), std::string::npos)
      << slurp(dir / "log");
  // A failing task fails its index (and names the task).
  ASSERT_EQ(shell(dir, "echo 'motiondiff-cli info /nonexistent.c3d > out/bad.json' > bad.txt"), 0);
  EXPECT_NE(shell(dir, "SLURM_ARRAY_TASK_ID=0 TASKS=bad.txt bash " +
                           batchScript("motiondiff-array.sbatch")),
            0);
  EXPECT_NE(slurp(dir / "log").find("failed: motiondiff-cli info /nonexistent.c3d"),
            std::string::npos)
      << slurp(dir / "log");
}

TEST(cli_Batch, SearchRecipeFindsTheMotionInEveryTake) {
  MD_REQUIRE_BATCH_TOOLS();
  const md::test::ScratchDir scratch("batch-search");
  const fs::path& dir = scratch.path;
  const fs::path archive = makeArchive(dir);
  const std::string reference = quote((archive / "ll_qq_03_1.c3d").string());
  ASSERT_EQ(shell(dir, "mkdir out && " + batchScript("tasks.sh") + " search out " + reference +
                           " C-0" + takeList(archive) +
                           " -- --criterion velocity --markers 3 --count 1 > tasks.txt && "
                           "parallel --jobs 2 --halt now,fail=1 < tasks.txt && "
                           "motiondiff-cli merge out --json > merged.json"),
            0)
      << slurp(dir / "log");
  const auto doc = json::parse(slurp(dir / "merged.json"));
  const auto& occ = doc.at("references").asArray().at(0).at("occurrences").asArray();
  ASSERT_EQ(occ.size(), 4u);  // one occurrence in each take
  // The motion is found in its own take first, at its own frames (0..250,
  // give or take the frame the search's boundary may drop).
  EXPECT_EQ(occ[0].at("target").asString(), (archive / "ll_qq_03_1.c3d").string());
  EXPECT_NEAR(occ[0].at("start_frame").asInt(), 0, 2);
  EXPECT_NEAR(occ[0].at("end_frame").asInt(), 250, 2);
  // The other Cha-cha intro before both Tango takes.
  EXPECT_EQ(occ[1].at("target").asString(), (archive / "ll_qq_03_2.c3d").string());
}

// --threads (for schedulers that give a task one core) changes the work's
// spread, not the answer.
TEST(cli_Batch, IdentifyOnOneThreadRanksAsOnEveryCore) {
  const std::string take = md::test::demoFile("ll_qq_02_2.c3d").string();
  const std::vector<std::string> base = {"identify", "--reference", take,       "--target",
                                         take,       "--criterion", "velocity", "--markers",
                                         "3",        "--json"};
  auto all = md::test::runCli(base);
  auto args = base;
  args.insert(args.end(), {"--threads", "1"});
  auto one = md::test::runCli(args);
  ASSERT_EQ(all.code, 0) << all.err;
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(one.out, all.out);
  args.back() = "-1";
  auto bad = md::test::runCli(args);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--threads"), std::string::npos) << bad.err;
}
