// TRC reader and writer: hand-made files (padding, units, gaps, lying
// headers), malformed input, round trips, and conformance with the OpenSim
// files of the shared suite.
#include "IoTestUtil.h"
#include "TestData.h"
#include "io/TrcReader.h"
#include "io/TrcWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

namespace {

using md::Axis;
using md::Take;
using md::io::parseTrc;
using md::io::readTrc;
using md::io::writeTrc;
using md::test::catchReadError;

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto path = md::test::tempDir("trc") / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

bool anyWarningHas(const Take& t, const std::string& s) {
  for (const auto& w : t.warnings)
    if (w.find(s) != std::string::npos) return true;
  return false;
}

const char* kHeader =
    "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n"
    "60\t60\t2\t1\tmm\t60\t1\t2\n"
    "Frame#\tTime\tM1\t\t\n"
    "\t\tX1\tY1\tZ1\n"
    "\n";

TEST(TrcReader, ReadsPaddedCentimetreFileWithGaps) {
  const Take t = readTrc(md::test::testData("trc/small_cm.trc"));
  EXPECT_EQ(t.format, "trc");
  EXPECT_EQ(t.name, "small_cm");
  EXPECT_DOUBLE_EQ(t.rate_hz, 50.0);
  EXPECT_EQ(t.first_frame, 5);
  ASSERT_EQ(t.frameCount(), 4);
  ASSERT_EQ(t.markerCount(), 3);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"Sub:Head", "RASI", "RTOE"}));
  EXPECT_EQ(t.names, (std::vector<std::string>{"Head", "RASI", "RTOE"}));
  EXPECT_EQ(t.original_unit, "cm");
  EXPECT_EQ(t.vertical, Axis::Y);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
  // cm -> mm
  EXPECT_DOUBLE_EQ(t.positions(0, 0), 100.0);
  EXPECT_DOUBLE_EQ(t.positions(0, 1), 1700.0);
  EXPECT_DOUBLE_EQ(t.positions(2, 0), 125.0);
  EXPECT_DOUBLE_EQ(t.positions(3, 1), 1730.0);  // " 173 " padded cell
  EXPECT_DOUBLE_EQ(t.positions(3, 2), -62.5);
  EXPECT_DOUBLE_EQ(t.positions(3, 7), 52.5);
  // Blank cells are gaps; one blank coordinate makes the whole marker a gap.
  EXPECT_FALSE(t.valid(1, 1));
  EXPECT_TRUE(std::isnan(t.positions(1, 3)));
  EXPECT_FALSE(t.valid(2, 2));
  EXPECT_TRUE(std::isnan(t.positions(2, 6)));
  EXPECT_TRUE(std::isnan(t.positions(2, 7)));
  EXPECT_EQ(t.gapCount(0), 0);
  EXPECT_EQ(t.gapCount(1), 1);
  EXPECT_EQ(t.gapCount(2), 1);
}

TEST(TrcReader, TrustsTheColumnsPresentOverALyingHeader) {
  // Header: NumFrames 1e9, NumMarkers 2; the file holds 2 rows of 3 markers (CRLF, metres).
  const Take t = readTrc(md::test::testData("trc/lying_header.trc"));
  EXPECT_EQ(t.frameCount(), 2);
  ASSERT_EQ(t.markerCount(), 3);
  EXPECT_EQ(t.labels[2], "");  // unnamed third triplet keeps a blank label
  EXPECT_EQ(t.original_unit, "m");
  EXPECT_DOUBLE_EQ(t.positions(0, 1), 1500.0);
  EXPECT_DOUBLE_EQ(t.positions(1, 8), 600.0);
  EXPECT_TRUE(anyWarningHas(t, "NumFrames says 1000000000"));
  EXPECT_TRUE(anyWarningHas(t, "NumMarkers says 2"));
  EXPECT_TRUE(anyWarningHas(t, "blank labels"));
}

