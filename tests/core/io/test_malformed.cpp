// Hand-made awkward inputs every reader must survive: non-ASCII paths, labels
// that are not valid UTF-8, unreadable files.
#include "TestData.h"
#include "io/C3dWriter.h"
#include "io/Json.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

namespace {
md::Take smallTake() {
  md::Take t;
  t.name = "small";
  t.rate_hz = 100;
  t.labels = {
      "\xff\xfe"
      "BAD",
      "Subj:\xC3\xA9paule"};  // invalid UTF-8; valid UTF-8 with a prefix
  t.names = {md::cleanMarkerName(t.labels[0]), md::cleanMarkerName(t.labels[1])};
  t.resize(5, 2);
  for (int f = 0; f < 5; ++f)
    for (int m = 0; m < 2; ++m) {
      t.valid(f, m) = true;
      for (int a = 0; a < 3; ++a) t.positions(f, 3 * m + a) = 100.0 * (m + 1) + 10.0 * f + a;
    }
  return t;
}
}  // namespace

TEST(io_Malformed, NonAsciiPathsReadAndAppearInMessages) {
  const auto dir =
      md::test::tempDir("nonascii") / "t\xC3\xA4nzer \xE3\x83\x86\xE3\x82\xB9\xE3\x83\x88";
  std::filesystem::create_directories(dir);
  const auto good = dir / "\xC3\xA9tude.c3d";
  std::filesystem::copy_file(md::test::testData("c3d/pc_real.c3d"), good);
  EXPECT_EQ(md::io::readTake(good).frameCount(), 89);
  const auto bad = dir / "ca\xC3\xAF.c3d";
  std::ofstream(bad, std::ios::binary) << "not a c3d file at all";
  try {
    md::io::readTake(bad);
    FAIL() << "garbage accepted";
  } catch (const md::ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("ca\xC3\xAF.c3d"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir.parent_path());
}

TEST(io_Malformed, LabelsThatAreNotUtf8AreKeptAndStillWriteValidJson) {
  const auto dir = md::test::tempDir("utf8");
  const auto p = dir / "labels.c3d";
  md::io::writeC3d(smallTake(), p);
  const md::Take back = md::io::readTake(p);
  ASSERT_EQ(back.markerCount(), 2);
  EXPECT_EQ(back.labels[0],
            "\xff\xfe"
            "BAD");  // as stored, byte for byte
  EXPECT_EQ(back.names[1], "\xC3\xA9paule");
  md::json::Array labels;
  for (const auto& l : back.labels) labels.push_back(l);
  const auto parsed = md::json::parse(md::json::write(md::json::Value(labels)));
  EXPECT_EQ(parsed.asArray()[0].asString(),
            "\xEF\xBF\xBD\xEF\xBF\xBD"
            "BAD");
  std::filesystem::remove_all(dir);
}

TEST(io_Malformed, UnreadableFileIsRefusedClearly) {
  const auto dir = md::test::tempDir("perm");
  const auto p = dir / "locked.c3d";
  std::filesystem::copy_file(md::test::testData("c3d/pc_real.c3d"), p);
  std::filesystem::permissions(p, std::filesystem::perms::none);
  // Root reads files whatever their permission bits: the check runs in a child
  // that gives up root first (as user "nobody").
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
    try {
      md::io::readTake(p);
      ::_exit(1);  // accepted: wrong
    } catch (const md::ReadError& e) {
      ::_exit(std::string(e.what()).find("locked.c3d") != std::string::npos ? 0 : 2);
    } catch (...) {
      ::_exit(4);
    }
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "1: accepted, 2: message lacks the file, 3: cannot drop root";
  std::filesystem::permissions(p, std::filesystem::perms::owner_all);
  std::filesystem::remove_all(dir);
}
