// summarizeC3d (what `motiondiff-cli info` reads) never materialises the
// positions; it must report exactly what the full reader's Take says, field
// by field, and refuse exactly the files the full reader refuses, with the
// same words.
#include "C3dBuilder.h"
#include "IoTestUtil.h"
#include "TestData.h"
#include "io/C3dReader.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"
#include "io/TakeSummary.h"
#include "io/detail/C3dBinary.h"
#include "io/detail/FileBytes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using md::Take;
using md::TakeSummary;
using md::test::C3dBuilder;
using md::test::Processor;

namespace fs = std::filesystem;

namespace {

// The summary against the full reader's Take: its own fields, and the gap
// counts against Take's column-wise gapCount (not the summary's code).
void expectMatches(const TakeSummary& s, const Take& t) {
  EXPECT_EQ(s.name, t.name);
  EXPECT_EQ(s.source, t.source);
  EXPECT_EQ(s.format, t.format);
  EXPECT_EQ(s.rate_hz, t.rate_hz);
  EXPECT_EQ(s.first_frame, t.first_frame);
  EXPECT_EQ(s.frames, t.frameCount());
  EXPECT_EQ(s.duration_s(), t.duration_s());
  EXPECT_EQ(s.labels, t.labels);
  EXPECT_EQ(s.names, t.names);
  ASSERT_EQ(s.gaps.size(), static_cast<size_t>(t.markerCount()));
  for (int m = 0; m < t.markerCount(); ++m) {
    EXPECT_EQ(s.gaps[static_cast<size_t>(m)], t.gapCount(m)) << "marker " << m;
    EXPECT_EQ(s.validFrames(m), t.valid.col(m).count()) << "marker " << m;
  }
  EXPECT_EQ(s.original_unit, t.original_unit);
  ASSERT_EQ(s.events.size(), t.events.size());
  for (size_t i = 0; i < t.events.size(); ++i) {
    EXPECT_EQ(s.events[i].label, t.events[i].label);
    EXPECT_EQ(s.events[i].context, t.events[i].context);
    EXPECT_EQ(s.events[i].time_s, t.events[i].time_s);
    EXPECT_EQ(s.events[i].frame, t.events[i].frame);
  }
  EXPECT_EQ(s.vertical, t.vertical);
  EXPECT_EQ(s.warnings, t.warnings);
}

// A full read against a summary of the same bytes: the same error text, or
// matching fields. Returns whether both loaded.
template <class Full, class Summary>
bool expectSame(Full full, Summary summary) {
  Take t;
  TakeSummary s;
  const auto a = md::test::catchReadError([&] { t = full(); });
  const auto b = md::test::catchReadError([&] { s = summary(); });
  EXPECT_EQ(b.what, a.what);
  if (a.thrown || b.thrown) return false;
  expectMatches(s, t);
  return true;
}

// The file through readC3d and summarizeC3d(path), and its bytes through
// decodeC3d and summarizeC3d(bytes), also in chunks of a few frames (a long
// take's mix of chunks that hold a frame the vertical-axis rule samples and
// chunks that do not).
void expectSameOutcome(const fs::path& path) {
  SCOPED_TRACE(path.string());
  expectSame([&] { return md::io::readC3d(path); }, [&] { return md::io::summarizeC3d(path); });
  if (!fs::is_regular_file(path) || fs::file_size(path) == 0) return;  // no bytes to decode
  const auto bytes = md::io::detail::readFileBytes(path);
  const auto whole = [&] { return md::io::decodeC3d(bytes, path); };
  expectSame(whole, [&] { return md::io::summarizeC3d(bytes, path); });
  expectSame(whole, [&] { return md::io::detail::summarizeC3d(bytes, path, 1000); });
}

void write(const fs::path& p, const std::vector<uint8_t>& bytes) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// The C3D gap rule stated independently of the decoder: a negative residual
// word (for floats: the residual as a 16-bit word, negative, or not one), a
// NaN or infinite float coordinate, or the exact triple (0, 0, 0).
bool storedGap(const std::array<float, 4>& s, bool isFloat) {
  if (s[0] == 0.0f && s[1] == 0.0f && s[2] == 0.0f) return true;
  if (!isFloat) return static_cast<int16_t>(s[3]) < 0;
  const auto word = md::io::detail::residualWordFromFloat(s[3]);
  return !word || *word < 0 || s[3] < 0.0f || !std::isfinite(s[0]) || !std::isfinite(s[1]) ||
         !std::isfinite(s[2]);
}

}  // namespace