TEST(TrcReader, RecognisesItsFirstBytes) {
  auto bytes = [](std::string_view s) {
    return std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  };
  EXPECT_TRUE(md::io::looksLikeTrc(bytes("PathFileType\t4\t(X/Y/Z)")));
  EXPECT_TRUE(md::io::looksLikeTrc(bytes("\xEF\xBB\xBF  PathFileType 4")));
  EXPECT_FALSE(md::io::looksLikeTrc(bytes("HIERARCHY\n")));
  EXPECT_FALSE(md::io::looksLikeTrc(bytes("")));
}

TEST(TrcReader, ReadsBlankSeparatedRowsAndFrameNumbering) {
  const std::string text =
      "PathFileType 4 (X/Y/Z) s.trc\n"
      "DataRate CameraRate NumFrames NumMarkers Units\n"
      "30 30 3 1 mm\n"
      "Frame# Time M1\n"
      "X1 Y1 Z1\n"
      "10 0 1 2 3\n"
      "11 0.033 1 2 3\n"
      "13 0.1 1 2 3\n";
  const Take t = parseTrc(text, "s.trc");
  EXPECT_EQ(t.first_frame, 10);
  EXPECT_EQ(t.frameCount(), 3);
  EXPECT_EQ(t.labels, std::vector<std::string>{"M1"});
  EXPECT_TRUE(anyWarningHas(t, "breaks the sequence"));
}

TEST(TrcReader, MissingUnitsAndRateFallbacks) {
  const std::string text =
      "PathFileType\t4\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\n"
      "x\t120\t1\t1\n"
      "Frame#\tTime\tM1\t\t\n"
      "\t\tX1\tY1\tZ1\n\n"
      "1\t0\t1\t2\t3\n";
  const Take t = parseTrc(text, "f.trc");
  EXPECT_DOUBLE_EQ(t.rate_hz, 120.0);
  EXPECT_TRUE(anyWarningHas(t, "using CameraRate"));
  EXPECT_TRUE(anyWarningHas(t, "assumed mm"));
}

TEST(TrcReader, MalformedFilesThrowReadErrorsNamingFileAndLine) {
  struct Case {
    std::string what, text;
    int64_t line;
    std::string message;
  };
  const std::string h(kHeader);
  const std::vector<Case> cases = {
      {"empty", "", -1, "empty file"},
      {"blank", "\n \n\t\n", -1, "empty file"},
      {"not trc", "HIERARCHY\nROOT x\n", 1, "not a TRC file"},
      {"keys only", "PathFileType\t4\nDataRate\tCameraRate\n", 3, "truncated header"},
      {"no keys", "PathFileType\t4\n", 2, "truncated header"},
      {"wrong keys", "PathFileType\t4\nFoo\tBar\n1\t2\n", 2, "DataRate"},
      {"bad rate", "PathFileType\t4\nDataRate\tUnits\n-5\tmm\n", 3, "DataRate"},
      {"no name line", "PathFileType\t4\nDataRate\n60\n", 4, "truncated header"},
      {"bad name line", "PathFileType\t4\nDataRate\n60\nFoo\tBar\n\t\tX1\n", 4, "Frame#"},
      {"no axis line", "PathFileType\t4\nDataRate\n60\nFrame#\tTime\tM\n", 5, "truncated header"},
      {"no rows", h, 6, "no data rows"},
      {"bad number", h + "1\t0\t1\t2\t3\n2\t0\t1\t2,5\t3\n", 8,
       "bad number '2,5' for marker 'M1' Y"},
      {"bad frame", h + "one\t0\t1\t2\t3\n", 7, "bad frame number 'one'"},
      {"huge frame", h + "9223372036854775807\t0\t1\t2\t3\n", 7, "out of range"},
      {"only frame column", "PathFileType\t4\nDataRate\n60\nFrame#\tTime\n\t\n\n1\t0\n", 6,
       "no marker columns"},
  };
  for (const auto& c : cases) {
    const auto e = catchReadError([&] { parseTrc(c.text, "bad.trc"); });
    ASSERT_TRUE(e.thrown) << c.what;
    EXPECT_NE(e.what.find("bad.trc"), std::string::npos) << c.what << ": " << e.what;
    EXPECT_NE(e.what.find(c.message), std::string::npos) << c.what << ": " << e.what;
    if (c.line > 0) {
      EXPECT_EQ(e.where, md::ReadError::Where::Line) << c.what;
      EXPECT_EQ(e.at, c.line) << c.what << ": " << e.what;
    }
  }
}

