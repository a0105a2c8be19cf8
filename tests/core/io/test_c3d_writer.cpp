// C3D writer: round trips (synthetic and real files), > 65,535 frames, atomic writes.
#include "TestData.h"
#include "io/C3dReader.h"
#include "io/C3dWriter.h"

#include <gtest/gtest.h>

#include <cmath>

using md::Take;

namespace {

Take makeTake(int64_t frames, int markers) {
  Take t;
  t.name = "synthetic";
  t.format = "c3d";
  t.rate_hz = 120.0;
  t.first_frame = 7;
  for (int m = 0; m < markers; ++m) {
    std::string name = "M";
    name += std::to_string(m);
    t.names.push_back(name);
    t.labels.push_back(std::string("Subj:").append(name));
  }
  t.resize(frames, markers);
  for (int64_t f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m) {
      if ((f + m) % 17 == 3) continue;  // a gap
      t.valid(f, m) = true;
      t.positions(f, 3 * m) = 0.1 * double(f) + m;
      t.positions(f, 3 * m + 1) = -1234.5678 + m;
      t.positions(f, 3 * m + 2) = 1e-3 * double(f * m) + 900.0;
    }
  t.events.push_back({"Foot Strike", "Left", 0.5, 61});
  t.events.push_back({"Foot Off", "Right", 75.25, 9031});
  t.vertical = md::Axis::Y;
  return t;
}

// Equal to float precision: the writer stores 32-bit floats.
void expectSameTake(const Take& a, const Take& b) {
  ASSERT_EQ(a.frameCount(), b.frameCount());
  ASSERT_EQ(a.markerCount(), b.markerCount());
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_FLOAT_EQ(float(a.rate_hz), float(b.rate_hz));
  EXPECT_TRUE((a.valid == b.valid).all());
  for (int64_t f = 0; f < a.frameCount(); ++f)
    for (int c = 0; c < a.positions.cols(); ++c) {
      if (!a.valid(f, c / 3)) {
        ASSERT_TRUE(std::isnan(b.positions(f, c)));
        continue;
      }
      ASSERT_EQ(float(a.positions(f, c)), float(b.positions(f, c))) << f << " " << c;
    }
}

}  // namespace

TEST(io_C3dWriter, RoundTripKeepsEverything) {
  const Take t = makeTake(500, 5);
  const auto dir = md::test::tempDir("c3d-writer");
  const auto path = dir / "take.c3d";
  md::io::writeC3d(t, path);
  const Take r = md::io::readC3d(path);
  expectSameTake(t, r);
  EXPECT_EQ(r.names, t.names);
  EXPECT_EQ(r.original_unit, "mm");
  EXPECT_EQ(r.vertical, md::Axis::Y);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].label, "Foot Strike");
  EXPECT_EQ(r.events[0].context, "Left");
  EXPECT_NEAR(r.events[1].time_s, 75.25, 1e-5);
  EXPECT_EQ(r.events[1].frame, 9031);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();

  // A second write of what was read is byte-identical: exact to float precision.
  EXPECT_EQ(md::io::encodeC3d(r), md::io::encodeC3d(md::io::readC3d(path)));
  // Atomic: nothing but the target is left in the folder.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(io_C3dWriter, GapsAreStoredAsZeroWithResidualMinusOne) {
  const Take t = makeTake(20, 2);
  const auto bytes = md::io::encodeC3d(t);
  const size_t data = (size_t(bytes[16] | (bytes[17] << 8)) - 1) * 512;
  // Frame 3, marker 0 is a gap ((3 + 0) % 17 == 3).
  const uint8_t* p = bytes.data() + data + 3 * 2 * 16;
  float v[4];
  std::memcpy(v, p, 16);
  EXPECT_EQ(v[0], 0.0f);
  EXPECT_EQ(v[1], 0.0f);
  EXPECT_EQ(v[2], 0.0f);
  EXPECT_EQ(v[3], -1.0f);
}

TEST(io_C3dWriter, MoreThan65535Frames) {
  const Take t = makeTake(70000, 2);
  const auto dir = md::test::tempDir("c3d-long");
  const auto path = dir / "long.c3d";
  md::io::writeC3d(t, path);
  const Take r = md::io::readC3d(path);
  EXPECT_EQ(r.frameCount(), 70000);
  EXPECT_EQ(r.first_frame, 7);
  expectSameTake(t, r);
  std::filesystem::remove_all(dir);
}

TEST(io_C3dWriter, ZeroMarkersAndManyLabels) {
  const Take empty = makeTake(5, 0);
  const Take r0 = md::io::decodeC3d(md::io::encodeC3d(empty), "empty.c3d");
  EXPECT_EQ(r0.markerCount(), 0);
  EXPECT_EQ(r0.frameCount(), 5);
  const Take many = makeTake(3, 300);  // LABELS + LABELS2
  const Take r1 = md::io::decodeC3d(md::io::encodeC3d(many), "many.c3d");
  expectSameTake(many, r1);
}

TEST(io_C3dWriter, UnwritableTargetThrows) {
  const Take t = makeTake(5, 1);
  EXPECT_THROW(md::io::writeC3d(t, "/nonexistent-dir/x/take.c3d"), std::runtime_error);
}

TEST(io_C3dWriter, RealFilesRoundTrip) {
  MD_REQUIRE_SHARED_DATA();
  for (const char* f : {"c3d-org/sample_02/pc_real.c3d", "c3d-org/sample_01/Eb015vi.c3d",
                        "choreonet/c3d/mm_tg_03_1.c3d"}) {
    const Take a = md::io::readC3d(md::test::sharedData(f));
    const Take b = md::io::decodeC3d(md::io::encodeC3d(a), "copy.c3d");
    expectSameTake(a, b);
    EXPECT_EQ(b.events.size(), a.events.size()) << f;
  }
}
