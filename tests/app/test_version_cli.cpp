// `motiondiff-cli --version` prints the project's version (CMakeLists.txt's
// project() line) in the GNU form "motiondiff-cli X.Y.Z", and the top-level
// help lists every command, merge included.
#include "CliRun.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace {
std::string projectVersion() {
  std::ifstream in(md::test::sourceDir() / "CMakeLists.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  std::smatch m;
  const std::string text = ss.str();
  if (!std::regex_search(text, m, std::regex(R"(project\(MotionDiff VERSION ([0-9.]+))")))
    return {};
  return m[1];
}
}  // namespace

TEST(cli_Version, PrintsTheProjectVersion) {
  const std::string v = projectVersion();
  ASSERT_FALSE(v.empty()) << "no version in CMakeLists.txt's project()";
  auto r = md::test::runCli({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "motiondiff-cli " + v + "\n");
  EXPECT_EQ(r.err, "");
}

TEST(cli_Version, HelpListsEveryCommand) {
  auto r = md::test::runCli({"--help"});
  ASSERT_EQ(r.code, 0);
  for (const char* c :
       {"align", "convert", "identify", "info", "merge", "project", "search", "sweep"})
    EXPECT_NE(r.out.find(std::string("\n  ") + c + " "), std::string::npos) << c << "\n" << r.out;
}
