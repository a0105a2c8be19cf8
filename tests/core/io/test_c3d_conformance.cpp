// Conformance on the shared real-data suite. The expected outcome of every
// shared C3D file lives in ONE place, the table in docs/formats.md; this test
// parses that table and checks each row, and checks that the table lists
// every C3D file of the suite. The table's values come from the suite's own
// documentation and an independent parse (see docs/formats.md), not from
// this reader.
#include "TestData.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

using md::Take;

namespace {

struct Row {
  std::string file, outcome, firstLabel, unit, sample;
  int64_t frames = 0, first = 0;
  double rate = 0;
  int points = 0;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

std::vector<Row> table() {
  std::ifstream in(md::test::sourceDir() / "docs/formats.md");
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| c3d-org/", 0) != 0 && line.rfind("| choreonet/", 0) != 0) continue;
    std::vector<std::string> c;
    std::stringstream ss(line.substr(1));
    for (std::string cell; std::getline(ss, cell, '|');) c.push_back(trim(cell));
    if (c.size() < 9) {
      ADD_FAILURE() << "bad table row: " << line;
      continue;
    }
    Row r;
    r.file = c[0];
    r.outcome = c[1];
    if (r.outcome.rfind("refused", 0) != 0) {
      r.frames = std::stoll(c[2]);
      r.first = std::stoll(c[3]);
      r.rate = std::stod(c[4]);
      r.points = std::stoi(c[5]);
    }
    r.firstLabel = c[6];
    r.unit = c[7];
    r.sample = c[8];
    rows.push_back(r);
  }
  return rows;
}

double unitFactor(const std::string& u) {
  if (u == "m" || u == "mete") return 1000.0;
  if (u == "cm") return 10.0;
  return 1.0;  // "mm", or "-" (missing: millimetres assumed)
}

}  // namespace

TEST(io_C3dConformance, TableCoversEverySharedC3dFile) {
  MD_REQUIRE_SHARED_DATA();
  std::set<std::string> listed;
  for (const auto& r : table()) {
    EXPECT_TRUE(listed.insert(r.file).second) << "listed twice: " << r.file;
    EXPECT_TRUE(std::filesystem::exists(md::test::sharedData(r.file))) << r.file;
  }
  int found = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(md::test::sharedData())) {
    std::string ext = e.path().extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".c3d") continue;
    ++found;
    const std::string rel = std::filesystem::relative(e.path(), md::test::sharedData()).string();
    EXPECT_TRUE(listed.count(rel)) << "missing from docs/formats.md: " << rel;
  }
  EXPECT_EQ(found, static_cast<int>(listed.size()));
}

TEST(io_C3dConformance, EveryFileGivesItsDocumentedOutcome) {
  MD_REQUIRE_SHARED_DATA();
  const auto rows = table();
  ASSERT_GT(rows.size(), 100u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    const auto path = md::test::sharedData(r.file);
    if (r.outcome.rfind("refused", 0) == 0) {
      const std::string why = trim(r.outcome.substr(std::strlen("refused")));
      try {
        md::io::readTake(path);
        ADD_FAILURE() << "expected a refusal";
      } catch (const md::ReadError& e) {
        EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
      }
      continue;
    }
    Take t;
    ASSERT_NO_THROW(t = md::io::readTake(path));
    EXPECT_EQ(t.frameCount(), r.frames);
    EXPECT_EQ(t.first_frame, r.first);
    EXPECT_NEAR(t.rate_hz, r.rate, 1e-4 * r.rate);
    ASSERT_EQ(t.markerCount(), r.points);
    if (r.points > 0) {
      EXPECT_EQ(t.labels[0], r.firstLabel == "(blank)" ? "" : r.firstLabel);
    }
    const double k = unitFactor(r.unit);
    EXPECT_EQ(t.original_unit, k == 1000.0 ? "m" : k == 10.0 ? "cm" : "mm");
    if (r.outcome == "warns") {
      EXPECT_FALSE(t.warnings.empty());
    }
    if (r.outcome == "all-gaps") {
      EXPECT_FALSE(t.valid.any());
    }
    if (r.sample != "-") {
      int m = 0;
      double x = 0, y = 0, z = 0;
      ASSERT_EQ(std::sscanf(r.sample.c_str(), "%d (%lf, %lf, %lf)", &m, &x, &y, &z), 4);
      ASSERT_TRUE(t.valid(0, m - 1));
      const double tol = 0.0006 * k;  // the table has 3 decimals in the file's unit
      EXPECT_NEAR(t.positions(0, 3 * (m - 1)), x * k, tol);
      EXPECT_NEAR(t.positions(0, 3 * (m - 1) + 1), y * k, tol);
      EXPECT_NEAR(t.positions(0, 3 * (m - 1) + 2), z * k, tol);
    }
  }
}