TEST(io_C3dSummary, EverySharedFileSummarisesAsTheFullReaderReads) {
  MD_REQUIRE_SHARED_DATA();
  int files = 0;
  for (const auto& path : md::test::sharedTakes("")) {
    const std::string ext = path.extension().string();
    if (ext != ".c3d" && ext != ".C3D") continue;
    expectSameOutcome(path);
    ++files;
  }
  EXPECT_GT(files, 100);
}

TEST(io_C3dSummary, BundledAndFuzzFilesIncludingTheTruncatedOne) {
  int files = 0;
  for (const auto& dir : {md::test::testData("c3d"), md::test::testData("fuzz-regressions/c3d")})
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().extension() == ".md") continue;
      expectSameOutcome(e.path());
      ++files;
    }
  EXPECT_GE(files, 4);
  // The truncated copy is refused by both, naming the file and the counts.
  const fs::path cut = md::test::testData("c3d/pc_real_truncated.c3d");
  try {
    md::io::summarizeC3d(cut);
    FAIL() << "truncated file accepted";
  } catch (const md::ReadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(cut.string()), std::string::npos) << what;
    EXPECT_NE(what.find("truncated: header promises 89 frames, file holds 40"), std::string::npos)
        << what;
  }
}

TEST(io_C3dSummary, FileErrorsAreTheFullReadersOnes) {
  const auto dir = md::test::tempDir("c3d-summary-errors");
  std::ofstream(dir / "empty.c3d").close();
  std::ofstream(dir / "text.c3d") << std::string(2048, 'a');
  std::ofstream(dir / "short.c3d") << std::string(100, 'P');
  for (const fs::path& p :
       {dir / "missing.c3d", dir, dir / "empty.c3d", dir / "text.c3d", dir / "short.c3d"}) {
    expectSameOutcome(p);
    EXPECT_THROW(md::io::summarizeC3d(p), md::ReadError) << p;
  }
  fs::remove_all(dir);
}

// Every encoding, integer and float, gaps of every kind, analog samples in
// between, several summary chunks, with and without POINT:Y_SCREEN (without
// it the vertical axis is detected from the streamed frames).
TEST(io_C3dSummary, AllEncodingsWithGapsOverManyChunks) {
  const auto dir = md::test::tempDir("c3d-summary");
  int cases = 0;
  for (Processor proc : {Processor::Intel, Processor::Dec, Processor::Mips})
    for (bool isFloat : {false, true})
      for (bool yScreen : {false, true}) {
        SCOPED_TRACE(std::to_string(int(proc)) + (isFloat ? " float" : " int") +
                     (yScreen ? " Y_SCREEN" : ""));
        C3dBuilder b;
        b.proc = proc;
        b.isFloat = isFloat;
        b.scale = 0.5f;
        b.points = 6;
        b.frames = 3001;  // 3001 x 6 x 16 bytes: about six 64 kB chunks of frames
        b.analogChannels = 2;
        b.labels = {"S:LFHD", "S:RFHD", "S:LTOE", "S:RTOE", "S:LWRA", ""};
        if (yScreen) b.extra.push_back(C3dBuilder::text(1, "Y_SCREEN", "+Y"));
        // A figure standing along Y (head 1700 mm above the toes), and the
        // awkward residuals: 32767 and -0 are tracked; 32767.5, -0.25, NaN,
        // and an infinite coordinate are gaps, as are the exact zero triple
        // and negative residual words.
        const float k = isFloat ? 1.0f : 2.0f;  // integer storage: counts of 0.5 mm
        b.sample = [k, isFloat](int64_t f, int m) -> std::array<float, 4> {
          const float height[] = {1700, 1700, 0, 0, 900, 500};
          std::array<float, 4> s{k * float(40 * m - 100), k * height[m], k * float(f % 900), 1.0f};
          const int64_t r = (f * 7 + m * 3) % 53;
          if (r == 0) s[3] = -1.0f;
          if (r == 1) s[0] = s[1] = s[2] = 0.0f;
          if (isFloat) {
            if (r == 2) s[3] = 32767.0f;
            if (r == 3) s[3] = 32767.5f;
            if (r == 4) s[3] = -0.0f;
            if (r == 5) s[3] = -0.25f;
            if (r == 6) s[3] = NAN;
            if (r == 7) s[2] = INFINITY;
          }
          if (m == 5 && f > 100) s[0] = s[1] = s[2] = 0.0f;  // a marker lost for good
          return s;
        };
        const fs::path path = dir / ("take" + std::to_string(cases++) + ".c3d");
        write(path, b.build());
        expectSameOutcome(path);
        const TakeSummary s = md::io::summarizeC3d(path);
        ASSERT_EQ(s.frames, b.frames);
        ASSERT_EQ(s.markerCount(), b.points);
        for (int m = 0; m < b.points; ++m) {
          int64_t expected = 0;
          for (int64_t f = 0; f < b.frames; ++f) {
            auto stored = b.sample(f, m);
            if (proc == Processor::Dec)  // VAX floats have no NaN or infinity: the builder stores 0
              for (float& v : stored)
                if (!std::isfinite(v)) v = 0.0f;
            expected += storedGap(stored, isFloat);
          }
          EXPECT_EQ(s.gaps[static_cast<size_t>(m)], expected) << "marker " << m;
        }
        EXPECT_GT(s.gaps[0], 0);
        EXPECT_EQ(s.vertical, md::Axis::Y);  // stated, or detected from head and toes
      }
  fs::remove_all(dir);
}