TEST(TrcReader, MalformedFilesOnDisk) {
  auto e = catchReadError([] { readTrc(md::test::testData("trc/bad_number.trc")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_EQ(e.at, 8);
  EXPECT_NE(e.what.find("bad_number.trc: line 8: bad number '2x'"), std::string::npos) << e.what;
  e = catchReadError([] { readTrc(md::test::testData("trc/truncated_header.trc")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_EQ(e.at, 3);
  e = catchReadError([] { readTrc(writeTemp("empty.trc", "")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_NE(e.what.find("empty file"), std::string::npos) << e.what;
  e = catchReadError([] { readTrc(md::test::testData("trc")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_NE(e.what.find("is a directory"), std::string::npos) << e.what;
  e = catchReadError([] { readTrc(md::test::testData("trc/no_such_file.trc")); });
  ASSERT_TRUE(e.thrown);
  EXPECT_NE(e.what.find("not found"), std::string::npos) << e.what;
}

TEST(TrcReader, ShortRowsAreGapsNotOutOfBoundsReads) {
  const std::string text =
      "PathFileType\t4\nDataRate\tUnits\n100\tmm\nFrame#\tTime\tA\t\t\tB\t\t\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n"
      "1\t0\t1\t2\t3\t4\t5\t6\n"
      "2\t0.01\t1\t2\n"
      "3\n";
  const Take t = parseTrc(text, "short.trc");
  ASSERT_EQ(t.frameCount(), 3);
  ASSERT_EQ(t.markerCount(), 2);
  EXPECT_TRUE(t.valid(0, 1));
  EXPECT_FALSE(t.valid(1, 0));
  EXPECT_FALSE(t.valid(1, 1));
  EXPECT_FALSE(t.valid(2, 0));
}

TEST(TrcReader, RefusesRowCountsTheFileCannotHold) {
  // One very wide row and many one-cell rows: allocating rows x markers would be
  // quadratic in the file size.
  std::string text = "PathFileType\t4\nDataRate\n60\nFrame#\tTime\n\t\n\n1\t0";
  for (int i = 0; i < 200000; ++i) text += "\t1";
  text += "\n";
  for (int i = 0; i < 200000; ++i) text += "2\n";
  const auto e = catchReadError([&] { parseTrc(text, "wide.trc"); });
  ASSERT_TRUE(e.thrown);
  EXPECT_NE(e.what.find("far more than"), std::string::npos) << e.what;
}

// Half the last written digit (6 decimals), plus the binary rounding of the decimal.
constexpr double kHalfMicron = 0.5e-6 * (1 + 1e-6);

Take syntheticTake() {
  Take t;
  t.name = "synthetic";
  t.rate_hz = 250.0;
  t.first_frame = 17;
  t.labels = {"S:LASI", "", "RTOE", "C7"};
  for (const auto& l : t.labels) t.names.push_back(md::cleanMarkerName(l));
  t.resize(40, 4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  for (int f = 0; f < 40; ++f)
    for (int m = 0; m < 4; ++m) {
      if ((f * 7 + m) % 11 == 0 || m == 3) continue;  // gaps, and a marker with no data at all
      for (int a = 0; a < 3; ++a) t.positions(f, 3 * m + a) = u(rng);
      t.valid(f, m) = true;
    }
  return t;
}

TEST(TrcWriter, RoundTripIsExactToTheWrittenPrecision) {
  const Take a = syntheticTake();
  const auto dir = md::test::tempDir("trc-roundtrip");
  const auto p1 = dir / "a.trc";
  writeTrc(a, p1);
  const Take b = readTrc(p1);
  for (const auto& w : b.warnings)  // random markers: only the vertical guess may be noted
    EXPECT_NE(w.find("vertical axis"), std::string::npos) << w;
  EXPECT_EQ(b.labels, a.labels);
  EXPECT_EQ(b.first_frame, a.first_frame);
  EXPECT_DOUBLE_EQ(b.rate_hz, a.rate_hz);
  EXPECT_EQ(b.original_unit, "mm");
  ASSERT_EQ(b.frameCount(), a.frameCount());
  ASSERT_EQ(b.markerCount(), a.markerCount());
  EXPECT_TRUE((b.valid == a.valid).all());
  for (int f = 0; f < a.frameCount(); ++f)
    for (int c = 0; c < a.positions.cols(); ++c)
      if (a.valid(f, c / 3)) {
        EXPECT_NEAR(b.positions(f, c), a.positions(f, c), kHalfMicron);
      }
  // Written once, the values are exactly representable in the file: a second
  // round trip changes nothing, and the bytes are identical.
  const auto p2 = dir / "b.trc";
  writeTrc(b, p2);
  const Take c = readTrc(p2);
  for (int f = 0; f < b.frameCount(); ++f)
    for (int k = 0; k < b.positions.cols(); ++k)
      if (b.valid(f, k / 3)) {
        EXPECT_EQ(c.positions(f, k), b.positions(f, k));
      }
  EXPECT_EQ(md::io::formatTrc(b, "x.trc"), md::io::formatTrc(c, "x.trc"));
  // Atomic: nothing but the two targets is left in the folder.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2);
}

TEST(TrcWriter, KeepsAnUnnamedMarkerThatIsNeverSeen) {
  // Found by fuzz_trc: a last marker with a blank label and no data at all is
  // written as empty cells only; the X/Y/Z line must keep it in the take.
  Take t;
  t.rate_hz = 60;
  t.labels = {"A", ""};
  t.names = {"A", ""};
  t.resize(3, 2);
  t.positions.block(0, 0, 3, 3).setConstant(1.0);
  t.valid.col(0).setConstant(true);
  const Take back = parseTrc(md::io::formatTrc(t), "x.trc");
  ASSERT_EQ(back.markerCount(), 2);
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_TRUE((back.valid == t.valid).all());
}

TEST(TrcWriter, ReplacesAnExistingFileAndReportsFailures) {
  const auto dir = md::test::tempDir("trc-write");
  const auto p = dir / "t.trc";
  std::ofstream(p) << "old";
  writeTrc(syntheticTake(), p);
  EXPECT_EQ(readTrc(p).frameCount(), 40);
  EXPECT_THROW(writeTrc(syntheticTake(), dir / "missing-dir" / "t.trc"), std::runtime_error);
  Take bad = syntheticTake();
  bad.labels.pop_back();
  EXPECT_THROW(writeTrc(bad, dir / "bad.trc"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.trc"));
}

TEST(TrcVertical, DetectsYUpAndZUp) {
  Take y = readTrc(md::test::testData("trc/small_cm.trc"));
  EXPECT_EQ(md::io::detectTrcVertical(y), Axis::Y);
  // The same markers rotated to z-up: (x, y, z) -> (x, -z, y).
  Take z = y;
  for (int f = 0; f < z.frameCount(); ++f)
    for (int m = 0; m < z.markerCount(); ++m) {
      const double py = y.positions(f, 3 * m + 1), pz = y.positions(f, 3 * m + 2);
      z.positions(f, 3 * m + 1) = -pz;
      z.positions(f, 3 * m + 2) = py;
    }
  std::string why;
  EXPECT_EQ(md::io::detectTrcVertical(z, &why), Axis::Z);
  EXPECT_NE(why.find("trunk markers"), std::string::npos) << why;
  // No recognisable names: the tall axis of the point cloud decides.
  Take anon = z;
  for (auto& n : anon.names) n = "m";
  for (auto& l : anon.labels) l = "m";
  EXPECT_EQ(md::io::detectTrcVertical(anon, &why), Axis::Z);
  EXPECT_NE(why.find("extent"), std::string::npos) << why;
  // Nothing to go on: the OpenSim convention.
  Take one;
  one.labels = {"m"};
  one.names = {"m"};
  one.resize(2, 1);
  EXPECT_EQ(md::io::detectTrcVertical(one, &why), Axis::Y);
}

// ---- shared suite -------------------------------------------------------------------------

std::vector<md::test::ConformanceRow> trcRows() {
  std::vector<md::test::ConformanceRow> out;
  for (const auto& r : md::test::conformanceTable(md::test::sourceDir() / "docs/formats-text.md"))
    if (r.format == "trc") out.push_back(r);
  return out;
}

TEST(TrcConformance, EverySharedTrcFileLoadsAsTabulated) {
  MD_REQUIRE_SHARED_DATA();
  const auto rows = trcRows();
  ASSERT_EQ(rows.size(), 8u) << "conformance table in docs/formats-text.md";
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    const Take t = readTrc(md::test::sharedData(r.file));
    EXPECT_EQ(t.frameCount(), r.frames);
    EXPECT_DOUBLE_EQ(t.rate_hz, r.rate_hz);
    EXPECT_EQ(t.markerCount(), r.markers);
    EXPECT_EQ(t.first_frame, r.first_frame);
    EXPECT_EQ(md::axisName(t.vertical), r.vertical);
    EXPECT_EQ(t.original_unit, "mm");
    EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
    for (int m = 0; m < t.markerCount(); ++m) EXPECT_FALSE(t.labels[m].empty());
    EXPECT_TRUE(t.valid.all());
  }
}

TEST(TrcConformance, SharedFilesRoundTrip) {
  MD_REQUIRE_SHARED_DATA();
  const auto dir = md::test::tempDir("trc-shared");
  for (const auto& r : trcRows()) {
    SCOPED_TRACE(r.file);
    const Take a = readTrc(md::test::sharedData(r.file));
    writeTrc(a, dir / "copy.trc");
    const Take b = readTrc(dir / "copy.trc");
    ASSERT_EQ(b.frameCount(), a.frameCount());
    EXPECT_EQ(b.labels, a.labels);
    EXPECT_EQ(b.first_frame, a.first_frame);
    EXPECT_DOUBLE_EQ(b.rate_hz, a.rate_hz);
    EXPECT_LE((b.positions - a.positions).cwiseAbs().maxCoeff(), kHalfMicron);
  }
}

}  // namespace

TEST(TrcReader, NamesDataColumnsBeyondTheNamedMarkers) {
  // A writer that names two markers but lays out a third triplet, numbered 34
  // on the X/Y/Z line: the stored label stays blank, the name tells it apart.
  const std::string text =
      "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
      "60\t60\t2\t2\tmm\n"
      "Frame#\tTime\tA\t\t\tB\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX34\tY34\tZ34\n"
      "\n"
      "1\t0\t1\t2\t3\t4\t5\t6\t7\t8\t9\n"
      "2\t0.0167\t1\t2\t3\t4\t5\t6\t7\t8\t9\n";
  const Take t = parseTrc(text, "t.trc");
  ASSERT_EQ(t.markerCount(), 3);
  EXPECT_EQ(t.labels[2], "");
  EXPECT_EQ(t.names, (std::vector<std::string>{"A", "B", "unnamed 34"}));
  EXPECT_EQ(t.find("unnamed 34"), 2);
  // Without an X/Y/Z number, its place in the file.
  const Take lying = readTrc(md::test::testData("trc/lying_header.trc"));
  EXPECT_EQ(lying.names[2], "unnamed 3");
  for (const auto& n : lying.names) EXPECT_FALSE(n.empty());
}
