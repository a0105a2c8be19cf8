// C3D reader on synthetic files: every encoding, gaps, units, labels,
// analog skipping, frame counts beyond 16 bits, disagreements and refusals.
#include "C3dBuilder.h"
#include "TestData.h"
#include "io/C3dReader.h"
#include "io/ReadError.h"
#include "io/detail/C3dBinary.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>

using md::ReadError;
using md::Take;
using md::io::decodeC3d;
using md::test::C3dBuilder;
using md::test::Processor;

namespace {

Take decode(const std::vector<uint8_t>& bytes) { return decodeC3d(bytes, "synthetic.c3d"); }

bool hasWarning(const Take& t, const std::string& part) {
  for (const auto& w : t.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

std::string refusal(const std::vector<uint8_t>& bytes) {
  try {
    decode(bytes);
  } catch (const ReadError& e) {
    return e.what();
  }
  return "(loaded)";
}

}  // namespace

TEST(io_C3dBinary, VaxFloatDecodesKnownPatterns) {
  // VAX 1.0: exponent 129, zero fraction: word 0x4080 stored little-endian first.
  const uint8_t one[4] = {0x80, 0x40, 0x00, 0x00};
  EXPECT_EQ(md::io::detail::decodeVaxFloat(one), 1.0f);
  const uint8_t minusHalf[4] = {0x00, 0xc0, 0x00, 0x00};  // sign, exponent 128
  EXPECT_EQ(md::io::detail::decodeVaxFloat(minusHalf), -0.5f);
  const uint8_t zero[4] = {0, 0, 0, 0};
  EXPECT_EQ(md::io::detail::decodeVaxFloat(zero), 0.0f);
  for (float v : {248.583f, -1e-30f, 3.0e30f, 0.08333f, -1.0f}) {
    uint8_t b[4];
    md::io::detail::encodeVaxFloat(v, b);
    EXPECT_EQ(md::io::detail::decodeVaxFloat(b), v) << v;
  }
}

TEST(io_C3dBinary, ResidualFloatConvertsWithoutUndefinedBehaviour) {
  using md::io::detail::residualWordFromFloat;
  EXPECT_FALSE(residualWordFromFloat(32768.0f));
  EXPECT_FALSE(residualWordFromFloat(-32769.0f));
  EXPECT_FALSE(residualWordFromFloat(NAN));
  EXPECT_FALSE(residualWordFromFloat(INFINITY));
  EXPECT_FALSE(residualWordFromFloat(1e30f));
  EXPECT_EQ(*residualWordFromFloat(-1.0f), -1);
  EXPECT_EQ(*residualWordFromFloat(32767.0f), 32767);
  EXPECT_EQ(*residualWordFromFloat(5.7f), 5);
}

TEST(io_C3dReader, AllSixEncodingsDecodeTheSameValues) {
  std::vector<Take> takes;
  for (Processor p : {Processor::Intel, Processor::Dec, Processor::Mips})
    for (bool fl : {false, true}) {
      C3dBuilder b;
      b.proc = p;
      b.isFloat = fl;
      b.scale = 0.5f;
      // Float files store scaled values; integer files the counts.
      b.sample = [fl](int64_t f, int m) {
        const float k = fl ? 0.5f : 1.0f;
        return std::array<float, 4>{k * float(10 * m + f + 1), k * float(-2 * f - 3),
                                    k * float(100 + m), 1.0f};
      };
      takes.push_back(decode(b.build()));
    }
  for (const auto& t : takes) {
    ASSERT_EQ(t.frameCount(), 10);
    ASSERT_EQ(t.markerCount(), 2);
    EXPECT_DOUBLE_EQ(t.rate_hz, 100.0);
    EXPECT_DOUBLE_EQ(t.positions(3, 3), 0.5 * (10 + 3 + 1));  // marker 1 x, frame 3
    EXPECT_DOUBLE_EQ(t.positions(3, 4), 0.5 * (-2 * 3 - 3));
    EXPECT_TRUE((t.positions.array() == takes[0].positions.array()).all());
    EXPECT_TRUE(t.valid.all());
  }
}

TEST(io_C3dReader, GapsBecomeNaNNeverZeros) {
  for (bool fl : {false, true}) {
    C3dBuilder b;
    b.isFloat = fl;
    b.points = 3;
    b.labels = {"A", "B", "C"};
    b.sample = [fl](int64_t f, int m) {
      if (f == 2 && m == 0) return std::array<float, 4>{5, 6, 7, -1};  // residual -1
      if (f == 3 && m == 1) return std::array<float, 4>{0, 0, 0, 1};   // zero triple
      if (fl && f == 4 && m == 2) return std::array<float, 4>{0, 0, 0, 32768.0f};
      if (fl && f == 5 && m == 2) return std::array<float, 4>{1, 2, 3, 1e20f};  // out of range
      if (fl && f == 6 && m == 2) return std::array<float, 4>{1, 2, 3, -0.5f};  // negative
      return std::array<float, 4>{1, 2, 3, 0};
    };
    const Take t = decode(b.build());
    EXPECT_FALSE(t.valid(2, 0));
    EXPECT_TRUE(std::isnan(t.positions(2, 0)));
    EXPECT_FALSE(t.valid(3, 1));
    EXPECT_TRUE(std::isnan(t.positions(3, 5)));
    EXPECT_EQ(t.gapCount(0), 1);
    EXPECT_EQ(t.gapCount(1), 1);
    EXPECT_EQ(t.gapCount(2), fl ? 3 : 0);
    EXPECT_TRUE(t.valid(0, 0));
  }
}

TEST(io_C3dReader, UnitsConvertToMillimetres) {
  struct Case {
    std::optional<std::string> units;
    double factor;
    const char* unit;
    bool warns;
  };
  for (const Case& c :
       {Case{"mm", 1, "mm", false}, Case{"m", 1000, "m", false}, Case{"mete", 1000, "m", false},
        Case{"meters", 1000, "m", false}, Case{"cm", 10, "cm", false}, Case{"  ", 1, "mm", true},
        Case{std::nullopt, 1, "mm", true}}) {
    C3dBuilder b;
    b.units = c.units;
    const Take t = decode(b.build());
    EXPECT_EQ(t.original_unit, c.unit) << c.units.value_or("(none)");
    EXPECT_DOUBLE_EQ(t.positions(0, 0), 1.0 * c.factor);
    EXPECT_EQ(hasWarning(t, "assuming millimetres"), c.warns);
  }
}

TEST(io_C3dReader, IntegerStorageAppliesScale) {
  C3dBuilder b;
  b.isFloat = false;
  b.scale = 0.25f;
  const Take t = decode(b.build());
  EXPECT_DOUBLE_EQ(t.positions(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(t.positions(0, 1), -0.75);
}

TEST(io_C3dReader, LabelsUseOnlyTheFirstUsedAndContinueInLabels2) {
  C3dBuilder b;
  b.points = 3;
  b.labels = {"S:A", "S:B", "S:C", "X", "Y"};  // more labels than points (Eb015 style)
  b.labelsPerParam = 2;                        // LABELS, LABELS2, LABELS3
  const Take t = decode(b.build());
  ASSERT_EQ(t.markerCount(), 3);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"S:A", "S:B", "S:C"}));
  EXPECT_EQ(t.names, (std::vector<std::string>{"A", "B", "C"}));
}

TEST(io_C3dReader, LockedNamesAndMultiDimensionalParameters) {
  C3dBuilder b;
  b.lockedGroups = true;
  // A 3-D float array (like FORCE_PLATFORM:CORNERS 3 x 4 x 2) and a locked byte parameter.
  std::vector<float> corners(24);
  for (int i = 0; i < 24; ++i) corners[i] = float(i);
  b.extra.push_back({5, "CORNERS", 4, {3, 4, 2}, b.f32s(corners)});
  b.extra.push_back({5, "FLAGS", 1, {3}, {7, 8, 9}, true});
  const Take t = decode(b.build());
  EXPECT_EQ(t.frameCount(), 10);
  EXPECT_EQ(t.labels[0], "Subj:A");
}

TEST(io_C3dReader, SkipsAnalogSamplesBetweenFrames) {
  for (bool fl : {false, true}) {
    C3dBuilder b;
    b.isFloat = fl;
    b.analogChannels = 3;
    b.analogRatio = 4;
    const Take t = decode(b.build());
    ASSERT_EQ(t.frameCount(), 10);
    EXPECT_NEAR(t.positions(9, 0), (fl ? 1.0 : 0.1) * 10, 1e-6);  // last frame marker 0 x
    EXPECT_TRUE(t.valid.all());
  }
}

TEST(io_C3dReader, ZeroPointsLoadAsEmptyTake) {
  C3dBuilder b;
  b.points = 0;
  b.labels = {};
  b.analogChannels = 2;
  const Take t = decode(b.build());
  EXPECT_EQ(t.markerCount(), 0);
  EXPECT_EQ(t.frameCount(), 10);
}

TEST(io_C3dReader, FirstFrameAsStoredAndHeaderEvents) {
  C3dBuilder b;
  b.first = 300;
  auto bytes = b.build();
  // Two header events (word 151 count; times at byte 304; labels at 396).
  bytes[300] = 2;
  b.f32(&bytes[304], 0.05f);
  b.f32(&bytes[308], 0.08f);
  std::memcpy(&bytes[396], "RHS LTO ", 8);
  const Take t = decode(bytes);
  EXPECT_EQ(t.first_frame, 300);
  ASSERT_EQ(t.events.size(), 2u);
  EXPECT_EQ(t.events[0].label, "RHS");
  EXPECT_NEAR(t.events[1].time_s, 0.08, 1e-6);
  EXPECT_EQ(t.events[0].frame, 6);  // t = (frame - 1) / rate
}

TEST(io_C3dReader, MoreThan65535FramesFromFileLengthWhenPointFramesIsMinusOne) {
  C3dBuilder b;
  b.points = 1;
  b.labels = {"M"};
  b.frames = 70000;
  b.headerLast = 65535;
  b.pointFramesWord = 0xffff;  // int16 -1
  const Take t = decode(b.build());
  EXPECT_EQ(t.frameCount(), 70000);
  EXPECT_DOUBLE_EQ(t.positions(69999, 0), 70000.0);
}

TEST(io_C3dReader, MoreThan65535FramesFromTrialFields) {
  C3dBuilder b;
  b.points = 1;
  b.labels = {"M"};
  b.frames = 70000;
  b.headerLast = 65535;
  b.trial = std::make_pair(1u, 70000u);
  const Take t = decode(b.build());
  EXPECT_EQ(t.frameCount(), 70000);
  EXPECT_EQ(t.first_frame, 1);
}

TEST(io_C3dReader, MoreThan65535FramesFromFloatPointFrames) {
  C3dBuilder b;
  b.points = 1;
  b.labels = {"M"};
  b.frames = 70000;
  b.headerLast = 65535;
  b.pointFramesFloat = 70000.0f;
  EXPECT_EQ(decode(b.build()).frameCount(), 70000);
}

TEST(io_C3dReader, DataStartDisagreementPrefersThePlausibleOneAndWarns) {
  C3dBuilder b;
  b.paramDataStart = 1;  // points at the header (Dance1.c3d style)
  const Take t = decode(b.build());
  EXPECT_DOUBLE_EQ(t.positions(0, 0), 1.0);
  EXPECT_TRUE(hasWarning(t, "DATA_START"));
}

TEST(io_C3dReader, PointCountDisagreementUsesTheOneThatFitsTheFile) {
  C3dBuilder b;
  b.pointUsed = 3;  // kyowadengyo style: parameter says one point more than stored
  const Take t = decode(b.build());
  EXPECT_EQ(t.markerCount(), 2);
  EXPECT_TRUE(hasWarning(t, "POINT:USED"));
}

TEST(io_C3dReader, NoParameterSectionUsesTheHeader) {
  C3dBuilder b;
  b.noParameters = true;
  const Take t = decode(b.build());
  EXPECT_EQ(t.frameCount(), 10);
  EXPECT_EQ(t.markerCount(), 2);
  EXPECT_EQ(t.labels[0], "");
  EXPECT_EQ(t.names[0], "#1");
  EXPECT_TRUE(hasWarning(t, "no parameters"));
}

TEST(io_C3dReader, TruncatedFileIsRefusedWithCounts) {
  C3dBuilder b;
  b.frames = 100;
  auto bytes = b.build();
  bytes.erase(bytes.end() - 40 * 32, bytes.end());  // drop 40 frames of 2 float points
  const std::string e = refusal(bytes);
  EXPECT_NE(e.find("truncated: header promises 100 frames, file holds 60"), std::string::npos) << e;
  EXPECT_NE(e.find("synthetic.c3d"), std::string::npos);
  EXPECT_NE(e.find("at byte"), std::string::npos);
}

TEST(io_C3dReader, HugeFrameClaimInTinyFileIsRefusedAtOnce) {
  C3dBuilder b;
  b.frames = 3;
  b.headerLast = 65535;
  b.trial = std::make_pair(1u, 1000000000u);  // 1e9 frames
  const auto bytes = b.build();
  ASSERT_LT(bytes.size(), 4096u);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = refusal(bytes);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(200));
  EXPECT_NE(e.find("promises 1000000000 frames"), std::string::npos) << e;
}