// A long take without POINT:Y_SCREEN streams most chunks as the head and
// foot markers' columns only. Here the head marker is tracked only in frames
// of such chunks (2-frame chunks; the vertical-axis rule samples every 5th
// frame), beside markers far off along X: a column decoded from the wrong
// place, or not at all, changes the axis or the reason the warning gives.
TEST(io_C3dSummary, HeadAndFootColumnsDecideTheVerticalAxis) {
  C3dBuilder b;
  b.points = 4;
  b.frames = 1000;
  b.labels = {"S:LFHD", "S:X1", "S:LTOE", "S:X2"};
  b.sample = [](int64_t f, int m) -> std::array<float, 4> {
    if (m == 0) return {10.0f, 1700.0f, float(f), (f % 5 == 2 || f % 5 == 3) ? 1.0f : -1.0f};
    if (m == 2) return {-10.0f, 1.0f, float(f), 1.0f};
    return {5000.0f * float(m), 20.0f * float(m), float(f), 1.0f};
  };
  const auto bytes = b.build();
  const Take t = md::io::decodeC3d(bytes, "columns.c3d");
  ASSERT_EQ(t.vertical, md::Axis::Y);
  ASSERT_NE(t.warnings.back().find("head markers above foot markers"), std::string::npos);
  const size_t frameBytes = 4 * 16;
  expectMatches(md::io::detail::summarizeC3d(bytes, "columns.c3d", 2 * frameBytes), t);
}

// Mutated and cut copies of a valid file: the summary loads exactly the ones
// the full reader loads, with the same fields, and refuses the rest with the
// same message.
TEST(io_C3dSummary, CorruptedFilesAreRefusedWithTheSameWords) {
  C3dBuilder b;
  b.analogChannels = 2;
  b.analogRatio = 2;
  b.frames = 40;
  const auto good = b.build();
  std::mt19937 rng(4321);
  int refused = 0, loaded = 0;
  for (int i = 0; i < 1500; ++i) {
    const auto bytes = md::test::mutatedC3d(good, rng, i);
    SCOPED_TRACE("mutation " + std::to_string(i));
    const bool ok = expectSame([&] { return md::io::decodeC3d(bytes, "mutated.c3d"); },
                               [&] { return md::io::summarizeC3d(bytes, "mutated.c3d"); });
    ++(ok ? loaded : refused);
  }
  EXPECT_GT(refused, 50);  // both outcomes are exercised
  EXPECT_GT(loaded, 50);
}

// Other formats have no streaming summary: summarizeTake is summarize() of
// the full read, and a C3D's equals it too.
TEST(io_TakeSummary, EveryFormatThroughSummarizeTake) {
  for (const char* rel : {"c3d/pc_real.c3d", "c3d/pc_int.c3d"}) {
    const fs::path p = md::test::testData(rel);
    expectMatches(md::io::summarizeTake(p), md::io::readTake(p));
  }
  int others = 0;
  for (const char* folder : {"trc", "bvh"})
    for (const auto& e : fs::directory_iterator(md::test::testData(folder))) {
      const std::string ext = e.path().extension().string();
      if (ext != ".trc" && ext != ".bvh") continue;
      SCOPED_TRACE(e.path().string());
      expectSame([&] { return md::io::readTake(e.path()); },
                 [&] { return md::io::summarizeTake(e.path()); });
      ++others;
    }
  EXPECT_GT(others, 0);
}