// sample01 and sample02: one trial in all six encodings. Float files agree to
// float precision, integer files to one POINT:SCALE step (readme: 0.08 / 0.28).
TEST(io_C3dConformance, SixEncodingsGiveIdenticalCoordinates) {
  MD_REQUIRE_SHARED_DATA();
  struct Set {
    std::string ref;
    std::vector<std::string> files;
    double intStep;
  };
  const Set sets[] = {
      {"c3d-org/sample_01/Eb015pr.c3d",
       {"Eb015pi", "Eb015si", "Eb015sr", "Eb015vi", "Eb015vr"},
       0.0834},
      {"c3d-org/sample_02/pc_real.c3d",
       {"pc_int", "sgi_int", "sgi_real", "dec_int", "dec_real"},
       0.2812},
  };
  for (const auto& s : sets) {
    const Take ref = md::io::readTake(md::test::sharedData(s.ref));
    for (const auto& f : s.files) {
      const auto path = md::test::sharedData(s.ref).parent_path() / (f + ".c3d");
      SCOPED_TRACE(path.string());
      const Take t = md::io::readTake(path);
      ASSERT_EQ(t.frameCount(), ref.frameCount());
      ASSERT_EQ(t.labels, ref.labels);
      ASSERT_TRUE((t.valid == ref.valid).all());
      const bool isInt = f.find("int") != std::string::npos || f.back() == 'i';
      const double tol = isInt ? s.intStep + 1e-3 : 1e-4;
      double worst = 0;
      for (int64_t fr = 0; fr < t.frameCount(); ++fr)
        for (int c = 0; c < t.positions.cols(); ++c)
          if (ref.valid(fr, c / 3))
            worst = std::max(worst, std::abs(t.positions(fr, c) - ref.positions(fr, c)));
      EXPECT_LE(worst, tol);
    }
  }
  // Values stated by the suite's documentation (SOURCES.md conformance notes).
  const Take eb = md::io::readTake(md::test::sharedData("c3d-org/sample_01/Eb015vr.c3d"));
  const int rft1 = eb.find("RFT1");
  ASSERT_EQ(rft1, 0);
  EXPECT_NEAR(eb.positions(0, 0), 248.583, 1e-3);
  EXPECT_NEAR(eb.positions(0, 1), 226.833, 1e-3);
  EXPECT_NEAR(eb.positions(0, 2), 37.417, 1e-3);
  EXPECT_EQ(eb.labels.size(), 26u);  // 48 labels stored, 26 used
  const Take s2 = md::io::readTake(md::test::sharedData("c3d-org/sample_02/sgi_real.c3d"));
  EXPECT_NEAR(s2.positions(0, 75), 462.83, 6e-3);
  EXPECT_NEAR(s2.positions(0, 76), 34.30, 6e-3);
  EXPECT_NEAR(s2.positions(0, 77), 1182.37, 6e-3);
}

// mm_tg_03_1: 74 gap samples stored as (0,0,0) with residual 32768.0, the
// longest a 31-frame RTHI gap. Checked against the raw bytes too.
TEST(io_C3dConformance, ChoreonetGaps) {
  MD_REQUIRE_SHARED_DATA();
  const auto path = md::test::sharedData("choreonet/c3d/mm_tg_03_1.c3d");
  const Take t = md::io::readTake(path);
  int64_t gaps = 0, longest = 0;
  std::string longestName;
  for (int m = 0; m < t.markerCount(); ++m) {
    gaps += t.gapCount(m);
    int64_t run = 0;
    for (int64_t f = 0; f < t.frameCount(); ++f) {
      run = t.valid(f, m) ? 0 : run + 1;
      if (run > longest) longest = run, longestName = t.names[m];
    }
  }
  EXPECT_EQ(gaps, 74);
  EXPECT_EQ(longest, 31);
  EXPECT_EQ(longestName, "RTHI");

  std::ifstream in(path, std::ios::binary);
  std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t dataStart = (static_cast<uint8_t>(raw[16]) | (static_cast<uint8_t>(raw[17]) << 8));
  const size_t base = (dataStart - 1) * 512;
  for (int64_t f = 0; f < t.frameCount(); ++f)
    for (int m = 0; m < t.markerCount(); ++m) {
      if (t.valid(f, m)) continue;
      float v[4];
      std::memcpy(v, raw.data() + base + (f * t.markerCount() + m) * 16, 16);
      ASSERT_EQ(v[0], 0.0f);
      ASSERT_EQ(v[1], 0.0f);
      ASSERT_EQ(v[2], 0.0f);
      ASSERT_EQ(v[3], 32768.0f);
      ASSERT_TRUE(std::isnan(t.positions(f, 3 * m)));
    }
}

TEST(io_C3dConformance, ChoreonetHasNoOtherGapsAndPrefixedLabels) {
  MD_REQUIRE_SHARED_DATA();
  const std::vector<std::string> expected = {
      "LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "RBAC", "LSHO", "LUPA",
      "LELB", "LFRM", "LWRA", "LWRB", "LFIN", "RSHO", "RUPA", "RELB", "RFRM", "RWRA", "RWRB",
      "RFIN", "LFWT", "RFWT", "LBWT", "RBWT", "LTHI", "LKNE", "LSHN", "LANK", "LHEE", "LTOE",
      "LMT5", "RTHI", "RKNE", "RSHN", "RANK", "RHEE", "RTOE", "RMT5"};
  for (const auto& e : std::filesystem::directory_iterator(md::test::sharedData("choreonet/c3d"))) {
    SCOPED_TRACE(e.path().string());
    const Take t = md::io::readTake(e.path());
    if (e.path().filename() != "mm_tg_03_1.c3d") {
      EXPECT_TRUE(t.valid.all());
    }
    std::vector<std::string> names(t.names);
    std::sort(names.begin(), names.end());
    auto want = expected;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(names, want);
    for (int m = 0; m < t.markerCount(); ++m) {
      const auto colon = t.labels[m].find(':');
      ASSERT_NE(colon, std::string::npos) << t.labels[m];
      EXPECT_EQ(t.labels[m].substr(0, 3), "vsk");
      EXPECT_EQ(t.names[m], t.labels[m].substr(colon + 1));
    }
    EXPECT_EQ(t.vertical, md::Axis::Z);
  }
}