TEST(io_C3dReader, RefusesNonC3dAndShortFiles) {
  EXPECT_NE(refusal({}).find("empty"), std::string::npos);
  EXPECT_NE(refusal(std::vector<uint8_t>(100, 0x50)).find("too short"), std::string::npos);
  std::vector<uint8_t> text(1024, 'a');
  EXPECT_NE(refusal(text).find("not a C3D file"), std::string::npos);
}

TEST(io_C3dReader, FileErrorsNameTheFile) {
  const auto dir = md::test::tempDir("c3d-errors");
  auto msg = [](const std::filesystem::path& p) {
    try {
      md::io::readC3d(p);
    } catch (const ReadError& e) {
      EXPECT_EQ(e.file(), p);
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_NE(msg(dir / "missing.c3d").find("no such file"), std::string::npos);
  EXPECT_NE(msg(dir).find("directory"), std::string::npos);
  std::ofstream(dir / "empty.c3d").close();
  EXPECT_NE(msg(dir / "empty.c3d").find("empty"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Mutated and cut copies of a valid file: each either loads or throws
// ReadError; never crashes, hangs or throws anything else (run under the
// sanitizer build to catch out-of-bounds reads).
TEST(io_C3dReader, SurvivesCorruptedFiles) {
  C3dBuilder b;
  b.analogChannels = 2;
  b.analogRatio = 2;
  const auto good = b.build();
  std::mt19937 rng(1234);
  for (int i = 0; i < 3000; ++i) {
    const auto bytes = md::test::mutatedC3d(good, rng, i);
    try {
      decode(bytes);
    } catch (const ReadError&) {
    }
  }
}
