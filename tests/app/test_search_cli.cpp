// search through the real binary: the demo follower's take searched for the
// leader's C-10 without using her segment file.
#include "CliRun.h"
#include "TestData.h"
#include "io/Json.h"

#include <gtest/gtest.h>

using md::test::runCli;
namespace json = md::json;

namespace {
std::string demo(const std::string& f) { return md::test::demoFile(f).string(); }
}  // namespace

TEST(cli_Search, FindsThePartnersFigureInHerUnsegmentedTake) {
  // ll_qq_02_2.csv says performer C danced C-10 at 2364..2520; search never reads it.
  auto r =
      runCli({"search", demo("15.c3d"), "--segment", "C-10", demo("ll_qq_02_2.c3d"), "--criterion",
              "distance", "--markers", "1", "--mirror", "on", "--count", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = json::parse(r.out);
  EXPECT_EQ(v.at("criterion").asString(), "distance");
  EXPECT_EQ(v.at("reference").at("start_frame").asInt(), 3032);
  const auto& occ = v.at("occurrences").asArray();
  ASSERT_EQ(occ.size(), 2u);
  const int64_t s = occ[0].at("start_frame").asInt(), e = occ[0].at("end_frame").asInt();
  EXPECT_TRUE(s <= 2520 && 2364 <= e) << s << ".." << e;
  EXPECT_TRUE(occ[0].at("mirrored").asBool());
  EXPECT_LE(occ[0].at("search_cost").asNumber(), occ[1].at("search_cost").asNumber());
  const int64_t s1 = occ[1].at("start_frame").asInt(), e1 = occ[1].at("end_frame").asInt();
  EXPECT_TRUE(e1 < s || e < s1) << "overlapping spans";
}

TEST(cli_Search, AsksForTheMotionAndACount) {
  auto r = runCli({"search", demo("15.c3d"), demo("ll_qq_02_2.c3d")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--segment"), std::string::npos) << r.err;
  r = runCli(
      {"search", demo("15.c3d"), "--segment", "C-10", demo("ll_qq_02_2.c3d"), "--count", "0"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--count"), std::string::npos) << r.err;
  r = runCli({"search", demo("15.c3d"), "--segment", "Z-99", demo("ll_qq_02_2.c3d")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("Z-99"), std::string::npos) << r.err;
}
