// The GUI's recovery file: a session round-trips whole; a truncated file, a
// file from another version and a file of another kind are refused, each
// with a message naming the file.
#include "analysis/Recovery.h"
#include "io/ReadError.h"

#include <gtest/gtest.h>

#include "TestData.h"

#include <fstream>

using namespace md;
using namespace md::analysis;

namespace {

Recovery sample() {
  Recovery r;
  r.session.reference.file = test::demoFile("15.c3d");
  r.session.target.file = test::demoFile("ll_qq_02_2.c3d");
  r.session.reference.segments = std::vector<Segment>{{"cut", 120, 240, {}}};
  r.session.target.notes = {{300, "knee lower"}};
  r.session.settings.criterion.markers = 5;
  r.session.settings.whole_take_band_percent = 7;
  r.session.pair.reference = Segment{"cut", 120, 240, {}};
  r.session.view = ProjectView{42, 0.5};
  r.project_file = "/home/coach/session.motiondiff";
  r.saved_at = "2026-12-17T10:00:00";
  r.pid = 1234;
  return r;
}

std::string failure(const std::filesystem::path& f) {
  try {
    readRecovery(f);
  } catch (const ReadError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(Recovery, ASessionComesBackWhole) {
  const auto dir = test::tempDir("recovery");
  const auto file = dir / "session-1234.json";
  writeRecovery(file, sample());
  const Recovery r = readRecovery(file);
  EXPECT_EQ(r.session.reference.file, test::demoFile("15.c3d"));
  ASSERT_TRUE(r.session.reference.segments);
  EXPECT_EQ(*r.session.reference.segments, (std::vector<Segment>{{"cut", 120, 240, {}}}));
  EXPECT_EQ(r.session.target.notes, (std::vector<Note>{{300, "knee lower"}}));
  EXPECT_EQ(r.session.settings.criterion.markers, 5);
  EXPECT_DOUBLE_EQ(r.session.settings.whole_take_band_percent, 7);
  EXPECT_EQ(r.session.pair.reference, (Segment{"cut", 120, 240, {}}));
  ASSERT_TRUE(r.session.view);
  EXPECT_EQ(r.session.view->step, 42);
  EXPECT_EQ(r.project_file, std::filesystem::path("/home/coach/session.motiondiff"));
  EXPECT_EQ(r.saved_at, "2026-12-17T10:00:00");
  EXPECT_EQ(r.pid, 1234);
  std::filesystem::remove_all(dir);
}

TEST(Recovery, TruncatedOlderAndForeignFilesAreRefusedByName) {
  const auto dir = test::tempDir("recovery");
  const auto good = dir / "good.json";
  writeRecovery(good, sample());
  std::ifstream in(good, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto write = [&](const std::string& name, const std::string& body) {
    const auto p = dir / name;
    std::ofstream(p, std::ios::binary) << body;
    return p;
  };
  const auto cut = write("cut.json", text.substr(0, text.size() / 2));
  EXPECT_NE(failure(cut).find("truncated or damaged"), std::string::npos) << failure(cut);
  EXPECT_NE(failure(cut).find(cut.string()), std::string::npos);
  std::string older = text;
  older.replace(older.find("\"version\": 1"), 12, "\"version\": 0");
  const auto old = write("old.json", older);
  EXPECT_NE(failure(old).find("written by recovery version 0"), std::string::npos) << failure(old);
  const auto other = write("other.json", R"({"format": "motiondiff-project", "version": 1})");
  EXPECT_NE(failure(other).find("not a MotionDiff recovery file"), std::string::npos);
  EXPECT_NE(failure(dir / "missing.json").find("cannot open"), std::string::npos);
  std::filesystem::remove_all(dir);
}
